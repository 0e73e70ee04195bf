// solve_exact_moreau: Moreau-Jean time-stepping of the exact model (Siconos' default one-step
// integrator for nonsmooth mechanics). With h = run.dt and theta = run.theta, per step
//   v+ - v = h [F_theta - xi v_theta - q_theta] + p,   q+ = q + h v_theta,
//   v_theta = (1 - theta) v + theta v+,  q_theta = (1 - theta) q + theta q+,
//   F_theta = (1 - theta) F(t) + theta F(t + h),
// and the friction impulse p in the disk |p| <= h mu, p = -h mu v+/|v+| when v+ != 0 (the
// set-valued law of docs/physics.md on the velocity at the step end). Eliminating q+ gives, per
// axis,
//   v+ = v_free + W p,   W = 1 / (1 + h theta xi + h^2 theta^2),
//   v_free = v + W h [F_theta - xi v - q - theta h v],
// so p is the closed-form projection: stick (v+ = 0) when |v_free| <= W h mu, else
// v+ = v_free (1 - W h mu/|v_free|). With xi_x != xi_y the weights differ per axis and the speed
// s = |v+| solves sum_i v_free,i^2 / (s + W_i h mu)^2 = 1 (monotone: bracketed TOMS 748).
// mu = mu_s when the mass was at rest at the previous step, mu_k otherwise. First order.
#include <algorithm>
#include <cmath>
#include <string>

#include <boost/math/tools/toms748_solve.hpp>

#include "coulomb2d/exact_model.hpp"

namespace coulomb2d {

namespace {

// The friction-projected velocity for per-axis weights Wx, Wy and impulse bound h mu.
Vec2 project(Vec2 vf, double Wx, double Wy, double hmu) {
  if (Wx == Wy) {
    const double n = norm(vf);
    return n <= Wx * hmu ? Vec2{} : vf * (1.0 - Wx * hmu / n);
  }
  const double ax = vf.x / (Wx * hmu), ay = vf.y / (Wy * hmu);
  if (ax * ax + ay * ay <= 1.0) return {}; // the stick test |W^-1 v_free| <= h mu
  const auto g = [&](double s) {
    const double bx = vf.x / (s + Wx * hmu), by = vf.y / (s + Wy * hmu);
    return bx * bx + by * by - 1.0;
  };
  double lo = 0.0, hi = norm(vf); // g(0) > 0 >= g(|v_free|)
  double glo = g(lo), ghi = g(hi);
  double s = hi;
  if (ghi < 0.0) {
    std::uintmax_t it = 200;
    const auto r = boost::math::tools::toms748_solve(
        g, lo, hi, glo, ghi,
        [](double a, double b) { return std::abs(b - a) <= 1e-16 * std::max(1.0, std::abs(b)); },
        it);
    s = 0.5 * (r.first + r.second);
  }
  return {vf.x * s / (s + Wx * hmu), vf.y * s / (s + Wy * hmu)};
}

} // namespace

Solution solve_exact_moreau(const Scene& scene, const SolveOptions& options) {
  Solution sol;
  sol.solver = "exact/moreau";
  sol.exact_stick = true;
  exact::Recorder rec(sol, options);
  const System& sys = scene.system;
  const double h = scene.run.dt, th = scene.run.theta;
  const double t_end = run_duration(scene);
  sol.t_begin = std::max(0.0, options.record_from);
  if (!(h > 0.0) || !(th >= 0.0 && th <= 1.0)) {
    rec.fail(Status::non_finite, "moreau needs dt > 0 and 0 <= theta <= 1");
    return sol;
  }
  const auto n_steps = static_cast<std::int64_t>(std::ceil(t_end / h - 1e-9));
  if (n_steps > scene.run.max_steps) {
    rec.fail(Status::step_budget, "moreau needs " + std::to_string(n_steps) +
                                      " steps, above the budget " +
                                      std::to_string(scene.run.max_steps));
    return sol;
  }
  const auto sample_of = [&](double t, Vec2 q, Vec2 v) {
    if (norm(v) == 0.0) return exact::Recorder::stick_sample(scene, t, q);
    return exact::Recorder::slip_sample(scene, t, make_state(q, v), v / norm(v));
  };
  Vec2 q = position(scene.start), v = velocity(scene.start);
  double t = 0.0;
  sol.final_state = scene.start;
  rec.sample(sample_of(0.0, q, v));
  double stick_begin = norm(v) == 0.0 ? 0.0 : -1.0; // < 0: not at rest
  Vec2 F0 = scene.forcing.value(0.0);
  for (std::int64_t k = 1; k <= n_steps; ++k) {
    const double t1 = k == n_steps ? t_end : static_cast<double>(k) * h;
    const double hk = t1 - t;
    const double Wx = 1.0 / (1.0 + hk * th * sys.xi_x + hk * hk * th * th);
    const double Wy = 1.0 / (1.0 + hk * th * sys.xi_y + hk * hk * th * th);
    const Vec2 F1 = scene.forcing.value(t1);
    sol.stats.rhs_calls += 1;
    const Vec2 Ft = (1.0 - th) * F0 + th * F1;
    const Vec2 vfree{v.x + Wx * hk * (Ft.x - sys.xi_x * v.x - q.x - th * hk * v.x),
                     v.y + Wy * hk * (Ft.y - sys.xi_y * v.y - q.y - th * hk * v.y)};
    const bool was_rest = norm(v) == 0.0;
    const double mu = was_rest ? sys.mu_s : sys.mu_k;
    const Vec2 v1 = project(vfree, Wx, Wy, hk * mu);
    const Vec2 q1 = q + hk * ((1.0 - th) * v + th * v1);
    if (!std::isfinite(q1.x) || !std::isfinite(q1.y) || !std::isfinite(v1.x) ||
        !std::isfinite(v1.y)) {
      rec.fail(Status::non_finite, "non-finite state at t = " + std::to_string(t1));
      break;
    }
    const bool rest = norm(v1) == 0.0;
    if (rest && !was_rest) {
      if (!rec.mark(EventKind::stop, t1, q1)) break;
      stick_begin = t1;
    } else if (!rest && was_rest) {
      if (!rec.mark(EventKind::breakaway, t, q)) break;
      if (stick_begin >= 0.0) rec.stick(stick_begin, t, q);
      stick_begin = -1.0;
    }
    q = q1;
    v = v1;
    t = t1;
    F0 = F1;
    ++sol.stats.steps;
    if (rec.records(t)) rec.sample(sample_of(t, q, v));
    if (options.progress && k % 4096 == 0) options.progress(t / t_end);
  }
  if (stick_begin >= 0.0) rec.stick(stick_begin, t, q);
  sol.t_end = t;
  sol.final_state = make_state(q, v);
  return sol;
}

} // namespace coulomb2d
