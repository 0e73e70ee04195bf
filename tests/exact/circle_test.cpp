// The symmetric oscillator under a rotating force from rest settles on the exact circle
// (docs/physics.md, Fig. 5): radius A from [(1 - W^2)^2 + (xi W)^2] A^2 + 2 xi W mu_k A + mu_k^2 -
// beta^2 = 0. Event solver within 1e-9; Moreau-Jean within O(dt), observed order 1 +- 0.2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

Scene rotating(double xi, double mu, double beta, double W, double periods) {
  Scene s = test::exact_scene(xi, mu, mu, beta, W, 0.0, beta, W, -test::pi / 2);
  s.run.periods = periods;
  return s;
}

// max | |q| - A | over the samples of the last period
double radius_error(const Solution& sol, double A, double T) {
  double e = 0.0;
  for (const Sample& s : sol.samples)
    if (s.t >= sol.t_end - T) e = std::max(e, std::abs(norm(position(s.state)) - A));
  return e;
}

TEST(Circle, EventSolverSettlesOnTheExactCircle) {
  struct Case {
    double xi, mu, beta, W, periods;
  };
  // the second case is near resonance (W = 1, light damping): A = 1 exactly; its transient
  // decays like exp(-xi t / 2), so 120 periods bring it far below 1e-9
  for (const Case c : {Case{1.0, 0.4, 0.5, 0.2, 12}, Case{0.1, 0.4, 0.5, 1.0, 120}}) {
    const Scene s = rotating(c.xi, c.mu, c.beta, c.W, c.periods);
    ASSERT_FALSE(collinear_direction(s).has_value());
    const Solution sol = solve(s);
    ASSERT_TRUE(sol.ok()) << sol.message;
    EXPECT_EQ(sol.solver, "exact/event-2d");
    const double A = test::circle_radius(c.xi, c.mu, c.beta, c.W);
    const double e = radius_error(sol, A, 2 * test::pi / c.W);
    std::printf("[circle] xi %.2f W %.2f: A = %.15f, max ||q| - A| = %.2e, steps/period %.0f\n",
                c.xi, c.W, A, e, static_cast<double>(sol.stats.steps) / c.periods);
    // 1e-9 (issue 3): the transient has decayed below it and the solver runs at rtol 1e-12
    EXPECT_LT(e, 1e-9);
    EXPECT_TRUE(sol.stick_intervals.empty()); // it never stops on the way (beta > mu_s)
  }
}

TEST(Circle, StiffRadauStepsMeetTheClosedForm) {
  // At rtol 1e-7 and 1e-9 the slide is taken almost entirely by Radau IIA steps (mu_k dt > |v|:
  // the friction direction's relaxation rate mu_k/|v| = 8.5 here); from rtol 1e-10 on (Radau's
  // steps then fall below |v|/mu_k) and at the default 1e-12 mostly by rkf78. Both must meet
  // the circle: the stiff path checked against the closed form, not only against the explicit
  // one.
  const Scene base = rotating(1.0, 0.4, 0.5, 0.2, 12);
  const double A = test::circle_radius(1.0, 0.4, 0.5, 0.2);
  for (const double rtol : {1e-7, 1e-9}) {
    Scene s = base;
    s.run.rtol = rtol;
    exact::EventDiagnostics diag;
    SolveOptions o; // the last period recorded (in the recorded window stiff steps end on the
    o.record_from = run_duration(s) - 2 * test::pi / 0.2; // output grid, which caps them)
    const Solution sol = exact::solve_exact_event(s, o, diag);
    ASSERT_TRUE(sol.ok()) << sol.message;
    const double e = radius_error(sol, A, 2 * test::pi / 0.2);
    const double share =
        static_cast<double>(diag.stiff_steps) / static_cast<double>(sol.stats.steps);
    std::printf("[circle/radau] rtol %.0e: max ||q| - A| = %.2e, Radau steps %.0f %% of %lld\n",
                rtol, e, 100 * share, static_cast<long long>(sol.stats.steps));
    EXPECT_GT(share, 0.5) << "rtol " << rtol; // (the path under test is the one taken)
    // 1e-9 as above; measured 1.3e-10 at rtol 1e-7, 2.0e-12 at 1e-9 (the orbit attracts: its
    // error stays below the global error of a conservative problem at the same rtol)
    EXPECT_LT(e, 1e-9) << "rtol " << rtol;
  }
}

TEST(Circle, MoreauJeanIsFirstOrder) {
  const double xi = 1.0, mu = 0.4, beta = 0.5, W = 0.2;
  const double A = test::circle_radius(xi, mu, beta, W);
  Scene s = rotating(xi, mu, beta, W, 12);
  s.run.method = Method::moreau;
  double prev = 0.0;
  for (int k = 0; k <= 4; ++k) {
    s.run.dt = 1e-2 / std::pow(2.0, k);
    SolveOptions o;
    o.record_from = run_duration(s) - 2 * test::pi / W;
    const Solution sol = solve(s, o);
    ASSERT_TRUE(sol.ok()) << sol.message;
    EXPECT_EQ(sol.solver, "exact/moreau");
    const double e = radius_error(sol, A, 2 * test::pi / W);
    std::printf("[moreau circle] dt %.3e: max ||q| - A| = %.3e", s.run.dt, e);
    if (k > 0) {
      const double order = std::log2(prev / e);
      std::printf(", observed order %.3f", order);
      // issue 3: first order, 1 +- 0.2
      EXPECT_NEAR(order, 1.0, 0.2) << "dt " << s.run.dt;
    }
    std::printf("\n");
    EXPECT_LT(e, 10.0 * s.run.dt); // O(dt) with a modest constant
    prev = e;
  }
}

} // namespace
} // namespace coulomb2d
