// Events of the exact model (issue 3): mu_s > mu_k, the threshold |F_in| = mu_s, instant
// reversals, no duplicate events, the chatter bound and the step budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../independent/compare.hpp"
#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/reference/free_decay.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

void expect_no_duplicates(const Solution& sol) {
  for (std::size_t i = 1; i < sol.events.size(); ++i) {
    const Event &p = sol.events[i - 1], &e = sol.events[i];
    EXPECT_LE(p.t, e.t) << sol.solver << " events out of order at " << i;
    EXPECT_FALSE(p.t == e.t && p.kind == e.kind) << sol.solver << " duplicate at t " << e.t;
    // a stop is never followed by a stop without a breakaway in between
    if (p.kind == EventKind::stop) {
      EXPECT_EQ(e.kind, EventKind::breakaway) << sol.solver;
    }
  }
}

TEST(Events, StaticAboveKineticFig8) {
  Scene s = test::exact_scene(1.0, 0.4, 0.3, 0.5, 0.5, 0.0, 0.3, 0.7, 0.0);
  s.run.periods = 2;
  const Solution sol = solve(s);
  ASSERT_TRUE(sol.ok()) << sol.message;
  expect_no_duplicates(sol);
  int stops = 0, breakaways = 0;
  for (const Event& e : sol.events) {
    const double F_in = norm(s.forcing.value(e.t) - e.position);
    if (e.kind == EventKind::breakaway && e.t > 0.0) {
      ++breakaways;
      // a breakaway is where |F(t) - q_s| = mu_s: refined to ~1e-15 in time, so 1e-12 on F_in
      EXPECT_NEAR(F_in, 0.4, 1e-12) << "t " << e.t;
    }
    if (e.kind == EventKind::stop) {
      ++stops;
      EXPECT_LE(F_in, 0.4 + 1e-12) << "t " << e.t; // it sticks only while |F_in| <= mu_s
    }
  }
  EXPECT_GT(stops, 0);
  EXPECT_GT(breakaways, 0);
  // each stick interval runs from a stop to the next breakaway (or the end)
  for (const StickInterval& st : sol.stick_intervals) EXPECT_GT(st.end, st.begin);
  // In 2-D the speed reaches zero only where |F_in| < mu_k (a turning stop: the friction exceeds
  // the input force) unless the motion is collinear (docs/physics.md, "The exact isotropic Coulomb
  // law"), so on this non-collinear scene every stop has |F_in| < mu_k, however large mu_s:
  // computed from the forcing at the event's time and position, not from the recorded friction.
  double worst = 0.0;
  for (const Event& e : sol.events)
    if (e.kind == EventKind::stop) worst = std::max(worst, norm(s.forcing.value(e.t) - e.position));
  EXPECT_LT(worst, 0.3);
  std::printf("[fig8 events] %d stops, %d breakaways, largest |F_in| at a stop %.6f (mu_k 0.3)\n",
              stops, breakaways, worst);
  // and the whole event sequence, the stick intervals and the final state are those of the
  // independent reference (tests/independent/compare.hpp: tolerances from both sides' estimates)
  test::expect_agreement(s, "fig8, 2 periods");
}

