// A touch: |F_in| reaches mu_s (to round-off) at a maximum, so that a slide from there cannot be
// resolved. exact::find_upcrossing's after_touch search does not find the touch again, and the
// 1-D solver takes a zero-length slide from rest as a stop instead of reversing in zero time
// until its chatter guard ends the run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

constexpr double pi = std::numbers::pi;

// g = cos t - 1 + 1e-6: a maximum of 1e-6 at t = 0 between the roots -+r, r = acos(1 - 1e-6),
// and the next rise through zero at 2 pi - r. The search starts just before -r, where g is
// below zero but within the margin (-1.4e-12, margin 1e-11: a touch as the solvers see one):
// the first crossing is at -r, but after a touch at t0 it is at 2 pi - r.
TEST(Touch, AfterATouchTheTouchIsNotFoundAgain) {
  const auto g = [](double t) { return std::cos(t) - 1.0 + 1e-6; };
  const auto dg = [](double t) { return -std::sin(t); };
  const double r = std::acos(1.0 - 1e-6), t0 = -r - 1e-9, margin = 1e-11;
  ASSERT_LT(g(t0), 0.0);
  ASSERT_GT(g(t0), -margin);
  std::int64_t calls = 0;
  const auto first = exact::find_upcrossing(g, dg, t0, 10.0, 0.1, calls, margin);
  const auto after = exact::find_upcrossing(g, dg, t0, 10.0, 0.1, calls, margin, true);
  ASSERT_TRUE(first && after);
  EXPECT_NEAR(*first, -r, 1e-12);
  EXPECT_NEAR(*after, 2.0 * pi - r, 1e-12);
}

// g = 5e-7 - 1e-6 sin(2 pi t) from t0 = 0: g falls to -5e-7 at t = 1/4 and rises through zero
// at 5/12, all within the first sample step (h = 1/2). No sample lies below zero (g = 5e-7 at
// every multiple of 1/2): the local minimum located between two samples arms the search, and
// the crossing at 5/12 is found.
TEST(Touch, ALocalMinimumBetweenSamplesArmsTheSearch) {
  const auto g = [](double t) { return 5e-7 - 1e-6 * std::sin(2.0 * pi * t); };
  const auto dg = [](double t) { return -2e-6 * pi * std::cos(2.0 * pi * t); };
  std::int64_t calls = 0;
  const auto r = exact::find_upcrossing(g, dg, 0.0, 3.0, 0.5, calls, 1e-16, true);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 5.0 / 12.0, 1e-12);
}

// Elliptic forcing with phase difference 0 is the line (1, 1) with beta_z = sqrt 2; at mu_s =
// mu_k = sqrt 2 (1 - 2.6e-10) the largest input force from rest exceeds mu_s by 2.6e-10
// relative, once every half period T/2 = pi/Omega, for 2 sqrt(2 delta)/Omega = 6.5e-5 time
// units. The run is a point of map_elliptic --full's rest boundary, where the 1-D solver
// chattered (1001 events in zero time at t = 107.7: status chattering).
TEST(Touch, AMicroSlideAtTheRestBoundaryIsAStop) {
  const double mu = std::sqrt(2.0) * (1.0 - 2.6e-10), Omega = 0.7;
  Scene s = test::exact_scene(0.5, mu, mu, 1.0, Omega, 0.0, 1.0, Omega, 0.0);
  s.run.periods = 40;
  const Solution sol = solve(s);
  ASSERT_TRUE(sol.ok()) << sol.message;
  EXPECT_EQ(sol.solver, "exact/analytic-1d");
  const Analysis a = analyse(s, sol);
  // Slip only in the windows where |F_in| > mu_k and just after them: a slide from rest with a
  // net force of at most 2.6e-10 mu lasts less than 3 windows (its speed rises while the force
  // exceeds mu_k and falls at the same rate after), 2e-4 of every half period of 4.49: a slip
  // fraction below 5e-5 (observed 2.0e-5).
  EXPECT_LT(1.0 - a.stick_fraction, 5e-5);
  // Its speed is at most 2.6e-10 mu times the window's length, ~2.4e-14, and its displacement
  // ~1e-18: the mass stays at the origin to the closed form's round-off (observed 4.7e-14).
  EXPECT_LT(a.max_abs_x, 1e-12);
}

} // namespace
} // namespace coulomb2d
