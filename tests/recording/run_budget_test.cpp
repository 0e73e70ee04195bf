// What a run will store and write, predicted from the scene (run_budget.hpp), and the refusals of
// the runs of issue 20 that exhausted memory or ran to the step budget: each refusal gives the
// numbers and the key to change. The predicted counts are checked against what runs record.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/run_budget.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d {
namespace {

constexpr double pi = std::numbers::pi;

Scene base(Model model) {
  Scene s;
  s.system.xi_x = 1.0;
  s.system.xi_y = 1.0;
  s.system.mu_s = 0.4;
  s.system.mu_k = 0.4;
  s.run.model = model;
  return s;
}

Scene fig6(Model model, double periods) {
  Scene s = base(model);
  s.forcing.x = AxisForcing({Harmonic{0.5, 0.2, 0.0}});
  s.forcing.y = AxisForcing({Harmonic{0.5, 0.2, pi / 4}});
  s.run.duration = periods * 2 * pi / 0.2;
  return s;
}

bool has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

// Unforced, mu_k = 10, duration 1e9, --out: ~880 GB needed, std::bad_alloc after 58 s before.
TEST(RunBudget, UnforcedLongRunWithOutIsRefused) {
  Scene s = base(Model::exact);
  s.system.mu_s = 10.0;
  s.system.mu_k = 10.0;
  s.start[ix] = 1.0;
  s.run.duration = 1e9;
  const OutputPlan plan{*s.run.duration - 2 * pi, true, std::nullopt};
  const RunEstimate e = estimate_run(s, plan);
  EXPECT_DOUBLE_EQ(e.output_step, 2 * pi / 64);
  EXPECT_DOUBLE_EQ(e.rows_min, std::floor(1e9 / (2 * pi / 64)) + 1);
  const auto why = check_run_budget(s, plan);
  ASSERT_TRUE(why);
  EXPECT_TRUE(has(*why, "1.02e+10 trajectory rows")) << *why; // 1e9 / (2 pi/64)
  EXPECT_TRUE(has(*why, "run.duration")) << *why;

  // the same run without --out stores two periods: it fits
  EXPECT_FALSE(check_run_budget(s, {*s.run.duration - 2 * pi, false, std::nullopt}));
  // a coarse grid does not help: the resampler still reads the solver's 1.02e10 grid samples
  EXPECT_FALSE(has(*why, "--sample-dt (at least")) << *why;
  const auto coarse = check_run_budget(s, {*s.run.duration - 2 * pi, true, 100.0});
  ASSERT_TRUE(coarse);
  EXPECT_TRUE(has(*coarse, "resamples the solver's samples, at least 1.02e+10")) << *coarse;
  EXPECT_TRUE(has(*coarse, "run.duration")) << *coarse;
  // a duration of 1e7: 1.02e8 solver samples to resample; 1e6 rows at --sample-dt 10 fit,
  // 1e7 rows at 1 fit, the 1.02e8 rows of the solver's own samples do not
  s.run.duration = 1e7;
  EXPECT_FALSE(check_run_budget(s, {*s.run.duration - 2 * pi, true, 10.0}));
  const auto fine = check_run_budget(s, {*s.run.duration - 2 * pi, true, std::nullopt});
  ASSERT_TRUE(fine);
  EXPECT_TRUE(has(*fine, "--sample-dt (at least 0.5)")) << *fine;
  const auto finer = check_run_budget(s, {*s.run.duration - 2 * pi, true, 0.1});
  ASSERT_TRUE(finer);
  EXPECT_TRUE(has(*finer, "give a --sample-dt of at least 0.5")) << *finer;
}

// alpha 1e12, rk4 with dt 1e-12: ran to the 2e7-step budget before.
TEST(RunBudget, FixedStepBeyondTheStepBudgetIsRefused) {
  Scene s = fig6(Model::xia, 1);
  s.run.alpha = 1e12;
  s.run.method = Method::rk4;
  s.run.dt = 1e-12;
  const RunEstimate e = estimate_run(s, {0.0, false, std::nullopt});
  EXPECT_DOUBLE_EQ(e.steps, std::ceil(10 * pi / 1e-12 - 1e-9));
  const auto why = check_run_budget(s, {0.0, false, std::nullopt});
  ASSERT_TRUE(why);
  EXPECT_TRUE(has(*why, "rk4 with run.dt = 1e-12 needs 3.14e+13 steps")) << *why;
  EXPECT_TRUE(has(*why, "run.max_steps = 2e+07")) << *why;
  EXPECT_TRUE(has(*why, "raise run.dt")) << *why;
  s.run.dt = 1e-2; // 3142 steps
  EXPECT_FALSE(check_run_budget(s, {0.0, false, std::nullopt}));
}

// An undamped run of duration 1e9 with --out: 2.8 GB resident and 1.6-3.5 GB of CSV before.
TEST(RunBudget, UndampedLongRunWithOutIsRefused) {
  Scene s = fig6(Model::exact, 1);
  s.system.xi_x = 0.0;
  s.system.xi_y = 0.0;
  s.run.duration = 1e9;
  const auto why = check_run_budget(s, {*s.run.duration - 20 * pi, true, std::nullopt});
  ASSERT_TRUE(why);
  // the grid is 1/64 of the natural period 2 pi (shorter than the forcing's 10 pi)
  EXPECT_TRUE(has(*why, "1.02e+10 trajectory rows")) << *why;
  EXPECT_TRUE(has(*why, "2.3 TB of CSV")) << *why; // 1.02e10 rows of at most 226 bytes
}

// Omega 1e9 over 1e9 periods (duration 2 pi) in Xia's adaptive methods: 133 s and 2.5 GB without
// --out before; the largest step (1/16 of the forcing period) alone needs 1.6e10 steps.
TEST(RunBudget, AdaptiveXiaBeyondTheStepBudgetIsRefused) {
  Scene s = base(Model::xia);
  s.forcing.x = AxisForcing({Harmonic{0.5, 1e9, 0.0}});
  s.forcing.y = AxisForcing({Harmonic{0.5, 1e9, pi / 4}});
  s.run.duration = 1e9 * 2 * pi / 1e9;
  s.run.method = Method::dopri5;
  const auto why = check_run_budget(s, {0.0, false, std::nullopt});
  ASSERT_TRUE(why);
  EXPECT_TRUE(has(*why, "dopri5 needs at least 1.6e+10 steps")) << *why;
  EXPECT_TRUE(has(*why, "run.duration / run.periods")) << *why;
  EXPECT_TRUE(has(*why, "run.max_steps")) << *why;
}

// The predicted certain counts are lower bounds of what runs record: a run's rows are at least
// rows_min and, for the exact solver, at most rows_min plus its steps and events' samples.
TEST(RunBudget, EstimateBoundsTheRecordedSamples) {
  for (Model m : {Model::exact, Model::xia}) {
    Scene s = fig6(m, 4);
    s.run.method = m == Model::exact ? Method::event : Method::dopri5;
    s.run.alpha = 1e3;
    const OutputPlan plan{0.0, true, std::nullopt};
    const RunEstimate e = estimate_run(s, plan);
    const Solution sol = solve(s, {});
    ASSERT_TRUE(sol.ok());
    const auto n = static_cast<double>(sol.samples.size());
    EXPECT_GE(n, e.rows_min) << to_string(m);
    EXPECT_LE(n, e.rows_min + static_cast<double>(sol.stats.steps + 2 * sol.stats.events))
        << to_string(m);
    EXPECT_GE(n, e.stored_min) << to_string(m);
    EXPECT_FALSE(check_run_budget(s, plan)) << to_string(m);
    std::printf("[budget] %s: %.0f samples recorded, %.0f predicted at least\n",
                std::string(to_string(m)).c_str(), n, e.rows_min);
  }
}

} // namespace
} // namespace coulomb2d
