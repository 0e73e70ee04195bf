// The Radau IIA stepper of the exact event solver's stiff slides (solver/src/radau5.hpp), checked
// on problems with closed-form solutions: a non-stiff pair of harmonic oscillators (the error
// follows the tolerance) and a stiff Prothero-Robinson problem (the step is not limited by the
// stiffness, the answer is the smooth solution).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../../solver/src/radau5.hpp"

namespace {

using coulomb2d::detail::Cx;
using coulomb2d::detail::Lu4;
using coulomb2d::detail::Mat4;
using coulomb2d::detail::Radau5;
using coulomb2d::detail::RadauStats;
using coulomb2d::detail::SecondOrderSolve;
using coulomb2d::detail::Vec4;

struct Integration {
  Vec4 y{};
  long steps = 0;
  long attempts = 0;
};

template <class F, class J>
Integration integrate(F f, J jac, Vec4 y, double t_end, double rtol, RadauStats& stats) {
  Radau5<F, J> r(f, jac, rtol, rtol / 100.0, stats);
  Integration out;
  double t = 0.0, h = 1e-3;
  while (t < t_end && out.attempts < 1'000'000) {
    const double step = std::min(h, t_end - t);
    Vec4 y1;
    ++out.attempts;
    if (r.try_step(y, t, y1, step, h)) {
      y = y1;
      t = step == t_end - t ? t_end : t + step;
      ++out.steps;
    }
  }
  out.y = y;
  return out;
}

// x'' = -x and y'' = -9 y: (x, y, x', y') = (cos t, cos 3t, -sin t, -3 sin 3t).
TEST(Radau5, HarmonicOscillatorsFollowTheTolerance) {
  const auto f = [](const Vec4& y, Vec4& d, double) { d = {y[2], y[3], -y[0], -9.0 * y[1]}; };
  const auto jac = [](const Vec4&, double, double, const Vec4&, Mat4& J) {
    J = {};
    J[0][2] = J[1][3] = 1.0;
    J[2][0] = -1.0;
    J[3][1] = -9.0;
  };
  const double T = 10.0;
  const Vec4 exact{std::cos(T), std::cos(3 * T), -std::sin(T), -3 * std::sin(3 * T)};
  double previous = 1.0;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
    RadauStats stats;
    const Integration run = integrate(f, jac, {1.0, 1.0, 0.0, 0.0}, T, rtol, stats);
    double err = 0.0;
    for (int i = 0; i < 4; ++i) err = std::max(err, std::abs(run.y[i] - exact[i]));
    std::printf("rtol %.0e: error %.3e = %.2f rtol in %ld steps (%ld attempts, %ld Newton "
                "iterations)\n",
                rtol, err, err / rtol, run.steps, run.attempts,
                static_cast<long>(stats.newton_iterations));
    // The global error over ~5 periods of the fast oscillator is proportional to rtol (the
    // tolerance transformation 0.2 rtol^(4/5)): measured 0.71 ... 0.75 rtol from 1e-4 to 1e-10,
    // 1.5 rtol at 1e-12 where the round-off of 3300 steps takes part. RADAU5's 0.1 rtol^(2/3)
    // gave 1.4 ... 32 rtol and fails this.
    EXPECT_LT(err, 2.0 * rtol) << "rtol " << rtol;
    // ... and it falls with the tolerance (at 1e-12 round-off takes part: a factor 3 at least).
    EXPECT_LT(err, previous / 3.0) << "rtol " << rtol;
    previous = err;
  }
}

