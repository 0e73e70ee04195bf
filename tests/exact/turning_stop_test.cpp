// Turning stops (a 2-D slide that stops while its direction turns towards the line of F_in),
// checked against a second integrator: GSL's rk8pd on the slide in the variable sigma
// (dt/dsigma = |v|, docs/physics.md exact law), written here from Eqs. (10)-(11) with
// F_mu = mu_k v/|v|, at 1e-14, followed down to |v| = 1e-12 |v0| where the remaining time
// |v|/rate is below 1e-10 and its first-order error below 1e-20. Checked:
//  - exact::extrapolate_stop from states on that reference path: its time and stop position
//    lie within its own error estimate of the reference stop (the estimate is what the event
//    solver trusts to end an approach at the tolerance);
//  - the event solver's first stop against the reference, rtol 1e-6 ... 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

struct Point {
  double t;
  State x;
};
struct Reference {
  bool stopped = false;
  double t_stop = 0.0;
  Vec2 q_stop{};
  std::vector<Point> path; // the accepted steps
};

// u = (t, x, y, x', y'): dt/dsigma = |v|, dq/dsigma = |v| v, dv/dsigma = |v| F_in - mu_k v,
// F_in = F(t) - q - Xi v.
int sigma_rhs(double, const double u[], double du[], void* p) {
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

// The slide from (t0, x0), |v0| > 0, to its first stop (or to t0 + duration).
Reference reference_slide(const Scene& s, double t0, const State& x0, double duration) {
  Reference r;
  gsl_odeiv2_system sys{sigma_rhs, nullptr, 5, const_cast<Scene*>(&s)};
  gsl_odeiv2_step* step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 5);
  gsl_odeiv2_control* control = gsl_odeiv2_control_standard_new(1e-16, 1e-14, 1.0, 1.0);
  gsl_odeiv2_evolve* evolve = gsl_odeiv2_evolve_alloc(5);
  double u[5] = {t0, x0[ix], x0[iy], x0[ivx], x0[ivy]};
  const double v0 = std::hypot(u[3], u[4]);
  double sigma = 0.0, h = 1e-3 / v0;
  for (int n = 0; n < 2'000'000 && u[0] < t0 + duration; ++n) {
    if (gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &sigma, 1e300, &h, u) != GSL_SUCCESS)
      break;
    const State x{u[1], u[2], u[3], u[4]};
    r.path.push_back({u[0], x});
    const double sp = std::hypot(u[3], u[4]);
    if (sp <= 1e-12 * v0) {
      const Vec2 e{u[3] / sp, u[4] / sp};
      const Vec2 F = s.forcing.value(u[0]);
      const Vec2 F_in{F.x - u[1] - s.system.xi_x * u[3], F.y - u[2] - s.system.xi_y * u[4]};
      const double rate = s.system.mu_k - dot(F_in, e);
      r.stopped = rate > 0.0;
      r.t_stop = u[0] + sp / rate;
      r.q_stop = Vec2{u[1], u[2]} + (0.5 * sp * sp / rate) * e;
      break;
    }
  }
  gsl_odeiv2_evolve_free(evolve);
  gsl_odeiv2_control_free(control);
  gsl_odeiv2_step_free(step);
  return r;
}

struct Case {
  const char* name;
  Scene scene;
  State start; // at t = 0, moving
};

std::vector<Case> cases() {
  using test::pi;
  std::vector<Case> c;
  // Fig. 6's forcing (xi 1, mu 0.4, beta 0.5/0.5, Omega 0.2, phi_y = pi/4)
  c.push_back({"fig6 forcing", test::exact_scene(1.0, 0.4, 0.4, 0.5, 0.2, 0.0, 0.5, 0.2, pi / 4),
               make_state({0.1, 0.0}, {0.0, 0.05})});
  // Fig. 7-left's forcing (xi 0.5, mu 0.4, beta 0.4/0.3, Omega 0.3/0.2)
  c.push_back({"fig7 forcing", test::exact_scene(0.5, 0.4, 0.4, 0.4, 0.3, 0.0, 0.3, 0.2, 0.0),
               make_state({0.0, 0.1}, {0.1, 0.0})});
  // unforced, light damping: a decaying orbit about the origin that stops with |q| < mu_s
  c.push_back({"free decay", test::exact_scene(0.1, 0.4, 0.4, 0, 0, 0, 0, 0, 0),
               make_state({0.6, 0.0}, {0.0, 0.25})});
  for (Case& k : c) k.scene.start = k.start;
  return c;
}

