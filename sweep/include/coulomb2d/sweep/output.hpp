#pragma once
// The output files of a sweep: STEM.csv (header + one row per point) and STEM.jsonl (one JSON
// object per point), both in grid order, appended one complete line at a time.
//
// Rows arrive in any order (threads, MPI ranks). A row that is next in grid order goes into both
// files at once; a row that arrives early waits in memory and in STEM.pending (one line per
// row: the JSON line, a tab, the CSV line), so that an interrupted sweep loses only the points
// in flight. --resume reads the files back: a trailing partial line (the process was killed
// mid-write, or the machine went down) is cut off, every row must be the point of this sweep it
// claims to be, the two files are cut to the rows they share, and the pending rows are taken
// back. The files are flushed to disk (fdatasync) at most every second and at the end; the
// pending file is removed when every row is written.
#include <cstddef>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "coulomb2d/sweep/rows.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep {

/// An output file that cannot be used: it exists (without --resume or --overwrite), it belongs
/// to another sweep, or it cannot be written. The message names the file.
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct OutputPaths {
  std::filesystem::path csv, jsonl, pending;
};
/// STEM.csv, STEM.jsonl, STEM.pending (a trailing .csv or .jsonl of STEM is dropped first).
OutputPaths output_paths(const std::filesystem::path& stem);

enum class OpenMode {
  create,    ///< new files; refuse existing ones
  overwrite, ///< new files, replacing existing ones
  resume,    ///< continue existing files (or create them)
};

class SweepOutput {
public:
  /// The output of points [begin, end) of the sweep (a shard, or all of it).
  SweepOutput(const Sweep&, const std::filesystem::path& stem, std::size_t begin, std::size_t end,
              OpenMode);
  ~SweepOutput();
  SweepOutput(const SweepOutput&) = delete;
  SweepOutput& operator=(const SweepOutput&) = delete;

  /// The points of [begin, end) that are not in the output yet, in grid order.
  std::vector<std::size_t> todo() const;
  /// Rows found in the files (and the pending file) when they were opened.
  std::size_t resumed() const { return resumed_; }
  /// Adds a computed row; thread-safe.
  void add(const Row&);
  /// Every row written: flushes to disk and removes the pending file. Throws OutputError when
  /// rows are missing.
  void finish();
  const OutputPaths& paths() const { return paths_; }

private:
  void write_in_order(const Row&);
  void append(int fd, const std::filesystem::path&, const std::string& line);
  void sync(bool force);

  const Sweep& sweep_;
  OutputPaths paths_;
  std::size_t begin_, end_, next_;
  std::size_t resumed_ = 0;
  std::map<std::size_t, Row> early_;
  int csv_fd_ = -1, jsonl_fd_ = -1, pending_fd_ = -1;
  double last_sync_ = 0.0;
  mutable std::mutex mutex_;
};

} // namespace coulomb2d::sweep