// y_i' = lambda (y_i - g_i(t)) + g_i'(t) with lambda = -1e4: from y(0) = g(0) the solution is
// g(t) = (sin t, cos t, sin 2t, cos 2t); an explicit method would need ~|lambda| T / 4 = 25 000
// steps for t in [0, 10] whatever the tolerance.
TEST(Radau5, StiffProtheroRobinsonTakesTheSmoothSolutionsSteps) {
  constexpr double lambda = -1e4;
  const auto g = [](double t) -> Vec4 {
    return {std::sin(t), std::cos(t), std::sin(2 * t), std::cos(2 * t)};
  };
  const auto dg = [](double t) -> Vec4 {
    return {std::cos(t), -std::sin(t), 2 * std::cos(2 * t), -2 * std::sin(2 * t)};
  };
  const auto f = [&](const Vec4& y, Vec4& d, double t) {
    const Vec4 gt = g(t), dgt = dg(t);
    for (int i = 0; i < 4; ++i) d[i] = lambda * (y[i] - gt[i]) + dgt[i];
  };
  const auto jac = [](const Vec4&, double, double, const Vec4&, Mat4& J) {
    J = {};
    for (int i = 0; i < 4; ++i) J[i][i] = lambda;
  };
  const double T = 10.0;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    RadauStats stats;
    const Integration run = integrate(f, jac, g(0.0), T, rtol, stats);
    const Vec4 exact = g(T);
    double err = 0.0;
    for (int i = 0; i < 4; ++i) err = std::max(err, std::abs(run.y[i] - exact[i]));
    std::printf("rtol %.0e: error %.3e in %ld steps\n", rtol, err, run.steps);
    // (stiff: the error of the stiff components follows the stage order; measured 0.02 ... 2.7
    // rtol)
    EXPECT_LT(err, 100.0 * rtol) << "rtol " << rtol;
    // the steps resolve sin 2t, not 1/|lambda|
    EXPECT_LT(run.steps, 2500) << "rtol " << rtol;
  }
}

// The 2x2 Schur-complement solve of a second-order system's g I - J against the 4x4 LU, for a
// real and a complex g (the two matrices of a Radau step) over step sizes from stiff to large.
TEST(Radau5, SecondOrderSolveMeetsTheLu) {
  Mat4 J{};
  J[0][2] = J[1][3] = 1.0;
  J[2][0] = -1.0;
  J[2][1] = 0.3;
  J[3][0] = -0.2;
  J[3][1] = -4.0;
  J[2][2] = -7.5;
  J[2][3] = J[3][2] = 2.25;
  J[3][3] = -1.5;
  ASSERT_TRUE(SecondOrderSolve<double>::applies(J));
  for (double h : {1e-6, 1e-3, 0.1, 1.0, 30.0}) {
    const double g1 = 3.6378342527444957 / h; // RADAU5's real eigenvalue over h
    const Cx g2{2.6810828736277521 / h, 3.0504301992474105 / h};
    Lu4<double> lu1;
    Lu4<Cx> lu2;
    SecondOrderSolve<double> s1;
    SecondOrderSolve<Cx> s2;
    ASSERT_TRUE(lu1.factor(g1, J) && lu2.factor(g2, J) && s1.factor(g1, J) && s2.factor(g2, J));
    double a[4] = {1.0, -2.0, 0.5, 3.0}, b[4] = {1.0, -2.0, 0.5, 3.0};
    Cx c[4] = {{1.0, 0.5}, {-2.0, 0.0}, {0.5, -1.0}, {3.0, 2.0}}, d[4] = {c[0], c[1], c[2], c[3]};
    lu1.solve(a);
    s1.solve(b);
    lu2.solve(c);
    s2.solve(d);
    double scale = 0.0;
    for (int i = 0; i < 4; ++i)
      scale = std::max({scale, std::abs(a[i]), std::abs(c[i].re), std::abs(c[i].im)});
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(a[i], b[i], 1e-14 * scale) << "h " << h << " i " << i;
      EXPECT_NEAR(c[i].re, d[i].re, 1e-14 * scale) << "h " << h << " i " << i;
      EXPECT_NEAR(c[i].im, d[i].im, 1e-14 * scale) << "h " << h << " i " << i;
    }
  }
  J[0][3] = 0.1; // not a second-order system's Jacobian: the 4x4 LU
  EXPECT_FALSE(SecondOrderSolve<double>::applies(J));
}

} // namespace
