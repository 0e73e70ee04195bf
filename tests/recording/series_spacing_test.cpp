// A time series' smallest interval does not set the output spacing (issue 20): one interval of
// 1e-9 in a CSV series made the output step a fraction of it (duration 1e-3: 145 s, 2.9 GB;
// duration 10 never ended). The output grid follows the series' mean spacing
// (exact::sampling_frequency), and the breakaway search resolves a series piece by piece between
// its sample times, so a crossing inside a short piece is still found.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d {
namespace {

Scene series_scene(std::vector<double> t, std::vector<double> F, Series::Interpolation how,
                   Model model) {
  Scene s;
  s.system.xi_x = 0.5;
  s.system.xi_y = 0.5;
  s.system.mu_s = 0.4;
  s.system.mu_k = 0.3;
  s.forcing.x = AxisForcing({}, std::make_shared<Series>(std::move(t), std::move(F), how));
  s.run.model = model;
  s.run.method = Method::automatic;
  s.run.duration = 10.0;
  return s;
}

// t = 0, 1, 1 + 1e-9, 2, 5, 10, 20: the mean spacing is 20/6, the smallest 1e-9.
Scene short_interval_scene(Model model) {
  return series_scene({0, 1, 1 + 1e-9, 2, 5, 10, 20}, {0, 0.5, 0.6, 0.2, 0.7, -0.3, 0.1},
                      Series::Interpolation::linear, model);
}

TEST(SeriesSpacing, OneShortIntervalDoesNotSetTheOutputStep) {
  const Scene s = short_interval_scene(Model::exact);
  // the natural period sets it (the series' mean-spacing frequency pi 6/20 < 1)
  EXPECT_DOUBLE_EQ(exact::sampling_frequency(s.forcing), std::numbers::pi * 6.0 / 20.0);
  EXPECT_DOUBLE_EQ(exact::output_step(s), 2.0 * std::numbers::pi / 64.0);
  for (Model m : {Model::exact, Model::xia}) {
    Scene sc = short_interval_scene(m);
    sc.run.alpha = 1e2;
    std::int64_t rows = 0;
    SolveOptions o;
    o.sink = [&](const Sample&) { ++rows; };
    const Solution sol = solve(sc, o);
    ASSERT_TRUE(sol.ok()) << sol.solver << ": " << sol.message;
    // the grid (64 per 2 pi: 102 over 10) plus the solver's steps and 2 rows per event;
    // measured 218 (exact), 411 (xia/dopri5)
    EXPECT_LE(rows, 1000) << sol.solver;
    std::printf("[series spacing] %s: %lld rows, %lld steps, %lld events\n", sol.solver.c_str(),
                static_cast<long long>(rows), static_cast<long long>(sol.stats.steps),
                static_cast<long long>(sol.stats.events));
  }
}

// A spike 1e-6 wide that exceeds mu_s = 0.4 only inside it: F = 0.3 -> 0.5 over [1, 1 + 1e-6],
// back to 0.3 by 1 + 2e-6. Linear: |F| = mu_s at t = 1 + 0.5e-6 exactly (F - 0.4 is linear
// there). The search samples h = 2 pi/64 apart; the spike lies between two samples.
TEST(SeriesSpacing, BreakawayInsideAShortPieceIsFound) {
  const Scene s = series_scene({0, 1, 1 + 1e-6, 1 + 2e-6, 20}, {0.3, 0.3, 0.5, 0.3, 0.3},
                               Series::Interpolation::linear, Model::exact);
  std::int64_t calls = 0;
  const auto tb =
      exact::find_breakaway(s.forcing, {}, 0.4, 0.0, 10.0, exact::output_step(s), calls);
  ASSERT_TRUE(tb.has_value());
  EXPECT_NEAR(*tb, 1.0 + 0.5e-6, 1e-14);
  EXPECT_LE(calls, 200);
  // and the event solver breaks away there
  const Solution sol = solve(s, {});
  ASSERT_TRUE(sol.ok()) << sol.message;
  ASSERT_FALSE(sol.events.empty());
  EXPECT_EQ(sol.events[0].kind, EventKind::breakaway);
  EXPECT_NEAR(sol.events[0].t, 1.0 + 0.5e-6, 1e-14);
}

} // namespace
} // namespace coulomb2d
