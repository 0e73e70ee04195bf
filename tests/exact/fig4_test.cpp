// Fig. 4's scene is collinear (equal frequencies and phases): the 1-D closed-form solver runs,
// and the 2-D event solver must give the same answer to 1e-10 (issue 3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

TEST(Fig4, EventSolverAgreesWithTheAnalytic1D) {
  Scene s = test::exact_scene(0.5, 0.4, 0.4, 0.4, 0.7, 0.0, 0.2, 0.7, 0.0);
  s.run.periods = 10;
  const auto d = collinear_direction(s);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->x, 0.4 / std::hypot(0.4, 0.2), 1e-15);
  EXPECT_NEAR(d->y, 0.2 / std::hypot(0.4, 0.2), 1e-15);
  const Solution a = solve(s);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.solver, "exact/analytic-1d");
  exact::EventDiagnostics diag;
  const Solution e = exact::solve_exact_event(s, {}, diag);
  ASSERT_TRUE(e.ok()) << e.message;
  const double T = 2 * test::pi / 0.7;
  double worst = 0.0;
  for (const Sample& x : a.samples) {
    if (x.t < a.t_end - T) continue;
    const State y = interpolate(e, x.t);
    worst = std::max(worst, norm(position(x.state) - position(y)));
  }
  std::printf("[fig4] max |q_analytic - q_event| over the last period = %.2e; events %zu / %zu;"
              " event-2d steps %lld\n",
              worst, a.events.size(), e.events.size(), static_cast<long long>(e.stats.steps));
  // 1e-10 (issue 3): the analytic solver is exact to round-off, the event solver runs at rtol
  // 1e-12 and the quintic Hermite interpolation of its samples adds ~1e-11
  EXPECT_LT(worst, 1e-10);
  ASSERT_EQ(a.events.size(), e.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].kind, e.events[i].kind);
    EXPECT_NEAR(a.events[i].t, e.events[i].t, 1e-10);
  }
}

// A slide from rest that ends within one output step (undamped, mu_s = mu_k, found by the
// analytic solver's speed-up review): the 1-D solver took such a slide to end where it began, a
// stop of zero length followed by the same reversal, and reported chattering at t = 15.95. The
// slide lasts about 0.06 (output step 0.098); both solvers must run through and agree.
TEST(Fig4, ShortSlideFromRestIsNotAZeroLengthStop) {
  Scene s;
  s.system = System{.xi_x = 0.0, .xi_y = 0.0, .mu_k = 0.1, .mu_s = 0.1};
  s.forcing.x = AxisForcing({Harmonic{1.0, 0.6, 0.3}});
  s.run.model = Model::exact;
  s.run.duration = 40.0;
  const Solution a = solve_exact_analytic_1d(s, {});
  ASSERT_TRUE(a.ok()) << a.message;
  s.run.rtol = 1e-12;
  const Solution e = solve_exact_event(s, {});
  ASSERT_TRUE(e.ok()) << e.message;
  ASSERT_EQ(a.events.size(), e.events.size());
  double worst_t = 0.0;
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].kind, e.events[i].kind) << "event " << i;
    worst_t = std::max(worst_t, std::abs(a.events[i].t - e.events[i].t));
  }
  const State& x = a.samples.back().state;
  const State& y = e.samples.back().state;
  double worst = 0.0;
  for (std::size_t i = 0; i < 4; ++i) worst = std::max(worst, std::abs(x[i] - y[i]));
  std::printf("[short slide] %zu events, max event-time difference %.2e, final state %.2e\n",
              a.events.size(), worst_t, worst);
  EXPECT_LT(worst_t, 1e-10); // (the event solver at rtol 1e-12; the 1-D one exact to round-off)
  EXPECT_LT(worst, 1e-10);
}

} // namespace
} // namespace coulomb2d
