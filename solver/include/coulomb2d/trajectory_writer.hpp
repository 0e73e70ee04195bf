#pragma once
// The trajectory as CSV, written while the run computes it (SolveOptions::sink): resident memory
// does not grow with the run. Columns t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode (mode 0 slip, 1 stick),
// full precision; the rows of write_trajectory_csv (output.hpp) for the same samples. With an
// event column (the uniform grid of `run --sample-dt`, resample.hpp) a last column `event` is 1
// on the two rows of a switch (before and after it) and 0 on the grid rows.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "coulomb2d/solution.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d {

class TrajectoryCsvWriter {
public:
  /// Creates (truncates) the file and writes the header. Throws std::runtime_error naming the
  /// file when it cannot be created.
  explicit TrajectoryCsvWriter(const std::filesystem::path& file, bool event_column = false);
  TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
  TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;
  ~TrajectoryCsvWriter(); ///< closes the file if close() was not called (errors then unreported)

  /// One row; `event` fills the event column (ignored without it).
  void write(const Sample& s, bool event = false);
  /// A sink that writes every sample it receives (the writer must outlive the run).
  SampleSink sink();
  /// Flushes and closes. Throws std::runtime_error naming the file on a write error (disk full).
  void close();
  std::int64_t rows() const { return rows_; }
  const std::filesystem::path& file() const { return file_; }

private:
  std::filesystem::path file_;
  std::unique_ptr<FILE, int (*)(FILE*)> f_;
  bool event_column_;
  std::int64_t rows_ = 0;
  bool failed_ = false;
};

} // namespace coulomb2d
