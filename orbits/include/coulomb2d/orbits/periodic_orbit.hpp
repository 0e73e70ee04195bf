#pragma once
// Periodic orbits and their stability (issue 15): the fixed point s* of the period map
//   P(s) = state at t_s + k T of the flow from (t_s, s),   T = statistics_period(scene),
// found by a damped Newton iteration on P(s) - s from a short marching run, the monodromy
// M = dP/ds(s*) from the variational equations (period_map.hpp), its Floquet multipliers
// (eigenvalues), the verdict `stable` and the kind of loss of stability near the unit circle.
//
// Sections. P is taken at t_s = t0 (the window start of a marching run, = 0 mod T) unless the
// orbit is stuck there (v = 0 at t0: the map is not smooth at a stuck state); then t_s is moved to
// the middle of the longest slide of the period. `fixed_point` is always the state at t0 (the
// orbit flowed from t_s to the next window start); `section_time`/`section_state` say where
// Newton ran. The multipliers do not depend on the section (eig(AB) = eig(BA)).
//
// Usage (thread-safe, no globals; the scene is taken by const reference and not kept):
//   coulomb2d::orbits::OrbitOptions o;             // o.multiple = 2 for a period-2T orbit
//   const auto orbit = coulomb2d::orbits::periodic_orbit(scene, o);
//   if (orbit.converged) ... orbit.multipliers, orbit.stable, orbit.samples ...
// A continuation passes the previous point's `section_state` as `initial_guess` with the same
// `section_time`.
#include <array>
#include <complex>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coulomb2d/energy.hpp"
#include "coulomb2d/orbits/period_map.hpp"
#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d::orbits {

struct OrbitOptions {
  int multiple = 1;           ///< k: the orbit's period is k T (subharmonics)
  std::optional<double> rtol; ///< the orbit integrator's tolerance; default effective_rtol(scene)
  std::optional<double> atol; ///< default rtol / 100
  /// The marching run that gives Newton's start: this many periods k T from scene.start with the
  /// scene's own solver (solve()). Ignored with initial_guess.
  double warmup_periods = 3.0;
  /// Newton starts here (at section_time, default 0) instead of after a marching run.
  std::optional<State> initial_guess;
  /// P(initial_guess) with its Jacobian, when the caller has it already (a continuation's last
  /// corrector evaluation): period_map(scene, section_time, initial_guess, k T) at these rtol and
  /// atol, with jacobian = true. Newton's first evaluation is then not repeated.
  std::optional<PeriodMapResult> initial_map;
  /// The section time t_s in [0, k T); default: automatic (see the file comment).
  std::optional<double> section_time;
  int max_iterations = 40;
  /// Converged when |P(s*) - s*| <= residual_tolerance; default (<= 0) derived from the
  /// integration tolerance: rtol (1 + |s*|), the error of P itself (docs/orbits.md, "Convergence").
  double residual_tolerance = 0.0;
  /// stable when every |mu| < 1 - stability_margin (multipliers are accurate to ~1e-8 at the
  /// default tolerances: docs/orbits.md).
  double stability_margin = 1e-6;
  /// A multiplier within this distance of the unit circle is named as the kind of loss of
  /// stability (fold, period doubling, Neimark-Sacker).
  double near_unit_circle = 0.05;
  /// Line orbits: the sizes of the transverse perturbations whose growth is measured (empty: not
  /// probed; `stable` is then the in-line verdict alone).
  std::vector<double> transverse_sizes = {1e-2, 1e-4, 1e-6, 1e-8};
  bool samples = true; ///< fill PeriodicOrbit::samples (one period of the orbit from t0)
};

enum class OrbitStatus {
  converged,
  not_converged, ///< Newton stopped above the residual tolerance (the message says why)
  failed,        ///< the flow failed (a solver status), bad input for orbits, or no period
};
std::string_view to_string(OrbitStatus);

/// How stability is lost (or would be) at the multiplier of largest modulus.
enum class CriticalKind {
  none,            ///< every multiplier is farther than near_unit_circle inside the circle
  fold,            ///< a real multiplier near (or beyond) +1
  period_doubling, ///< a real multiplier near (or beyond) -1
  neimark_sacker,  ///< a complex pair near (or beyond) the unit circle
  neutral,         ///< a continuum of fixed points (a rest orbit: multipliers 1, 1)
};
std::string_view to_string(CriticalKind);

