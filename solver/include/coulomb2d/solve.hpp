#pragma once
// solve(scene): joins a scene (the problem, as data) with its model and method.
#include <functional>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d {

/// Receives recorded samples one by one, in time order (two with the same t mark a switch).
using SampleSink = std::function<void(const Sample&)>;

struct SolveOptions {
  /// Samples before this time are not stored in Solution::samples (the statistics only need the
  /// last periods), nor are the events before it and the stick intervals that end before it:
  /// those are counted (Stats::events, Stats::stick_intervals). +infinity stores nothing.
  double record_from = 0.0;
  /// Store every event and stick interval of the whole run, whatever record_from (the exact
  /// solvers): a caller that needs the events but not the samples (the periodic-orbit solver's
  /// 1-D period map builds its monodromy from them) sets record_from to the end and this.
  bool keep_events = false;
  /// When set, every sample of the whole run from t = 0 (the samples Solution::samples holds
  /// with record_from = 0) is handed to it as it is computed, whatever record_from: a run can
  /// stream its trajectory (TrajectoryCsvWriter, trajectory_writer.hpp) in bounded memory.
  /// Recording never changes the computation: with or without a sink, and for any record_from,
  /// a solver takes the same steps to the same final state (tests/recording/recording_test.cpp);
  /// the work of output samples is counted apart (Stats::output_calls).
  SampleSink sink;
  /// Called now and then with the fraction of the run done (progress display).
  std::function<void(double)> progress;
};

/// Runs the scene with its model and method (Scene::run) from t = 0 to run_duration(scene).
/// Throws SceneError (scene.hpp) on an invalid scene, with the scene reader's message.
Solution solve(const Scene&, const SolveOptions& = {});

// The individual solvers; solve() dispatches to them.
Solution solve_xia(const Scene&, const SolveOptions&);               ///< dopri5, rk4, rosenbrock4
Solution solve_exact_event(const Scene&, const SolveOptions&);       ///< 2-D event-driven
Solution solve_exact_analytic_1d(const Scene&, const SolveOptions&); ///< 1-D closed-form slides
Solution solve_exact_moreau(const Scene&, const SolveOptions&);      ///< Moreau-Jean time-stepping

/// The line of a collinear scene: motion that provably stays on a line through the origin
/// (forcing on both axes proportional to one function of time, start state on the line,
/// equal damping). Returns the unit direction of the line; nullopt when the scene is not 1-D.
std::optional<Vec2> collinear_direction(const Scene&);

} // namespace coulomb2d
