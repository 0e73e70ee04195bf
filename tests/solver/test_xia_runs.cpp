// Whole runs of Xia's model against closed forms and against a second integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

using namespace coulomb2d;

namespace {

Scene fig6(Method method, double rtol) {
  Scene s;
  s.system = System{.xi_x = 1.0, .xi_y = 1.0, .mu_k = 0.4, .mu_s = 0.4};
  s.forcing.x = AxisForcing::harmonic(0.5, 0.2, 0.0);
  s.forcing.y = AxisForcing::harmonic(0.5, 0.2, std::numbers::pi / 4);
  s.run.model = Model::xia;
  s.run.method = method;
  s.run.alpha = 1e3;
  s.run.rtol = rtol;
  s.run.periods = 3;
  return s;
}

} // namespace

TEST(XiaRuns, FrictionlessIsTheLinearOscillator) {
  // mu_s = mu_k = 0: F_r = F_in exactly, the steady amplitude is beta g,
  // g = 1 / sqrt((1 - Omega^2)^2 + (xi Omega)^2). The transient decays like exp(-xi t / 2): the
  // run lasts 40 / (xi / 2) time units, leaving exp(-40) ~ 4e-18. dopri5 at rtol 1e-11 keeps
  // the global error well below 1e-9; the dense output at its zeros of x' adds O(h^6) ~ 1e-12.
  // So 1e-8 (the floor) holds with margin.
  for (auto [Omega, xi] : {std::pair{0.7, 0.5}, {1.0, 0.5}, {1.6, 0.2}}) {
    Scene s;
    s.system = System{.xi_x = xi, .xi_y = xi, .mu_k = 0.0, .mu_s = 0.0};
    s.forcing.x = AxisForcing::harmonic(0.4, Omega, 0.0);
    s.forcing.y = AxisForcing::harmonic(0.2, Omega, 1.0);
    s.run.model = Model::xia;
    s.run.periods = std::ceil(40.0 / (xi / 2) / (2 * std::numbers::pi / Omega));
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    const Solution sol = solve_xia(s, {});
    ASSERT_TRUE(sol.ok()) << sol.message;
    const Analysis an = analyse(s, sol);
    const double g = 1.0 / std::sqrt(std::pow(1 - Omega * Omega, 2) + std::pow(xi * Omega, 2));
    EXPECT_NEAR(an.max_abs_x, 0.4 * g, 1e-8) << "Omega " << Omega;
    EXPECT_NEAR(an.max_abs_y, 0.2 * g, 1e-8) << "Omega " << Omega;
    EXPECT_TRUE(an.steady);
    EXPECT_EQ(an.shape.orbit, "ellipse");
  }
}

TEST(XiaRuns, UnforcedAxisStaysExactlyOnTheLine) {
  // beta_y = 0 with y = y' = 0: F_in,y = 0, theta in {0, pi}, sin(theta) = 0, so every y force
  // is exactly 0 and y stays 0.0 bit for bit (all three integrators).
  for (Method m : {Method::dopri5, Method::rk4, Method::rosenbrock4}) {
    Scene s;
    s.system = System{.xi_x = 0.5, .xi_y = 0.5, .mu_k = 0.4, .mu_s = 0.4};
    s.forcing.x = AxisForcing::harmonic(0.9, 0.7, 0.0);
    s.run.model = Model::xia;
    s.run.method = m;
    s.run.periods = 4;
    s.run.dt = 1e-2;
    const Solution sol = solve_xia(s, {});
    ASSERT_TRUE(sol.ok()) << sol.message;
    for (const Sample& x : sol.samples) {
      ASSERT_EQ(x.state[iy], 0.0);
      ASSERT_EQ(x.state[ivy], 0.0);
    }
    EXPECT_GT(analyse(s, sol).max_abs_x, 0.1);
  }
}

