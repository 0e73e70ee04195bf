// Arbitrary excitation: a sampled time series in place of the harmonic forcing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

using namespace coulomb2d;
constexpr double pi = std::numbers::pi;

namespace {

std::shared_ptr<const Series> sampled(double beta, double Omega, double phi, double t_end, int n,
                                      Series::Interpolation how,
                                      Series::Extension extend = Series::Extension::none) {
  std::vector<double> t, F;
  for (int i = 0; i <= n; ++i) {
    t.push_back(t_end * i / n);
    F.push_back(beta * std::cos(Omega * t.back() + phi));
  }
  return std::make_shared<Series>(t, F, how, extend);
}

// Fig. 6's scene over one period, harmonic or sampled with n points.
Scene fig6(Model model, int n, Series::Interpolation how) {
  Scene s;
  s.system = System{.xi_x = 1.0, .xi_y = 1.0, .mu_k = 0.4, .mu_s = 0.4};
  const double T = 2 * pi / 0.2;
  if (n == 0) {
    s.forcing.x = AxisForcing::harmonic(0.5, 0.2, 0.0);
    s.forcing.y = AxisForcing::harmonic(0.5, 0.2, pi / 4);
  } else {
    s.forcing.x = AxisForcing({}, sampled(0.5, 0.2, 0.0, T, n, how));
    s.forcing.y = AxisForcing({}, sampled(0.5, 0.2, pi / 4, T, n, how));
  }
  s.run.model = model;
  s.run.period = T;
  s.run.periods = 1;
  s.run.rtol = model == Model::exact ? 1e-12 : 1e-10;
  return s;
}

double final_error(Model model, int n, Series::Interpolation how) {
  const State a = solve(fig6(model, 0, how), {}).samples.back().state;
  const Solution sol = solve(fig6(model, n, how), {});
  EXPECT_TRUE(sol.ok()) << sol.message;
  const State b = sol.samples.back().state;
  return std::hypot(a[ix] - b[ix], a[iy] - b[iy]);
}

} // namespace

TEST(SeriesForcing, InterpolatesExactlyAtSamplesAndBetween) {
  const auto lin = sampled(1.0, 1.0, 0.0, 10.0, 100, Series::Interpolation::linear);
  const auto cub = sampled(1.0, 1.0, 0.0, 10.0, 100, Series::Interpolation::cubic);
  EXPECT_DOUBLE_EQ(lin->value(0.1), std::cos(0.1));
  EXPECT_NEAR(cub->value(0.1), std::cos(0.1), 1e-15);
  // h = 0.1. Linear: error <= h^2/8 max|F''| = 1.25e-3. Cubic, far from the natural ends:
  // (5/384) h^4 max|F''''| = 1.3e-6 (so 1e-5 holds), and the rate is O(h^3) ~ 1e-4.
  EXPECT_NEAR(lin->value(5.05), std::cos(5.05), 0.1 * 0.1 / 8 * 1.0001);
  EXPECT_NEAR(cub->value(5.05), std::cos(5.05), 1e-5);
  EXPECT_NEAR(cub->rate(5.05), -std::sin(5.05), 1e-4);
  EXPECT_GE(cub->amplitude_bound(), 1.0);
}

TEST(SeriesForcing, ErrorShrinksAtTheInterpolationOrder) {
  // A series sampled from the harmonic forcing reproduces the harmonic run to the interpolation
  // error. Linear: O(h^2) everywhere, so the response error is O(h^2). Natural cubic spline:
  // O(h^4) inside, but the natural end condition F'' = 0 (untrue for a cosine) leaves an O(h^2)
  // error over the first few intervals, O(h) long: its effect on the response is
  // O(h^2) * O(h) = O(h^3), which dominates. Observed orders within 0.3 of 2 and 3, from two
  // refinements, for Xia's model and for the exact event solver.
  for (Model model : {Model::xia, Model::exact})
    for (auto [how, order, slack] : {std::tuple{Series::Interpolation::linear, 2.0, 0.3},
                                     std::tuple{Series::Interpolation::cubic, 3.0, 0.3}}) {
      const double e1 = final_error(model, 256, how), e2 = final_error(model, 512, how);
      std::printf("%s %s: error %.3g -> %.3g, order %.2f\n", std::string(to_string(model)).c_str(),
                  how == Series::Interpolation::linear ? "linear" : "cubic", e1, e2,
                  std::log2(e1 / e2));
      EXPECT_NEAR(std::log2(e1 / e2), order, slack);
    }
}

