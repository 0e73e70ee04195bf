// The closed forms at extreme force magnitudes. The 1-D and circular problems are homogeneous of
// degree one in (beta, mu_k, mu_s) and the positions, so X0 / beta, Z / beta and R / beta must not
// depend on the magnitude. Before the scaled arithmetic, Den Hartog said "no solution" from
// beta ~ 1e154 on (a square overflowed) and was wrong at beta ~ 1e-300, the circle's radius was
// NaN from ~1e154 and two-stop's solver did not converge from ~1e200.
//
// Tolerance: at magnitude m the parameters (beta, 0.3 m) hold the ratio mu/beta only to one
// rounding (eps/2), and the answers are of condition ~1 in that ratio; 8 eps allows for that and
// for the rounding of the division X0 / beta. Observed: 0 to 1 ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/two_stop.hpp"

namespace cr = coulomb2d::reference;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

} // namespace

TEST(Scaling, DenHartogAtAnyMagnitude) {
  const cr::DenHartog unit = cr::den_hartog({1.0, 1.3, 0.2, 0.3, 0.3});
  ASSERT_TRUE(unit.exists);
  for (double m : {1e-300, 1e-150, 1e150, 1e155, 1e200, 1e300}) {
    const cr::DenHartog d = cr::den_hartog({m, 1.3, 0.2, 0.3 * m, 0.3 * m});
    EXPECT_TRUE(d.exists) << "beta " << m;
    EXPECT_LE(rel(d.amplitude / m, unit.amplitude), 8 * eps) << "beta " << m;
    EXPECT_LE(std::abs(d.phase - unit.phase), 8 * eps * unit.phase) << "beta " << m;
    EXPECT_LE(rel(d.turning_force / m, unit.turning_force), 8 * eps) << "beta " << m;
  }
}

TEST(Scaling, TwoStopAtAnyMagnitude) {
  const cr::TwoStop unit = cr::two_stop({1.0, 0.5, 0.5, 0.3, 0.3});
  ASSERT_TRUE(unit.exists) << unit.reason;
  for (double m : {1e-300, 1e200, 1e300}) {
    const cr::TwoStop t = cr::two_stop({m, 0.5, 0.5, 0.3 * m, 0.3 * m});
    EXPECT_TRUE(t.exists) << "beta " << m << ": " << t.reason;
    // The shooting solves to a residual of 1e-15 (1 + beta + mu_s) at forces of order one: the
    // roots agree to that, not to round-off (observed 2e-16 on Z, 3e-16 on the stick fraction).
    EXPECT_LE(rel(t.stick_position / m, unit.stick_position), 1e-14) << "beta " << m;
    EXPECT_LE(std::abs(t.stick_fraction - unit.stick_fraction), 1e-14) << "beta " << m;
  }
}

TEST(Scaling, CircleAtAnyMagnitude) {
  const cr::Circle unit = cr::rotating_circle(0.5, 0.2, 1.0, 0.4, 0.4);
  ASSERT_TRUE(unit.exists);
  for (double m : {1e-300, 1e200, 1e300}) {
    const cr::Circle c = cr::rotating_circle(0.5 * m, 0.2, 1.0, 0.4 * m, 0.4 * m);
    EXPECT_TRUE(c.exists && c.moves) << "beta " << m;
    EXPECT_LE(rel(c.radius / m, unit.radius), 8 * eps) << "beta " << m;
    EXPECT_LE(std::abs(c.phase - unit.phase), 8 * eps * unit.phase) << "beta " << m;
  }
}
