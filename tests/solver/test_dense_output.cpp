// The quintic Hermite dense output and the orbit classes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/trajectory.hpp"

using namespace coulomb2d;

namespace {
Solution sampled(double h, int n) {
  // x = sin t, y = cos 2t sampled exactly with their derivatives.
  Solution s;
  for (int i = 0; i <= n; ++i) {
    const double t = i * h;
    Sample x;
    x.t = t;
    x.state = {std::sin(t), std::cos(2 * t), std::cos(t), -2 * std::sin(2 * t)};
    x.accel = {-std::sin(t), -4 * std::cos(2 * t)};
    s.samples.push_back(x);
  }
  s.t_end = n * h;
  return s;
}
double max_error(double h) {
  const Solution s = sampled(h, static_cast<int>(std::round(2.0 / h)));
  double e = 0;
  for (int j = 0; j < 1000; ++j) {
    const double t = 1.999 * j / 1000;
    const State q = interpolate(s, t);
    e = std::max({e, std::abs(q[ix] - std::sin(t)), std::abs(q[iy] - std::cos(2 * t))});
  }
  return e;
}
} // namespace

TEST(DenseOutput, QuinticHermiteIsSixthOrder) {
  // The interpolation error of a quintic Hermite is O(h^6): halving h divides it by ~64.
  const double e1 = max_error(0.2), e2 = max_error(0.1);
  EXPECT_NEAR(std::log2(e1 / e2), 6.0, 0.3);
  EXPECT_LT(e2, 1e-8);
}

TEST(DenseOutput, NeverCrossesASwitch) {
  Solution s;
  Sample a, b, c;
  a.t = 0;
  a.state = {0, 0, 1, 0};
  b.t = 1;
  b.state = {1, 0, 1, 0};
  c = b;
  c.state[ivx] = 0; // a stop at t = 1: velocity jumps
  Sample d = c;
  d.t = 2;
  s.samples = {a, b, c, d};
  EXPECT_EQ(interpolate(s, 1.5)[ivx], 0.0);
  EXPECT_EQ(interpolate(s, 1.0)[ivx], 0.0); // at the switch: the interval after it
  EXPECT_NEAR(interpolate(s, 0.5)[ivx], 1.0, 1e-15);
}

TEST(OrbitClass, RestLineCircleEllipseCurve) {
  std::vector<Vec2> rest(10, Vec2{0.3, 0.1}), line, circle, ellipse, curve;
  for (int j = 0; j < 400; ++j) {
    const double t = 2 * std::numbers::pi * j / 400;
    line.push_back({0.4 * std::cos(t), 0.2 * std::cos(t)});
    circle.push_back({1 + 0.5 * std::cos(t), 0.5 * std::sin(t)});
    ellipse.push_back({0.5 * std::cos(t), 0.5 * std::cos(t + 0.7)});
    curve.push_back({0.5 * std::cos(3 * t), 0.3 * std::cos(2 * t)});
  }
  EXPECT_EQ(classify_orbit(rest, 1e-9).orbit, "rest");
  EXPECT_EQ(classify_orbit(line, 1e-9).orbit, "line");
  EXPECT_EQ(classify_orbit(circle, 1e-9).orbit, "circle");
  EXPECT_EQ(classify_orbit(ellipse, 1e-9).orbit, "ellipse");
  EXPECT_EQ(classify_orbit(curve, 1e-9).orbit, "curve");
  // An ellipse traversed unevenly (dwelling at two points, as with stops) is still an ellipse.
  std::vector<Vec2> dwell = ellipse;
  for (int k = 0; k < 200; ++k) dwell.push_back(ellipse[100]);
  EXPECT_EQ(classify_orbit(dwell, 1e-9).orbit, "ellipse");
}
