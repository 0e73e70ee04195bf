// Readings of the paper that the code takes (docs/physics.md "Reading the paper"), pinned by the
// numbers they give.
#include <gtest/gtest.h>

#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/solve.hpp"

using namespace coulomb2d;

namespace {
Scene fig7(double Omega_y) {
  Scene s;
  s.system = System{.xi_x = 0.5, .xi_y = 0.5, .mu_k = 0.4, .mu_s = 0.4};
  s.forcing.x = AxisForcing::harmonic(0.4, 0.3, 0.0);
  s.forcing.y = AxisForcing::harmonic(0.3, Omega_y, 0.0);
  s.run.model = Model::exact;
  s.run.periods = 4;
  return s;
}
} // namespace

TEST(PaperReading, StopsPerAxisCycleFig7) {
  // Item 11: the paper's "two and three" (Fig. 7 left) and "two and four" (right) stops per
  // cycle along x and y are the whole-mass stick intervals of the common period divided by the
  // forcing cycles of each axis in it: left T = 20 pi holds 3 x-cycles and 2 y-cycles and 6
  // stops; right T = 2 pi / 0.15 holds 2 and 1, and 4 stops. Counts are integers: exact match.
  struct Case {
    double Omega_y, stops, per_x, per_y;
  };
  for (Case c : {Case{0.2, 6, 2, 3}, Case{0.15, 4, 2, 4}}) {
    const Scene s = fig7(c.Omega_y);
    const Solution sol = solve(s, {});
    ASSERT_TRUE(sol.ok()) << sol.message;
    const Analysis an = analyse(s, sol);
    EXPECT_EQ(an.stops_per_period, c.stops) << "Omega_y " << c.Omega_y;
    EXPECT_NEAR(an.stops_per_x_cycle, c.per_x, 1e-12) << "Omega_y " << c.Omega_y;
    EXPECT_NEAR(an.stops_per_y_cycle, c.per_y, 1e-12) << "Omega_y " << c.Omega_y;
  }
}

TEST(PaperReading, UnstatedPhasesOfFig7DoNotChangeItsCounts) {
  // Item 10 (the phases of Fig. 7 are not given; we assume 0): with unequal frequencies a shift
  // of time changes both phases, so phi_y alone (phi_x = 0) spans the steady orbits. Item 11's
  // counts must not depend on it for the reproduction's claim to stand: swept at 8 phases.
  struct Case {
    double Omega_y, per_x, per_y;
  };
  for (Case c : {Case{0.2, 2, 3}, Case{0.15, 2, 4}}) {
    for (int k = 0; k < 8; ++k) {
      Scene s = fig7(c.Omega_y);
      s.forcing.y = AxisForcing::harmonic(0.3, c.Omega_y, k * std::numbers::pi / 4);
      const Solution sol = solve(s, {});
      ASSERT_TRUE(sol.ok()) << sol.message;
      const Analysis an = analyse(s, sol);
      EXPECT_NEAR(an.stops_per_x_cycle, c.per_x, 1e-12) << "Omega_y " << c.Omega_y << " k " << k;
      EXPECT_NEAR(an.stops_per_y_cycle, c.per_y, 1e-12) << "Omega_y " << c.Omega_y << " k " << k;
    }
  }
}

TEST(PaperReading, SmoothModelNeverStopsExactly) {
  // Item 9: Xia's model is smooth, so after the mass first moves its speed is never exactly 0;
  // a "stop" needs a threshold, and what it counts depends on it (the stick fraction of Fig. 6
  // changes with run.stick_speed), while the exact model has v == 0 on its stick intervals.
  Scene s = fig7(0.2);
  s.system = System{.xi_x = 1.0, .xi_y = 1.0, .mu_k = 0.4, .mu_s = 0.4};
  s.forcing.x = AxisForcing::harmonic(0.5, 0.2, 0.0);
  s.forcing.y = AxisForcing::harmonic(0.5, 0.2, std::numbers::pi / 4);
  s.run.model = Model::xia;
  s.run.periods = 3;
  const Solution sol = solve(s, {});
  ASSERT_TRUE(sol.ok());
  bool moved = false;
  for (const Sample& x : sol.samples) {
    const double speed = norm(velocity(x.state));
    if (moved) {
      ASSERT_GT(speed, 0.0) << "t " << x.t;
    }
    moved = moved || speed > 0.0;
  }
  Scene tight = s, loose = s;
  tight.run.stick_speed = 1e-4;
  loose.run.stick_speed = 1e-2;
  const double f_tight = analyse(tight, sol).stick_fraction,
               f_loose = analyse(loose, sol).stick_fraction;
  EXPECT_GT(f_loose - f_tight, 1e-3) << f_tight << " " << f_loose;
}