TEST(TurningStop, ExtrapolationErrorEstimateHolds) {
  for (const Case& k : cases()) {
    const Reference ref = reference_slide(k.scene, 0.0, k.start, 50.0);
    ASSERT_TRUE(ref.stopped) << k.name;
    int checked = 0, tight = 0, second = 0;
    double worst_ratio = 0.0;
    for (const Point& p : ref.path) {
      const double sp = norm(velocity(p.x));
      if (sp > 1e-2 || sp < 1e-9) continue; // the speeds at which the solver extrapolates
      const auto est = exact::extrapolate_stop(k.scene, p.t, p.x);
      if (!est || est->error > 1e-6) continue;
      ++checked;
      if (est->error <= 1e-10) ++tight;
      if (est->order == 2) ++second;
      const double dt = std::abs(p.t + est->tau - ref.t_stop);
      const double dq = norm(est->q_stop - ref.q_stop);
      // the reference stop is good to ~1e-14 (rk8pd at 1e-14 over O(1) time)
      EXPECT_LE(dt, est->error + 1e-13) << k.name << " |v| " << sp << " order " << est->order;
      EXPECT_LE(dq, est->error + 1e-13) << k.name << " |v| " << sp << " order " << est->order;
      worst_ratio = std::max(worst_ratio, std::max(dt, dq) / (est->error + 1e-13));
    }
    std::printf("[turning stop] %-12s t* = %.15f: %d states checked (%d with estimate <= 1e-10, "
                "%d second order), worst error/estimate %.3f\n",
                k.name, ref.t_stop, checked, tight, second, worst_ratio);
    EXPECT_GE(tight, 3) << k.name << ": the regime the solver uses was not reached";
  }
}

// The event solver's first event is this stop. Its error: the slide's integration error at rtol
// (turned into a time error by the deceleration rate, 0.02 ... 0.1 here: x 10 ... 50) and the
// extrapolation (<= atol = rtol/100): |dt| <= 100 rtol, and 1e-12 at rtol 1e-12 (round-off).
TEST(TurningStop, EventSolverMeetsTheReference) {
  for (const Case& k : cases()) {
    const Reference ref = reference_slide(k.scene, 0.0, k.start, 50.0);
    ASSERT_TRUE(ref.stopped) << k.name;
    for (double rtol : {1e-6, 1e-8, 1e-10, 1e-12}) {
      Scene s = k.scene;
      s.run.rtol = rtol;
      s.run.duration = ref.t_stop + 1.0;
      exact::EventDiagnostics diag;
      const Solution sol = exact::solve_exact_event(s, {}, diag);
      ASSERT_TRUE(sol.ok()) << sol.message;
      ASSERT_FALSE(sol.events.empty()) << k.name;
      const Event& ev = sol.events.front();
      EXPECT_EQ(ev.kind, EventKind::stop) << k.name;
      const double dt = std::abs(ev.t - ref.t_stop), dq = norm(ev.position - ref.q_stop);
      const double tol = std::max(100.0 * rtol, 1e-12);
      EXPECT_LE(dt, tol) << k.name << " rtol " << rtol;
      EXPECT_LE(dq, tol) << k.name << " rtol " << rtol;
      std::printf("[turning stop] %-12s rtol %.0e: |dt*| = %.2e, |dq*| = %.2e (sigma approaches "
                  "%lld, tail steps %lld, steps %lld)\n",
                  k.name, rtol, dt, dq, static_cast<long long>(diag.approaches),
                  static_cast<long long>(diag.tail_steps), static_cast<long long>(sol.stats.steps));
    }
  }
}

} // namespace
} // namespace coulomb2d
