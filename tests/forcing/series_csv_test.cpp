// Reading time series from CSV (series_csv.hpp) and the extensions beyond the samples: no row is
// lost, a header is detected, blanks or commas separate, one file may hold several columns, every
// message names a line of the file, and what is not a regular file is refused unread.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "coulomb2d/series_csv.hpp"

using namespace coulomb2d;
namespace fs = std::filesystem;

namespace {

// A file in a fresh temporary folder, removed with the fixture.
class SeriesCsv : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coulomb2d-series-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // The message of the SeriesError reading `text` gives ("" when it reads).
  std::string error(const std::string& text, SeriesFile src = {}) {
    src.file = write("f.csv", text);
    try {
      read_series_csv(src);
    } catch (const SeriesError& e) {
      return e.what();
    }
    return "";
  }
  Series read(const std::string& text, SeriesFile src = {}) {
    src.file = write("f.csv", text);
    return read_series_csv(src);
  }
  fs::path dir_;
};

} // namespace

TEST_F(SeriesCsv, AHeaderlessFileKeepsItsFirstRow) {
  // The first line used to be dropped as a header even when it was numbers.
  const Series s = read("0,0.1\n1,0.2\n2,0.3\n");
  EXPECT_EQ(s.times(), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(s.values(), (std::vector<double>{0.1, 0.2, 0.3}));
  const Series h = read("t,F\n0,0.1\n1,0.2\n");
  EXPECT_EQ(h.times(), (std::vector<double>{0, 1}));
}

TEST_F(SeriesCsv, BlanksOrCommasCrlfCommentsAndBlankLines) {
  const std::vector<double> t{0, 1, 2}, F{0.5, -0.25, 1e-3};
  for (const std::string text : {"0 0.5\n1 -0.25\n2 1e-3\n", "0\t0.5\n1\t\t-0.25\n  2   +1e-3  \n",
                                 "# comment\r\nt F\r\n0, 0.5\r\n\r\n1 ,-0.25\r\n# more\r\n2,1e-3",
                                 "\xEF\xBB\xBFt,F\n0,0.5\n1,-0.25\n2,1e-3\n"}) {
    SCOPED_TRACE(text);
    const Series s = read(text);
    EXPECT_EQ(s.times(), t);
    EXPECT_EQ(s.values(), F);
  }
}

TEST_F(SeriesCsv, SeveralColumnsByNameOrNumber) {
  const std::string text = "t,Fx,Fy\n0,0.1,0.2\n10,0.3,0.4\n";
  SeriesFile by_name;
  by_name.column_name = "Fy";
  EXPECT_EQ(read(text, by_name).values(), (std::vector<double>{0.2, 0.4}));
  SeriesFile by_number;
  by_number.column_number = 2;
  EXPECT_EQ(read(text, by_number).values(), (std::vector<double>{0.1, 0.3}));
  by_number.column_number = 3;
  EXPECT_EQ(read("0 0.1 0.2\n10 0.3 0.4\n", by_number).values(), (std::vector<double>{0.2, 0.4}));
  // Which column, when there are several, is the user's choice: refused without one.
  try {
    read(text);
    FAIL();
  } catch (const SeriesError& e) {
    EXPECT_TRUE(e.about_column());
    EXPECT_NE(std::string(e.what()).find("has 3 columns (t, Fx, Fy)"), std::string::npos);
  }
  SeriesFile bad;
  bad.column_name = "fy";
  EXPECT_NE(error(text, bad).find("no column is named 'fy' (the header, line 1, names: t, Fx, Fy)"),
            std::string::npos);
  bad.column_name = "t";
  EXPECT_NE(error(text, bad).find("is the first column, the time"), std::string::npos);
}

// Every message names a line of the file: blank and comment lines count, data rows do not.
TEST_F(SeriesCsv, MessagesNameFileLines) {
  EXPECT_NE(error("t,F\n\n# c\n0,0\nx,1\n").find("f.csv: line 5: not a row of numbers: 'x,1'"),
            std::string::npos);
  EXPECT_NE(error("t,F\n0,0\n\n2,1\n1,2\n").find("line 5: the time decreases"), std::string::npos);
  EXPECT_NE(error("0,0\n1,inf\n").find("line 2: the value is not a finite number"),
            std::string::npos);
  EXPECT_NE(error("0,0\n\n1e999,1\n").find("line 3: the time is not a finite number"),
            std::string::npos);
  EXPECT_NE(error("# c\n0,0\n1,1,1\n").find("line 3: 3 columns, but the first row (line 2) has 2"),
            std::string::npos);
  EXPECT_NE(error("t,F\n0,0\n").find("line 2: a single data row"), std::string::npos);
  SeriesFile cubic;
  cubic.interpolation = Series::Interpolation::cubic;
  EXPECT_NE(error("0,0\n1,1\n1,2\n2,0\n", cubic).find("line 3: the time repeats"),
            std::string::npos);
  EXPECT_NE(error("0,0\n1,1\n1,2\n1,3\n").find("line 4: the time appears three times"),
            std::string::npos);
  // "0;0" has no number in it, so it reads as a header; the next line is then no row.
  EXPECT_NE(error("0;0\n1;1\n")
                .find("line 2: not a row of numbers: '1;1' ('1;1' is not a number; "
                      "fields are separated by commas or blanks, not ';')"),
            std::string::npos)
      << error("0;0\n1;1\n");
  EXPECT_NE(error("time,1\n0,0\n").find("a header line has no number in it"), std::string::npos);
}

// What the file is, said as such (all three were "empty series file").
TEST_F(SeriesCsv, WhatIsNotASeriesIsNamed) {
  EXPECT_NE(error("").find("is empty (0 bytes)"), std::string::npos);
  EXPECT_NE(error("\n  \n# only a comment\n").find("holds no data rows"), std::string::npos);
  EXPECT_NE(error("t,F\n").find("holds a header (line 1) but no data rows"), std::string::npos);
  EXPECT_NE(error("t,F\r0,0\r1,1\r").find("line 1: a carriage return (CR) without a line feed"),
            std::string::npos);
  const auto refused = [](const fs::path& p) -> std::string {
    try {
      read_series_csv(p, Series::Interpolation::linear);
    } catch (const SeriesError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refused(dir_).find("is a directory, not a CSV file"), std::string::npos);
  EXPECT_NE(refused("/dev/zero").find("is a character device"), std::string::npos);
  EXPECT_NE(refused(dir_ / "absent.csv").find("No such file or directory"), std::string::npos);
  const fs::path fifo = dir_ / "pipe.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(refused(fifo).find("is a named pipe (FIFO)"), std::string::npos); // never opened
  // A file past the size limit is refused from its size, unread (a sparse file: no disk used).
  const fs::path big = dir_ / "big.csv";
  std::ofstream(big) << "0,0\n1,1\n";
  fs::resize_file(big, series_max_file_bytes + 1);
  EXPECT_NE(refused(big).find("larger than 64 MiB"), std::string::npos) << refused(big);
}

TEST(SeriesExtension, HoldZeroPeriodic) {
  const std::vector<double> t{1.0, 2.0, 3.0}, F{1.0, 3.0, 2.0};
  using E = Series::Extension;
  const Series none(t, F, Series::Interpolation::linear);
  const Series hold(t, F, Series::Interpolation::linear, E::hold);
  const Series zero(t, F, Series::Interpolation::linear, E::zero);
  const Series per(t, F, Series::Interpolation::linear, E::periodic);
  for (const Series* s : {&none, &hold}) {
    EXPECT_EQ(s->value(0.0), 1.0);
    EXPECT_EQ(s->value(5.0), 2.0);
    EXPECT_EQ(s->rate(5.0), 0.0);
  }
  EXPECT_EQ(zero.value(0.999), 0.0);
  EXPECT_EQ(zero.value(1.0), 1.0);
  EXPECT_EQ(zero.value(3.0), 2.0);
  EXPECT_EQ(zero.value(3.001), 0.0);
  // Periodic with P = 2: F(t + 2k) = F(t), right-continuous at the joins (F(3) = F(1) = 1).
  EXPECT_EQ(per.value(1.5), 2.0);
  EXPECT_EQ(per.value(3.5), 2.0);
  EXPECT_EQ(per.value(-0.5), 2.0);
  EXPECT_EQ(per.value(1001.5), 2.0);
  EXPECT_EQ(per.value(3.0), 1.0);
  EXPECT_EQ(per.rate(5.25), 2.0);
  EXPECT_EQ(per.rate(6.25), -1.0);
  // The breakpoints repeat: 1, 2, 3 = 1 + P, 4, 5, ...
  EXPECT_EQ(per.next_breakpoint(0.5), 1.0);
  EXPECT_EQ(per.next_breakpoint(2.5), 3.0);
  EXPECT_EQ(per.next_breakpoint(3.0), 4.0);
  EXPECT_EQ(per.next_breakpoint(1e6 + 0.5), 1e6 + 1.0);
  EXPECT_EQ(none.next_breakpoint(3.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(to_string(E::periodic), "periodic");
}
