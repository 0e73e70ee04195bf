#pragma once
// The analysis of a run over its last statistics period: extremes, stick intervals, stops per
// period, the friction locus, the periodic residual and the orbit class. The window analysed is
// part of the result (WindowKind): a run shorter than a period is not extrapolated to one, and a
// run that did not finish has no statistics.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d {

struct Interval {
  double begin = 0.0;
  double end = 0.0;
  double length() const { return end - begin; }
};

/// Orbit classes, tested in this order on the positions of the last period:
///  rest    - the largest distance from the centroid is <= 1e-9 times the scene's scale
///            (sum of the forcing amplitudes and of |start position| and |start velocity|);
///  line    - sqrt(lambda_min / lambda_max) of the position covariance <= 1e-6;
///  ellipse - the best algebraic conic through the points is an ellipse and no point lies
///            farther than 1e-3 of the orbit size from it (geometric distance);
///  circle  - an ellipse whose axis ratio is >= 1 - 1e-3;
///  curve   - anything else.
struct OrbitShape {
  std::string orbit;          ///< rest | line | circle | ellipse | curve
  double extent = 0.0;        ///< largest distance from the centroid
  double line_residual = 0.0; ///< sqrt(lambda_min / lambda_max)
  double ellipse_residual =
      0.0;                 ///< largest distance to the fitted conic / extent (NaN: no ellipse)
  double axis_ratio = 0.0; ///< minor / major axis of the fitted ellipse (NaN: no ellipse)
};

/// What the statistics of an Analysis describe.
enum class WindowKind {
  /// The last statistics period [t_end - T, t_end] of a finished run: "per period" is per T.
  last_period,
  /// No statistics period (run.duration without run.period, incommensurate or series forcing):
  /// the whole recorded run, its transient included; "per period" means per this window.
  whole_run,
  /// A finished run (or record) shorter than one period: the window is all of it. Counts, extremes
  /// and the stick fraction are of the window; the per-period and per-cycle numbers are NaN (a
  /// fraction of a period is not extrapolated to a period) and the orbit class is empty (an arc is
  /// not an orbit).
  short_run,
  /// The run did not finish (Solution::status): no statistics at all (every number NaN), since
  /// the window of a motion that was not computed does not exist.
  none,
};
std::string_view to_string(WindowKind); ///< "last_period", "whole_run", "short_run", "none"

struct Analysis {
  WindowKind window_kind = WindowKind::none;
  std::optional<double> period; ///< the statistics period (nullopt: window = whole run)
  double periods = 0.0;         ///< time reached / period (NaN without a period)
  Interval window;              ///< [t_end - T, t_end] (NaN, NaN for WindowKind::none)
  double window_periods = 0.0;  ///< window length / period (NaN without a period)
  bool steady = false;          ///< steady_residual <= 1e-6 (1 + extent + max speed)
  double steady_residual = 0.0; ///< |state(t_end) - state(t_end - T)|
  double max_abs_x = 0.0;       ///< located at the zeros of x' (dense output)
  double max_abs_y = 0.0;
  double max_radius = 0.0; ///< max |q|, located at the zeros of q.q' (dense output)
  /// Stick intervals of the whole mass that intersect the window (exact: v == 0; smooth models:
  /// speed below the threshold for at least the minimum duration, see RunSettings).
  std::vector<StickInterval> stick_intervals;
  std::vector<Interval> stick_x; ///< the same for x' alone
  std::vector<Interval> stick_y; ///< the same for y' alone
  double stops_in_window = 0.0;  ///< stick intervals that begin in the window
  double stops_x_in_window = 0.0;
  double stops_y_in_window = 0.0;
  double events_in_window = 0.0;
  double stops_per_period = 0.0; ///< stops_in_window per period (NaN for a short run)
  double stops_x_per_period = 0.0;
  double stops_y_per_period = 0.0;
  double events_per_period = 0.0;
  /// The paper's apparent count (docs/physics.md, errata 11): whole-mass stops per period divided
  /// by the forcing cycles of that axis in the period (NaN for an unforced axis).
  double stops_per_x_cycle = 0.0;
  double stops_per_y_cycle = 0.0;
  double stick_fraction = 0.0; ///< time at rest in the window / window length
  double max_friction = 0.0;   ///< max |F_mu| over the window
  double stick_speed = 0.0;    ///< the absolute speed threshold used (0 for exact solvers)
  OrbitShape shape;
};

/// What analyse computes beyond the always-computed statistics.
struct AnalysisOptions {
  /// The orbit class (OrbitShape: 2049 positions and a conic fit, the costliest part). Without it
  /// `shape` is left empty and `steady` takes max |q| for the orbit's extent (a caller that needs
  /// only the statistics, e.g. the periodic-orbit solver's description of its orbit).
  bool shape = true;
};

Analysis analyse(const Scene&, const Solution&, const AnalysisOptions& = {});
/// One line saying which window the statistics describe, e.g. "the last period [1225.2, 1256.6]
/// of 40 (T = 31.4159)" or "none: the run did not finish (step_budget at t = 7.99e5 of 1.26e6)".
std::string describe_window(const Scene&, const Solution&, const Analysis&);
/// The orbit class of points in the plane (exposed for tests); an extent <= rest_extent is rest.
OrbitShape classify_orbit(const std::vector<Vec2>& points, double rest_extent);

} // namespace coulomb2d
