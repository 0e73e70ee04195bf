// The orbit against the scene's own marching solver (solve()): the fixed point against a long
// run from rest, and the stability verdict against what a perturbed run does.
#include <gtest/gtest.h>

#include "coulomb2d/reference/two_stop.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"
#include "helpers.hpp"

namespace {

using namespace orbit_test;

double distance(const State& a, const State& b) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

TEST(Marching, FixedPointMeetsALongRunFromRest) {
  struct Case {
    const char* name;
    Scene scene;
    double periods;
  };
  const Case cases[] = {
      {"Fig. 5 left (circle)", repro_scene("fig5_left.toml"), 30},
      {"Fig. 6 (two stops, stuck at t0)", repro_scene("fig6.toml"), 20},
      {"Fig. 7 left", repro_scene("fig7_left.toml"), 10},
      {"Fig. 8", repro_scene("fig8.toml"), 10},
      {"Den Hartog (1-D)", line_scene(1.0, 1.0, 0.5, 0.3, 0.3), 60},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto orb = orbits::periodic_orbit(c.scene);
    ASSERT_TRUE(orb.converged) << orb.message;
    Scene m = c.scene;
    m.run.periods = c.periods;
    SolveOptions so;
    so.record_from = run_duration(m) - orb.period;
    const Solution sol = solve(m, so);
    ASSERT_TRUE(sol.ok());
    // The transient is below round-off after these periods (multipliers <= 0.19); the two
    // integrators (Radau IIA here, the event solver or the 1-D closed forms there) then agree to
    // their tolerances (rtol 1e-12). Issue 15 asks 1e-10; measured <= 7.9e-14, asserted 5e-12.
    EXPECT_LT(distance(orb.fixed_point, sol.samples.back().state), 5e-12);
    // and the scene's solver, started on the fixed point, returns to it after one period
    // (measured <= 7.3e-14)
    EXPECT_LT(orb.residual_solver, 5e-12);
  }
}

// The symmetric two-stop orbit of x'' + 0.1 x' + x + F_f = cos(Omega t), mu_k 0.3, mu_s 0.6
// (reproductions/shaw.cpp): Newton from the closed-form orbit (reference::two_stop).
orbits::PeriodicOrbit symmetric_two_stop(double Omega, Scene& scene) {
  const reference::OscillatorParameters p{1.0, Omega, 0.1, 0.3, 0.6};
  const auto ts = reference::two_stop(p);
  EXPECT_TRUE(ts.exists) << ts.reason;
  scene = line_scene(1.0, Omega, 0.1, 0.3, 0.6);
  const double T = 2 * pi / Omega;
  const double t_mid = std::fmod(ts.breakaway_phase / Omega + 0.5 * ts.slide_time, T);
  const auto y = reference::two_stop_state(p, ts, t_mid);
  orbits::OrbitOptions o;
  o.initial_guess = State{y[0], 0.0, y[1], 0.0};
  o.section_time = t_mid;
  o.transverse_sizes = {}; // the 1-D oscillator: the in-line stability
  return orbits::periodic_orbit(scene, o);
}

TEST(Marching, TheVerdictIsWhatAPerturbedRunDoes) {
  for (const double Omega : {0.55, 0.625}) {
    SCOPED_TRACE(testing::Message() << "Omega " << Omega);
    Scene scene;
    const auto orb = symmetric_two_stop(Omega, scene);
    ASSERT_TRUE(orb.converged) << orb.message;
    ASSERT_EQ(orb.multipliers.size(), 2u);
    const double mu = orb.multipliers[0].real(); // real; the other is 0 (a stop)
    EXPECT_LT(std::abs(orb.multipliers[1]), 1e-12);
    EXPECT_EQ(orb.stable, Omega < 0.6); // 0.708 at 0.55, 1.453 at 0.625
    // march from s* + 1e-6 in x: the distance after 5 and 10 periods (the 1-D solver)
    Scene m = orbits::time_shifted(scene, orb.section_time);
    m.start = orb.section_state;
    m.start[0] += 1e-6;
    m.run.duration = 10 * orb.period;
    const Solution sol = solve(m);
    ASSERT_TRUE(sol.ok());
    const double d5 = distance(interpolate(sol, 5 * orb.period), orb.section_state);
    const double d10 = distance(interpolate(sol, 10 * orb.period), orb.section_state);
    // Unstable: Newton found the orbit, marching leaves it. Both: the distance changes by mu^5
    // over five periods (linear regime: d <= 4e-5). Measured within 9e-5 (relative).
    EXPECT_NEAR(d10 / d5, std::pow(mu, 5), 5e-3 * std::pow(mu, 5));
    if (orb.stable)
      EXPECT_LT(d10, d5);
    else
      EXPECT_GT(d10, 5.0 * d5);
  }
}

TEST(Marching, OffTheLineAStopOfShawsOrbitDoesNotStick) {
  // The symmetric orbit's stops have mu_k < |F_in| = 0.44 < mu_s: on the line the mass sticks,
  // off it the exact law turns the velocity towards F_in at vanishing speed and the mass slides
  // back at once. So P jumps across the line (measured displacement 0.13 after one period for
  // every size 1e-2 ... 1e-8): stable in 1-D (0.708), not in 2-D.
  Scene scene;
  const double Omega = 0.55;
  const reference::OscillatorParameters p{1.0, Omega, 0.1, 0.3, 0.6};
  const auto ts = reference::two_stop(p);
  ASSERT_TRUE(ts.exists);
  scene = line_scene(1.0, Omega, 0.1, 0.3, 0.6);
  const double t_mid = std::fmod(ts.breakaway_phase / Omega + 0.5 * ts.slide_time, 2 * pi / Omega);
  const auto y = reference::two_stop_state(p, ts, t_mid);
  orbits::OrbitOptions o;
  o.initial_guess = State{y[0], 0.0, y[1], 0.0};
  o.section_time = t_mid;
  const auto orb = orbits::periodic_orbit(scene, o);
  ASSERT_TRUE(orb.converged);
  EXPECT_LT(std::abs(orb.multipliers[0]), 1.0);
  EXPECT_FALSE(orb.transverse_continuous);
  EXPECT_FALSE(orb.stable);
  for (const auto& q : orb.transverse) EXPECT_GT(q.displacement, 0.05);
}

} // namespace
