#pragma once
// The period map of a scene with its Jacobian (the monodromy matrix when the map is over a period):
// the flow of the scene's model from the state s at time t0 over a duration, with d(state)/ds
// from the variational equations (docs/orbits.md, "How the monodromy is computed"):
//  - Xia's models: the variational equations along the smooth flow with the analytic Jacobian
//    (xia_model.hpp), by the same Radau IIA steps as the flow;
//  - the exact model in 2-D: each slide in t and, near a turning stop, in the variable sigma with
//    dt/dsigma = |v| and the polar velocity (log|v|, angle), in which the stop is a smooth
//    exponential approach; saltation matrices at every breakaway; the exact collapse at a stop
//    (every nearby state stops at a nearby position: the velocity columns vanish);
//  - the exact model on a line (a collinear scene): the closed-form slides of the 1-D solver,
//    the in-line 2 x 2 block from exp(A tau) and the saltation matrices of reversals, stops and
//    breakaways. The transverse block of a line orbit is not computed (not differentiable).
// Thread-safe: no globals; the scene is read, never written.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d::orbits {

using Mat4 = std::array<std::array<double, 4>, 4>; ///< row major: m[row][column]
using Mat2 = std::array<std::array<double, 2>, 2>;

/// What the flow met between t0 and t0 + duration.
struct FlowEvent {
  EventKind kind = EventKind::stop;
  double t = 0.0;
  Vec2 position;
  /// stop: the rate mu_k - F_in.e of the speed's fall (> 0: a turning stop); breakaway:
  /// d|F_in|^2/dt / 2 = F_in.F' at the breakaway (> 0: transversal); reversal (line): |F_in| at the
  /// reversal.
  double transversality = 0.0;
};

struct MapStats {
  std::int64_t rhs_calls = 0; ///< right-hand-side evaluations (all flows and variations)
  std::int64_t steps = 0;     ///< accepted steps (line flows: closed-form pieces)
  std::int64_t rejected = 0;
  double time_integrated = 0.0; ///< time units integrated
  std::int64_t approaches = 0;  ///< exact 2-D: slides continued in sigma (approaches to a stop)
  bool ended_in_sigma = false;  ///< exact 2-D: the end time fell inside such an approach
};

struct PeriodMapOptions {
  std::optional<double> rtol; ///< default: effective_rtol(scene.run)
  std::optional<double> atol; ///< default: rtol / 100 (as effective_atol)
  bool jacobian = true;       ///< false: the state only (cheaper)
};

struct PeriodMapResult {
  bool ok = false;
  std::string message; ///< why not ok
  State state{};       ///< the state at t0 + duration
  /// d state(t0 + duration) / d s (meaningful when jacobian was asked and `differentiable`).
  Mat4 jacobian{};
  /// False when the map is not differentiable at s: a line orbit's transverse directions, or a
  /// degenerate event (a stop or breakaway that is not transversal). `reason` says which.
  bool differentiable = true;
  std::string reason;
  /// Line flows (collinear exact scenes): the unit direction d of the line and the in-line block
  /// d(z, z')(t1) / d(z, z')(t0), z = d.q. nullopt for a 2-D flow.
  std::optional<Vec2> line;
  Mat2 inline_block{};
  std::vector<FlowEvent> events;
  /// Stick intervals met (begin, end, position), clipped to [t0, t0 + duration].
  std::vector<StickInterval> stick_intervals;
  /// True when a stick interval of positive length lies inside the interval (a full stop:
  /// the map's velocity columns vanish, two multipliers are exactly 0 on a periodic orbit).
  bool full_stop = false;
  /// The state (position and velocity) at every event and at the ends: the piecewise structure.
  MapStats stats;
  std::string solver; ///< "orbits/exact-2d", "orbits/exact-line", "orbits/xia"
};

/// The flow of the scene's model (scene.run.model; scene.start is ignored) from the state s at
/// time t0 to t0 + duration, and its Jacobian. The forcing must be harmonic (closed-form phase
/// shifts and rates); the exact model of a collinear scene with s on its line takes the line flow.
PeriodMapResult period_map(const Scene& scene, double t0, const State& s, double duration,
                           const PeriodMapOptions& options = {});

/// The scene with its forcing shifted in time by t_s: F'(t) = F(t + t_s) (harmonic forcing:
/// phi -> phi + Omega t_s). solve() on it from state s runs the flow from (t_s, s).
Scene time_shifted(const Scene& scene, double t_s);

} // namespace coulomb2d::orbits