TEST(Events, StaticAboveKineticOnALine) {
  // Collinear motion is where a mass stops with mu_k < |F_in| <= mu_s and must stick (in 2-D it
  // stops only below mu_k): free decay (beta = 0) on the line d = (0.6, 0.8) with xi 0.5,
  // mu_k 0.3, mu_s 0.45 from rest at x0 = (0.4 + mu_k)/q + mu_k, q = exp(-zeta pi/omega_d), so
  // that the first swing ends at rest at -0.4 d (reference::free_decay_extremes: x1 = -0.4),
  // where the spring pulls back with |F_in| = 0.4: between mu_k and mu_s, the mass stays. Both
  // exact solvers: one stop at pi/omega_d at -0.4 d, then rest to the end.
  const double xi = 0.5, mu_k = 0.3, mu_s = 0.45, zeta = xi / 2, wd = std::sqrt(1 - zeta * zeta);
  const double q = std::exp(-zeta * test::pi / wd), x0 = (0.4 + mu_k) / q + mu_k;
  const auto ext = reference::free_decay_extremes(x0, xi, mu_k, mu_s);
  ASSERT_EQ(ext.size(), 2u);
  ASSERT_NEAR(ext[1], -0.4, 1e-14);
  const Vec2 d{0.6, 0.8};
  Scene s = test::exact_scene(xi, mu_s, mu_k, 0, 0, 0, 0, 0, 0);
  s.start = make_state(x0 * d, {});
  s.run.duration = 3 * test::pi / wd;
  for (const Solution& sol : {solve_exact_event(s, {}), solve_exact_analytic_1d(s, {})}) {
    ASSERT_TRUE(sol.ok()) << sol.message;
    ASSERT_EQ(sol.events.size(), 2u) << sol.solver;
    EXPECT_EQ(sol.events[0].kind, EventKind::breakaway);
    EXPECT_EQ(sol.events[1].kind, EventKind::stop) << sol.solver;
    const Event& e = sol.events[1];
    const double F_in = norm(s.forcing.value(e.t) - e.position);
    EXPECT_GT(F_in, mu_k) << sol.solver;
    // the stop: the time and place of the closed form (the 2-D solver at rtol 1e-12: observed
    // ~1e-13; the 1-D one ~1e-16)
    EXPECT_NEAR(e.t, test::pi / wd, 1e-11) << sol.solver;
    EXPECT_NEAR(e.position.x, -0.4 * d.x, 1e-12) << sol.solver;
    EXPECT_NEAR(e.position.y, -0.4 * d.y, 1e-12) << sol.solver;
    ASSERT_EQ(sol.stick_intervals.size(), 1u) << sol.solver;
    EXPECT_EQ(sol.stick_intervals[0].end, sol.t_end);
    std::printf("[line mu_s 0.45 mu_k 0.3] %s: stop at t %.15f (pi/omega_d %.15f), |F_in| %.6f\n",
                sol.solver.c_str(), e.t, test::pi / wd, F_in);
  }
}

TEST(Events, DecisionAtTheThreshold) {
  // |F_in| = mu_s exactly: a reversal when |F_in| is increasing, a stick otherwise
  EXPECT_TRUE(exact::stop_is_reversal({0.4, 0.0}, {1.0, 0.0}, 0.4));
  EXPECT_FALSE(exact::stop_is_reversal({0.4, 0.0}, {-1.0, 0.0}, 0.4));
  EXPECT_FALSE(exact::stop_is_reversal({0.3, 0.0}, {1.0, 0.0}, 0.4));
  EXPECT_TRUE(exact::stop_is_reversal({0.0, -0.5}, {0.0, 1.0}, 0.4));
}

TEST(Events, StartExactlyAtTheThreshold) {
  // F_x(t) = mu_s + 0.1 sin(+-t): |F_in(0)| = mu_s at rest, increasing (-> slides at once, no
  // stick) or decreasing (-> sticks, and breaks away later with a strict sign change).
  for (double sign : {1.0, -1.0}) {
    Scene s = test::exact_scene(0.5, 0.4, 0.3, 0, 0, 0, 0, 0, 0);
    s.forcing.x = AxisForcing({{0.4, 0.0, 0.0}, {0.1, 1.0, -sign * test::pi / 2}});
    s.run.duration = 20.0;
    for (const Solution& sol : {solve_exact_analytic_1d(s, {}), solve_exact_event(s, {})}) {
      ASSERT_TRUE(sol.ok()) << sol.message;
      ASSERT_FALSE(sol.events.empty());
      expect_no_duplicates(sol);
      if (sign > 0) {
        EXPECT_EQ(sol.events[0].kind, EventKind::breakaway);
        EXPECT_EQ(sol.events[0].t, 0.0) << sol.solver;
        if (!sol.stick_intervals.empty()) {
          EXPECT_GT(sol.stick_intervals[0].begin, 0.0);
        }
      } else {
        ASSERT_FALSE(sol.stick_intervals.empty());
        EXPECT_EQ(sol.stick_intervals[0].begin, 0.0);
        EXPECT_EQ(sol.events[0].kind, EventKind::breakaway);
        // F_x = 0.4 - 0.1 sin t returns to 0.4 at t = pi, increasing: breakaway at pi
        EXPECT_NEAR(sol.events[0].t, test::pi, 1e-12) << sol.solver;
      }
    }
  }
}

