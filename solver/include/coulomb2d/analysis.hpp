#pragma once
// The analysis of a run over its last statistics period: extremes, stick intervals, stops per
// period, the friction locus, the periodic residual and the orbit class.
#include <optional>
#include <string>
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

struct Analysis {
  std::optional<double> period; ///< the statistics period (nullopt: window = whole run)
  double periods = 0.0;         ///< run length / period
  Interval window;              ///< [t_end - T, t_end]
  bool steady = false;          ///< steady_residual <= 1e-6 (1 + extent + max speed)
  double steady_residual = 0.0; ///< |state(t_end) - state(t_end - T)|
  double max_abs_x = 0.0;       ///< located at the zeros of x' (dense output)
  double max_abs_y = 0.0;
  /// Stick intervals of the whole mass that intersect the window (exact: v == 0; smooth models:
  /// speed below the threshold for at least the minimum duration, see RunSettings).
  std::vector<StickInterval> stick_intervals;
  std::vector<Interval> stick_x; ///< the same for x' alone
  std::vector<Interval> stick_y; ///< the same for y' alone
  double stops_per_period = 0.0; ///< stick intervals that begin in the window, per period
  double stops_x_per_period = 0.0;
  double stops_y_per_period = 0.0;
  double events_per_period = 0.0;
  /// The paper's apparent count (PHYSICS.md item 11): whole-mass stops per period divided by the
  /// forcing cycles of that axis in the period (NaN for an unforced axis).
  double stops_per_x_cycle = 0.0;
  double stops_per_y_cycle = 0.0;
  double stick_fraction = 0.0; ///< time at rest in the window / window length
  double max_friction = 0.0;   ///< max |F_mu| over the window
  double stick_speed = 0.0;    ///< the absolute speed threshold used (0 for exact solvers)
  OrbitShape shape;
};

Analysis analyse(const Scene&, const Solution&);
/// The orbit class of points in the plane (exposed for tests); an extent <= rest_extent is rest.
OrbitShape classify_orbit(const std::vector<Vec2>& points, double rest_extent);

} // namespace coulomb2d
