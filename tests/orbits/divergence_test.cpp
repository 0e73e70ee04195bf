// Where no periodic orbit exists, periodic_orbit says so: undamped resonance with friction too
// weak to bound it (pi beta > 4 mu_k: the amplitude grows by pi beta - 4 mu_k per cycle,
// docs/physics.md) has P(s) - s tending to a constant drift, and Newton's iterates run away.
// Before the divergence guard the Xia model "converged" at |s| ~ 3e9 (the relative tolerance
// rtol (1 + |s|) swallowed the drift) and the exact model aborted with an uncaught SceneError.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace {

using namespace orbit_test;

Scene undamped_resonance(Model m) {
  Scene s;
  s.system.xi_x = 0.0;
  s.system.xi_y = 0.0;
  s.system.mu_k = 0.1;
  s.system.mu_s = 0.1;
  s.forcing.x = AxisForcing::harmonic(1.0, 1.0, 0.0);
  s.run.model = m;
  s.run.alpha = 1e3;
  return s;
}

TEST(OrbitDivergence, UndampedResonanceHasNoOrbitAndSaysSo) {
  for (Model m : {Model::exact, Model::xia}) {
    orbits::PeriodicOrbit o;
    ASSERT_NO_THROW(o = orbits::periodic_orbit(undamped_resonance(m)));
    EXPECT_FALSE(o.converged) << "model " << static_cast<int>(m) << ": |s*| " << o.fixed_point[0]
                              << ", " << o.fixed_point[2];
    EXPECT_NE(o.status, orbits::OrbitStatus::converged);
    EXPECT_FALSE(o.message.empty());
  }
}

} // namespace
