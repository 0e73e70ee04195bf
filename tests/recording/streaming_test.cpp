// `run --out` streams trajectory.csv as the run computes it (TrajectoryCsvWriter on
// SolveOptions::sink, trajectory_writer.hpp): the file is byte for byte the one
// write_trajectory_csv writes from a run that stores every sample (the rows of the days before
// streaming), for the exact event solver and Xia's dopri5, while the streaming run stores only
// its last period. (Resident memory of a 10 000-period run: docs/run.md, measured with
// /usr/bin/time -v; not a timed test.)
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "coulomb2d/output.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory_writer.hpp"

namespace coulomb2d {
namespace {

constexpr double pi = std::numbers::pi;

std::string read(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Streaming, CsvIsTheStoredRunsRows) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("coulomb2d-streaming-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (Model m : {Model::exact, Model::xia}) {
    Scene s;
    s.system.xi_x = 1.0;
    s.system.xi_y = 1.0;
    s.system.mu_s = 0.4;
    s.system.mu_k = 0.4;
    s.forcing.x = AxisForcing({Harmonic{0.5, 0.2, 0.0}});
    s.forcing.y = AxisForcing({Harmonic{0.5, 0.2, pi / 4}});
    s.run.model = m;
    s.run.method = m == Model::exact ? Method::event : Method::dopri5;
    s.run.alpha = 1e3;
    const double T = 2 * pi / 0.2;
    s.run.duration = 6 * T;
    const std::string name(to_string(m));

    const Solution stored = solve(s, {});
    ASSERT_TRUE(stored.ok());
    write_trajectory_csv(dir / (name + "-stored.csv"), stored);

    TrajectoryCsvWriter w(dir / (name + "-streamed.csv"));
    SolveOptions o;
    o.record_from = run_duration(s) - T;
    o.sink = w.sink();
    const Solution streamed = solve(s, o);
    w.close();
    ASSERT_TRUE(streamed.ok());
    EXPECT_LT(streamed.samples.size(), stored.samples.size() / 4) << name; // one period of six

    const std::string a = read(dir / (name + "-stored.csv")),
                      b = read(dir / (name + "-streamed.csv"));
    EXPECT_EQ(w.rows(), static_cast<std::int64_t>(stored.samples.size())) << name;
    EXPECT_GT(a.size(), 100'000u) << name;
    EXPECT_TRUE(a == b) << name << ": " << a.size() << " vs " << b.size() << " bytes";
    EXPECT_EQ(a.substr(0, a.find('\n')), "t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode") << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(Streaming, AWriteErrorIsReported) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TrajectoryCsvWriter w("/dev/full");
  Sample s;
  for (int i = 0; i < 100'000; ++i) w.write(s); // > the 1 MiB buffer: the disk-full error shows
  EXPECT_THROW(w.close(), std::runtime_error);
}

} // namespace
} // namespace coulomb2d
