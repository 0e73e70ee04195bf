// The branch of periodic orbits against what shares no code with it: the rotating circle's closed
// form (radius, lag, multipliers, the friction work mu_k 2 pi A per period), Den Hartog's
// non-stop amplitude and lag, his existence boundary (reference boundary) at the stop-count
// change, marching runs from rest on either side of it, and the closed-form stop-to-stop map of
// Shaw's symmetric two-stop orbit at its loss of stability.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/continuation/orbit_branch.hpp"
#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/reference/circle_floquet.hpp"
#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/linear_flow.hpp"
#include "coulomb2d/reference/two_stop.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d::continuation {
namespace {

constexpr double pi = std::numbers::pi;

// Fig. 5 (left)'s rotating force: beta 0.5 on both axes, phi_y - phi_x = pi/2, xi 1, mu 0.4;
// exact law. phi_x = 0.7 rather than Fig. 5's 0: by rotation invariance the circle and its lag
// behind the x forcing are the same, and the lag's reference to the forcing phase is tested.
Scene circle_scene(double Omega) {
  Scene s;
  s.system.xi_x = 1.0;
  s.system.xi_y = 1.0;
  s.system.mu_s = 0.4;
  s.system.mu_k = 0.4;
  s.forcing.x = AxisForcing::harmonic(0.5, Omega, 0.7);
  s.forcing.y = AxisForcing::harmonic(0.5, Omega, 0.7 + pi / 2);
  s.run.model = Model::exact;
  return s;
}

// The 1-D oscillator x'' + xi x' + x + mu sgn(x') = beta cos(Omega t) (forcing along x).
Scene line_scene(double Omega, double xi, double mu_k, double mu_s) {
  Scene s;
  s.system.xi_x = xi;
  s.system.xi_y = xi;
  s.system.mu_s = mu_s;
  s.system.mu_k = mu_k;
  s.forcing.x = AxisForcing::harmonic(1.0, Omega, 0.0);
  s.run.model = Model::exact;
  return s;
}

double wrap(double a) { // to (-pi, pi]
  a = std::fmod(a, 2 * pi);
  if (a > pi) a -= 2 * pi;
  if (a <= -pi) a += 2 * pi;
  return a;
}

TEST(OrbitBranch, TheRotatingCircleMeetsItsClosedForm) {
  OrbitBranchOptions o;
  o.from = 0.1;
  o.to = 3.0;
  o.step = 0.2;
  const OrbitBranch b = continue_orbits(circle_scene, o);
  ASSERT_TRUE(b.complete) << b.message;
  EXPECT_FALSE(b.line);
  EXPECT_TRUE(b.special_points.empty());
  ASSERT_GE(b.points.size(), 10u);
  double e_radius = 0, e_phase = 0, e_mult = 0, e_diss = 0, e_balance = 0;
  for (const OrbitPoint& p : b.points) {
    const auto c = reference::rotating_circle(0.5, p.param, 1.0, 0.4, 0.4);
    const auto f = reference::circle_floquet(0.5, p.param, 1.0, 0.4);
    // |q| is A at every time of the circle: the section state's radius
    e_radius =
        std::max(e_radius, std::abs(std::hypot(p.section_state[0], p.section_state[1]) - c.radius));
    e_phase = std::max(e_phase, std::abs(wrap(p.phase - c.phase)));
    ASSERT_EQ(p.multipliers.size(), 4u);
    for (int i = 0; i < 4; ++i)
      e_mult = std::max(e_mult, std::abs(p.multipliers[i]) - std::abs(f.multipliers[i]));
    e_diss = std::max(e_diss, std::abs(p.dissipation_per_period - 0.4 * 2 * pi * c.radius));
    e_balance = std::max(e_balance, std::abs(p.energy_residual));
    EXPECT_EQ(p.stops_per_period, 0.0);
    EXPECT_TRUE(p.stable);
  }
  std::printf("circle: radius %.3g phase %.3g |mu| %.3g dissipation %.3g balance %.3g\n", e_radius,
              e_phase, e_mult, e_diss, e_balance);
  // measured (rtol 1e-12, the exact law's default): radius 7.6e-13, lag 2.8e-10 (the time of the
  // maximum of x, a root of x' on the dense output), |mu| 1.9e-14, dissipation 1.9e-13, balance
  // 3.7e-14; the bounds within ~100x
  EXPECT_LE(e_radius, 5e-11);
  EXPECT_LE(e_phase, 1e-9);
  EXPECT_LE(e_mult, 1e-12);
  EXPECT_LE(e_diss, 1e-11);
  EXPECT_LE(e_balance, 1e-12);
}

TEST(OrbitBranch, DenHartogsBranchAndItsStopCountChange) {
  const double xi = 0.5, mu = 0.4;
  OrbitBranchOptions o;
  o.from = 0.3;
  o.to = 1.5;
  o.step = 0.1;
  const OrbitBranch b = continue_orbits([&](double Om) { return line_scene(Om, xi, mu, mu); }, o);
  ASSERT_TRUE(b.complete) << b.message;
  EXPECT_TRUE(b.line);
  double e_amp = 0, e_phase = 0, e_balance = 0;
  int nonstop = 0;
  for (const OrbitPoint& p : b.points) {
    reference::OscillatorParameters op;
    op.beta = 1.0;
    op.Omega = p.param;
    op.xi = xi;
    op.mu_k = mu;
    op.mu_s = mu;
    const auto dh = reference::den_hartog(op);
    EXPECT_EQ(dh.exists, p.stops_per_period == 0.0) << "Omega " << p.param;
    e_balance = std::max(e_balance, std::abs(p.energy_residual));
    if (!dh.exists || p.stops_per_period != 0.0) continue;
    ++nonstop;
    e_amp = std::max(e_amp, std::abs(p.max_abs_x - dh.amplitude));
    e_phase = std::max(e_phase, std::abs(wrap(p.phase - dh.phase)));
  }
  std::printf("den hartog: %d non-stop points: amplitude %.3g phase %.3g balance %.3g\n", nonstop,
              e_amp, e_phase, e_balance);
  // measured: amplitude 2.0e-13, lag 1.1e-13, balance 3.8e-12 (over the stick-slip points too)
  EXPECT_GE(nonstop, 5);
  EXPECT_LE(e_amp, 1e-11);
  EXPECT_LE(e_phase, 1e-11);
  EXPECT_LE(e_balance, 1e-10);

  // the one stop-count change: two stops below, none above, where Den Hartog's boundary is mu
  ASSERT_EQ(b.special_points.size(), 1u);
  const OrbitSpecialPoint& sp = b.special_points[0];
  EXPECT_EQ(sp.kind, "stop_count");
  EXPECT_EQ(sp.stops_before, 2.0);
  EXPECT_EQ(sp.stops_after, 0.0);
  EXPECT_LE(sp.bracket, 1e-8);
  // the closed form's crossing: den_hartog_boundary(Omega, xi) = mu, by bisection
  double lo = b.points[sp.after].param, hi = b.points[sp.after + 1].param;
  for (int k = 0; k < 100 && hi - lo > 1e-13; ++k) {
    const double m = 0.5 * (lo + hi);
    (reference::den_hartog_boundary(m, xi) < mu ? lo : hi) = m;
  }
  std::printf("stop change at %.12f, closed form %.12f (bracket %.2g)\n", sp.param, lo, sp.bracket);
  // the refinement knows the point to its bracket (measured: 3e-12 from the closed form)
  EXPECT_NEAR(sp.param, lo, 0.5 * sp.bracket + 1e-12);
  // marching from rest either side (the scene's own solver, not the orbit solver): the steady
  // motion has two stops just below, none just above
  for (const auto& [Om, stops] : {std::pair{sp.param - 1e-5, 2.0}, {sp.param + 1e-5, 0.0}}) {
    Scene s = line_scene(Om, xi, mu, mu);
    s.run.periods = 40;
    const Solution sol = solve(s);
    const Analysis an = analyse(s, sol);
    EXPECT_TRUE(an.steady) << Om;
    EXPECT_EQ(an.stops_per_period, stops) << "Omega " << Om;
  }
}

// Shaw's symmetric two-stop orbit (xi 0.1, mu_k 0.3, mu_s 0.6): its half-period map g (stuck at
// -Z, breakaway, slide to +Z', reflected) has slope g'(Z) = -1 at the loss of stability; the
// period map's multiplier g'^2 crosses +1 there. g from the closed-form slide (reference), g' by
// central differences (h 1e-6: truncation 1e-12, round-off ~1e-9).
double half_map_slope(double Omega) {
  reference::OscillatorParameters op;
  op.beta = 1.0;
  op.Omega = Omega;
  op.xi = 0.1;
  op.mu_k = 0.3;
  op.mu_s = 0.6;
  const double Z = reference::two_stop(op).stick_position;
  const auto next = [&](double z) {
    const double theta = 2 * pi - std::acos(0.6 - z);
    const reference::Slide slide(1.0, Omega, 0.1, 0.3, 1.0, theta, {-z, 0.0});
    return slide.state(reference::first_velocity_zero(slide, 1.5 * pi / Omega))[0];
  };
  const double h = 1e-6;
  return (next(Z + h) - next(Z - h)) / (2 * h);
}

TEST(OrbitBranch, ShawsTwoStopOrbitLosesStabilityWhereTheClosedFormMapSays) {
  OrbitBranchOptions o;
  o.from = 0.57;
  o.to = 0.61;
  o.step = 0.01;
  const OrbitBranch b = continue_orbits([](double Om) { return line_scene(Om, 0.1, 0.3, 0.6); }, o);
  ASSERT_TRUE(b.complete) << b.message;
  const OrbitSpecialPoint* flip = nullptr;
  for (const auto& sp : b.special_points)
    if (sp.kind == "unit_multiplier") flip = &sp;
  ASSERT_NE(flip, nullptr);
  EXPECT_LT(flip->radius_before, 1.0);
  EXPECT_GT(flip->radius_after, 1.0);
  double lo = 0.57, hi = 0.61;
  for (int k = 0; k < 60 && hi - lo > 1e-12; ++k) {
    const double m = 0.5 * (lo + hi);
    (half_map_slope(m) > -1.0 ? lo : hi) = m;
  }
  std::printf("unit multiplier at %.12f, closed-form map %.12f (bracket %.2g)\n", flip->param, lo,
              flip->bracket);
  // the bracket, and the closed form's own error: g' to ~1e-9 by differences, over
  // d g'/d Omega ~ 10 (measured: 8.5e-10 apart, bracket 5.5e-9)
  EXPECT_NEAR(flip->param, lo, 0.5 * flip->bracket + 1e-9);
  EXPECT_TRUE(b.points.front().stable);
  EXPECT_FALSE(b.points.back().stable);
}

TEST(OrbitBranch, AJumpAcrossTheUnitCircleAtAStopChangeIsNonsmooth) {
  // Shaw's symmetric orbit from Omega 0.5 to 0.64: where a stop ceases to stick (0.63253) the
  // spectral radius jumps from 1.64 to 0.09 with the stop count (2 -> 1); that is no multiplier
  // passing through the unit circle (once labelled unit_multiplier, a fold-type loss).
  OrbitBranchOptions o;
  o.from = 0.5;
  o.to = 0.64;
  const OrbitBranch b = continue_orbits([](double Om) { return line_scene(Om, 0.1, 0.3, 0.6); }, o);
  ASSERT_TRUE(b.complete) << b.message;
  const OrbitSpecialPoint* stops = nullptr;
  for (const auto& sp : b.special_points)
    if (sp.kind == "stop_count" && !stops) stops = &sp;
  ASSERT_NE(stops, nullptr);
  int nonsmooth = 0;
  for (const auto& sp : b.special_points) {
    if (std::abs(sp.param - stops->param) > 1e-7) continue;
    EXPECT_NE(sp.kind, "unit_multiplier") << sp.param;
    EXPECT_NE(sp.kind, "period_doubling") << sp.param;
    nonsmooth += sp.kind == "nonsmooth_crossing";
  }
  EXPECT_EQ(nonsmooth, 1);
}

} // namespace
} // namespace coulomb2d::continuation
