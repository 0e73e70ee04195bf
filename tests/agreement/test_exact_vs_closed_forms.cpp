// The exact solver against the closed forms of reference/ (issue 4, "Checks"): Den Hartog's
// non-stop amplitude and phase on a grid on both sides of his boundary, stops where it does not
// exist, and the two-stop shooting solution where that orbit exists.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/two_stop.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

using namespace coulomb2d;
namespace ref = coulomb2d::reference;
constexpr double pi = std::numbers::pi;

namespace {

// The 1-D scene x'' + xi x' + x + mu sgn(x') = beta cos(Omega t), run long enough that the
// transient, which decays at least like exp(-xi t / 2) between switches, is below 1e-12 of the
// amplitude: t = 2 ln(1e13) / xi, rounded up to whole periods.
Scene line(double beta, double Omega, double xi, double mu) {
  Scene s;
  s.system = System{.xi_x = xi, .xi_y = xi, .mu_k = mu, .mu_s = mu};
  s.forcing.x = AxisForcing::harmonic(beta, Omega, 0.0);
  s.run.model = Model::exact;
  const double T = 2 * pi / Omega;
  s.run.periods = std::ceil(2 * std::log(1e13) / xi / T) + 2;
  return s;
}

struct Steady {
  double amplitude, phase;
  Analysis an;
  Solution sol;
};

// Amplitude and lag of the displacement maximum behind the force maximum over the last period.
Steady steady(const Scene& s) {
  SolveOptions o;
  const double T = *statistics_period(s);
  o.record_from = run_duration(s) - 2 * T;
  Steady r{0, 0, {}, solve(s, o)};
  r.an = analyse(s, r.sol);
  r.amplitude = r.an.max_abs_x;
  // The time of the maximum: the zero of x' with x > 0 in the last period (bisection on the
  // dense output; the velocity decreases through zero there).
  const double t1 = r.sol.t_end, t0 = t1 - T;
  const int n = 4096;
  double best = -1e300, tb = t0;
  for (int j = 0; j <= n; ++j) {
    const double t = t0 + T * j / n, x = interpolate(r.sol, t)[ix];
    if (x > best) best = x, tb = t;
  }
  double a = std::max(t0, tb - T / n), b = std::min(t1, tb + T / n);
  for (int k = 0; k < 200 && b - a > 1e-15 * t1; ++k) {
    const double m = 0.5 * (a + b);
    (interpolate(r.sol, m)[ivx] > 0 ? a : b) = m;
  }
  const double Omega = s.forcing.x.harmonics()[0].Omega;
  r.phase = std::fmod(Omega * 0.5 * (a + b), 2 * pi);
  return r;
}

} // namespace

TEST(ExactVsDenHartog, GridOnBothSidesOfTheBoundary) {
  // 60 points: xi in {0.1, 0.5, 1}, Omega in {0.6, 0.8, 1.0, 1.3, 2.0}, mu/beta at 0.3, 0.7, 0.95
  // and 1.05, 1.3 of the boundary ratio. Where the non-stop motion exists the exact solver's
  // steady amplitude and phase agree with Den Hartog's closed form to 1e-9 (the floor;
  // the solver's slides are closed form and its events are located to ~1e-13, the transient is
  // below 1e-12). Where it does not exist the exact solver shows stops.
  int exists = 0, not_exists = 0;
  for (double xi : {0.1, 0.5, 1.0})
    for (double Omega : {0.6, 0.8, 1.0, 1.3, 2.0}) {
      const double r_b = ref::den_hartog_boundary(Omega, xi);
      for (double f : {0.3, 0.7, 0.95, 1.05, 1.3}) {
        const double beta = 1.0, mu = f * r_b * beta;
        const ref::DenHartog dh = ref::den_hartog({beta, Omega, xi, mu, mu});
        const Steady st = steady(line(beta, Omega, xi, mu));
        ASSERT_TRUE(st.sol.ok()) << st.sol.message;
        EXPECT_EQ(st.sol.solver, "exact/analytic-1d");
        if (dh.exists) {
          ++exists;
          EXPECT_NEAR(st.amplitude, dh.amplitude, 1e-9)
              << "xi " << xi << " Omega " << Omega << " mu " << mu;
          const double dphase = std::remainder(st.phase - dh.phase, 2 * pi);
          EXPECT_NEAR(dphase, 0.0, 1e-9) << "xi " << xi << " Omega " << Omega << " mu " << mu;
          EXPECT_EQ(st.an.stops_per_period, 0.0);
        } else {
          ++not_exists;
          EXPECT_GT(st.an.stick_fraction, 0.0)
              << "no stops where Den Hartog fails (" << ref::to_string(dh.failed_condition)
              << "): xi " << xi << " Omega " << Omega << " mu " << mu;
        }
      }
      // 2 more points per (xi, Omega) just around the boundary itself.
      for (double f : {0.999, 1.001}) {
        const double mu = f * r_b;
        const ref::DenHartog dh = ref::den_hartog({1.0, Omega, xi, mu, mu});
        EXPECT_EQ(dh.exists, f < 1.0);
      }
    }
  std::printf("grid: %d points with the non-stop motion, %d without\n", exists, not_exists);
  EXPECT_GE(exists + not_exists, 50);
  EXPECT_GE(exists, 20);
  EXPECT_GE(not_exists, 20);
}

TEST(ExactVsTwoStop, Fig4LineAndOthers) {
  // Where the symmetric two-stop orbit exists, the exact solver settles on it: the stick
  // position and the stick fraction agree with the shooting solution to 1e-9. Fig. 4's line:
  // beta_z = sqrt(0.4^2 + 0.2^2), Omega 0.7, xi 0.5, mu 0.4.
  struct P {
    double beta, Omega, xi, mu;
  };
  for (P p : {P{std::sqrt(0.2), 0.7, 0.5, 0.4}, P{1.0, 0.5, 0.5, 0.3}, P{0.8, 0.4, 1.0, 0.5}}) {
    const ref::TwoStop ts = ref::two_stop({p.beta, p.Omega, p.xi, p.mu, p.mu});
    ASSERT_TRUE(ts.exists) << ts.reason;
    const Steady st = steady(line(p.beta, p.Omega, p.xi, p.mu));
    ASSERT_TRUE(st.sol.ok());
    EXPECT_NEAR(st.an.stick_fraction, ts.stick_fraction, 1e-9) << "beta " << p.beta;
    EXPECT_NEAR(st.amplitude, ts.stick_position, 1e-9) << "beta " << p.beta;
    EXPECT_EQ(st.an.stops_per_period, 2.0);
  }
}
