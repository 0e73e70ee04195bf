// Xia's models: their multipliers tend to the exact law's as alpha grows. The data (Fig. 6 and
// the circle of Fig. 5 left, rtol 1e-10):
//   Fig. 6, isotropic weight:  alpha 1e2: mu1 9.746e-3, mu2 1.194e-5, mu3 5.9e-9
//                              alpha 1e3: mu1 1.1465e-2, mu2 4.936e-5, mu3 1.2e-13
//                              alpha 1e4: mu1 1.15577e-2, mu2 5.2116e-5, mu3 1.1e-17
//                              exact:     mu1 1.15596e-2, mu2 5.2172e-5, mu3, mu4 = 0
//   Fig. 6, per-component weight (Eq. 25-26): alpha 1e2 8.93e-4, 1e3 1.0162e-2, 1e4 1.1446e-2
// The isotropic weight's relative error in mu1 is 0.16, 8.2e-3, 1.6e-4 (19x, then 52x per decade
// of alpha), and the exact law's two zero multipliers appear as mu3 ~ alpha^-4. Asserted: the
// errors fall with alpha, and at 1e4 below 2e-4 relative.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace {

using namespace orbit_test;

TEST(Xia, MultipliersTendToTheExactOnesAsAlphaGrows) {
  const Scene exact = repro_scene("fig6.toml");
  const auto e = orbits::periodic_orbit(exact);
  ASSERT_TRUE(e.converged);
  ASSERT_EQ(e.multipliers.size(), 4u);
  double last1 = 1e300, last3 = 1e300;
  for (const double alpha : {1e2, 1e3, 1e4}) {
    SCOPED_TRACE(testing::Message() << "alpha " << alpha);
    Scene x = repro_scene("fig6.toml", Model::xia_isotropic);
    x.run.alpha = alpha;
    orbits::OrbitOptions o;
    o.rtol = 1e-10;
    const auto orb = orbits::periodic_orbit(x, o);
    ASSERT_TRUE(orb.converged) << orb.message;
    ASSERT_EQ(orb.multipliers.size(), 4u);
    EXPECT_TRUE(orb.differentiable);
    const double err1 =
        std::abs(orb.multipliers[0] - e.multipliers[0]) / std::abs(e.multipliers[0]);
    const double mu3 = std::abs(orb.multipliers[2]);
    EXPECT_LT(err1, last1);
    EXPECT_LT(mu3, last3);
    last1 = err1;
    last3 = mu3;
  }
  EXPECT_LT(last1, 2e-4);
  EXPECT_LT(last3, 1e-15);
}

TEST(Xia, TheCircleIsExactOnceTheWeightVanishesOnIt) {
  // On the circle |v| = A Omega = 0.047: sech(alpha |v|) is 0.018 at alpha 100 and 4e-21 at 1000,
  // so the isotropic model is the exact law there; its multipliers meet the exact ones to the
  // integration error (rtol 1e-10: measured 2.4e-13).
  const auto e = orbits::periodic_orbit(repro_scene("fig5_left.toml"));
  Scene x = repro_scene("fig5_left.toml", Model::xia_isotropic);
  x.run.alpha = 1000.0;
  orbits::OrbitOptions o;
  o.rtol = 1e-10;
  const auto orb = orbits::periodic_orbit(x, o);
  ASSERT_TRUE(orb.converged && e.converged);
  ASSERT_FALSE(orb.multipliers.empty() || e.multipliers.empty());
  EXPECT_NEAR(orb.multipliers[0].real(), e.multipliers[0].real(), 1e-11);
  x.run.alpha = 100.0;
  const auto far = orbits::periodic_orbit(x, o);
  ASSERT_FALSE(far.multipliers.empty());
  EXPECT_GT(std::abs(far.multipliers[0] - e.multipliers[0]), 1e-5);
}

} // namespace
