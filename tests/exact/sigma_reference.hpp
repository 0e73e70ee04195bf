#pragma once
// An independent integration of a 2-D slide of the exact model from rest to its first stop, for
// the near-threshold checks: written here from Eqs. (10)-(11) with F_mu = mu_k v/|v| (the exact
// law of docs/physics.md), sharing no code with the event solver but Forcing::value/rate. The
// slide is integrated in the variable sigma with dt/dsigma = |v|:
//   dt/dsigma = |v|,  dq/dsigma = |v| v,  dv/dsigma = |v| F_in - mu_k v,  F_in = F(t) - q - Xi v,
// whose stop |v| -> 0 is an equilibrium approached at the rate mu_k - F_in.e while the friction
// direction relaxes at the rate mu_k: stiff when the forcing is at the threshold, so the
// integrator is GSL's implicit Bulirsch-Stoer (bsimp) with the analytic Jacobian below.
// The start from rest at the breakaway t_b is its Taylor expansion to tau0 = 1e-6 later: the
// speed |v| = a0 tau0 + a1 tau0^2/2 (a0 = |F_in| - mu_k, a1 = F'(t_b).e0 with e0 = F_in/|F_in|:
// the speed grows at |F_in| - mu_k while v follows the direction of F_in, with a lag ~ |v|/|F_in|
// in time), along F_in at t_b + tau0; the neglected terms are O(tau0^3 |F''|) ~ 1e-20 in |v| (a
// stop-time error of that over the deceleration rate). (From tau0 = 1e-12 with v along F'
// instead, the start of a slide with a0 = 0, |v| ~ t^2, crossed the pole of t(sigma), t ->
// infinity at a finite sigma, in 1e5 steps; it still does at tau0 = 1e-6 when a1 is tiny too:
// 2.6e5 steps at forcing 1e-9 above mu_s = mu_k.) The stop: once |v| <= 1e-14 of the slide's
// largest speed, t* = t + |v|/rate and q* = q + |v|^2/(2 rate) e (first order; the neglected
// terms are below 1e-28 there).
#include <cmath>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "coulomb2d/scene.hpp"

namespace coulomb2d::test {

struct SigmaStop {
  bool stopped = false;
  double t = 0.0;     ///< the stop time
  Vec2 q{};           ///< the stop position
  double rate = 0.0;  ///< mu_k - F_in.e at the stop
  double v_max = 0.0; ///< the slide's largest speed
  long steps = 0;
};

namespace sigma_detail {
inline int rhs(double, const double u[], double du[], void* p) {
  const Scene& s = *static_cast<const Scene*>(p);
  const Vec2 F = s.forcing.value(u[0]);
  const double vx = u[3], vy = u[4], sp = std::hypot(vx, vy);
  const double Fx = F.x - u[1] - s.system.xi_x * vx, Fy = F.y - u[2] - s.system.xi_y * vy;
  du[0] = sp;
  du[1] = sp * vx;
  du[2] = sp * vy;
  du[3] = sp * Fx - s.system.mu_k * vx;
  du[4] = sp * Fy - s.system.mu_k * vy;
  return GSL_SUCCESS;
}
inline int jac(double, const double u[], double* J, double dfds[], void* p) {
  const Scene& s = *static_cast<const Scene*>(p);
  const Vec2 F = s.forcing.value(u[0]), dF = s.forcing.rate(u[0]);
  const double vx = u[3], vy = u[4], sp = std::hypot(vx, vy);
  const double ex = sp > 0 ? vx / sp : 0.0, ey = sp > 0 ? vy / sp : 0.0;
  const double Fx = F.x - u[1] - s.system.xi_x * vx, Fy = F.y - u[2] - s.system.xi_y * vy;
  const double m = s.system.mu_k;
  const double rows[5][5] = {{0, 0, 0, ex, ey},
                             {0, 0, 0, vx * ex + sp, vx * ey},
                             {0, 0, 0, vy * ex, vy * ey + sp},
                             {sp * dF.x, -sp, 0, Fx * ex - sp * s.system.xi_x - m, Fx * ey},
                             {sp * dF.y, 0, -sp, Fy * ex, Fy * ey - sp * s.system.xi_y - m}};
  for (int i = 0; i < 5; ++i) {
    dfds[i] = 0.0; // autonomous in sigma
    for (int j = 0; j < 5; ++j) J[i * 5 + j] = rows[i][j];
  }
  return GSL_SUCCESS;
}
} // namespace sigma_detail

/// The first stop of the slide from rest at the origin at t_b (|F(t_b)| >= mu_s), integrated to
/// the relative tolerance rtol (absolute 1e-30) in at most max_steps steps (stopped = false
/// when they do not reach it).
inline SigmaStop sigma_first_stop(const Scene& scene, double t_b, double rtol = 1e-14,
                                  long max_steps = 1'000'000) {
  constexpr double tau0 = 1e-6;
  Scene s = scene;
  SigmaStop r;
  const Vec2 F = s.forcing.value(t_b), dF = s.forcing.rate(t_b);
  const Vec2 e0 = F / norm(F);
  const double a0 = norm(F) - s.system.mu_k, a1 = dot(dF, e0); // |v|'(t_b), |v|''(t_b)
  const double sp0 = a0 * tau0 + a1 * tau0 * tau0 / 2;
  const Vec2 q0 = (a0 * tau0 * tau0 / 2 + a1 * tau0 * tau0 * tau0 / 6) * e0;
  const Vec2 F0 = s.forcing.value(t_b + tau0) - q0;
  const Vec2 v0 = sp0 * (F0 / norm(F0));
  double u[5] = {t_b + tau0, q0.x, q0.y, v0.x, v0.y};
  gsl_odeiv2_system sys{sigma_detail::rhs, sigma_detail::jac, 5, &s};
  gsl_odeiv2_step* step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_bsimp, 5);
  gsl_odeiv2_control* control = gsl_odeiv2_control_standard_new(1e-30, rtol, 1.0, 1.0);
  gsl_odeiv2_evolve* evolve = gsl_odeiv2_evolve_alloc(5);
  double sigma = 0.0, h = tau0;
  for (; r.steps < max_steps; ++r.steps) {
    if (gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &sigma, 1e300, &h, u) != GSL_SUCCESS)
      break;
    const double sp = std::hypot(u[3], u[4]);
    r.v_max = std::max(r.v_max, sp);
    if (sp <= 1e-14 * r.v_max) {
      const Vec2 e{u[3] / sp, u[4] / sp};
      const Vec2 Fn = s.forcing.value(u[0]);
      const Vec2 F_in{Fn.x - u[1] - s.system.xi_x * u[3], Fn.y - u[2] - s.system.xi_y * u[4]};
      r.rate = s.system.mu_k - dot(F_in, e);
      r.stopped = r.rate > 0.0;
      r.t = u[0] + sp / r.rate;
      r.q = Vec2{u[1], u[2]} + (0.5 * sp * sp / r.rate) * e;
      break;
    }
  }
  gsl_odeiv2_evolve_free(evolve);
  gsl_odeiv2_control_free(control);
  gsl_odeiv2_step_free(step);
  return r;
}

} // namespace coulomb2d::test
