// The event solver at the breakaway threshold under a nearly rotating force: the edge dphi ->
// pi/2, mu_s = mu_k = mu -> beta of the map_elliptic reproduction (beta_x = beta_y = 1, Omega 0.7,
// xi 0.5, F = (cos Omega t, cos(Omega t + dphi))). From rest max |F| = sqrt(1 + |cos dphi|)
// exceeds mu_s by ~ cos(dphi)/2, and the mass slides in micro-slides at speeds ~1e-16 ... 1e-6
// that are stiff throughout (the friction direction relaxes at mu_k/|v|) while F turns. Three
// failures of the solver there, each a case below:
//  - dphi = pi/2 - 4.0e-6: step_underflow at t = 42.389, a stiff step taken explicitly (v along
//    F_in, F_in turning: neither straight nor stiff) after a breakaway;
//  - dphi = pi/2 - 2.0e-6: step_underflow at t = 33.413, the tail of a "stop" made by the noise
//    of the integration at |v| ~ 1e-16 while |F_in| > mu_k;
//  - dphi = 0.28379 (mu 1.4, max |F| = mu_s (1 + ~1e-9)): a micro-slide peaking at |v| = 1.2e-15
//    whose stop the speed-floor proof did not admit (step_underflow in the approach);
// and the cost of the small circles (mu = 1 - delta at dphi = pi/2, radius ~2.86 delta): 1.68M f
// calls and 138 222 rejected steps at delta 1e-8, the stiff steps held to (|v|/(mu_k w^2))^(1/3)
// by Radau's Newton iteration (exact_event.cpp, PolarSlipSystem). Checked against the
// independent reference of tests/independent (a second implementation in the Sundman time,
// no shared code) and the circle's closed form (reference rotating_circle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/solve.hpp"
#include "rotating_threshold.hpp"

namespace coulomb2d {
namespace {

// Each scene runs past the time its failure happened (or a neighbour of it) and meets the
// independent reference at rtol 1e-12 (rotating_threshold.hpp): the same events; positions within
// 1e-12 (the slides move ~4e-6); a stop's time within 100 atol/rate + 1e-9 (the velocity error
// over the deceleration rate = mu_k - |F_in| at the stop, as in near_threshold_test.cpp; rate
// ~1e-8 ... 1e-6 here), a breakaway's within 1e-9 + 1e-12/slope (the position tolerance over
// the slope of |F - q| there, ~3e-6); the final state within 1e-12. The scenes with
// mu_s = mu_k exactly, where the failures were, cost the reference ~1 min each (its start from rest
// at |F_in| = mu_k): they are checked in the slow label (tests/independent/slow/
// rotating_threshold_slow_test.cpp); here their neighbours with mu_s/mu_k slightly above 1, and
// the micro-slide at mu 1.4.
TEST(RotatingThreshold, MicroSlidesMeetTheIndependentReference) {
  const test::ThresholdCase cases[] = {
      {"dphi pi/2 - 4.0e-6, mu_s/mu_k = 1 + 1e-9", 1.5707923320532613, 1.0, 1.0 / (1.0 + 1e-9),
       5.0},
      {"dphi pi/2 - 4.0e-6, mu_s/mu_k = 1 + 1e-6", 1.5707923320532613, 1.0, 1.0 / (1.0 + 1e-6),
       5.0},
      {"dphi pi/2 - 2.0e-6, mu_s/mu_k = 1 + 1e-9", 1.570794329424079, 1.0, 1.0 / (1.0 + 1e-9), 4.0},
      {"dphi 0.28379, mu 1.4 (a micro-slide at |v| ~ 1e-15)", 0.28379410852374287,
       1.4000000000000001, 1.4000000000000001, 25.0},
  };
  for (const auto& c : cases) test::expect_reference_agreement(c);
}

// The scenes of the three failures themselves (mu_s = mu_k) over map_elliptic's 40 periods: each
// finishes, within 50 000 steps (measured 41 351, 41 150 and 240: ~500 per slide at speeds ~1e-6,
// 80 slides), its stick-slip cycle of 160 events; their events against the independent
// reference are in the slow label (see above). Each of the three fixes undone on purpose fails
// here: step_underflow at t = 91.8 (the explicit stiff step), 118.7 (no projection onto F_in's
// line at |v| ~ 1e-16), 210.7 (the speed-floor proof with |F'|).
TEST(RotatingThreshold, FailedScenesFinishInBoundedWork) {
  const test::ThresholdCase cases[] = {
      {"dphi pi/2 - 4.0e-6", 1.5707923320532613, 1.0, 1.0, 40.0},
      {"dphi pi/2 - 2.0e-6", 1.570794329424079, 1.0, 1.0, 40.0},
      {"dphi 0.28379, mu 1.4", 0.28379410852374287, 1.4000000000000001, 1.4000000000000001, 40.0},
  };
  for (const auto& c : cases) {
    const Solution sol =
        solve_exact_event(test::elliptic_scene(c.dphi, c.mu_s, c.mu_k, c.periods), {});
    ASSERT_TRUE(sol.ok()) << c.name << ": " << sol.message;
    EXPECT_LE(sol.stats.steps, 50'000) << c.name;
    EXPECT_GE(sol.stats.events, 150) << c.name << ": the stick-slip cycle";
    std::printf("[rotating threshold] %-22s %lld events, %lld steps, %lld rejected\n", c.name,
                static_cast<long long>(sol.stats.events), static_cast<long long>(sol.stats.steps),
                static_cast<long long>(sol.stats.rejected));
  }
}

// The rotating force with mu = 1 - delta: the circle of radius A (reference rotating_circle,
// ~2.86 delta) at speed A Omega. After 40 periods |q| and |v| against A and A Omega within
// 3 atol (atol 1e-14 at the default rtol 1e-12; measured 2.7e-15 ... 1.4e-14), in bounded work:
// before the polar stiff steps delta 1e-8 took 99 474 steps and 138 222 rejected, 1e-9 216 027
// and 299 196; now each takes fewer than 5000 (measured: at most 3423, delta 1e-6).
TEST(RotatingThreshold, SmallCirclesInBoundedWork) {
  for (double delta : {1e-6, 1e-7, 1e-8, 1e-9}) {
    const double mu = 1.0 - delta;
    const Scene s = test::elliptic_scene(std::numbers::pi / 2, mu, mu, 40.0);
    const Solution sol = solve_exact_event(s, {});
    ASSERT_TRUE(sol.ok()) << sol.message;
    const double A =
        reference::rotating_circle(1.0, test::elliptic_Omega, test::elliptic_xi, mu, mu).radius;
    const double dA = std::abs(norm(position(sol.final_state)) - A);
    const double dV = std::abs(norm(velocity(sol.final_state)) - A * test::elliptic_Omega);
    EXPECT_LE(dA, 3e-14) << "delta " << delta;
    EXPECT_LE(dV, 3e-14) << "delta " << delta;
    EXPECT_LT(sol.stats.steps, 5000) << "delta " << delta;
    EXPECT_LT(sol.stats.rejected, 5000) << "delta " << delta;
    std::printf("[rotating threshold] circle delta %.0e: A %.10e, |d|q|| %.2e, |d|v|| %.2e, "
                "%lld steps, %lld rejected, %lld f calls\n",
                delta, A, dA, dV, static_cast<long long>(sol.stats.steps),
                static_cast<long long>(sol.stats.rejected),
                static_cast<long long>(sol.stats.rhs_calls));
  }
}

} // namespace
} // namespace coulomb2d
