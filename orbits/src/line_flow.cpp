// The exact law on the line d of a collinear scene (period_map.hpp): the state from the 1-D
// closed-form solver (solve_exact_analytic_1d through solve()), the in-line block
// d(z, z')(t1)/d(z, z')(t0), z = d.q, from its events. On a slide z'' + xi z' + z = G(t) -
// mu_k sgn z' is linear with a constant friction term, so the variation is exp(A tau),
// A = [[0, 1], [-1, -xi]]; at each event the saltation matrix S = I + (f+ - f-) grad h^T/(dh/dt):
//  - reversal (z' = 0, |F_in| > mu_s; h = z'): S = diag(1, (|F_in| - mu_k)/(|F_in| + mu_k));
//  - stop (z' = 0, the mass sticks): S = diag(1, 0), and the variation stays (dz, 0) while stuck;
//  - breakaway (h = s_b (G - z) - mu_s, s_b = sgn(G - z)): dt_b = dz/G', dz'+ = -a_b dt_b with
//    a_b = s_b (mu_s - mu_k): S = [[1, 0], [-(mu_s - mu_k)/|G'|, 1]].
#include <cmath>
#include <limits>

#include "coulomb2d/solve.hpp"
#include "flows.hpp"

namespace coulomb2d::orbits::detail {

namespace {

struct M2 {
  double a = 1, b = 0, c = 0, d = 1; // [[a, b], [c, d]]
  friend M2 operator*(const M2& x, const M2& y) {
    return {x.a * y.a + x.b * y.c, x.a * y.b + x.b * y.d, x.c * y.a + x.d * y.c,
            x.c * y.b + x.d * y.d};
  }
};

/// exp(A tau) for A = [[0, 1], [-1, -xi]]: with zeta = xi/2, (A + zeta I)^2 = (zeta^2 - 1) I, so
/// exp(A tau) = e^(-zeta tau) [C I + S (A + zeta I)], C = cos(w tau), S = sin(w tau)/w,
/// w^2 = 1 - zeta^2 (cosh and sinh past critical damping; their series near it).
M2 exp_A(double xi, double tau) {
  const double zeta = 0.5 * xi, k2 = 1.0 - zeta * zeta; // w^2
  double C, S;
  const double x = k2 * tau * tau;
  if (std::abs(x) < 1e-3) { // C = sum (-x)^n/(2n)!, S = tau sum (-x)^n/(2n+1)!
    C = 0.0;
    S = 0.0;
    double tc = 1.0, ts = 1.0;
    for (int n = 0; n < 12; ++n) {
      C += tc;
      S += ts;
      tc *= -x / ((2.0 * n + 1.0) * (2.0 * n + 2.0));
      ts *= -x / ((2.0 * n + 2.0) * (2.0 * n + 3.0));
    }
    S *= tau;
  } else if (k2 > 0.0) {
    const double w = std::sqrt(k2);
    C = std::cos(w * tau);
    S = std::sin(w * tau) / w;
  } else {
    const double w = std::sqrt(-k2);
    C = std::cosh(w * tau);
    S = std::sinh(w * tau) / w;
  }
  const double E = std::exp(-zeta * tau);
  // A + zeta I = [[zeta, 1], [-1, zeta - xi]] = [[zeta, 1], [-1, -zeta]]
  return {E * (C + S * zeta), E * S, -E * S, E * (C - S * zeta)};
}

} // namespace

PeriodMapResult exact_flow_line(const Scene& scene, Vec2 d, double t0, const State& s,
                                double duration, const FlowTolerances& tol) {
  PeriodMapResult res;
  res.solver = "orbits/exact-line";
  res.line = d;
  Scene sc = time_shifted(scene, t0);
  sc.start = s;
  sc.run.model = Model::exact;
  sc.run.method = Method::automatic;
  sc.run.duration = duration;
  sc.run.rtol = tol.rtol;
  sc.run.atol = tol.atol;
  // The events build the monodromy: every event and stick interval is kept, no sample (the
  // output grid would cost more than the slides). Recording does not change the computation.
  SolveOptions so;
  so.record_from = std::numeric_limits<double>::infinity();
  so.keep_events = true;
  const Solution sol = solve(sc, so);
  res.stats.rhs_calls = sol.stats.rhs_calls;
  res.stats.steps = sol.stats.steps;
  res.stats.time_integrated = duration;
  if (!sol.ok()) {
    res.message = "the 1-D solver: " + std::string(to_string(sol.status)) + " " + sol.message;
    return res;
  }
  res.state = sol.final_state;
  const System& sy = scene.system;
  const double xi = sy.xi_x;
  M2 M;
  double tp = 0.0;
  bool stuck = norm(velocity(s)) == 0.0;
  if (stuck) { // (a start at rest is stuck or breaks away: either way the velocity is forgotten)
    res.differentiable = false;
    res.reason = "the start state is at rest";
    M = M2{1.0, 0.0, 0.0, 0.0};
  }
  for (const Event& e : sol.events) {
    if (!stuck) M = exp_A(xi, e.t - tp) * M;
    const double z = dot(d, e.position);
    const double G = dot(d, sc.forcing.value(e.t)), dG = dot(d, sc.forcing.rate(e.t));
    const double F_in = G - z; // at rest
    switch (e.kind) {
    case EventKind::reversal: {
      const double f = std::abs(F_in);
      M = M2{1.0, 0.0, 0.0, (f - sy.mu_k) / (f + sy.mu_k)} * M;
      res.events.push_back({e.kind, t0 + e.t, e.position, f});
      break;
    }
    case EventKind::stop:
      M = M2{1.0, 0.0, 0.0, 0.0} * M;
      stuck = true;
      res.events.push_back({e.kind, t0 + e.t, e.position, std::abs(F_in)});
      break;
    case EventKind::breakaway: {
      if (!(std::abs(dG) > 0.0)) {
        res.differentiable = false;
        res.reason = "a breakaway where |F_in| touches mu_s tangentially";
      }
      M = M2{1.0, 0.0, -(sy.mu_s - sy.mu_k) / std::abs(dG), 1.0} * M;
      stuck = false;
      res.events.push_back({e.kind, t0 + e.t, e.position, std::abs(dG)});
      break;
    }
    }
    tp = e.t;
  }
  if (!stuck) M = exp_A(xi, duration - tp) * M;
  for (const StickInterval& k : sol.stick_intervals) {
    res.stick_intervals.push_back({t0 + k.begin, t0 + k.end, k.position});
    if (k.end > k.begin) res.full_stop = true;
  }
  res.inline_block = {{{M.a, M.b}, {M.c, M.d}}};
  // the embedding: d(q, v) = (dz d, dz' d) in the line's directions; transverse entries unknown
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) res.jacobian[i][j] = nan;
  if (res.differentiable) {
    res.differentiable = false;
    res.reason = "a line orbit: the in-line 2 x 2 block is the derivative; the transverse block "
                 "is not computed (off the line every reversal and stop is a turn of the "
                 "velocity at vanishing speed, whose outcome depends on the perturbation)";
  }
  res.ok = true;
  return res;
}

} // namespace coulomb2d::orbits::detail
