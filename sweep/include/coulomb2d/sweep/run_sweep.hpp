#pragma once
// A sweep (or one shard of it) on the threads of one machine, into its output files.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "coulomb2d/sweep/output.hpp"
#include "coulomb2d/sweep/runner.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep {

struct SweepJob {
  std::filesystem::path stem; ///< output STEM (.csv, .jsonl)
  Shard shard;                ///< {0, 1}: the whole sweep
  OpenMode mode = OpenMode::create;
  unsigned threads = 0; ///< 0: all cores
  bool progress = false;
};

struct SweepReport {
  std::size_t points = 0;   ///< points of the shard
  std::size_t resumed = 0;  ///< rows already in the output
  std::size_t computed = 0; ///< rows computed by this run
  double seconds = 0.0;     ///< wall time of the computation (reading the output back included)
  /// Rows of the output per status, and the first message of each status.
  std::map<std::string, std::size_t> statuses;
  std::map<std::string, std::string> first_message;
  OutputPaths paths;
  bool all_finished() const;
};

/// Runs the points of the shard that are not yet in the output and counts the statuses of all
/// its rows. Throws OutputError.
SweepReport run_sweep(const Sweep&, const SweepJob&);

/// Counts the statuses of the rows of a JSON-lines output.
void count_statuses(const std::filesystem::path& jsonl, SweepReport&);

} // namespace coulomb2d::sweep
