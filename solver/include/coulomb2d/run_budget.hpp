#pragma once
// What a run will store and write, predicted from the scene before it starts, and the documented
// limits past which `coulomb2d run` refuses it (exit 2, with the numbers and the key to change;
// docs/run.md). Samples are stored for the analysis window only (SolveOptions::record_from) and
// streamed to disk (SolveOptions::sink), so memory no longer grows with the run; what can still
// grow is the number of steps (bounded by run.max_steps), the rows written and the stored window.
#include <optional>
#include <string>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d {

/// How a run records (the command's --out, --sample-dt and its analysis window).
struct OutputPlan {
  double record_from = 0.0;        ///< samples stored from here on (the analysis window)
  bool stream = false;             ///< the whole trajectory is written (run --out)
  std::optional<double> sample_dt; ///< ... on the uniform grid t = k sample_dt (run --sample-dt)
};

/// Counts predicted from the scene. "min" counts are certain (the output grid, or every step of
/// a fixed-step method); "max" ones add what adaptive steps may add up to the step budget
/// (each accepted step is one sample, each event two).
struct RunEstimate {
  double duration = 0.0;
  double output_step = 0.0; ///< the grid of the exact solvers; 0 where every step is a sample
  /// Steps the run needs at least: fixed-step methods exactly D/dt; Xia's adaptive methods D over
  /// their largest step (1/16 of the shortest period, xia_recorder.hpp); the exact event solver 0
  /// (no step bound: its work is bounded by run.max_steps only).
  double steps = 0.0;
  double step_budget = 0.0; ///< run.max_steps
  double stored_min = 0.0;  ///< samples stored for the analysis window
  double stored_max = 0.0;
  double rows_min = 0.0; ///< rows of trajectory.csv (0 without --out)
  double rows_max = 0.0;
  /// Samples the solver hands to the stream (--out): with --sample-dt the resampler reads them
  /// all (the output grid and the steps) whatever H, so they bound the run's work, not its files.
  double streamed_min = 0.0;
  static constexpr double sample_bytes = sizeof(Sample); ///< one stored Sample
  static constexpr double row_bytes = 9 * 24 + 10;       ///< a CSV row at most (%.17g)
};

/// The limits (docs/run.md).
struct RunLimits {
  double max_rows = 2e7;             ///< trajectory rows of one run (~4.5 GB of CSV)
  double max_stored_samples = 1e7;   ///< samples stored for the analysis (~1 GB)
  double max_streamed_samples = 2e8; ///< samples streamed through --sample-dt (minutes of work)
};

RunEstimate estimate_run(const Scene&, const OutputPlan&);

/// nullopt when the run fits the limits; else what exceeds which limit, with the numbers and the
/// keys (or options) that change it.
std::optional<std::string> check_run_budget(const Scene&, const OutputPlan&, const RunLimits& = {});

} // namespace coulomb2d
