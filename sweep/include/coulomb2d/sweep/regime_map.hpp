#pragma once
// A regime map: a sweep over two axes whose points are classed by their motion (regime), with the
// boundaries between regimes refined by bisection on the edges of the grid cells.
//
// The regime of a point: `rest` when the mass never leaves rest in the window analysed
// (stick_fraction = 1), `not_steady` when the run has not settled on a motion of the period
// (steady = false: a transient, a subharmonic or unbounded growth), `failed` when the run did not
// finish or the scene was invalid, and otherwise its number of stops (stick intervals) per
// period: 0 is the non-stop motion, 2 Den Hartog's two-stop motion, and so on.
#include <cstddef>
#include <string>
#include <vector>

#include "coulomb2d/sweep/point.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep {

inline constexpr int regime_not_steady = -3;
inline constexpr int regime_failed = -2;
inline constexpr int regime_rest = -1;

int regime(const PointResult&);
/// "rest", "non-stop", "2 stops", ...
std::string regime_name(int);

/// One refined boundary point: the edge between grid points `a` and `b` runs along `axis` (the
/// other axis stays at `fixed`); bisection left the bracket [lo, hi] (lo on a's side), with
/// regime_lo at lo and regime_hi at hi.
struct BoundaryPoint {
  std::size_t axis = 0;
  std::size_t a = 0, b = 0;
  double fixed = 0.0;
  double lo = 0.0, hi = 0.0;
  int regime_lo = 0, regime_hi = 0;
  int evaluations = 0; ///< runs spent on this edge
  /// A third regime turned up inside the edge: the bisection followed the boundary between a's
  /// regime and the new one.
  bool third_regime = false;
  /// A run inside the edge failed (e.g. its step budget): the bisection stopped there and the
  /// bracket is wider than asked; `why` is that run's status and message.
  bool unresolved = false;
  std::string why;
  double mid() const { return 0.5 * (lo + hi); }
  /// The point (axis-0 value, axis-1 value) of the boundary.
  double x() const { return axis == 0 ? mid() : fixed; }
  double y() const { return axis == 1 ? mid() : fixed; }
};

struct RegimeMap {
  std::vector<PointResult> grid; ///< in grid order (axis 1 fastest)
  std::vector<int> regimes;      ///< regime(grid[i])
  std::vector<BoundaryPoint> boundary;
  std::size_t refinement_runs = 0;
};

/// The grid of a two-axis sweep and, with refine > 0, its boundaries: every cell edge whose ends
/// differ in regime (neither failed) is bisected on its axis until the bracket is at most
/// `refine` times the axis' span (in log for a log axis), or until a run fails (unresolved).
/// Threads over the grid points, then over the edges. Throws std::invalid_argument unless the sweep
/// has exactly two axes.
RegimeMap compute_map(const Sweep&, const MapSettings&, unsigned threads = 0,
                      bool progress = false);

} // namespace coulomb2d::sweep
