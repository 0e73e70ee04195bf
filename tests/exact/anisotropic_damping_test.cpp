// Unequal damping xi_x != xi_y (Eq. 23 per axis) in the exact model's solvers: the event solver's
// energy balance, Moreau-Jean against the independent reference at first order, and a collinear
// forcing with unequal damping, which leaves its line (so no 1-D reduction may run it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../independent/compare.hpp"
#include "coulomb2d/energy.hpp"
#include "coulomb2d/independent/reference.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

Scene unequal_damping() {
  Scene s = test::exact_scene(0.3, 0.35, 0.25, 0.6, 0.5, 0.3, 0.45, 0.35, 1.1);
  s.system.xi_x = 0.3;
  s.system.xi_y = 0.9;
  s.run.duration = 120.0;
  return s;
}

TEST(AnisotropicDamping, EventSolverEnergyBalance) {
  // The balance uses the damping of each axis (energy.hpp) and the friction law at the
  // interpolated state; its quadrature of the quintic Hermite output is exact to ~1e-12 of the
  // work scale here (observed relative residual 1.1e-12 ... see the print): 1e-10. With the y
  // damping taken from xi_x in the dynamics the residual is ~1e-1.
  const Scene s = unequal_damping();
  const Solution sol = solve_exact_event(s, {});
  ASSERT_TRUE(sol.ok()) << sol.message;
  ASSERT_GT(sol.stick_intervals.size(), 2u);
  const EnergyBalance b = energy_balance(s, sol, 0.0, sol.t_end);
  EXPECT_LT(std::abs(b.relative()), 1e-10);
  std::printf("[anisotropic energy] residual %.3e of scale %.3e (relative %.2e), viscous %.4f\n",
              b.residual, b.scale, b.relative(), b.viscous);
}

TEST(AnisotropicDamping, MoreauJeanFirstOrderAgainstTheReference) {
  // Moreau-Jean (theta 0.5) is first order at the stick-slip switches: its error at dt is about
  // the distance between its runs at 2 dt and dt. Against the independent reference (error ~1e-12,
  // negligible) the dt = 1e-3 run's final state must be within 3x that distance, and the
  // distance itself of the first-order size C dt with C <= 10 (observed: see the print).
  Scene s = unequal_damping();
  s.run.method = Method::moreau;
  s.run.duration = 60.0;
  const auto run = [&](double dt) {
    Scene m = s;
    m.run.dt = dt;
    return solve_exact_moreau(m, {});
  };
  const Solution a = run(2e-3), b = run(1e-3);
  ASSERT_TRUE(a.ok() && b.ok());
  independent::Options o;
  o.rtol = 1e-12;
  o.estimate_error = false;
  const independent::Orbit r = independent::integrate(s, 60.0, o);
  ASSERT_TRUE(r.ok) << r.message;
  const double d = test::max_state_diff(a.samples.back().state, b.samples.back().state);
  const double e = test::max_state_diff(b.samples.back().state, r.final_state);
  EXPECT_LE(e, 3.0 * d);
  EXPECT_LE(d, 10.0 * 1e-3);
  EXPECT_GT(e, 0.0);
  std::printf("[anisotropic moreau] dt 1e-3: error %.3e, |M(2e-3) - M(1e-3)| %.3e\n", e, d);
}

TEST(AnisotropicDamping, CollinearForcingLeavesItsLine) {
  // Forcing along (0.6, 0.8) with xi_x 0.2, xi_y 0.8: the damping force Xi v is not along v, so
  // the motion leaves the line: collinear_direction must refuse the scene, and solve() (the
  // exact model's automatic method) must meet the independent reference in 2-D.
  Scene s = test::exact_scene(0.2, 0.3, 0.3, 0.6 * 0.9, 0.6, 0.0, 0.8 * 0.9, 0.6, 0.0);
  s.system.xi_x = 0.2;
  s.system.xi_y = 0.8;
  s.run.method = Method::automatic;
  s.run.periods = 3;
  EXPECT_FALSE(collinear_direction(s).has_value());
  const auto g = test::expect_agreement(s, "collinear forcing, xi 0.2/0.8");
  EXPECT_GT(g.events, 2u);
}

} // namespace
} // namespace coulomb2d
