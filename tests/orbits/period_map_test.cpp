// The period map's pieces (period_map.hpp), each against what shares no code with it: the state
// against the scene's own event solver (solve_exact_event), the Jacobian against fourth-order
// central differences of the map at two step sizes. The pieces: a slide (the circle), a slide
// into a turning stop (the sigma approach and the stop extrapolation), a breakaway with
// mu_s = mu_k (|v| ~ tau^2) and with mu_s > mu_k (|v| ~ tau, saltation dv = -a_b dt_b), and whole
// periods with several stops.
#include <gtest/gtest.h>

#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"
#include "helpers.hpp"

namespace {

using namespace orbit_test;

// The scene's state at time t from rest (its own solver).
State marched(const Scene& scene, double t) {
  Scene m = scene;
  m.run.duration = t;
  m.run.rtol = 1e-13;
  SolveOptions so;
  so.record_from = t;
  return solve(m, so).samples.back().state;
}

// The event solver from (t0, s) over dur, at rtol 1e-13.
State event_solver(const Scene& scene, double t0, const State& s, double dur) {
  Scene m = orbits::time_shifted(scene, t0);
  m.start = s;
  m.run.duration = dur;
  m.run.rtol = 1e-13;
  SolveOptions so;
  so.record_from = dur;
  return solve_exact_event(m, so).samples.back().state;
}

struct Piece {
  const char* name;
  Scene scene;
  double t0;   // from rest up to t0, then the piece
  double dur;  // the piece
  int columns; // the columns checked: 4, or 2 (a stuck start: the position columns)
  std::vector<EventKind> expected;
  bool ends_in_sigma = false;
  std::array<double, 2> fd_steps = {1e-3, 1e-4};
};

std::vector<Piece> pieces() {
  const Scene c = repro_scene("fig5_left.toml"), f7 = repro_scene("fig7_left.toml"),
              f8 = repro_scene("fig8.toml");
  // Fig. 7-left's steady orbit from t = 376.99 (12 pi/0.2 ...): a stop after 1.09, the
  // breakaway after 7.64; Fig. 8's: a stop after 1.46, a breakaway after 3.03.
  const double t7 = 6 * 20 * pi, t8 = 6 * 20 * pi;
  return {
      {"slide (circle)", c, 60 * pi, 5.0, 4, {}},
      {"slide into a turning stop", f7, t7, 4.0, 4, {EventKind::stop}},
      // 0.005 before that stop (at t7 + 1.08707): inside the sigma approach, which lands on the
      // end time; differences small enough (2h = 2e-5) not to move the stop before it
      {"approach in sigma, landing on t_end", f7, t7, 1.08707 - 0.005, 4, {}, true, {1e-4, 1e-5}},
      {"breakaway mu_s = mu_k", f7, t7 + 5.0, 4.0, 2, {EventKind::breakaway}},
      {"breakaway mu_s > mu_k", f8, t8 + 2.0, 3.0, 2, {EventKind::breakaway}},
      {"Fig. 7-left, one period", f7, t7, 20 * pi, 4, {}},
  };
}

TEST(PeriodMap, EachPieceMeetsTheEventSolverAndFiniteDifferences) {
  for (const Piece& p : pieces()) {
    SCOPED_TRACE(p.name);
    const State s = marched(p.scene, p.t0);
    orbits::PeriodMapOptions o;
    o.rtol = 1e-11;
    const auto r = orbits::period_map(p.scene, p.t0, s, p.dur, o);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.solver, "orbits/exact-2d");
    EXPECT_EQ(r.stats.ended_in_sigma, p.ends_in_sigma);
    for (std::size_t k = 0; k < p.expected.size(); ++k) {
      ASSERT_GT(r.events.size(), k);
      EXPECT_EQ(r.events[k].kind, p.expected[k]);
    }
    // the state: two integrators that share no code (Radau IIA in t and sigma here; rkf78,
    // Radau and the sigma approach there). Measured <= 1.9e-13 at rtol 1e-11 (this map) against
    // rtol 1e-13 (the event solver); 1e-11 is the tolerance asked for.
    const State e = event_solver(p.scene, p.t0, s, p.dur);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.state[i], e[i], 1e-11) << "component " << i;
    // the Jacobian against fourth-order differences at h = 1e-3 and 1e-4 (truncation
    // h^4 |P^(5)|/30, the map's noise ~1e-13/h). Measured at rtol 1e-11: <= 2.8e-9 on the circle's
    // slide (the same at both h: the variations' own error, M ~ 0.4), <= 2.5e-10 on the pieces
    // with events, 7.5e-10 and 4.6e-9 (the differences' noise ~1.5e-13/h) for the landing in
    // sigma; 1e-8 is 2x the worst.
    const Eigen::Matrix4d M = to_eigen(r.jacobian);
    for (const double h : p.fd_steps) {
      const Eigen::Matrix4d F = fd_jacobian(p.scene, p.t0, s, p.dur, h, 1e-11);
      const double err = (M - F).leftCols(p.columns).cwiseAbs().maxCoeff();
      EXPECT_LT(err, 1e-8) << "h = " << h << "\nM =\n" << M << "\nFD =\n" << F;
    }
  }
}

