#pragma once
// The elliptic forcing of the map_elliptic reproduction near its edge dphi -> pi/2, mu -> beta
// (beta_x = beta_y = 1, Omega 0.7, xi 0.5), and its comparison with the independent reference
// (tests/independent): shared by tests/exact/rotating_threshold_test.cpp and the slow label's
// tests/independent/slow/rotating_threshold_slow_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "coulomb2d/independent/reference.hpp"
#include "coulomb2d/solve.hpp"
#include "helpers.hpp"

namespace coulomb2d::test {

inline constexpr double elliptic_Omega = 0.7, elliptic_xi = 0.5;

/// F = (cos Omega t, cos(Omega t + dphi)); rest at the origin; the exact model, event method, at
/// its default rtol 1e-12; periods of 2 pi/Omega; step budget 1e5.
inline Scene elliptic_scene(double dphi, double mu_s, double mu_k, double periods) {
  Scene s =
      exact_scene(elliptic_xi, mu_s, mu_k, 1.0, elliptic_Omega, 0.0, 1.0, elliptic_Omega, dphi);
  s.run.period = 2.0 * std::numbers::pi / elliptic_Omega;
  s.run.periods = periods;
  s.run.max_steps = 100'000;
  return s;
}

struct ThresholdCase {
  const char* name;
  double dphi, mu_s, mu_k, periods;
};

/// The event solver against the independent reference at rtol 1e-12 (tolerances: see
/// rotating_threshold_test.cpp).
inline void expect_reference_agreement(const ThresholdCase& c) {
  const Scene s = elliptic_scene(c.dphi, c.mu_s, c.mu_k, c.periods);
  const double t_end = run_duration(s);
  const Solution ev = solve_exact_event(s, {});
  ASSERT_TRUE(ev.ok()) << c.name << ": " << ev.message;
  independent::Options o;
  o.rtol = 1e-12;
  o.estimate_error = false;
  const independent::Orbit ref = independent::integrate(s, t_end, o);
  ASSERT_TRUE(ref.ok) << c.name << ": " << ref.message;
  ASSERT_EQ(ev.events.size(), ref.events.size()) << c.name;
  ASSERT_GE(ev.events.size(), 3u) << c.name << ": it moves";
  const double atol = 1e-14;
  double dq = 0.0, dt_stop = 0.0, dt_break = 0.0, df = 0.0;
  for (std::size_t i = 0; i < ev.events.size(); ++i) {
    const Event& a = ev.events[i];
    const independent::Event& b = ref.events[i];
    const bool stop = b.kind == independent::EventKind::stop;
    EXPECT_EQ(a.kind == EventKind::stop, stop) << c.name << " event " << i;
    const double q = std::max(std::abs(a.position.x - b.x), std::abs(a.position.y - b.y));
    const double dt = std::abs(a.t - b.t);
    EXPECT_LE(q, 1e-12) << c.name << " event " << i;
    dq = std::max(dq, q);
    if (stop) {
      const double rate = s.system.mu_k - norm(s.forcing.value(b.t) - Vec2{b.x, b.y});
      const double tol = 100.0 * atol / rate + 1e-9;
      EXPECT_LE(dt, tol) << c.name << " stop " << i << " rate " << rate;
      dt_stop = std::max(dt_stop, dt / tol);
    } else {
      // |F - q| = mu_s moves by the position error (within 1e-12) over its slope there, as
      // small as Omega cos(dphi) ~ 3e-6 (|F|^2 = 1 + cos(2 Omega t + dphi) cos dphi)
      const Vec2 G = s.forcing.value(b.t) - Vec2{b.x, b.y};
      const double slope = std::abs(dot(G, s.forcing.rate(b.t))) / norm(G);
      const double tol = 1e-9 + 1e-12 / slope;
      EXPECT_LE(dt, tol) << c.name << " breakaway " << i << " slope " << slope;
      dt_break = std::max(dt_break, dt / tol);
    }
  }
  for (std::size_t k = 0; k < 4; ++k)
    df = std::max(df, std::abs(ev.final_state[k] - ref.final_state[k]));
  EXPECT_LE(df, 1e-12) << c.name;
  std::printf("[rotating threshold] %-52s %3zu events, %6lld steps, %6lld rejected: |dq| %.2e, "
              "stop |dt|/tol %.3f, breakaway |dt|/tol %.3f, final %.2e\n",
              c.name, ev.events.size(), static_cast<long long>(ev.stats.steps),
              static_cast<long long>(ev.stats.rejected), dq, dt_stop, dt_break, df);
}

} // namespace coulomb2d::test