/// A line orbit's transverse behaviour, measured: P of the 2-D exact law (period_map's 2-D flow)
/// at s* + h n and s* + h n' (n = the line's normal in position, n' in velocity), divided by h.
struct TransverseProbe {
  double size = 0.0;         ///< h
  Mat2 block{};              ///< columns: d(q.n, v.n)(t1) per unit h of position, of velocity
  double growth = 0.0;       ///< the spectral radius of `block`
  double inline_drift = 0.0; ///< max |in-line part of P(s* + h n) - P(s*)| / h over both columns
  double displacement = 0.0; ///< max |P(s* + h n) - P(s*)| over both columns (absolute)
  bool ok = true;            ///< both perturbed flows integrated (false: `message` says why)
  std::string message;       ///< why a perturbed flow failed (empty when ok)
};

struct OrbitStatsTotal {
  std::int64_t rhs_calls = 0;      ///< all right-hand-side evaluations (marching and orbit)
  double periods_integrated = 0.0; ///< time integrated / (k T), marching and orbit flows
  double warmup_periods = 0.0;     ///< of which marching
  std::int64_t map_evaluations = 0;
};

struct PeriodicOrbit {
  OrbitStatus status = OrbitStatus::failed;
  bool converged = false;
  std::string message;
  Model model = Model::exact;
  std::string solver; ///< the period map's solver (period_map.hpp)
  int multiple = 1;
  double period = 0.0;       ///< k T
  double window_start = 0.0; ///< t0 (0 mod k T)
  State fixed_point{};       ///< the orbit's state at t0
  double section_time = 0.0; ///< t_s in [0, k T): where Newton ran
  State section_state{};     ///< s* at t_s
  double residual = 0.0;     ///< |P(s*) - s*| of the period map that Newton used
  /// |x(t0 + k T) - x(t0)| of the scene's own marching solver (solve()) from fixed_point: an
  /// independent check of the fixed point.
  double residual_solver = 0.0;
  double residual_tolerance = 0.0;
  int newton_iterations = 0;
  Mat4 monodromy{}; ///< M = dP/ds at s* (at the section t_s)
  /// By decreasing modulus; a line orbit's are the in-line block's (see `transverse`).
  std::vector<std::complex<double>> multipliers;
  double spectral_radius = 0.0;
  /// Every multiplier inside 1 - stability_margin; for a line orbit also every measured
  /// transverse growth factor (TransverseProbe::growth).
  bool stable = false;
  double stability_margin = 0.0;
  CriticalKind critical = CriticalKind::none;
  bool differentiable = true;
  std::string differentiable_reason; ///< why (not); the blocks that are differentiable
  /// Line orbits (exact model, collinear scene): the direction, the in-line block and its
  /// multipliers, and the measured transverse growth (the transverse block is not a derivative).
  std::optional<Vec2> line;
  Mat2 inline_block{};
  std::vector<std::complex<double>> inline_multipliers;
  std::vector<TransverseProbe> transverse;
  /// The displacement of the smallest probe is at most 1e3 times its size (false: P jumps across
  /// the line; then `stable` is false).
  bool transverse_continuous = true;
  // The orbit over one period [t0, t0 + k T], from the scene's marching solver (analyse()):
  double stops_per_period = 0.0; ///< whole-mass stick intervals beginning in one period k T
  double stick_fraction = 0.0;
  bool full_stop = false; ///< a stick interval of positive length: two multipliers exactly 0
  double max_abs_x = 0.0, max_abs_y = 0.0;
  double max_radius = 0.0;             ///< max |q| (at the zeros of q.q' on the dense output)
  double dissipation_per_period = 0.0; ///< friction work int F_mu.v dt over the period
  /// The energy balance over the period from t0 (energy_balance on the samples): the work of the
  /// forcing, the viscous and friction work, the slip path and the residual of the balance.
  EnergyBalance energy;
  std::vector<Sample> samples; ///< the period from t0 (options.samples)
  std::vector<Event> events;
  std::vector<StickInterval> stick_intervals;
  OrbitStatsTotal stats;
};

/// The periodic orbit of the scene's model (scene.run.model, scene.run.method for the marching
/// run) with its stability. Never throws for a scene that validate_scene accepts; a scene the
/// orbit solver cannot handle (no common period, forcing that is not harmonic) gives
/// status failed with the reason.
PeriodicOrbit periodic_orbit(const Scene& scene, const OrbitOptions& options = {});

/// The eigenvalues of M sorted by decreasing modulus (Eigen's real Schur form).
std::vector<std::complex<double>> floquet_multipliers(const Mat4& M);
std::vector<std::complex<double>> eigenvalues2(const Mat2& M);
/// The kind of the critical multiplier (largest modulus) given the band near the unit circle.
CriticalKind critical_kind(const std::vector<std::complex<double>>& multipliers,
                           double near_unit_circle);

} // namespace coulomb2d::orbits