TEST(PeriodMap, AStopCollapsesTheVelocity) {
  // Through a turning stop every nearby state stops at a nearby position: the map onto the stuck
  // state has zero velocity rows, and its position rows have rank 2.
  const Scene f7 = repro_scene("fig7_left.toml");
  const double t0 = 6 * 20 * pi;
  const State s = marched(f7, t0);
  const auto r = orbits::period_map(f7, t0, s, 4.0);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.state[2], 0.0);
  EXPECT_EQ(r.state[3], 0.0);
  const Eigen::Matrix4d M = to_eigen(r.jacobian);
  EXPECT_EQ(M.bottomRows(2).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(M);
  EXPECT_GT(svd.singularValues()[1], 1e-3);
  EXPECT_TRUE(r.full_stop);
  EXPECT_GT(r.events[0].transversality, 0.0); // a turning stop: the speed falls at a rate > 0
}

TEST(PeriodMap, TheLineFlowTakesTheOneDimensionalSolver) {
  // Fig. 4 is collinear: the map runs the 1-D solver and reports the in-line block only.
  const Scene f4 = repro_scene("fig4.toml");
  const double t0 = 10 * 2 * pi / 0.7;
  const State s = marched(f4, t0);
  const auto r = orbits::period_map(f4, t0, s, 2 * pi / 0.7);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.solver, "orbits/exact-line");
  ASSERT_TRUE(r.line);
  EXPECT_FALSE(r.differentiable);
  EXPECT_TRUE(std::isnan(r.jacobian[0][0]));
  // the in-line block against differences of the in-line map (z = d.q, z' = d.v)
  const Vec2 d = *r.line;
  orbits::PeriodMapOptions o;
  o.jacobian = false;
  const double h = 1e-6;
  for (int col = 0; col < 2; ++col) {
    State a = s, b = s;
    for (int k = 0; k < 2; ++k) {
      a[2 * col + k] += h * (k == 0 ? d.x : d.y);
      b[2 * col + k] -= h * (k == 0 ? d.x : d.y);
    }
    const State pa = orbits::period_map(f4, t0, a, 2 * pi / 0.7, o).state;
    const State pb = orbits::period_map(f4, t0, b, 2 * pi / 0.7, o).state;
    const double dz = (d.x * (pa[0] - pb[0]) + d.y * (pa[1] - pb[1])) / (2 * h);
    const double dv = (d.x * (pa[2] - pb[2]) + d.y * (pa[3] - pb[3])) / (2 * h);
    // closed-form slides: differences at round-off / h ~ 1e-10, truncation h^2 |P'''| ~ 1e-12
    EXPECT_NEAR(r.inline_block[0][col], dz, 1e-8);
    EXPECT_NEAR(r.inline_block[1][col], dv, 1e-8);
  }
}

} // namespace
