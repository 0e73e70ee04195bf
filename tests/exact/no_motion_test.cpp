// From rest at the origin the mass never moves when beta <= mu_s (docs/physics.md; Fig. 5 right):
// the displacement is exactly 0, for the 1-D analytic, the 2-D event and the Moreau solvers.
#include <gtest/gtest.h>

#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d {
namespace {

void expect_rest(const Solution& sol) {
  ASSERT_TRUE(sol.ok()) << sol.message;
  EXPECT_TRUE(sol.events.empty());
  for (const Sample& s : sol.samples) {
    // exactly zero: no tolerance, nothing may move
    ASSERT_EQ(s.state[ix], 0.0) << sol.solver << " t " << s.t;
    ASSERT_EQ(s.state[iy], 0.0);
    ASSERT_EQ(s.state[ivx], 0.0);
    ASSERT_EQ(s.state[ivy], 0.0);
    ASSERT_EQ(s.mode, Mode::stick);
  }
  ASSERT_EQ(sol.stick_intervals.size(), 1u) << sol.solver;
  EXPECT_EQ(sol.stick_intervals[0].begin, 0.0);
  EXPECT_EQ(sol.stick_intervals[0].end, sol.t_end);
}

TEST(NoMotion, BetaAtMostMuSFromRest) {
  // 1-D: beta = mu_s exactly (|F_in| touches mu_s but never exceeds it), and mu_s > mu_k
  Scene line = test::exact_scene(0.5, 0.4, 0.3, 0.4, 0.7, 0.0, 0.0, 0.0, 0.0);
  line.run.periods = 5;
  ASSERT_TRUE(collinear_direction(line).has_value());
  expect_rest(solve_exact_analytic_1d(line, {}));
  expect_rest(solve_exact_event(line, {}));
  line.run.method = Method::moreau;
  expect_rest(solve(line));
  // rotating force, beta 0.3 < mu_s 0.4 (Fig. 5 right)
  Scene rot = test::exact_scene(1.0, 0.4, 0.4, 0.3, 0.2, 0.0, 0.3, 0.2, -test::pi / 2);
  rot.run.periods = 3;
  expect_rest(solve(rot));
  rot.run.method = Method::moreau;
  expect_rest(solve(rot));
}

} // namespace
} // namespace coulomb2d
