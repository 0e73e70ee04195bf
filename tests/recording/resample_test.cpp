// The uniform grid of `run --sample-dt H` (resample.hpp): rows at t = k H from the dense output of
// the interval that holds them, never across a switch; each switch as two extra rows (its samples
// before and after). Checked against the run's own dense output (trajectory.hpp, the same
// polynomial: equal to round-off), against a second run at rtol 1e-13 (the accuracy of the rows),
// and on the stick intervals (a row inside one is the stuck state exactly: an interpolation across
// the breakaway or the stop would give it a speed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "coulomb2d/resample.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

namespace coulomb2d {
namespace {

constexpr double pi = std::numbers::pi;

// Fig. 6 (xi 1, mu_s = mu_k = 0.4, beta 0.5, Omega 0.2, phi_y = pi/4): two stops per period.
Scene fig6(Model model, double periods) {
  Scene s;
  s.system.xi_x = 1.0;
  s.system.xi_y = 1.0;
  s.system.mu_s = 0.4;
  s.system.mu_k = 0.4;
  s.forcing.x = AxisForcing({Harmonic{0.5, 0.2, 0.0}});
  s.forcing.y = AxisForcing({Harmonic{0.5, 0.2, pi / 4}});
  s.run.model = model;
  s.run.method = model == Model::exact ? Method::event : Method::dopri5;
  s.run.alpha = 1e3;
  s.run.duration = periods * 2 * pi / 0.2;
  return s;
}

struct Row {
  Sample s;
  bool event;
};

std::vector<Row> resample(const Scene& scene, double H, const Solution& sol) {
  std::vector<Row> rows;
  UniformResampler r(scene, H, [&](const Sample& s, bool ev) { rows.push_back({s, ev}); });
  for (const Sample& s : sol.samples) r.add(s);
  EXPECT_EQ(r.grid_rows() + r.event_rows(), static_cast<std::int64_t>(rows.size()));
  return rows;
}

double state_diff(const State& a, const State& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

TEST(Resample, ExactGridFromTheDenseOutputNeverAcrossASwitch) {
  const Scene scene = fig6(Model::exact, 3);
  Scene fine = scene;
  fine.run.rtol = 1e-13;
  fine.run.atol = 1e-13;
  Scene coarse = scene;
  coarse.run.rtol = 1e-10;
  coarse.run.atol = 1e-10;
  const Solution sol = solve(coarse, {});
  const Solution ref = solve(fine, {});
  ASSERT_TRUE(sol.ok() && ref.ok());
  const double H = (2 * pi / 0.2) / 50.0; // not a multiple of the output step T/64
  const std::vector<Row> rows = resample(coarse, H, sol);

  // every grid time once, in order, at exactly k H; the switches' samples as event rows
  std::int64_t k = 0, events = 0;
  double self = 0.0, accuracy = 0.0;
  for (const Row& r : rows) {
    if (r.event) {
      ++events;
      continue;
    }
    ASSERT_EQ(r.s.t, static_cast<double>(k) * H) << "row " << k;
    ++k;
    self = std::max(self, state_diff(r.s.state, interpolate(sol, r.s.t)));
    accuracy = std::max(accuracy, state_diff(r.s.state, interpolate(ref, r.s.t)));
  }
  EXPECT_EQ(k, static_cast<std::int64_t>(std::floor(run_duration(coarse) / H + 1e-9)) + 1);
  std::size_t switch_samples = 0;
  for (std::size_t i = 0; i + 1 < sol.samples.size(); ++i)
    if (sol.samples[i + 1].t == sol.samples[i].t)
      switch_samples += (i > 0 && sol.samples[i - 1].t == sol.samples[i].t) ? 1 : 2;
  EXPECT_EQ(events, static_cast<std::int64_t>(switch_samples));
  EXPECT_GE(events, 2 * 6); // two stops and two breakaways per period: >= 12 switch samples

  // the same polynomial as the solution's dense output (the rows' state is that interpolant:
  // round-off of evaluating it, bound 1e-14 on |q|, |v| <= 1)
  EXPECT_LE(self, 1e-14);
  // the rows against a run at rtol 1e-13: the coarse run's own error (rtol 1e-10 on states of
  // size ~1; observed below) plus the dense output's O(h^6) error, which the output step T/64
  // keeps below the tolerance
  EXPECT_LE(accuracy, 1e-8);
  std::printf("[resample] %lld grid rows, %lld event rows; vs own dense output %.2g, vs rtol "
              "1e-13 %.2g\n",
              static_cast<long long>(k), static_cast<long long>(events), self, accuracy);

  // never across a switch: every row strictly inside a stick interval is that stuck state
  // exactly (v = 0, the stick position, mode stick); rows strictly inside a slide slip
  std::size_t inside = 0;
  for (const Row& r : rows) {
    if (r.event) continue;
    for (const StickInterval& st : sol.stick_intervals)
      if (r.s.t > st.begin && r.s.t < st.end) {
        ++inside;
        EXPECT_EQ(r.s.state[ivx], 0.0) << "t = " << r.s.t;
        EXPECT_EQ(r.s.state[ivy], 0.0) << "t = " << r.s.t;
        EXPECT_EQ(r.s.state[ix], st.position.x) << "t = " << r.s.t;
        EXPECT_EQ(r.s.state[iy], st.position.y) << "t = " << r.s.t;
        EXPECT_EQ(r.s.mode, Mode::stick) << "t = " << r.s.t;
      }
  }
  EXPECT_GE(inside, 10u); // Fig. 6 sticks for a good part of each period
  for (const Row& r : rows) {
    if (r.event) continue;
    const bool stuck =
        std::any_of(sol.stick_intervals.begin(), sol.stick_intervals.end(),
                    [&](const StickInterval& st) { return r.s.t >= st.begin && r.s.t <= st.end; });
    if (!stuck && r.s.t > 0.0) {
      EXPECT_EQ(r.s.mode, Mode::slip) << "t = " << r.s.t;
    }
  }
}

TEST(Resample, EventRowsAreTheSwitchSamples) {
  const Scene scene = fig6(Model::exact, 2);
  const Solution sol = solve(scene, {});
  ASSERT_TRUE(sol.ok());
  const std::vector<Row> rows = resample(scene, 0.7, sol);
  std::vector<Sample> expected;
  for (std::size_t i = 0; i + 1 < sol.samples.size(); ++i)
    if (sol.samples[i + 1].t == sol.samples[i].t) {
      if (expected.empty() || expected.back().t != sol.samples[i].t ||
          expected.back().mode != sol.samples[i].mode)
        expected.push_back(sol.samples[i]);
      expected.push_back(sol.samples[i + 1]);
    }
  std::vector<Sample> got;
  for (const Row& r : rows)
    if (r.event) got.push_back(r.s);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].t, expected[i].t);
    EXPECT_EQ(state_diff(got[i].state, expected[i].state), 0.0);
    EXPECT_EQ(got[i].mode, expected[i].mode);
  }
  // rows in time order, an event row's time never before the grid row written before it
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_LE(rows[i - 1].s.t, rows[i].s.t) << i;
}

TEST(Resample, XiaGridFromTheDenseOutput) {
  const Scene scene = fig6(Model::xia, 2);
  const Solution sol = solve(scene, {});
  ASSERT_TRUE(sol.ok());
  const double H = 0.1;
  const std::vector<Row> rows = resample(scene, H, sol);
  ASSERT_EQ(static_cast<std::int64_t>(rows.size()),
            static_cast<std::int64_t>(std::floor(run_duration(scene) / H + 1e-9)) + 1);
  double self = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_FALSE(rows[k].event); // a regularised model has no switch
    EXPECT_EQ(rows[k].s.t, static_cast<double>(k) * H);
    self = std::max(self, state_diff(rows[k].s.state, interpolate(sol, rows[k].s.t)));
  }
  EXPECT_LE(self, 1e-14);
}

} // namespace
} // namespace coulomb2d
