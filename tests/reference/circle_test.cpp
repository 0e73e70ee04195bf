// The exact circle under a rotating force: substituted back into the 2-D equations, integrated
// by RK4, and the stick/move logic of docs/physics.md.
#include "coulomb2d/reference/circle.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "coulomb2d/reference/linear_flow.hpp"

namespace cr = coulomb2d::reference;
using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;

TEST(Circle, SatisfiesTheTwoDimensionalEquations) {
  // z = A e^{i(Omega t - delta)}: residual of z'' + xi z' + z + mu_k z'/|z'| - beta e^{i Omega t}
  // is round-off of O(1) terms: 1e-13.
  for (const double xi : {0.0, 0.3, 1.0, 3.0})
    for (const double Omega : {0.2, 0.7, 1.0, 1.6})
      for (const double mu : {0.0, 0.1, 0.4}) {
        const double beta = 0.5;
        const cr::Circle c = cr::rotating_circle(beta, Omega, xi, mu, mu);
        if (xi == 0.0 && Omega == 1.0) {
          EXPECT_FALSE(c.exists);
          EXPECT_TRUE(std::isinf(c.radius));
          continue;
        }
        ASSERT_TRUE(c.exists);
        ASSERT_GT(c.radius, 0.0);
        EXPECT_GE(c.phase, 0.0);
        EXPECT_LE(c.phase, pi);
        if (xi > 0.0 || mu > 0.0) { // friction of either kind makes a strict lag
          EXPECT_GT(c.phase, 0.0);
          EXPECT_LT(c.phase, pi);
        }
        for (const double t : {0.0, 1.0, 2.5, 7.0}) {
          const cplx z = c.radius * std::exp(cplx(0, Omega * t - c.phase));
          const cplx v = cplx(0, Omega) * z, a = -Omega * Omega * z;
          const cplx res =
              a + xi * v + z + mu * v / std::abs(v) - beta * std::exp(cplx(0, Omega * t));
          EXPECT_LT(std::abs(res), 1e-13) << xi << " " << Omega << " " << mu;
        }
      }
}

TEST(Circle, LinearLimit) {
  // mu_k = 0: A = beta g, delta = the linear lag (same formulas rearranged: 1e-14).
  const cr::Circle c = cr::rotating_circle(0.5, 0.7, 0.4, 0.0, 0.0);
  const auto lin = cr::linear_response(0.7, 0.4);
  EXPECT_NEAR(c.radius, 0.5 * lin.gain, 1e-14);
  EXPECT_NEAR(c.phase, lin.lag, 1e-14);
}

TEST(Circle, Rk4StaysOnTheCircle) {
  // Fig. 5 left (beta 0.5, Omega 0.2, xi 1, mu 0.4): a 2-D RK4 of the sliding equations from the
  // circle for one period. The speed is constant (A Omega > 0), the right-hand side is smooth, and
  // RK4 with 20000 steps (dt = 1.6e-3) has error ~ dt^4 = 6e-12 times O(1) derivatives: 1e-9.
  const double beta = 0.5, Omega = 0.2, xi = 1.0, mu = 0.4;
  const cr::Circle c = cr::rotating_circle(beta, Omega, xi, mu, mu);
  EXPECT_TRUE(c.moves);
  using S = std::array<double, 4>;
  const auto rhs = [&](double t, const S& s) {
    const double speed = std::hypot(s[2], s[3]);
    return S{s[2], s[3], beta * std::cos(Omega * t) - xi * s[2] - s[0] - mu * s[2] / speed,
             beta * std::sin(Omega * t) - xi * s[3] - s[1] - mu * s[3] / speed};
  };
  const auto exact = [&](double t) {
    const double ph = Omega * t - c.phase;
    return S{c.radius * std::cos(ph), c.radius * std::sin(ph), -c.radius * Omega * std::sin(ph),
             c.radius * Omega * std::cos(ph)};
  };
  S s = exact(0.0);
  const int n = 20000;
  const double T = 2 * pi / Omega, dt = T / n;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const S k1 = rhs(t, s);
    S tmp;
    for (int j = 0; j < 4; ++j) tmp[j] = s[j] + 0.5 * dt * k1[j];
    const S k2 = rhs(t + 0.5 * dt, tmp);
    for (int j = 0; j < 4; ++j) tmp[j] = s[j] + 0.5 * dt * k2[j];
    const S k3 = rhs(t + 0.5 * dt, tmp);
    for (int j = 0; j < 4; ++j) tmp[j] = s[j] + dt * k3[j];
    const S k4 = rhs(t + dt, tmp);
    for (int j = 0; j < 4; ++j) s[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  const S e = exact(T);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(s[j], e[j], 1e-9) << j;
}

TEST(Circle, StickAndMoveLogic) {
  // Fig. 5 right: beta 0.3 <= mu_s 0.4: permanent stick from rest, and no circle (beta < mu_k).
  const cr::Circle rest = cr::rotating_circle(0.3, 0.2, 1.0, 0.4, 0.4);
  EXPECT_FALSE(rest.moves);
  EXPECT_FALSE(rest.exists);
  EXPECT_EQ(rest.radius, 0.0);
  // mu_k < beta <= mu_s: the circle exists but the mass at rest never leaves.
  const cr::Circle both = cr::rotating_circle(0.3, 0.2, 1.0, 0.2, 0.4);
  EXPECT_FALSE(both.moves);
  EXPECT_TRUE(both.exists);
  EXPECT_GT(both.radius, 0.0);
  // beta = mu_s: "reaches" is not "exceeds" -- still at rest (docs/physics.md: beta <= mu_s).
  EXPECT_FALSE(cr::rotating_circle(0.4, 0.2, 1.0, 0.4, 0.4).moves);
  EXPECT_TRUE(cr::rotating_circle(0.5, 0.2, 1.0, 0.4, 0.4).moves);
}
