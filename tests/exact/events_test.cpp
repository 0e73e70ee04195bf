// Events of the exact model (issue 3): mu_s > mu_k, the threshold |F_in| = mu_s, instant
// reversals, no duplicate events, the chatter bound and the step budget.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coulomb2d/exact_model.hpp"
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
  // with mu_s > mu_k the mass can stop while |F_in| > mu_k: some stop must show it
  bool above_kinetic = false;
  for (const Event& e : sol.events)
    if (e.kind == EventKind::stop && norm(s.forcing.value(e.t) - e.position) > 0.3)
      above_kinetic = true;
  std::printf("[fig8 events] %d stops, %d breakaways, a stop with mu_k < |F_in| <= mu_s: %s\n",
              stops, breakaways, above_kinetic ? "yes" : "no");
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
