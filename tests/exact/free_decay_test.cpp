// Free decay from rest at x0 > mu_s (docs/physics.md): successive extremes obey
// |x_{n+1}| = (|x_n| - mu_k) q - mu_k, q = exp(-zeta pi/omega_d), half-periods pi/omega_d, until
// |x_n| <= mu_s, where the mass stays. Checked for the 1-D analytic solver and, forced through
// solve_exact_event, for the 2-D event solver, on an axis and on an oblique line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

struct Decay {
  std::vector<double> extremes; // signed rest positions x0, x1, ...
  std::vector<double> times;    // the times of the stops/reversals
};

Decay predicted(double x0, double xi, double mu_s, double mu_k) {
  const double zeta = xi / 2.0, wd = std::sqrt(1.0 - zeta * zeta);
  const double q = std::exp(-zeta * test::pi / wd);
  Decay d{{x0}, {0.0}};
  double x = x0;
  while (std::abs(x) > mu_s) {
    const double a = (std::abs(x) - mu_k) * q - mu_k; // |x_{n+1}| on the other side
    x = a >= 0.0 ? -std::copysign(a, x) : std::copysign(-a, x);
    d.extremes.push_back(x);
    d.times.push_back(d.times.back() + test::pi / wd);
  }
  return d;
}

Scene decay_scene(double x0, Vec2 dir, double xi, double mu_s, double mu_k, double duration) {
  Scene s = test::exact_scene(xi, mu_s, mu_k, 0, 0, 0, 0, 0, 0);
  s.start = make_state(x0 * dir, {});
  s.run.duration = duration;
  return s;
}

// The events of the run: each stop/reversal is an extreme. Tolerance on the extremes 1e-12: an
// extreme is where z' = 0, so a time error dt moves it by O(dt^2), and the recursion itself is
// exact, so 1e-12 leaves two decades for the integration error of the 2-D solver (rtol 1e-12 on
// an O(1) state). The event times: see below.
void check_decay(const Solution& sol, const Decay& d, Vec2 dir, const char* what) {
  ASSERT_TRUE(sol.ok()) << sol.message;
  // the first event is the breakaway at t = 0; then one stop/reversal per extreme
  ASSERT_EQ(sol.events.size(), d.extremes.size()) << what;
  double worst_x = 0.0, worst_t = 0.0;
  for (std::size_t n = 1; n < d.extremes.size(); ++n) {
    const Event& e = sol.events[n];
    const double x = dot(e.position, dir);
    worst_x = std::max(worst_x, std::abs(x - d.extremes[n]));
    worst_t = std::max(worst_t, std::abs(e.t - d.times[n]));
    EXPECT_NEAR(x, d.extremes[n], 1e-12) << what << " extreme " << n;
    EXPECT_NEAR(std::abs(cross(e.position, dir)), 0.0, 1e-12) << what;
    EXPECT_EQ(e.kind, n + 1 == d.extremes.size() ? EventKind::stop : EventKind::reversal);
  }
  // the mass stays where the recursion says: one stick interval to the end, at the last extreme
  ASSERT_EQ(sol.stick_intervals.size(), 1u) << what;
  EXPECT_NEAR(dot(sol.stick_intervals.back().position, dir), d.extremes.back(), 1e-12);
  EXPECT_EQ(sol.stick_intervals.back().end, sol.t_end);
  // The event times against the half-periods n pi/omega_d. The analytic solver's slides are
  // closed forms and its stops roots of z' refined to ~1e-15: 1e-14 (observed <= 8.9e-16). The
  // 2-D solver's reversal time errs by its velocity error over the deceleration |F_in| + mu_k
  // >= mu_k, and the velocity error (rtol 1e-12 on an O(1) state, accumulated over up to 14
  // slides) reaches ~1e-12: 1e-10 (observed <= 4.8e-12).
  const bool analytic = std::string(what) == "analytic";
  EXPECT_LE(worst_t, analytic ? 1e-14 : 1e-10) << what;
  std::printf("[free decay] %-10s %zu extremes, max |dx| = %.2e, max |dt| = %.2e, steps %lld\n",
              what, d.extremes.size(), worst_x, worst_t, static_cast<long long>(sol.stats.steps));
}

TEST(FreeDecay, AnalyticAndEventSolversFollowTheRecursion) {
  struct Case {
    double x0, xi, mu_s, mu_k;
  };
  for (const Case c :
       {Case{5.0, 0.1, 0.4, 0.4}, Case{3.0, 0.5, 0.4, 0.3}, Case{7.3, 0.05, 0.2, 0.15}}) {
    const Decay d = predicted(c.x0, c.xi, c.mu_s, c.mu_k);
    const double duration = d.times.back() + 10.0;
    for (Vec2 dir : {Vec2{1, 0}, Vec2{0.6, 0.8}}) {
      const Scene s = decay_scene(c.x0, dir, c.xi, c.mu_s, c.mu_k, duration);
      ASSERT_TRUE(collinear_direction(s).has_value());
      check_decay(solve_exact_analytic_1d(s, {}), d, dir, "analytic");
      check_decay(solve_exact_event(s, {}), d, dir, "event-2d");
    }
  }
}

} // namespace
} // namespace coulomb2d
