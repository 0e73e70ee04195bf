#pragma once
// The project's exact solver (solve(), model exact, method event) against the independent
// reference on one scene: the same events (kinds, times, positions), the same stick intervals,
// the final state and the amplitudes max|x|, max|y| of the last statistics period (the solver's
// through analyse(), i.e. its dense output).
//
// Tolerance of each quantity: 4 (e_ind + e_exact) + 64 eps S, with e_ind the reference's own
// estimate (distance to its run at rtol/10) and e_exact the exact solver's, the distance between
// its runs at rtol 1e-12 (the one compared) and 1e-11 (so an estimate of the looser run's error:
// an upper estimate of the compared run's), S the quantity's scale. The amplitudes add the
// dense output's accuracy, which the two exact runs share and so cannot estimate: the largest
// difference between the Hermite interpolant and the solver's own samples at the midpoints would
// need a finer grid, so the allowance is measured: analyse()'s max|x| against the reference's
// located extremes differs by at most 2.4e-13 on Figs. 6-8, 1.2e-12 on the 3 random scenes of
// the unit set and 6.1e-12 on the 150 of the slow set (printed; there the tolerance was 9.7e-12
// through both sides' estimates), and 2e-12 is allowed (the dense output's error is
// ~h^6 x^(6)/720 with h = T/64: a smoothness bound, not a tolerance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/independent/reference.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d::test {

struct Agreement {
  double final_state = 0.0, event_time = 0.0, event_position = 0.0, amplitude = 0.0;
  double tol_final = 0.0, tol_time = 0.0, tol_position = 0.0, tol_amplitude = 0.0;
  std::size_t events = 0, sticks = 0;
};

inline constexpr double dense_output_allowance = 2e-12;

inline double max_state_diff(const State& a, const std::array<double, 4>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < 4; ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

inline Solution run_exact(Scene s, double rtol) {
  s.run.model = Model::exact;
  s.run.method = Method::event;
  s.run.rtol = rtol;
  s.run.atol.reset();
  return solve(s, {}); // the whole run stored: every event is compared (record_from would keep
                       // only the events from it on and count the others)
}

/// Runs both on the scene (its run length and statistics period) and checks every quantity.
inline Agreement expect_agreement(const Scene& scene, const std::string& what) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  Agreement g;
  const double t_end = run_duration(scene), T = *statistics_period(scene);
  const Solution a = run_exact(scene, 1e-12), b = run_exact(scene, 1e-11);
  EXPECT_TRUE(a.ok() && b.ok()) << what << ": " << a.message << b.message;
  if (!a.ok() || !b.ok()) return g;
  independent::Options o;
  o.rtol = 1e-12;
  o.window_begin = t_end - T;
  const independent::Orbit r = independent::integrate(scene, t_end, o);
  EXPECT_TRUE(r.ok) << what << ": " << r.message;
  if (!r.ok) return g;
  const auto& e = r.error_estimate;
  EXPECT_TRUE(e.events_match) << what << ": the reference's companion run disagrees";
  g.events = r.events.size();
  g.sticks = r.stick_intervals.size();

  // the exact solver's own estimates
  const double ex_final = max_state_diff(a.samples.back().state, b.samples.back().state);
  double ex_time = 0.0, ex_pos = 0.0;
  EXPECT_EQ(a.events.size(), b.events.size()) << what << ": the exact runs disagree";
  for (std::size_t i = 0; i < std::min(a.events.size(), b.events.size()); ++i) {
    ex_time = std::max(ex_time, std::abs(a.events[i].t - b.events[i].t));
    ex_pos = std::max({ex_pos, std::abs(a.events[i].position.x - b.events[i].position.x),
                       std::abs(a.events[i].position.y - b.events[i].position.y)});
  }
  const Analysis an = analyse(scene, a), bn = analyse(scene, b);
  const double ex_amp =
      std::max(std::abs(an.max_abs_x - bn.max_abs_x), std::abs(an.max_abs_y - bn.max_abs_y));

  const double S = std::max({1.0, r.max_abs_x, r.max_abs_y});
  g.tol_final = 4.0 * (e.final_state + ex_final) + 64.0 * eps * S;
  g.tol_time = 4.0 * (e.event_time + ex_time) + 64.0 * eps * t_end;
  g.tol_position = 4.0 * (e.event_position + ex_pos) + 64.0 * eps * S;
  g.tol_amplitude = 4.0 * (e.amplitude + ex_amp) + 64.0 * eps * S + dense_output_allowance;

  // events: the same sequence
  EXPECT_EQ(a.events.size(), r.events.size()) << what;
  const std::size_t n = std::min(a.events.size(), r.events.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Event& x = a.events[i];
    const independent::Event& y = r.events[i];
    EXPECT_EQ(static_cast<int>(x.kind), static_cast<int>(y.kind)) << what << " event " << i;
    g.event_time = std::max(g.event_time, std::abs(x.t - y.t));
    g.event_position =
        std::max({g.event_position, std::abs(x.position.x - y.x), std::abs(x.position.y - y.y)});
  }
  EXPECT_LE(g.event_time, g.tol_time) << what;
  EXPECT_LE(g.event_position, g.tol_position) << what;
  // stick intervals: the same, to the event tolerances
  EXPECT_EQ(a.stick_intervals.size(), r.stick_intervals.size()) << what;
  for (std::size_t i = 0; i < std::min(a.stick_intervals.size(), r.stick_intervals.size()); ++i) {
    const StickInterval& x = a.stick_intervals[i];
    const independent::StickInterval& y = r.stick_intervals[i];
    EXPECT_LE(std::max(std::abs(x.begin - y.begin), std::abs(x.end - y.end)), g.tol_time)
        << what << " stick " << i;
    EXPECT_LE(std::max(std::abs(x.position.x - y.x), std::abs(x.position.y - y.y)), g.tol_position)
        << what << " stick " << i;
  }
  g.final_state = max_state_diff(a.samples.back().state, r.final_state);
  EXPECT_LE(g.final_state, g.tol_final) << what;
  g.amplitude =
      std::max(std::abs(an.max_abs_x - r.max_abs_x), std::abs(an.max_abs_y - r.max_abs_y));
  EXPECT_LE(g.amplitude, g.tol_amplitude) << what;
  std::printf("[agreement %s] %zu events, %zu sticks: times %.2e (tol %.2e), positions %.2e "
              "(tol %.2e), final %.2e (tol %.2e), amplitudes %.2e (tol %.2e); max|x| %.12f "
              "max|y| %.12f\n",
              what.c_str(), g.events, g.sticks, g.event_time, g.tol_time, g.event_position,
              g.tol_position, g.final_state, g.tol_final, g.amplitude, g.tol_amplitude, r.max_abs_x,
              r.max_abs_y);
  return g;
}

} // namespace coulomb2d::test
