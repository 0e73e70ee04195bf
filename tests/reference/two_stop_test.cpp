// The symmetric two-stop orbit against an independent event-driven re-simulation (self-written
// RK4 slides, sampled-and-bisected breakaways) over a whole period, and against Den Hartog at the
// boundary where the stops are born.
#include "coulomb2d/reference/two_stop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "rk4.hpp"

namespace cr = coulomb2d::reference;
using cr::test::Slide1d;
constexpr double pi = std::numbers::pi;

namespace {

struct Event {
  double t;
  double x;
  bool stop; // true: slide -> stick, false: stick -> slide
};

// The exact 1-D stick-slip law (docs/physics.md), from a breakaway at (x0, t0) in direction sigma,
// until t_end: RK4 slides (dt) landed on x' = 0 by Newton steps, then stick while
// |beta cos(Omega t) - x| < mu_s, the breakaway sampled every dt and bisected to 1e-15.
std::vector<Event> simulate(const cr::OscillatorParameters& p, double t0, double x0, double sigma,
                            double t_end, double dt) {
  std::vector<Event> events;
  double t = t0, x = x0;
  while (t < t_end) {
    // Slide: local time from t, forcing phase Omega t.
    const Slide1d s{p.beta, p.Omega, p.xi, p.mu_k, sigma, p.Omega * t};
    const auto stop = s.to_next_stop({x, 0.0}, dt, t_end - t + 10.0);
    t += stop[0];
    x = stop[1];
    events.push_back({t, x, true});
    const auto F = [&](double tt) { return p.beta * std::cos(p.Omega * tt) - x; };
    if (std::abs(F(t)) > p.mu_s) return events; // no stick: not a two-stop orbit
    double a = t;
    while (std::abs(F(a + dt)) < p.mu_s) a += dt;
    double b = a + dt;
    for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
      const double m = 0.5 * (a + b);
      (std::abs(F(m)) < p.mu_s ? a : b) = m;
    }
    t = b;
    sigma = F(t) > 0 ? 1.0 : -1.0;
    events.push_back({t, x, false});
  }
  return events;
}

const cr::OscillatorParameters cases[] = {
    {1.0, 0.5, 0.5, 0.3, 0.3},            // the contract's example
    {std::sqrt(0.2), 0.7, 0.5, 0.4, 0.4}, // Fig. 4 as the 1-D oscillator along beta
    {1.0, 0.7, 0.5, 0.5, 0.7},            // mu_s > mu_k
    {1.0, 2.0, 0.5, 0.6, 0.6},            // above resonance
    {1.0, 1.0, 0.0, 0.9, 0.9},            // undamped resonance (secular slide)
};

} // namespace

TEST(TwoStop, ReSimulationReturnsToItsStartAfterAPeriod) {
  // RK4 at dt = 1e-3 has a global error ~1e-12 over a slide (measured on Den Hartog's half
  // period: 2e-11 at dt ~ 9e-3); event times land to ~1e-13. Events agree to 1e-9.
  for (const auto& p : cases) {
    const cr::TwoStop o = cr::two_stop(p);
    ASSERT_TRUE(o.exists) << p.beta << " " << p.Omega << " " << o.reason;
    EXPECT_GT(o.stick_fraction, 0.0);
    EXPECT_LT(o.stick_fraction, 1.0);
    const double T = 2 * pi / p.Omega, h = T / 2;
    const double tb = o.breakaway_phase / p.Omega;
    const auto ev = simulate(p, tb, -o.stick_position, 1.0, tb + T - 1e-6, 1e-3);
    ASSERT_EQ(ev.size(), 4u) << "stop, breakaway, stop, breakaway in one period";
    const double Z = o.stick_position, ts = o.slide_time;
    const double expected_t[] = {tb + ts, tb + h, tb + h + ts, tb + T};
    const double expected_x[] = {Z, Z, -Z, -Z};
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(ev[i].stop, i % 2 == 0);
      EXPECT_NEAR(ev[i].t, expected_t[i], 1e-9) << "event " << i << " Omega=" << p.Omega;
      EXPECT_NEAR(ev[i].x, expected_x[i], 1e-9) << "event " << i << " Omega=" << p.Omega;
    }
  }
}

