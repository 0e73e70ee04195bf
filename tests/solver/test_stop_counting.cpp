// Stops are counted in the period where they begin (regression: an interval that began before
// the window was clipped to the window start and counted again).
#include <gtest/gtest.h>

#include "coulomb2d/analysis.hpp"

using namespace coulomb2d;

TEST(StopCounting, AnIntervalStraddlingTheWindowStartIsNotCountedTwice) {
  // Period 10, run [0, 20], window [10, 20]; the mass is at rest on [9.5, 11.5], [14.5, 16.5]
  // and [19.5, 20]: two stops begin in the window (14.5 and 19.5).
  Scene scene;
  scene.system = System{.xi_x = 0.5, .xi_y = 0.5, .mu_k = 0.4, .mu_s = 0.4};
  scene.forcing.x = AxisForcing::harmonic(1.0, 2 * 3.141592653589793 / 10, 0.0);
  scene.run.model = Model::exact;
  scene.run.period = 10.0;
  scene.run.periods = 2;
  Solution sol;
  sol.exact_stick = true;
  const Interval rest[] = {{4.5, 6.5}, {9.5, 11.5}, {14.5, 16.5}, {19.5, 20.0}};
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.5 * i;
    Sample s;
    s.t = t;
    bool stuck = false;
    for (const Interval& r : rest) stuck = stuck || (t >= r.begin && t <= r.end);
    s.state = {0.1, 0.0, stuck ? 0.0 : 0.2, 0.0};
    sol.samples.push_back(s);
  }
  for (const Interval& r : rest) sol.stick_intervals.push_back({r.begin, r.end, {0.1, 0.0}});
  sol.t_end = 20.0;
  const Analysis an = analyse(scene, sol);
  EXPECT_EQ(an.stops_per_period, 2.0);
  EXPECT_EQ(an.stops_x_per_period, 2.0);
  EXPECT_NEAR(an.stick_fraction, (1.5 + 2.0 + 0.5) / 10.0, 1e-15);
}
