// The independent reference (coulomb2d/independent/reference.hpp) against the closed forms of
// reference/ (which share no code with it either): the exact circle under a rotating force, Den
// Hartog's non-stop orbit, the two-stop shooting orbit and free decay, the 1-D ones on an oblique
// line of the plane (the 2-D law must keep the motion on it).
//
// Tolerances: every check asserts error <= 4 e + 64 eps S, with e the reference's own error
// estimate (the distance to its companion run at rtol/10, which is ~0.9 of the error when the
// error scales with rtol; 4x leaves room for a companion that is only ~3x better) and S the
// scale of the quantity (round-off of the closed form and of the sums). The estimate itself must
// be small (<= 1e3 rtol per unit of run time): a reference that returns a large estimate for
// everything would pass the first test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "coulomb2d/independent/reference.hpp"
#include "coulomb2d/reference/reference.hpp"

namespace coulomb2d {
namespace {

namespace ind = coulomb2d::independent;
namespace ref = coulomb2d::reference;
constexpr double pi = std::numbers::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();

double bound(double estimate, double scale) {
  return 4.0 * estimate + 64.0 * eps * scale;
}

double state_error(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < 4; ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

Scene line_scene(double beta, double Omega, double xi, double mu_s, double mu_k, double dx,
                 double dy) {
  Scene s;
  s.system.xi_x = xi;
  s.system.xi_y = xi;
  s.system.mu_s = mu_s;
  s.system.mu_k = mu_k;
  if (beta != 0.0) {
    s.forcing.x = AxisForcing({Harmonic{beta * dx, Omega, 0.0}});
    s.forcing.y = AxisForcing({Harmonic{beta * dy, Omega, 0.0}});
  }
  return s;
}

std::array<double, 4> on_line(std::array<double, 2> z, double dx, double dy) {
  return {z[0] * dx, z[0] * dy, z[1] * dx, z[1] * dy};
}

TEST(ClosedForms, CircleUnderARotatingForce) {
  // Fig. 5 left's values with Omega 0.2 (beta 0.5, xi 1, mu 0.4) and a slower, lightly damped
  // one; the force beta (cos Omega t, sin Omega t), the start on the circle z = A e^{-i delta}.
  struct Case {
    double beta, Omega, xi, mu;
  };
  for (const Case c : {Case{0.5, 0.2, 1.0, 0.4}, Case{1.0, 0.7, 0.1, 0.3}}) {
    const auto circle = ref::rotating_circle(c.beta, c.Omega, c.xi, c.mu, c.mu);
    ASSERT_TRUE(circle.exists);
    const double A = circle.radius, d = circle.phase, W = c.Omega;
    Scene s;
    s.system.xi_x = c.xi;
    s.system.xi_y = c.xi;
    s.system.mu_s = c.mu;
    s.system.mu_k = c.mu;
    s.forcing.x = AxisForcing({Harmonic{c.beta, W, 0.0}});
    s.forcing.y = AxisForcing({Harmonic{c.beta, W, -pi / 2}});
    const auto exact = [&](double t) {
      const double ph = W * t - d;
      return std::array<double, 4>{A * std::cos(ph), A * std::sin(ph), -A * W * std::sin(ph),
                                   A * W * std::cos(ph)};
    };
    s.start = exact(0.0);
    const double T = 2 * pi / W, t_end = 5 * T;
    for (const double rtol : {1e-8, 1e-12}) {
      ind::Options o;
      o.rtol = rtol;
      o.window_begin = t_end - T;
      o.samples = 9;
      const ind::Orbit orbit = ind::integrate(s, t_end, o);
      ASSERT_TRUE(orbit.ok) << orbit.message;
      const double scale = A + A * W;
      const double err = state_error(orbit.final_state, exact(t_end));
      const auto& est = orbit.error_estimate;
      EXPECT_LE(err, bound(est.final_state, scale)) << rtol;
      EXPECT_LE(est.final_state, 1e3 * rtol * t_end);
      double err_samples = 0.0;
      for (const auto& p : orbit.samples)
        err_samples = std::max(err_samples, state_error(p.state, exact(p.t)));
      EXPECT_EQ(orbit.samples.size(), 9u);
      EXPECT_LE(err_samples, bound(est.samples, scale));
      const double err_amp = std::max(std::abs(orbit.max_abs_x - A), std::abs(orbit.max_abs_y - A));
      EXPECT_LE(err_amp, bound(est.amplitude, A));
      EXPECT_TRUE(orbit.events.empty()) << "the circle never stops";
      std::printf("[circle beta %.1f Omega %.1f] rtol %.0e: final %.2e (est %.2e), samples %.2e, "
                  "amplitude %.2e, steps %lld\n",
                  c.beta, W, rtol, err, est.final_state, err_samples, err_amp,
                  static_cast<long long>(orbit.stats.steps));
    }
  }
}

TEST(ClosedForms, DenHartogNonStopOrbit) {
  // beta 1, Omega 0.7, xi 0.5, mu 0.1 (mu/beta far below Den Hartog's boundary 0.4142): the
  // symmetric orbit with two reversals per period at the extremes -+X0, on the line (0.6, 0.8),
  // from its own state at t = 0.
  const ref::OscillatorParameters p{1.0, 0.7, 0.5, 0.1, 0.1};
  const auto dh = ref::den_hartog(p);
  ASSERT_TRUE(dh.exists);
  const double dx = 0.6, dy = 0.8;
  Scene s = line_scene(p.beta, p.Omega, p.xi, p.mu_s, p.mu_k, dx, dy);
  s.start = on_line(ref::den_hartog_state(p, dh, 0.0), dx, dy);
  const double T = 2 * pi / p.Omega, t_end = 4 * T;
  ind::Options o;
  o.rtol = 1e-12;
  o.window_begin = t_end - T;
  const ind::Orbit orbit = ind::integrate(s, t_end, o);
  ASSERT_TRUE(orbit.ok) << orbit.message;
  const auto& est = orbit.error_estimate;
  const double scale = dh.amplitude * (1 + p.Omega);
  const double err =
      state_error(orbit.final_state, on_line(ref::den_hartog_state(p, dh, t_end), dx, dy));
  EXPECT_LE(err, bound(est.final_state, scale));
  EXPECT_LE(est.final_state, 1e3 * o.rtol * t_end);
  // reversals at the extremes: t_min + k T/2 (t_min = phi_min/Omega), none stuck
  EXPECT_TRUE(orbit.stick_intervals.empty());
  ASSERT_EQ(orbit.reversals.size(), 8u);
  ASSERT_EQ(orbit.events.size(), 8u);
  const double t_min = dh.phi_min / p.Omega;
  double err_t = 0.0, err_q = 0.0;
  for (const ind::Event& e : orbit.events) {
    EXPECT_EQ(e.kind, ind::EventKind::reversal);
    const double k = std::round((e.t - t_min) / (T / 2));
    err_t = std::max(err_t, std::abs(e.t - (t_min + k * T / 2)));
    const double z = std::fmod(std::abs(k), 2.0) == 0.0 ? -dh.amplitude : dh.amplitude;
    err_q = std::max({err_q, std::abs(e.x - z * dx), std::abs(e.y - z * dy)});
  }
  // an extreme's time is ill-conditioned (x' = 0 there: dt ~ sqrt(dq)); the estimate is of the
  // same event times, so the bound applies as it is
  EXPECT_LE(err_t, bound(est.event_time, T));
  EXPECT_LE(err_q, bound(est.event_position, dh.amplitude));
  const double err_amp = std::max(std::abs(orbit.max_abs_x - dh.amplitude * dx),
                                  std::abs(orbit.max_abs_y - dh.amplitude * dy));
  EXPECT_LE(err_amp, bound(est.amplitude, dh.amplitude));
  std::printf("[den hartog] X0 %.6f: final %.2e (est %.2e), reversal times %.2e (est %.2e), "
              "positions %.2e, amplitude %.2e\n",
              dh.amplitude, err, est.final_state, err_t, est.event_time, err_q, err_amp);
}

TEST(ClosedForms, TwoStopShootingOrbit) {
  // Fig. 4 (beta_z = sqrt(0.2), Omega 0.7, xi 0.5, mu 0.4) on its line d = (0.4, 0.2)/|.|, and a
  // mu_s > mu_k variant: stuck at -+Z between breakaway (theta_b/Omega + k T/2) and stop
  // (+ tau_s), from the orbit's own state at t = 0.
  struct Case {
    double mu_s, mu_k;
  };
  for (const Case c : {Case{0.4, 0.4}, Case{0.45, 0.35}}) {
    const double bz = std::sqrt(0.2), dx = 0.4 / bz, dy = 0.2 / bz;
    const ref::OscillatorParameters p{bz, 0.7, 0.5, c.mu_k, c.mu_s};
    const auto ts = ref::two_stop(p);
    ASSERT_TRUE(ts.exists) << ts.reason;
    Scene s = line_scene(p.beta, p.Omega, p.xi, p.mu_s, p.mu_k, dx, dy);
    s.start = on_line(ref::two_stop_state(p, ts, 0.0), dx, dy);
    const double T = 2 * pi / p.Omega, t_end = 4 * T;
    ind::Options o;
    o.rtol = 1e-12;
    o.window_begin = t_end - T;
    const ind::Orbit orbit = ind::integrate(s, t_end, o);
    ASSERT_TRUE(orbit.ok) << orbit.message;
    const auto& est = orbit.error_estimate;
    const double Z = ts.stick_position;
    const double err =
        state_error(orbit.final_state, on_line(ref::two_stop_state(p, ts, t_end), dx, dy));
    EXPECT_LE(err, bound(est.final_state, Z));
    EXPECT_LE(est.final_state, 1e3 * o.rtol * t_end);
    EXPECT_TRUE(orbit.reversals.empty());
    // every stick interval: [stop, breakaway] at -+Z; the first may begin at 0, the last end at
    // t_end
    const double tb = ts.breakaway_phase / p.Omega, h = T / 2;
    double err_t = 0.0, err_q = 0.0;
    ASSERT_GE(orbit.stick_intervals.size(), 8u);
    for (const ind::StickInterval& st : orbit.stick_intervals) {
      const double k = std::round((st.end - tb) / h); // the breakaway that ends it
      if (st.end < t_end) err_t = std::max(err_t, std::abs(st.end - (tb + k * h)));
      if (st.begin > 0.0)
        err_t = std::max(err_t, std::abs(st.begin - (tb + (k - 1) * h + ts.slide_time)));
      const double z = std::fmod(std::abs(k), 2.0) == 0.0 ? -Z : Z;
      err_q = std::max({err_q, std::abs(st.x - z * dx), std::abs(st.y - z * dy)});
    }
    EXPECT_LE(err_t, bound(est.event_time, T));
    EXPECT_LE(err_q, bound(est.event_position, Z));
    const double err_amp =
        std::max(std::abs(orbit.max_abs_x - Z * dx), std::abs(orbit.max_abs_y - Z * dy));
    EXPECT_LE(err_amp, bound(est.amplitude, Z));
    std::printf("[two-stop mu_s %.2f mu_k %.2f] Z %.6f: final %.2e (est %.2e), event times %.2e "
                "(est %.2e), stick positions %.2e, amplitude %.2e\n",
                c.mu_s, c.mu_k, Z, err, est.final_state, err_t, est.event_time, err_q, err_amp);
  }
}

TEST(ClosedForms, FreeDecay) {
  // beta = 0 from rest at x0 > mu_s on the line (0.6, 0.8): the extremes of
  // reference::free_decay_extremes, one per half-period pi/omega_d, reversals until the last,
  // where the mass stays.
  struct Case {
    double x0, xi, mu_s, mu_k;
  };
  for (const Case c : {Case{5.0, 0.1, 0.4, 0.4}, Case{3.0, 0.5, 0.4, 0.3}}) {
    const double dx = 0.6, dy = 0.8;
    const auto ext = ref::free_decay_extremes(c.x0, c.xi, c.mu_k, c.mu_s);
    const double h = ref::free_decay_half_period(c.xi);
    Scene s = line_scene(0.0, 0.0, c.xi, c.mu_s, c.mu_k, dx, dy);
    s.start = {c.x0 * dx, c.x0 * dy, 0.0, 0.0};
    const double t_end = h * static_cast<double>(ext.size()) + 5.0;
    ind::Options o;
    o.rtol = 1e-12;
    const ind::Orbit orbit = ind::integrate(s, t_end, o);
    ASSERT_TRUE(orbit.ok) << orbit.message;
    const auto& est = orbit.error_estimate;
    // events: the breakaway at 0, then one per extreme: reversals, then the final stop
    ASSERT_EQ(orbit.events.size(), ext.size());
    double err_t = 0.0, err_q = 0.0;
    for (std::size_t n = 1; n < ext.size(); ++n) {
      const ind::Event& e = orbit.events[n];
      EXPECT_EQ(e.kind, n + 1 == ext.size() ? ind::EventKind::stop : ind::EventKind::reversal);
      err_t = std::max(err_t, std::abs(e.t - static_cast<double>(n) * h));
      err_q = std::max({err_q, std::abs(e.x - ext[n] * dx), std::abs(e.y - ext[n] * dy)});
    }
    EXPECT_LE(err_t, bound(est.event_time, t_end));
    EXPECT_LE(err_q, bound(est.event_position, c.x0));
    ASSERT_EQ(orbit.stick_intervals.size(), 1u);
    EXPECT_EQ(orbit.stick_intervals[0].end, t_end);
    EXPECT_LE(state_error(orbit.final_state, {ext.back() * dx, ext.back() * dy, 0.0, 0.0}),
              bound(est.final_state, c.x0));
    std::printf("[free decay x0 %.1f xi %.1f] %zu extremes: times %.2e (est %.2e), positions "
                "%.2e (est %.2e)\n",
                c.x0, c.xi, ext.size(), err_t, est.event_time, err_q, est.event_position);
  }
}

} // namespace
} // namespace coulomb2d
