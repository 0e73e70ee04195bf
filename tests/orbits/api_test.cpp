// periodic_orbit's contract: failures say so, the section, subharmonics, rest orbits, line
// orbits' transverse probe, threads.
#include <gtest/gtest.h>

#include <thread>

#include "coulomb2d/orbits/orbit_json.hpp"
#include "helpers.hpp"

namespace {

using namespace orbit_test;

TEST(OrbitApi, AScenePeriodMapsCannotHandleFailsWithTheReason) {
  Scene s = circle_scene(0.5, 0.2, 1.0, 0.4);
  s.forcing.x = AxisForcing({Harmonic{0.5, 0.2, 0.0}},
                            std::make_shared<Series>(std::vector<double>{0.0, 1000.0},
                                                     std::vector<double>{0.0, 0.0},
                                                     Series::Interpolation::linear));
  const auto o = orbits::periodic_orbit(s);
  EXPECT_EQ(o.status, orbits::OrbitStatus::failed);
  EXPECT_FALSE(o.converged);
  EXPECT_NE(o.message.find("harmonic"), std::string::npos);
}

TEST(OrbitApi, NoConvergenceIsSaid) {
  orbits::OrbitOptions o;
  o.initial_guess = State{1.0, -1.0, 0.3, 0.2}; // far from the circle
  o.max_iterations = 1;
  const auto orb = orbits::periodic_orbit(circle_scene(0.5, 0.2, 0.02, 0.4), o);
  EXPECT_EQ(orb.status, orbits::OrbitStatus::not_converged);
  EXPECT_FALSE(orb.converged);
  EXPECT_GT(orb.residual, orb.residual_tolerance);
  EXPECT_FALSE(orb.message.empty());
  EXPECT_EQ(orbits::orbit_json(circle_scene(0.5, 0.2, 0.02, 0.4), orb)["converged"], false);
}

TEST(OrbitApi, SubharmonicMultipliersAreThePowers) {
  // P over 2 T of a period-T orbit: the multipliers squared (the same orbit, k = 2)
  const Scene s = repro_scene("fig7_left.toml");
  const auto one = orbits::periodic_orbit(s);
  orbits::OrbitOptions o;
  o.multiple = 2;
  const auto two = orbits::periodic_orbit(s, o);
  ASSERT_TRUE(one.converged && two.converged);
  ASSERT_EQ(one.multipliers.size(), 4u);
  ASSERT_EQ(two.multipliers.size(), 4u);
  EXPECT_DOUBLE_EQ(two.period, 2.0 * one.period);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(std::abs(two.multipliers[i]), std::norm(one.multipliers[i]), 1e-12);
  EXPECT_EQ(two.stops_per_period, 2.0 * one.stops_per_period);
}

TEST(OrbitApi, MultipliersDoNotDependOnTheSection) {
  const Scene s = repro_scene("fig7_left.toml");
  const auto a = orbits::periodic_orbit(s);
  orbits::OrbitOptions o;
  o.section_time = 0.37 * a.period; // inside a slide
  const auto b = orbits::periodic_orbit(s, o);
  ASSERT_TRUE(a.converged && b.converged);
  ASSERT_EQ(a.multipliers.size(), 4u);
  ASSERT_EQ(b.multipliers.size(), 4u);
  EXPECT_NEAR(b.section_time, 0.37 * a.period, 1e-12);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(std::abs(a.multipliers[i]), std::abs(b.multipliers[i]), 1e-10);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.fixed_point[i], b.fixed_point[i], 1e-11);
}

TEST(OrbitApi, ARestOrbitIsNeutral) {
  // Fig. 5 right: beta 0.3 < mu_s, the mass never moves
  const auto orb = orbits::periodic_orbit(repro_scene("fig5_right.toml"));
  ASSERT_TRUE(orb.converged);
  EXPECT_EQ(orb.critical, orbits::CriticalKind::neutral);
  EXPECT_FALSE(orb.stable);
  ASSERT_EQ(orb.multipliers.size(), 4u);
  EXPECT_EQ(orb.multipliers[0], 1.0);
  EXPECT_EQ(orb.multipliers[1], 1.0);
  EXPECT_EQ(orb.multipliers[2], 0.0);
  EXPECT_EQ(orb.multipliers[3], 0.0);
  EXPECT_EQ(orb.stick_fraction, 1.0);
}

TEST(OrbitApi, ALineOrbitReportsItsTransverseGrowthBySize) {
  // Fig. 4 (collinear): in-line multipliers and the measured transverse block, which converges
  // as the perturbation shrinks (growth 0.7884 at 1e-2, 0.78902 at 1e-4 ... 1e-8)
  const auto orb = orbits::periodic_orbit(repro_scene("fig4.toml"));
  ASSERT_TRUE(orb.converged);
  ASSERT_TRUE(orb.line);
  EXPECT_FALSE(orb.differentiable);
  ASSERT_EQ(orb.inline_multipliers.size(), 2u);
  EXPECT_LT(std::abs(orb.inline_multipliers[1]), 1e-12); // the stop on the line
  ASSERT_EQ(orb.transverse.size(), 4u);
  for (const auto& p : orb.transverse) EXPECT_LT(p.growth, 1.0);
  EXPECT_NEAR(orb.transverse[2].growth, orb.transverse[3].growth, 1e-6);
  EXPECT_GT(std::abs(orb.transverse[0].growth - orb.transverse[3].growth), 1e-4);
  EXPECT_TRUE(orb.stable);
}

TEST(OrbitApi, EveryTransverseProbeOfDenHartogsOrbitIntegrates) {
  // Den Hartog's non-stop orbit (xi 0.5, mu/beta 0.3, Omega 0.7): the 1e-8 probe once reached
  // the speed floor mid-turn at a reversal with |F_in| > mu_s, failed, and the failure was read
  // as a jump across the line (stable: false). Its transverse displacement is linear in the size
  // up to O(h) (growth 0.0312778 at 1e-2, 0.0312896 at 1e-4 ... 1e-8, differences 1.2e-5 and
  // 1.2e-9, 1.5e-10 measured between 1e-6 and 1e-8): 1e-8 bounds the last difference.
  const auto orb = orbits::periodic_orbit(line_scene(1.0, 0.7, 0.5, 0.3, 0.3));
  ASSERT_TRUE(orb.converged) << orb.message;
  ASSERT_TRUE(orb.line);
  ASSERT_EQ(orb.transverse.size(), 4u);
  for (const auto& p : orb.transverse) {
    EXPECT_TRUE(p.ok) << "size " << p.size << ": " << p.message;
    EXPECT_LT(p.displacement, 1e3 * p.size);
  }
  EXPECT_NEAR(orb.transverse[3].growth, orb.transverse[2].growth, 1e-8);
  EXPECT_TRUE(orb.transverse_continuous);
  EXPECT_TRUE(orb.stable) << orb.differentiable_reason;
}

TEST(OrbitApi, ThreadsGiveTheSameOrbit) {
  const Scene s = repro_scene("fig6.toml");
  orbits::PeriodicOrbit a, b;
  std::thread ta([&] { a = orbits::periodic_orbit(s); });
  std::thread tb([&] { b = orbits::periodic_orbit(s); });
  ta.join();
  tb.join();
  const auto c = orbits::periodic_orbit(s);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.section_state[i], c.section_state[i]);
    EXPECT_EQ(b.section_state[i], c.section_state[i]);
  }
  EXPECT_EQ(a.multipliers, c.multipliers);
  EXPECT_EQ(b.multipliers, c.multipliers);
}

} // namespace