TEST(SeriesForcing, AStepInTheForcingIsABreakaway) {
  // F_x jumps from 0.2 to 0.6 at t = 5 (a repeated time in a linear series): the mass, stuck
  // since |F_in| = 0.2 < mu_s = 0.4, breaks away exactly at the step (to 1e-12).
  Scene s;
  s.system = System{.xi_x = 0.5, .xi_y = 0.5, .mu_k = 0.3, .mu_s = 0.4};
  s.forcing.x = AxisForcing({}, std::make_shared<Series>(std::vector<double>{0.0, 5.0, 5.0, 20.0},
                                                         std::vector<double>{0.2, 0.2, 0.6, 0.6},
                                                         Series::Interpolation::linear));
  s.forcing.y = AxisForcing::harmonic(0.1, 1.0, 0.0); // keeps the 2-D event solver in charge
  s.run.model = Model::exact;
  s.run.duration = 10.0;
  const Solution sol = solve(s, {});
  ASSERT_TRUE(sol.ok()) << sol.message;
  ASSERT_FALSE(sol.events.empty());
  EXPECT_EQ(sol.events.front().kind, EventKind::breakaway);
  EXPECT_NEAR(sol.events.front().t, 5.0, 1e-12);
}

TEST(SeriesForcing, PeriodicExtensionRepeatsTheSampledPeriod) {
  // One period of Fig. 6's forcing, sampled at n points and extended periodically, drives three
  // periods: the exact model's final position matches the harmonic run to the linear
  // interpolation's O(h^2) (h = T / n), as for a series sampled over all three periods. The joins
  // are breakpoints (the solver stops there); F(t_n) = F(t_0) up to rounding, so no step.
  const double T = 2 * pi / 0.2;
  const auto run = [&](int n) {
    Scene s = fig6(Model::exact, 0, Series::Interpolation::linear);
    s.run.periods = 3;
    const State a = solve(s, {}).samples.back().state;
    s.forcing.x = AxisForcing({}, sampled(0.5, 0.2, 0.0, T, n, Series::Interpolation::linear,
                                          Series::Extension::periodic));
    s.forcing.y = AxisForcing({}, sampled(0.5, 0.2, pi / 4, T, n, Series::Interpolation::linear,
                                          Series::Extension::periodic));
    const Solution sol = solve(s, {});
    EXPECT_TRUE(sol.ok()) << sol.message;
    const State b = sol.samples.back().state;
    return std::hypot(a[ix] - b[ix], a[iy] - b[iy]);
  };
  const double e1 = run(256), e2 = run(512);
  std::printf("periodic linear: error %.3g -> %.3g, order %.2f\n", e1, e2, std::log2(e1 / e2));
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.3);
  EXPECT_LT(e2, 1e-3);
}

TEST(SeriesForcing, ZeroExtensionIsRestBeforeTheSeries) {
  // F = 0 until the series starts at t = 5 (a push of 0.6 > mu_s = 0.4 from then on): the mass
  // stays exactly at the origin until t = 5, breaks away at t = 5, and moves after it.
  Scene s;
  s.system.xi_x = s.system.xi_y = 0.5;
  s.system.mu_k = 0.3;
  s.system.mu_s = 0.4;
  s.forcing.x = AxisForcing(
      {}, std::make_shared<Series>(std::vector<double>{5.0, 20.0}, std::vector<double>{0.6, 0.6},
                                   Series::Interpolation::linear, Series::Extension::zero));
  s.forcing.y = AxisForcing::harmonic(0.1, 1.0, 0.0); // |F| < mu_s: no motion alone
  s.run.model = Model::exact;
  s.run.duration = 10.0;
  const Solution sol = solve(s, {});
  ASSERT_TRUE(sol.ok()) << sol.message;
  ASSERT_FALSE(sol.events.empty());
  EXPECT_EQ(sol.events.front().kind, EventKind::breakaway);
  EXPECT_NEAR(sol.events.front().t, 5.0, 1e-12);
  for (const Sample& x : sol.samples)
    if (x.t < 5.0) {
      ASSERT_EQ(x.state, (State{0, 0, 0, 0})) << x.t;
    }
  EXPECT_GT(std::abs(sol.samples.back().state[ix]), 0.1);
}
