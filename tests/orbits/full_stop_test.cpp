// Orbits with a full stop (Figs. 6 and 8): a stop maps every nearby state onto the stop position,
// so exactly two multipliers are 0; the others are those of finite differences of P.
#include <gtest/gtest.h>

#include "coulomb2d/reference/two_stop.hpp"
#include "helpers.hpp"

namespace {

using namespace orbit_test;

void check_full_stop_orbit(const Scene& scene, double stops) {
  const auto orb = orbits::periodic_orbit(scene);
  ASSERT_TRUE(orb.converged) << orb.message;
  EXPECT_TRUE(orb.full_stop);
  EXPECT_EQ(orb.stops_per_period, stops);
  EXPECT_TRUE(orb.differentiable) << orb.differentiable_reason;
  // the multipliers of the returned monodromy, by Eigen here
  const Eigen::Matrix4d M = to_eigen(orb.monodromy);
  ASSERT_TRUE(M.allFinite());
  const auto mu = eig(M);
  EXPECT_LT(std::abs(mu[2]), 1e-12);
  EXPECT_LT(std::abs(mu[3]), 1e-12);
  // the others against the eigenvalues of fourth-order differences of P at the section
  // (h = 1e-3): issue 15 asks 1e-7; measured 4.5e-12 (Fig. 6: mu = 1.2e-2, 5.2e-5), 6e-12 (Fig.
  // 8: mu = 8.6e-10, 1.7e-13, where the differences' noise ~1e-11 dominates); asserted 5e-10
  const Eigen::Matrix4d F =
      fd_jacobian(scene, orb.section_time, orb.section_state, orb.period, 1e-3, 1e-11);
  const auto mf = eig(F);
  EXPECT_NEAR(mu[0].real(), mf[0].real(), 5e-10);
  EXPECT_NEAR(mu[0].imag(), mf[0].imag(), 5e-10);
  EXPECT_NEAR(mu[1].real(), mf[1].real(), 5e-10);
  EXPECT_NEAR(mu[1].imag(), mf[1].imag(), 5e-10);
  EXPECT_GT(std::abs(mu[1]), 1e3 * std::abs(mu[2])); // two, not more, vanish
}

TEST(FullStop, Figure6HasTwoZeroMultipliers) {
  // mu_s = mu_k: the section moves off the stuck window start into a slide
  const Scene s = repro_scene("fig6.toml");
  check_full_stop_orbit(s, 2.0);
  const auto orb = orbits::periodic_orbit(s);
  EXPECT_GT(orb.section_time, 0.0);
  EXPECT_EQ(orb.fixed_point[2], 0.0); // stuck at the window start
  EXPECT_EQ(orb.fixed_point[3], 0.0);
}

TEST(FullStop, Figure8HasTwoZeroMultipliers) {
  check_full_stop_orbit(repro_scene("fig8.toml"), 8.0); // mu_s > mu_k, 8 stick intervals
}

TEST(FullStop, AStopAtTheWindowStartIsCountedOnce) {
  // Den Hartog's two-stop orbit (beta 1, Omega 0.5, xi 0.5, mu 0.3) with the forcing phase set so
  // that its stop at +Z falls at t0 (the closed form's theta_b + Omega tau_s), and 1e-10 before
  // and after: a stop within the integration's error of t0 shows at both ends of the one-period
  // record or at neither; it is one stop (2 per period, as the closed form has).
  const reference::TwoStop ts = reference::two_stop({1.0, 0.5, 0.5, 0.3, 0.3});
  ASSERT_TRUE(ts.exists) << ts.reason;
  const double theta_stop = ts.breakaway_phase + 0.5 * ts.slide_time;
  for (const double shift : {-1e-10, 0.0, 1e-10}) {
    Scene s = line_scene(1.0, 0.5, 0.5, 0.3, 0.3);
    s.forcing.x = AxisForcing::harmonic(1.0, 0.5, theta_stop + shift);
    const auto orb = orbits::periodic_orbit(s);
    ASSERT_TRUE(orb.converged) << orb.message;
    EXPECT_EQ(orb.stops_per_period, 2.0) << "phase shift " << shift;
    // both sides' stop and breakaway times carry ~1e-13 (rtol 1e-12 over T = 12.6): measured
    // 8e-15, 9.5e-15, 1.5e-16
    EXPECT_NEAR(orb.stick_fraction, ts.stick_fraction, 1e-12) << "phase shift " << shift;
  }
}

} // namespace
