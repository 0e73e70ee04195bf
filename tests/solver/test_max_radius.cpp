// The analysis' max |q| (Analysis::max_radius: the largest |q| over the window, located where
// q.q' falls through zero on the dense output) against the closed form of an ellipse, and the
// statistics without the orbit class (AnalysisOptions::shape = false) against those with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/solve.hpp"

using namespace coulomb2d;

namespace {

constexpr double pi = std::numbers::pi;

// q = a (cos(Omega t), cos(Omega t + phi)) sampled every h with its exact velocity and
// acceleration (the dense output is then the quintic Hermite interpolant of the motion).
// |q|^2 = a^2 (cos^2 u + cos^2 (u + phi)) = a^2 (1 + cos(2 u + phi) cos phi): max |q| =
// a sqrt(1 + |cos phi|), reached at 2 Omega t + phi = 0 (mod pi), between the samples.
Solution ellipse(double a, double Omega, double phi, double h, double t_end) {
  Solution sol;
  sol.solver = "synthetic";
  sol.exact_stick = true;
  for (int i = 0; h * i <= t_end + 1e-12; ++i) {
    const double t = h * i, u = Omega * t;
    Sample s;
    s.t = t;
    s.state = {a * std::cos(u), a * std::cos(u + phi), -a * Omega * std::sin(u),
               -a * Omega * std::sin(u + phi)};
    s.accel = {-Omega * Omega * s.state[0], -Omega * Omega * s.state[1]};
    sol.samples.push_back(s);
  }
  sol.t_end = sol.samples.back().t;
  return sol;
}

Scene scene_with_period(double Omega) {
  Scene scene;
  scene.system.xi_x = scene.system.xi_y = 0.5;
  scene.system.mu_s = scene.system.mu_k = 0.4;
  scene.forcing.x = AxisForcing::harmonic(1.0, Omega, 0.0);
  scene.run.model = Model::exact;
  return scene;
}

} // namespace

TEST(MaxRadius, MeetsTheEllipsesClosedForm) {
  const double a = 1.7, Omega = 0.3, T = 2 * pi / Omega;
  for (const double phi : {0.1, 0.7, pi / 3, 1.3, 2.2}) {
    // samples every 0.37: the maxima fall between samples, never on one
    const Solution sol = ellipse(a, Omega, phi, 0.37, 3 * T);
    const Analysis an = analyse(scene_with_period(Omega), sol);
    const double expected = a * std::sqrt(1.0 + std::abs(std::cos(phi)));
    // the quintic Hermite interpolant errs ~ a (Omega h)^6 / 46080 ~ 6e-11 here; a search on a
    // grid of h/16 instead of the root errs ~ a Omega^2 (h/16)^2 / 2 ~ 4e-5
    EXPECT_NEAR(an.max_radius, expected, 1e-9) << "phi " << phi;
    EXPECT_LE(an.max_radius, expected + 1e-9) << "phi " << phi;
  }
}

TEST(MaxRadius, ACircleIsItsRadiusEverywhere) {
  // phi = pi/2: |q| = a at every time (q.q' is round-off): the maximum is a
  const Solution sol = ellipse(0.9, 0.5, pi / 2, 0.41, 40.0);
  const Analysis an = analyse(scene_with_period(0.5), sol);
  EXPECT_NEAR(an.max_radius, 0.9, 1e-14);
}

TEST(MaxRadius, TheStatisticsDoNotDependOnTheOrbitClass) {
  // Fig. 6's forcing with the exact law (two stops per period): every statistic but the class
  Scene s;
  s.system.xi_x = s.system.xi_y = 1.0;
  s.system.mu_s = s.system.mu_k = 0.4;
  s.forcing.x = AxisForcing::harmonic(0.5, 0.2, 0.0);
  s.forcing.y = AxisForcing::harmonic(0.5, 0.2, pi / 4);
  s.run.model = Model::exact;
  s.run.duration = 6 * 2 * pi / 0.2;
  const Solution sol = solve(s);
  ASSERT_TRUE(sol.ok());
  AnalysisOptions lean;
  lean.shape = false;
  const Analysis full = analyse(s, sol), part = analyse(s, sol, lean);
  EXPECT_FALSE(full.shape.orbit.empty()); // classified (a "curve": the stops bend the ellipse)
  EXPECT_TRUE(part.shape.orbit.empty());
  EXPECT_EQ(part.max_abs_x, full.max_abs_x);
  EXPECT_EQ(part.max_abs_y, full.max_abs_y);
  EXPECT_EQ(part.max_radius, full.max_radius);
  EXPECT_EQ(part.stops_per_period, full.stops_per_period);
  EXPECT_EQ(part.stick_fraction, full.stick_fraction);
  EXPECT_EQ(part.steady_residual, full.steady_residual);
  EXPECT_EQ(part.steady, full.steady);
  EXPECT_EQ(part.stick_intervals.size(), full.stick_intervals.size());
  EXPECT_GE(full.max_radius, std::max(full.max_abs_x, full.max_abs_y));
  EXPECT_LE(full.max_radius, std::hypot(full.max_abs_x, full.max_abs_y));
}
