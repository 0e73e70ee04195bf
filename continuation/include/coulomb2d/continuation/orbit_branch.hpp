#pragma once
// A branch of periodic orbits followed in one scene parameter (issue 16, "Frequency response by
// continuation"; docs/continuation.md): the unknowns are the orbit's state s at the section
// t_s = phase T(p) (the line coordinates (z, z') for a line orbit), the equations
// G(s, p) = P(s; p) - s with P the period map of the scene at parameter p (orbits/period_map.hpp:
// G_s = M - I from the variational equations and saltation matrices; G_p by central differences
// of P in p), continued by pseudo-arclength (arclength.hpp). Every point on the branch is
// described by the orbit solver from its state (periodic_orbit with initial_guess: multipliers,
// stops, stick fraction, one period of samples), and measured from those samples here:
// amplitudes, the phase lag, the friction dissipation mu_k x slip path length and the energy
// balance that checks it.
//
// Special points: the number of stops per period changes (a grazing: P is not smooth there;
// the bisection runs the orbit solver on each side and reports the bracket width), the spectral
// radius crosses 1 (the kind from the critical multiplier), folds (dp/dsigma = 0).
#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coulomb2d/continuation/arclength.hpp"
#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/scene.hpp"

namespace coulomb2d::continuation {

/// The scene at parameter value p (e.g. sweep::point_scene of a one-axis sweep). May throw
/// coulomb2d::SceneError: the point is then a failure of the branch at p, with the message.
using SceneAt = std::function<Scene(double)>;

struct OrbitBranchOptions {
  double from = 0.0, to = 1.0;
  double step =
      0.0; ///< the largest step along the branch (arclength in (s, p)); <= 0: |to - from|/50
  std::optional<double> rtol; ///< the period map's tolerance (default: the scene's)
  double parameter_tolerance = 1e-8;
  int max_points = 5000;
  /// A line orbit's transverse probe sizes (orbits::OrbitOptions::transverse_sizes); empty: the
  /// in-line verdict alone.
  std::vector<double> transverse_sizes = {};
  /// Newton's start at `from`: a marching run of this many periods (orbits::OrbitOptions).
  double warmup_periods = 20.0;
  bool refine = true;
};

/// One orbit on the branch, as the JSON `points` entries (docs/continuation.md).
struct OrbitPoint {
  double param = 0.0;
  double period = 0.0;
  double max_abs_x = 0.0, max_abs_y = 0.0, max_radius = 0.0;
  /// The lag of the first maximum of x behind the maximum of the x forcing, Omega_x (t_xmax -
  /// t_Fmax) in [0, 2 pi) (of y when x is not forced; NaN when neither is a single harmonic).
  double phase = 0.0;
  double stops_per_period = 0.0; ///< continuation::stops_per_period(orbit)
  double stick_fraction = 0.0;
  double slip_path_length = 0.0;       ///< int |v| dt over one period (the samples)
  double dissipation_per_period = 0.0; ///< mu_k x slip_path_length (exact law); Xia: int F_mu.v
  double work_forcing = 0.0;           ///< int F(t).v dt over one period
  double viscous = 0.0;                ///< int xi_x x'^2 + xi_y y'^2 dt
  double delta_energy = 0.0;           ///< the mechanical energy's change over the period
  /// work - viscous - dissipation - delta_energy (0 on a periodic orbit: the energy balance)
  double energy_residual = 0.0;
  std::vector<std::complex<double>> multipliers;
  double spectral_radius = 0.0;
  bool stable = false;
  std::string critical; ///< orbits::CriticalKind
  bool line = false;    ///< a line orbit: the multipliers are the in-line block's
  bool differentiable = true;
  std::string differentiable_reason;
  State section_state{};
  double section_time = 0.0;
  State fixed_point{}; ///< at t0
  double residual = 0.0;
  int newton_iterations = 0; ///< the orbit solver's, from the continuation's state (0 usually)
  bool fallback = false;     ///< corrected by the orbit solver at fixed p (not by arclength)
};

struct OrbitSpecialPoint {
  /// "stop_count", "fold", "unit_multiplier" (a real multiplier through +1: a fold of P or a
  /// branch point), "period_doubling" (through -1), "neimark_sacker" (a complex pair),
  /// "branch_point" (det [G_s G_p; t^T] changes sign: another branch crosses; the continuation
  /// may go on along either).
  std::string kind;
  double param = 0.0;
  double bracket = 0.0; ///< the parameter bracket width left by the refinement
  bool resolved = true;
  std::string message;
  double stops_before = 0.0, stops_after = 0.0;   ///< stop_count: either side (branch order)
  double radius_before = 0.0, radius_after = 0.0; ///< spectral radius either side
  std::size_t after = 0;                          ///< between points `after` and `after + 1`
};

struct OrbitBranch {
  bool complete = false;
  std::string message;
  std::string model;
  bool line = false; ///< the branch's orbits are line orbits (in-line block, see `line` per point)
  std::vector<OrbitPoint> points;
  std::vector<OrbitSpecialPoint> special_points;
  Stats stats;
  std::int64_t rhs_calls = 0; ///< all right-hand-side evaluations (maps, orbit solver, marching)
  double seconds = 0.0;
};

/// Follows the branch of periodic orbits of scene_at(p) from p = from (Newton from a marching
/// run) to p = to. Never throws for scenes the scene reader accepts; failures are in `message`.
OrbitBranch continue_orbits(const SceneAt& scene_at, const OrbitBranchOptions& options);

/// The stick intervals of positive length in one period [t0, t0 + T) of the orbit, a stick
/// that holds across t0 (seen as one piece at each end of the period) counted once. (The
/// orbit's own stops_per_period counts a stick that begins a hair after t0, where the flow to
/// the window start ends a hair before the stop, as a second one.)
double stops_per_period(const orbits::PeriodicOrbit& orbit);

/// The measures of one period of an orbit from its samples (OrbitPoint's amplitude, phase,
/// dissipation and energy fields); `orbit` must hold its samples.
void measure_orbit(const Scene& scene, const orbits::PeriodicOrbit& orbit, OrbitPoint& point);

} // namespace coulomb2d::continuation
