#pragma once
// What a solver returns: the trajectory with its forces, the switching events, the stick
// intervals, the statistics and the status. Failure is a status, not an exception.
#include <cstdint>
#include <string>
#include <vector>

#include "coulomb2d/state.hpp"

namespace coulomb2d {

enum class Mode : int { slip = 0, stick = 1 };

/// One point of the trajectory. `accel` is (x'', y''), so that (state, accel) at consecutive
/// samples define a quintic Hermite interpolant (trajectory.hpp). `friction` is the acting
/// friction F_mu (Eqs. 10-11: x'' = F_in - F_mu). `theta` is the friction direction angle
/// (Eq. 14, via atan2), NaN where it is undetermined. `mode`: exact solvers report the exact
/// state; Xia's models report the stick test of Eq. (30).
struct Sample {
  double t = 0.0;
  State state{};
  Vec2 accel;
  Vec2 friction;
  double theta = 0.0;
  Mode mode = Mode::slip;
};

enum class EventKind {
  stop,      ///< slip -> stick (|v| reaches 0 with |F_in| <= mu_s)
  breakaway, ///< stick -> slip (|F_in| reaches mu_s)
  reversal,  ///< |v| reaches 0 with |F_in| > mu_s: a stop of zero duration
};

struct Event {
  EventKind kind = EventKind::stop;
  double t = 0.0;
  Vec2 position;
};

/// A maximal interval of positive length with v == 0 (exact solvers).
struct StickInterval {
  double begin = 0.0;
  double end = 0.0;
  Vec2 position;
};

struct Stats {
  std::int64_t steps = 0;     ///< accepted steps (analytic solver: closed-form pieces)
  std::int64_t rejected = 0;  ///< rejected steps of adaptive methods
  std::int64_t rhs_calls = 0; ///< evaluations of the right-hand side (or of the forcing)
  std::int64_t events = 0;    ///< stop, breakaway and reversal events (all, stored or not)
  std::int64_t stick_intervals = 0; ///< stick intervals of the whole run (stored or not)
  /// Right-hand-side evaluations made only for output samples (the output grid inside a step),
  /// not part of rhs_calls: recording does not change the computation.
  std::int64_t output_calls = 0;
};

enum class Status {
  finished,
  step_underflow, ///< the adaptive step fell below the round-off floor
  step_budget,    ///< run.max_steps exceeded
  non_finite,     ///< the state became NaN or Inf
  chattering,     ///< too many events in too short a time
};
std::string_view to_string(Status);
std::string_view to_string(EventKind);
std::string_view to_string(Mode);

struct Solution {
  std::string solver; ///< e.g. "xia/dopri5", "exact/event-2d", "exact/analytic-1d", "exact/moreau"
  Status status = Status::finished;
  std::string message;  ///< the reason when status != finished
  double t_begin = 0.0; ///< the first recorded time
  double t_end = 0.0;   ///< the time reached
  /// In time order. Two samples with the same t mark a switch (an event): the interpolation never
  /// crosses it. Recording may start after the run start (SolveOptions::record_from).
  std::vector<Sample> samples;
  /// From SolveOptions::record_from on (all of them are counted in stats.events).
  std::vector<Event> events;
  /// Exact solvers only; those that end at or after SolveOptions::record_from (all of them are
  /// counted in stats.stick_intervals).
  std::vector<StickInterval> stick_intervals;
  State final_state{}; ///< the state at t_end (also when no sample is stored)
  bool exact_stick = false; ///< true when stick intervals are exact (v == 0), not thresholded
  Stats stats;
  bool ok() const { return status == Status::finished; }
};

} // namespace coulomb2d
