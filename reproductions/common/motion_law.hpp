#pragma once
// The exact isotropic Coulomb law read from the motion an exact solver produced, not from the
// friction it recorded (the recorder writes mu_k v/|v| while sliding and the clamped input force
// at rest, so checks on the recorded friction hold by construction).
//
// Slides. Eqs. (10)-(11) give the acting friction as F_mu = F_in - x'' with F_in = F(t) - xi v - q
// (Eq. 23). x'' is taken from the solver's own velocities by central differences: from a recorded
// sliding state at t0 the same solver is restarted (start state = that state, forcing shifted by
// t0) for durations h, 2h, ..., 8h, and the five-point formula
//   a(h) = [8 (v(c+h) - v(c-h)) - (v(c+2h) - v(c-2h))] / (12 h),   c = t0 + 4h,
// differentiates them. Its truncation error is h^4 |v^(5)| / 30; a(2h) from the same velocities
// has 16 times that, so |a(h) - a(2h)| (15 times the truncation error of a(h)) estimates it, with
// any noise of the restarts, which enters a(h) and a(2h) differently; round-off adds
// 1.5 * 4 eps max|v| / h. The law says F_mu = mu_k v/|v| at c; each probe's deviation is compared
// with its own estimate (measured on the paper's scenes: at most 0.2 of it). Nothing here calls the
// solver's friction or input-force code: F(t) is summed from the harmonic terms here, F_in from the
// scene's coefficients.
//
// Stick intervals. The motion must be at rest (q = q_s, v = 0 at every recorded sample inside),
// the input force F(t) - q_s within the static limit mu_s throughout (a grid of 256 points and
// the ends), equal to it at the breakaway (the interval's end, when the run continues), and
// within it at the stop (the interval's start).
#include <limits>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d::repro {

struct MotionLaw {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  // ---- slides
  int probes = 0;                   ///< probes used (sliding, no event within the stencil)
  int probes_skipped = 0;           ///< candidate probes whose stencil met an event
  double h = 0.0;                   ///< the difference step
  double slide_dev = nan;           ///< max |F_mu - mu_k v/|v|| over the probes
  double slide_magnitude_dev = nan; ///< max ||F_mu| - mu_k|
  double slide_angle_dev = nan;     ///< max angle between F_mu and v [rad]
  double difference_error = nan;    ///< max over the probes of the difference's error estimate
  /// max over the probes of |F_mu - mu_k v/|v|| / (that probe's error estimate): <= 1 when the
  /// motion obeys the law to the accuracy the differences can see.
  double slide_ratio = nan;
  // ---- sticks
  int stick_intervals = 0;
  double stuck_motion = nan; ///< max |q - q_s| + |v| at recorded samples inside the sticks
  double stuck_excess = nan; ///< max (|F(t) - q_s| - mu_s) inside the sticks (grid and ends)
  int breakaways = 0;
  double breakaway_dev = nan; ///< max ||F(t_b) - q_s| - mu_s| at the ends of the sticks
  double stop_excess = nan;   ///< max (|F(t_s) - q_s| - mu_s) at the starts of the sticks
  /// The force error an event time error becomes: max |dF/dt| (sum of beta Omega over the terms)
  /// times the breakaway root's time tolerance (1e-14 + 4 ulp of t, exact_model.hpp), plus
  /// round-off of |F - q_s| (8 eps (|F|max + |q_s|max)).
  double event_force_tolerance = nan;
};

/// The law from the motion of an exact solution (solver "exact/event-2d" or "exact/analytic-1d")
/// over the window; the slide probes are spread evenly over the sliding samples of the window,
/// at most `max_probes` of them. The scene's forcing must be harmonic (a series is evaluated with
/// its own interpolation; its probes are then shifted series).
MotionLaw motion_law(const Scene&, const Solution&, Interval window, int max_probes = 48);

/// F(t) summed from the harmonic terms of the scene (and the series' own value where there is one).
Vec2 forcing_here(const Scene&, double t);

/// The scene restarted at t0 from `start`: the forcing shifted by t0 (phases + Omega t0, series
/// times - t0, a series cut to 100 knot spacings around the span), running for `duration`.
Scene restarted(const Scene&, double t0, const State& start, double duration);

/// Runs an exact scene with the named exact solver ("exact/event-2d" or "exact/analytic-1d").
Solution solve_with(const std::string& solver, const Scene&);

} // namespace coulomb2d::repro
