// Stick-slip at the breakaway threshold (issue 20): forcing a fraction delta above mu_s, mu_s/mu_k
// from 1 to 1 + 1e-3 (near_threshold.hpp). The event solver must finish in bounded work (it took
// 2e7 steps creeping towards a stop at a deceleration ~1e-6 mu_k), locate each stop as well as its
// tolerance allows, and invent no motion at a loose tolerance. Checked against the 1-D analytic
// solver where the motion is 1-D and against an independent integration (sigma_reference.hpp,
// GSL's implicit bsimp in the variable sigma) where it is 2-D. The grid of all bases x ratios x
// delta = 1e-3 ... 1e-9 runs in the stress label (tests/stress/near_threshold_grid.cpp).
//
// How well a stop can be located: the speed falls at rate = mu_k - F_in.e, so a velocity error dv
// moves the stop by dv/rate; the event solver's velocity error is a few atol (atol = rtol/100),
// so its stop times carry ~atol/rate, which at rate ~1e-9 is 1e4 atol. Its stop positions do not
// (the speed at the stop is 0): they are checked to 1e-12.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/solve.hpp"
#include "near_threshold.hpp"
#include "sigma_reference.hpp"

namespace coulomb2d {
namespace {

const test::ThresholdBase& base(const std::string& name) {
  static const std::vector<test::ThresholdBase> all = test::threshold_bases();
  return *std::find_if(all.begin(), all.end(), [&](const auto& b) { return b.name == name; });
}

double max_abs_q(const Solution& s) {
  double m = 0.0;
  for (const Sample& x : s.samples) m = std::max({m, std::abs(x.state[ix]), std::abs(x.state[iy])});
  return m;
}

// The speed's deceleration mu_k - |F_in| at a stop of a line scene (v along F_in there).
double line_rate(const Scene& s, const Event& e) {
  return s.system.mu_k - norm(s.forcing.value(e.t) - e.position);
}

// Before: 29 of 80 such scenes ended in step_budget after ~2e7 steps. Now every base, ratio and a
// delta of 1e-4 and 1e-7, at rtol 1e-12 and 1e-8, finishes within 2000 steps (the most measured:
// 1243).
TEST(NearThreshold, EverySceneFinishesInBoundedWork) {
  std::int64_t most = 0;
  for (const auto& b : test::threshold_bases())
    for (double ratio : {1.0, 1.0 + 1e-9, 1.0 + 1e-6, 1.0 + 1e-3})
      for (double delta : {1e-4, 1e-7})
        for (double rtol : {1e-12, 1e-8}) {
          Scene s = test::threshold_scene(b, delta, ratio);
          s.run.rtol = rtol;
          s.run.max_steps = 100'000;
          const Solution sol = solve_exact_event(s, {});
          ASSERT_TRUE(sol.ok()) << b.name << " ratio-1 " << ratio - 1 << " delta " << delta
                                << " rtol " << rtol << ": " << sol.message;
          EXPECT_LE(sol.stats.steps, 2000)
              << b.name << " ratio-1 " << ratio - 1 << " delta " << delta << " rtol " << rtol;
          most = std::max(most, sol.stats.steps);
        }
  std::printf("[near threshold] most steps of one run: %lld\n", static_cast<long long>(most));
}

// The 2-D event solver on the 1-D scenes against the closed-form 1-D solver: the same events, the
// stop positions to 10 atol (1e-13), the times to 100 rtol plus atol/rate at stops (see the top;
// on a line the velocity error stays below atol) and 1e-9 at breakaways (both solvers refine |F_in|
// = mu_s at their own round-off margin, where the slope of |F| is as small as ~sqrt(2 mu_s delta
// |F''|) ~ 1e-6 at delta = 1e-9).
TEST(NearThreshold, LineScenesMeetTheAnalyticSolver) {
  double worst_q = 0.0, worst_stop = 0.0, worst_breakaway = 0.0, worst_stop_dt = 0.0;
  for (const char* name : {"rising-line", "fig4-line"})
    for (double ratio : {1.0, 1.0 + 1e-9, 1.0 + 1e-6, 1.0 + 1e-3})
      for (double delta : {1e-3, 1e-5, 1e-7, 1e-9}) {
        Scene s = test::threshold_scene(base(name), delta, ratio);
        s.run.rtol = 1e-12;
        const Solution ev = solve_exact_event(s, {});
        const Solution an = solve_exact_analytic_1d(s, {});
        ASSERT_TRUE(ev.ok() && an.ok()) << name << ": " << ev.message << an.message;
        ASSERT_EQ(ev.events.size(), an.events.size())
            << name << " ratio-1 " << ratio - 1 << " delta " << delta;
        const double atol = 1e-14;
        for (std::size_t i = 0; i < ev.events.size(); ++i) {
          const Event &a = ev.events[i], &b = an.events[i];
          const std::string where = std::string(name) + " ratio-1 " + std::to_string(ratio - 1) +
                                    " delta " + std::to_string(delta) + " event " +
                                    std::to_string(i);
          EXPECT_EQ(a.kind, b.kind) << where;
          const double dq = norm(a.position - b.position), dt = std::abs(a.t - b.t);
          EXPECT_LE(dq, 1e-13) << where;
          worst_q = std::max(worst_q, dq);
          if (b.kind == EventKind::breakaway) {
            EXPECT_LE(dt, 1e-9) << where;
            worst_breakaway = std::max(worst_breakaway, dt);
          } else {
            const double rate = line_rate(s, b);
            const double tol = 100.0 * 1e-12 * (1.0 + b.t) + atol / rate;
            EXPECT_LE(dt, tol) << where << " rate " << rate;
            worst_stop = std::max(worst_stop, dt / tol);
            worst_stop_dt = std::max(worst_stop_dt, dt);
          }
        }
      }
  std::printf("[near threshold] line: worst |dq| %.2e, breakaway |dt| %.2e, stop |dt| %.2e "
              "(/tolerance %.3f)\n",
              worst_q, worst_breakaway, worst_stop_dt, worst_stop);
}

// Den Hartog's non-stop orbit just past his boundary at light damping (beta 1, xi 0.05, Omega
// 0.48; the boundary is mu/beta = 0.2747840): after each reversal the net force exceeds mu_k by
// only 2.5e-4, s x' rises to 1e-5 and dips to -5.4e-7 within 0.08 time units, so the mass sticks
// briefly (the closed form fails its velocity-sign condition). The 1-D solver's output grid (step
// 0.2) did not see the dip and ran the non-stop orbit (a 9.5e-6 error of the refined boundary on
// the full xi = 0.05 regime map). The 1-D solver must agree with the closed form's verdict on
// both sides of the boundary (an RK4 integration of the closed form's half cycle, step 6.5e-5,
// gives the same dip: -5.4e-7 at 0.082). Known limitation: the 2-D event solver, run on this
// line scene directly (solve() sends collinear scenes to the 1-D solver), misses the dip too
// (0 sticks at 0.27479); docs/verification.md, "Known limitations".
TEST(NearThreshold, ADipAfterAReversalIsAStop) {
  for (const double mu : {0.27478, 0.27479}) {
    Scene s;
    s.system.xi_x = s.system.xi_y = 0.05;
    s.system.mu_s = s.system.mu_k = mu;
    s.forcing.x = AxisForcing::harmonic(1.0, 0.48, 0.0);
    s.run.duration = 1500.0; // the transient decays like exp(-0.025 t): 5e-17 at the end
    const bool nonstop = reference::den_hartog({1.0, 0.48, 0.05, mu, mu}).exists;
    EXPECT_EQ(nonstop, mu < 0.2747840) << mu;
    const double T = 2.0 * std::numbers::pi / 0.48;
    const Solution sol = solve_exact_analytic_1d(s, {});
    ASSERT_TRUE(sol.ok()) << mu << ": " << sol.message;
    int sticks = 0; // stick intervals of positive length in the last period
    for (const StickInterval& k : sol.stick_intervals)
      if (k.begin >= 1500.0 - T && k.end > k.begin) ++sticks;
    EXPECT_EQ(sticks, nonstop ? 0 : 2) << mu;
  }
}

// The first stop of a 2-D slide against the independent integration from the event solver's
// breakaway (itself checked against the first root of |F(t)| = mu_s to 1e-9, as above), at rtol
// 1e-12 and 1e-8: the position to 1e-12 or 10 atol, the time to 100 atol/rate. Cases where the
// reference is cheap (a start with |F_in| - mu_k > 0, or delta >= 1e-5; sigma_reference.hpp),
// and fig8 at delta 1e-9, mu_s/mu_k 1 + 1e-9, where the speed stays below atol for ~1e-5 after
// the breakaway: spurious reversals there when the solver ended slides at 10 atol whatever the
// force (t = 5e-6, rtol 1e-12) or trusted an extrapolation with |F_in| > mu_k (t = 5.8e-5, 1e-8).
TEST(NearThreshold, PlaneStopsMeetAnIndependentIntegration) {
  struct Case {
    const char* base;
    double ratio, delta;
  };
  const Case cases[] = {{"rising-turn", 1.0 + 1e-3, 1e-3},
                        {"rising-turn", 1.0 + 1e-6, 1e-5},
                        {"fig6", 1.0 + 1e-9, 1e-5},
                        {"fig6", 1.0 + 1e-6, 1e-7},
                        {"fig6", 1.0 + 1e-3, 1e-9},
                        {"fig7left", 1.0, 1e-7},
                        {"fig7left", 1.0 + 1e-9, 1e-5},
                        {"fig8", 1.0 + 1e-6, 1e-9},
                        {"fig8", 1.0, 1e-5},
                        {"fig8", 1.0 + 1e-9, 1e-9}};
  double worst_q = 0.0, worst_t = 0.0;
  for (const Case& c : cases) {
    const test::ThresholdBase& b = base(c.base);
    test::SigmaStop ref;
    double t_b = -1.0;
    for (double rtol : {1e-12, 1e-8}) {
      const double atol = rtol / 100;
      Scene s = test::threshold_scene(b, c.delta, c.ratio);
      s.run.rtol = rtol;
      const Solution sol = solve_exact_event(s, {});
      ASSERT_TRUE(sol.ok()) << sol.message;
      ASSERT_GE(sol.events.size(), 2u);
      const Event &brk = sol.events[0], &stop = sol.events[1];
      const std::string where = std::string(c.base) + " ratio-1 " + std::to_string(c.ratio - 1) +
                                " delta " + std::to_string(c.delta) + " rtol " +
                                std::to_string(rtol);
      ASSERT_EQ(brk.kind, EventKind::breakaway) << where;
      ASSERT_EQ(stop.kind, EventKind::stop) << where;
      if (t_b < 0.0) { // (from rest the first breakaway comes before any integration)
        t_b = test::first_breakaway(s.forcing, s.system.mu_s, b.period, *s.run.duration);
        EXPECT_LE(std::abs(brk.t - t_b), 1e-9) << where;
        ref = test::sigma_first_stop(s, brk.t, 1e-13, 100'000);
        ASSERT_TRUE(ref.stopped) << where << ": the reference did not reach the stop";
      }
      const double dq = norm(stop.position - ref.q), dt = std::abs(stop.t - ref.t);
      const double tol_q = std::max(1e-12, 10.0 * atol), tol_t = 100.0 * atol / ref.rate;
      EXPECT_LE(dq, tol_q) << where;
      EXPECT_LE(dt, tol_t) << where;
      std::printf("[near threshold] %-11s ratio-1 %-6g delta %-6g rtol %-6g: t* %.12f rate %.2e "
                  "|dt*| %.2e (%.2f atol/rate), |dq*| %.2e of |q*| %.2e\n",
                  c.base, c.ratio - 1, c.delta, rtol, ref.t, ref.rate, dt, dt * ref.rate / atol, dq,
                  norm(ref.q));
      worst_q = std::max(worst_q, dq / tol_q);
      worst_t = std::max(worst_t, dt / tol_t);
    }
  }
  std::printf("[near threshold] plane: worst |dq*|/tolerance %.3f, |dt*|/tolerance %.3f\n", worst_q,
              worst_t);
}

// At rtol 1e-8 (atol 1e-10) the solver once reported max|y| 7.3e-9 where the true slides are
// ~9e-14: integration noise at atol kept a mass sliding that had stopped. Now the largest
// displacement of every run at rtol 1e-8 is within atol of the one at rtol 1e-13 (the state's
// absolute tolerance; measured <= 5e-11), the ratio mu_s/mu_k from 1 to 1 + 1e-6, delta 1e-7 and
// 1e-9, where the motion is smallest.
TEST(NearThreshold, LooseToleranceInventsNoMotion) {
  double worst = 0.0;
  for (const auto& b : test::threshold_bases())
    for (double ratio : {1.0, 1.0 + 1e-9, 1.0 + 1e-6})
      for (double delta : {1e-7, 1e-9}) {
        Scene s = test::threshold_scene(b, delta, ratio);
        s.run.rtol = 1e-8;
        const Solution loose = solve_exact_event(s, {});
        s.run.rtol = 1e-13;
        const Solution tight = solve_exact_event(s, {});
        ASSERT_TRUE(loose.ok() && tight.ok()) << b.name;
        const double d = std::abs(max_abs_q(loose) - max_abs_q(tight));
        EXPECT_LE(d, 1e-10) << b.name << " ratio-1 " << ratio - 1 << " delta " << delta
                            << ": max|q| " << max_abs_q(loose) << " vs " << max_abs_q(tight);
        worst = std::max(worst, d);
      }
  std::printf("[near threshold] rtol 1e-8 against 1e-13: worst |d max|q|| %.2e\n", worst);
}

} // namespace
} // namespace coulomb2d