TEST(Events, InstantReversalsWithoutStops) {
  // 1-D, mu/beta = 0.1 far below Den Hartog's boundary (0.4142 at W 0.7, xi 0.5): after the
  // transient every stop is an instant reversal with |F_in| > mu_s.
  Scene s = test::exact_scene(0.5, 0.1, 0.1, 1.0, 0.7, 0.0, 0.0, 0.0, 0.0);
  s.run.periods = 20;
  for (const Solution& sol : {solve_exact_analytic_1d(s, {}), solve_exact_event(s, {})}) {
    ASSERT_TRUE(sol.ok()) << sol.message;
    expect_no_duplicates(sol);
    const double T = 2 * test::pi / 0.7;
    int n = 0;
    for (const Event& e : sol.events) {
      if (e.t < sol.t_end - 5 * T) continue;
      ++n;
      EXPECT_EQ(e.kind, EventKind::reversal) << sol.solver << " t " << e.t;
      EXPECT_GT(std::abs(s.forcing.x.value(e.t) - e.position.x), 0.1);
    }
    EXPECT_EQ(n, 10) << sol.solver; // two per period
    for (const StickInterval& st : sol.stick_intervals) EXPECT_LT(st.end, sol.t_end - 5 * T);
  }
}

TEST(Events, ChatteringIsReportedNotAHang) {
  // Forcing at W = 1e13 with beta > mu_s: the mass reverses twice per period 6.3e-13, i.e. more
  // than 1000 events within 1e-9: the chatter bound must stop the run with a status. (The 1-D
  // closed form resolves this scale; the 2-D event solver does not: its velocities, ~1e-13, sit
  // at its absolute tolerance, so it is checked through the shared bound below.)
  Scene s = test::exact_scene(0.5, 0.4, 0.4, 1.0, 1e13, 0.0, 0.0, 0.0, 0.0);
  s.run.duration = 1.0;
  const Solution sol = solve_exact_analytic_1d(s, {});
  EXPECT_EQ(sol.status, Status::chattering) << sol.message;
  EXPECT_LE(sol.events.size(), 2000u);
  std::printf("[chatter] %s: %s\n", sol.solver.c_str(), sol.message.c_str());
  // the bound itself (exact::Recorder, shared by all exact solvers): 1001 events in 1e-10
  Solution out;
  exact::Recorder rec(out, {});
  bool ok = true;
  for (int k = 0; k <= 1000 && ok; ++k) ok = rec.mark(EventKind::reversal, 1.0 + k * 1e-13, {});
  EXPECT_FALSE(ok);
  EXPECT_EQ(out.status, Status::chattering);
  // and events spread wider than the span are fine
  Solution calm;
  exact::Recorder rec2(calm, {});
  for (int k = 0; k <= 3000; ++k) ASSERT_TRUE(rec2.mark(EventKind::reversal, k * 1e-11, {}));
}

TEST(Events, StepBudget) {
  Scene s = test::exact_scene(1.0, 0.4, 0.3, 0.5, 0.5, 0.0, 0.3, 0.7, 0.0);
  s.run.periods = 1;
  s.run.max_steps = 100;
  const Solution sol = solve_exact_event(s, {});
  EXPECT_EQ(sol.status, Status::step_budget) << sol.message;
}

} // namespace
} // namespace coulomb2d