TEST(XiaRuns, Dopri5AndRosenbrock4AgreeOnFig6) {
  // Fig. 6 at alpha = 1e3, three periods. Each method's error at tol is estimated by its
  // distance to its own run at tol / 100 (which is more accurate: the errors decrease with tol).
  // The two methods must agree within the sum of these estimates, times 2 for the estimate's
  // own uncertainty; the tighter pair within the looser pair's estimates.
  auto final_state = [](Method m, double rtol) {
    const Scene s = fig6(m, rtol);
    const Solution sol = solve_xia(s, {});
    EXPECT_TRUE(sol.ok()) << sol.message;
    return sol.samples.back().state;
  };
  auto dist = [](const State& a, const State& b) {
    double d = 0;
    for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(a[k] - b[k]));
    return d;
  };
  const double tol = 1e-8;
  const State d1 = final_state(Method::dopri5, tol), d2 = final_state(Method::dopri5, tol / 100);
  const State r1 = final_state(Method::rosenbrock4, tol),
              r2 = final_state(Method::rosenbrock4, tol / 100);
  const double err_d = dist(d1, d2), err_r = dist(r1, r2);
  std::printf("dopri5 error estimate %.3g, rosenbrock4 %.3g, difference %.3g\n", err_d, err_r,
              dist(d1, r1));
  EXPECT_LE(dist(d2, r2), err_d + err_r); // the tighter pair
  EXPECT_LE(dist(d1, r1), 2 * (err_d + err_r));
}

TEST(XiaRuns, Rk4ConvergesAtOrderFour) {
  // Fixed-step rk4 on a scene whose motion is smooth: strong forcing (beta 2 >> mu 0.1), so the
  // mass never stops and |F_in| never meets mu_s where a sech weight is O(1) (the consistent
  // stick resultant has a kink at |F_in| = mu_s that would lower the order); alpha = 10 keeps the
  // sech transitions of x', y' resolved. Halving dt divides the error by 2^4: order 4 +- 0.3.
  Scene s = fig6(Method::rk4, 1e-8);
  s.system = System{.xi_x = 0.5, .xi_y = 0.5, .mu_k = 0.1, .mu_s = 0.1};
  s.forcing.x = AxisForcing::harmonic(2.0, 0.7, 0.0);
  s.forcing.y = AxisForcing::harmonic(2.0, 0.7, 1.0);
  s.run.alpha = 10;
  s.run.periods = 1;
  Scene ref = s;
  ref.run.method = Method::dopri5;
  ref.run.rtol = 1e-13;
  ref.run.atol = 1e-15;
  const State truth = solve_xia(ref, {}).samples.back().state;
  double prev = 0;
  for (double dt : {0.04, 0.02, 0.01}) {
    s.run.dt = dt;
    const State x = solve_xia(s, {}).samples.back().state;
    const double e = std::abs(x[ix] - truth[ix]) + std::abs(x[iy] - truth[iy]);
    if (prev > 0) {
      const double order = std::log2(prev / e);
      EXPECT_NEAR(order, 4.0, 0.3) << "dt " << dt;
    }
    prev = e;
  }
}

TEST(XiaRuns, StepBudgetIsAStatus) {
  Scene s = fig6(Method::dopri5, 1e-8);
  s.run.max_steps = 10;
  const Solution sol = solve_xia(s, {});
  EXPECT_EQ(sol.status, Status::step_budget);
  EXPECT_FALSE(sol.message.empty());
}

TEST(XiaRuns, RecordFromKeepsOnlyTheTail) {
  Scene s = fig6(Method::dopri5, 1e-8);
  SolveOptions o;
  o.record_from = 2 * 10 * std::numbers::pi;
  const Solution sol = solve_xia(s, o);
  ASSERT_TRUE(sol.ok());
  EXPECT_LE(sol.samples.front().t, o.record_from);
  EXPECT_GT(sol.samples[1].t, o.record_from);
  EXPECT_DOUBLE_EQ(sol.t_end, 3 * 10 * std::numbers::pi);
}