TEST(TwoStop, StateFunctionIsThePiecewiseOrbit) {
  // two_stop_state against itself: x(t + T/2) = -x(t), period T; stuck at +-Z; the forward slide
  // ends at (Z, 0). Round-off of phases only: 1e-12.
  const cr::OscillatorParameters p = cases[1];
  const cr::TwoStop o = cr::two_stop(p);
  ASSERT_TRUE(o.exists);
  const double T = 2 * pi / p.Omega, tb = o.breakaway_phase / p.Omega;
  for (double t = 0; t < T; t += T / 41) {
    const auto a = cr::two_stop_state(p, o, t), b = cr::two_stop_state(p, o, t + T / 2),
               c = cr::two_stop_state(p, o, t + 2 * T);
    EXPECT_NEAR(a[0], -b[0], 1e-12);
    EXPECT_NEAR(a[1], -b[1], 1e-12);
    EXPECT_NEAR(a[0], c[0], 1e-12);
    EXPECT_NEAR(a[1], c[1], 1e-12);
  }
  const auto end = cr::two_stop_state(p, o, tb + o.slide_time * (1 - 1e-15));
  EXPECT_NEAR(end[0], o.stick_position, 1e-12);
  EXPECT_NEAR(end[1], 0.0, 1e-12);
  const auto stuck = cr::two_stop_state(p, o, tb - 1e-3);
  EXPECT_EQ(stuck[0], -o.stick_position);
  EXPECT_EQ(stuck[1], 0.0);
}

TEST(TwoStop, Figure4HasATwoStopOrbit) {
  // Fig. 4: beta_z = sqrt(0.4^2 + 0.2^2), Omega 0.7, xi 0.5, mu 0.4: mu/beta = 0.894 is far above
  // Den Hartog's boundary 0.414, and a symmetric two-stop orbit exists (re-simulated above).
  const cr::OscillatorParameters p{std::hypot(0.4, 0.2), 0.7, 0.5, 0.4, 0.4};
  EXPECT_FALSE(cr::den_hartog(p).exists);
  const cr::TwoStop o = cr::two_stop(p);
  ASSERT_TRUE(o.exists) << o.reason;
  // Measured values (the re-simulation test checks them independently to 1e-9).
  EXPECT_NEAR(o.stick_position, 0.024786816525, 1e-9);
  EXPECT_NEAR(o.stick_fraction, 0.553364233157, 1e-9);
}

TEST(TwoStop, BornFromDenHartogAtTheBoundary) {
  // Just above Den Hartog's boundary (where condition (3) binds) the stick is short and the stick
  // position is Den Hartog's amplitude: with r - r_b = 1e-5, f and Z - X0 are O(1e-5)..O(1e-4)
  // (measured f = 4.7e-3 at r - r_b = 5.8e-3): bound them by 1e-3.
  const double Omega = 0.7, xi = 0.5;
  const double rb = cr::den_hartog_boundary(Omega, xi);
  const double r = rb + 1e-5;
  const cr::TwoStop o = cr::two_stop({1.0, Omega, xi, r, r});
  ASSERT_TRUE(o.exists) << o.reason;
  EXPECT_LT(o.stick_fraction, 1e-3);
  EXPECT_NEAR(o.stick_position, cr::den_hartog({1.0, Omega, xi, rb, rb}).amplitude, 1e-3);
}

TEST(TwoStop, AbsentWhereNoStickLasts) {
  // Below the boundary the motion has no stops: no admissible two-stop orbit.
  const cr::TwoStop o = cr::two_stop({1.0, 0.7, 0.5, 0.3, 0.3});
  EXPECT_FALSE(o.exists);
  EXPECT_FALSE(o.reason.empty());
  EXPECT_FALSE(cr::two_stop({0.0, 0.7, 0.5, 0.3, 0.3}).exists);  // unforced: permanent rest
  EXPECT_FALSE(cr::two_stop({1.0, -0.7, 0.5, 0.3, 0.3}).exists); // invalid Omega: reason
}
