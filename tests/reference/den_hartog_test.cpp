// Den Hartog's non-stop solution against independent computations: a self-written RK4 over the
// half-period, the explicit formulas of docs/physics.md, the linear and undamped limits.
#include "coulomb2d/reference/den_hartog.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coulomb2d/reference/linear_flow.hpp"
#include "rk4.hpp"

namespace cr = coulomb2d::reference;
using cr::test::Slide1d;
using cr::test::Y;
constexpr double pi = std::numbers::pi;

namespace {

// exp(A tau) by scaling and squaring of a 30-term Taylor series: independent of the closed form.
cr::Mat2 expm_series(double xi, double tau) {
  int k = 0;
  double s = tau;
  while (std::abs(s) * (1.0 + xi) > 0.25) {
    s *= 0.5;
    ++k;
  }
  const cr::Mat2 A{0.0, s, -s, -xi * s};
  cr::Mat2 E{1.0, 0.0, 0.0, 1.0}, term{1.0, 0.0, 0.0, 1.0};
  const auto mul = [](const cr::Mat2& a, const cr::Mat2& b) {
    return cr::Mat2{a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2],
                    a[2] * b[1] + a[3] * b[3]};
  };
  for (int n = 1; n < 30; ++n) {
    term = mul(term, A);
    for (double& t : term) t /= n;
    for (int i = 0; i < 4; ++i) E[static_cast<std::size_t>(i)] += term[static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < k; ++i) E = mul(E, E);
  return E;
}

const cr::OscillatorParameters existing[] = {
    {1.0, 1.3, 0.2, 0.3, 0.3},  // the contract's example
    {1.0, 0.7, 0.5, 0.3, 0.3},  // below the boundary 0.4142
    {1.0, 2.0, 2.5, 0.1, 0.1},  // overdamped
    {1.0, 2.0, 2.0, 0.2, 0.2},  // critically damped
    {1.0, 1.5, 0.0, 0.3, 0.3},  // undamped
    {1.0, 0.9, 1.0, 0.2, 0.25}, // mu_s > mu_k
    {2.0, 3.0, 0.1, 0.8, 0.8},  // beta != 1
};

} // namespace

TEST(TransitionMatrix, MatchesTaylorSeriesInAllDampingCases) {
  // Both are accurate to a few ulp of the entries (<= ~1, the series adds < 60 rounded terms and
  // squares at most ~8 times): 1e-13 absolute.
  for (const double xi : {0.0, 0.5, 1.0, 1.999, 2.0 - 1e-9, 2.0, 2.0 + 1e-9, 2.001, 3.0, 10.0})
    for (const double tau : {0.0, 1e-3, 0.5, 1.0, 4.0, 10.0}) {
      const auto a = cr::transition_matrix(xi, tau);
      const auto b = expm_series(xi, tau);
      for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(a[i], b[i], 1e-13) << "xi=" << xi << " tau=" << tau << " entry " << i;
    }
}

TEST(DenHartog, CoefficientsMatchExplicitFormulas) {
  // docs/physics.md: a1 = (E^2 - 1 + 2 zeta E S/w)/D, a2 = -2 E S/(w D), D = 1 + 2 E C + E^2, zeta
  // < 1. Same arithmetic up to the order of operations: 1e-13 relative.
  for (const double xi : {0.1, 0.5, 1.0, 1.9})
    for (const double Omega : {0.45, 0.7, 1.0, 1.3, 3.0}) {
      const double zeta = xi / 2, w = std::sqrt(1 - zeta * zeta), h = pi / Omega;
      const double E = std::exp(-zeta * h), C = std::cos(w * h), S = std::sin(w * h);
      const double D = 1 + 2 * E * C + E * E;
      const double a1 = (E * E - 1 + 2 * zeta * E * S / w) / D, a2 = -2 * E * S / (w * D);
      const auto a = cr::den_hartog_coefficients(Omega, xi);
      EXPECT_NEAR(a[0], a1, 1e-13 * (1 + std::abs(a1))) << xi << " " << Omega;
      EXPECT_NEAR(a[1], a2, 1e-13 * (1 + std::abs(a2))) << xi << " " << Omega;
    }
  // xi = 0: a1 = 0, a2 = -tan(pi/(2 Omega)) (round-off of cos/sin of pi/Omega: 1e-14).
  for (const double Omega : {0.6, 0.9, 1.1, 1.5, 2.0, 3.0}) {
    const auto a = cr::den_hartog_coefficients(Omega, 0.0);
    EXPECT_NEAR(a[0], 0.0, 1e-14);
    EXPECT_NEAR(a[1], -std::tan(pi / (2 * Omega)), 1e-14 * (1 + std::abs(a[1])));
  }
}

TEST(DenHartog, HalfPeriodSlideReachesPlusX0WithRk4) {
  // RK4 with 500 and 1000 steps from (-X0, 0) at forcing phase phi_min: the truncation error
  // (~1e-11) dominates round-off (~1e-15), and Richardson's estimate |y_500 - y_1000| 16/15 of the
  // 500-step error was measured within 0.2 % of the true error: allow 1.5 times it plus 1e-14.
  for (const auto& p : existing) {
    const cr::DenHartog d = cr::den_hartog(p);
    ASSERT_TRUE(d.exists) << p.Omega << " " << p.xi << " " << cr::to_string(d.failed_condition);
    const double h = pi / p.Omega;
    const Slide1d s{p.beta, p.Omega, p.xi, p.mu_k, 1.0, d.phi_min};
    double min_v_interior = INFINITY;
    const Y y1 = s.integrate({-d.amplitude, 0.0}, h, 500);
    const Y y2 = s.integrate({-d.amplitude, 0.0}, h, 1000, [&](double t, const Y& y) {
      if (t < h * (1 - 1e-3)) min_v_interior = std::min(min_v_interior, y[1]);
    });
    const double estimate = cr::test::distance(y1, y2) * 16.0 / 15.0;
    EXPECT_LE(cr::test::distance(y1, {d.amplitude, 0.0}), 1.5 * estimate + 1e-14)
        << "Omega=" << p.Omega << " xi=" << p.xi;
    EXPECT_GT(min_v_interior, 0.0) << "condition (2) seen by RK4";
    // Condition (3): input force at the turning point reaches mu_s.
    EXPECT_GE(p.beta * std::cos(d.phi_min) + d.amplitude, p.mu_s);
  }
}

TEST(DenHartog, StateIsSymmetricPeriodicAndMatchesTheSlide) {
  // Closed form against itself at shifted times: only round-off of phases (t <= 30): 1e-12.
  const cr::OscillatorParameters p{1.0, 1.3, 0.2, 0.3, 0.3};
  const cr::DenHartog d = cr::den_hartog(p);
  const double T = 2 * pi / p.Omega;
  for (double t = 0.0; t < T; t += T / 37) {
    const auto a = cr::den_hartog_state(p, d, t);
    const auto b = cr::den_hartog_state(p, d, t + T / 2);
    const auto c = cr::den_hartog_state(p, d, t + 3 * T);
    EXPECT_NEAR(a[0], -b[0], 1e-12);
    EXPECT_NEAR(a[1], -b[1], 1e-12);
    EXPECT_NEAR(a[0], c[0], 1e-12);
    EXPECT_NEAR(a[1], c[1], 1e-12);
  }
  const double t_min = d.phi_min / p.Omega;
  const auto lo = cr::den_hartog_state(p, d, t_min);
  EXPECT_NEAR(lo[0], -d.amplitude, 1e-12);
  EXPECT_NEAR(lo[1], 0.0, 1e-12);
  // Continuity at the turning point t_min + T/2 (forward slide end vs mirrored start): 1e-12.
  const auto before = cr::den_hartog_state(p, d, t_min + T / 2 - 1e-9);
  const auto after = cr::den_hartog_state(p, d, t_min + T / 2 + 1e-9);
  EXPECT_NEAR(before[0], d.amplitude, 1e-8);
  EXPECT_NEAR(after[0], d.amplitude, 1e-8);
  // psi is the lag of the maximum behind the force maximum: the maximum is at Omega t = psi.
  const auto top = cr::den_hartog_state(p, d, d.phase / p.Omega);
  EXPECT_NEAR(top[0], d.amplitude, 1e-12);
  EXPECT_NEAR(top[1], 0.0, 1e-12);
}

TEST(DenHartog, LinearLimitMuToZero) {
  for (const double xi : {0.0, 0.2, 1.0, 3.0})
    for (const double Omega : {0.5, 0.8, 1.3, 2.5}) {
      const auto lin = cr::linear_response(Omega, xi);
      const double g = 1 / std::sqrt(std::pow(1 - Omega * Omega, 2) + std::pow(xi * Omega, 2));
      // mu = 0 exactly: X0 = beta g, psi = delta (round-off: 1e-14).
      const cr::DenHartog d0 = cr::den_hartog({0.7, Omega, xi, 0.0, 0.0});
      EXPECT_NEAR(d0.amplitude, 0.7 * g, 1e-14 * g);
      EXPECT_NEAR(d0.phase, lin.lag, 1e-14);
      // mu = 1e-7: X0 - beta g = mu a1 + O(mu^2): the remainder is <= (mu a2/Omega)^2/(beta g).
      const double mu = 1e-7;
      const cr::DenHartog d = cr::den_hartog({0.7, Omega, xi, mu, mu});
      const double rem = std::pow(mu * d.a2 / Omega, 2) / (0.7 * g);
      EXPECT_NEAR(d.amplitude, 0.7 * g + mu * d.a1, rem + 1e-15) << xi << " " << Omega;
    }
}

TEST(DenHartog, UndampedFormula) {
  // X0 = sqrt(beta^2 V^2 - mu^2 U^2), V = 1/(1 - Omega^2), U = sin(pi/Omega)/(Omega(1 +
  // cos(pi/Omega))). Two algebraically equal forms evaluated in double: 1e-12 relative.
  for (const double Omega : {0.6, 0.8, 0.9, 1.1, 1.3, 2.0, 3.0})
    for (const double mu : {0.05, 0.2, 0.4}) {
      const double beta = 1.0;
      const double V = 1 / (1 - Omega * Omega);
      const double U = std::sin(pi / Omega) / (Omega * (1 + std::cos(pi / Omega)));
      const double rad = beta * beta * V * V - mu * mu * U * U;
      const cr::DenHartog d = cr::den_hartog({beta, Omega, 0.0, mu, mu});
      if (rad < 0) {
        EXPECT_TRUE(std::isnan(d.amplitude));
        EXPECT_EQ(d.failed_condition, cr::DenHartogFailure::root);
      } else {
        EXPECT_NEAR(d.amplitude, std::sqrt(rad), 1e-12 * std::sqrt(rad)) << Omega << " " << mu;
      }
    }
}

TEST(DenHartog, UndampedResonanceUnboundedExactlyBelowPiOver4) {
  // Near Omega = 1 + eps: U ~ 2/(pi eps), V ~ -1/(2 eps), so X0 |eps| -> sqrt(beta^2/4 - 4
  // mu^2/pi^2) with a relative correction O(eps): checked to 10 |eps| (the O(eps) coefficient is
  // ~1).
  const double beta = 1.0;
  for (const double r : {0.5, 0.7, 0.78}) {
    const double limit = std::sqrt(beta * beta / 4 - 4 * r * r / (pi * pi));
    for (const double eps : {1e-4, -1e-4, 1e-5, -1e-5, 1e-6}) {
      const cr::DenHartog d = cr::den_hartog({beta, 1 + eps, 0.0, r * beta, r * beta});
      ASSERT_TRUE(std::isfinite(d.amplitude)) << r << " " << eps;
      EXPECT_NEAR(d.amplitude * std::abs(eps) / limit, 1.0, 10 * std::abs(eps) / limit)
          << "r=" << r << " eps=" << eps;
    }
    const cr::DenHartog at = cr::den_hartog({beta, 1.0, 0.0, r * beta, r * beta});
    EXPECT_FALSE(at.exists);
    EXPECT_EQ(at.failed_condition, cr::DenHartogFailure::root);
    EXPECT_TRUE(std::isinf(at.amplitude));
  }
  // Above pi/4 the root is imaginary near Omega = 1: bounded (no non-stop motion), never NaN-crash.
  for (const double r : {0.79, 0.9})
    for (const double Omega : {1 - 1e-3, 1 - 1e-6, 1.0, 1 + 1e-6, 1 + 1e-3}) {
      const cr::DenHartog d = cr::den_hartog({beta, Omega, 0.0, r, r});
      EXPECT_FALSE(d.exists);
      EXPECT_EQ(d.failed_condition, cr::DenHartogFailure::root) << r << " " << Omega;
      EXPECT_TRUE(std::isnan(d.amplitude));
    }
}

TEST(DenHartog, SingularDReportsRootFailure) {
  // xi = 0, Omega = 1/3, 1/5: Phi(h) = -I, D = 0: no non-stop motion for mu > 0.
  for (const double Omega : {1.0 / 3.0, 0.2}) {
    const cr::DenHartog d = cr::den_hartog({1.0, Omega, 0.0, 0.1, 0.1});
    EXPECT_FALSE(d.exists);
    EXPECT_EQ(d.failed_condition, cr::DenHartogFailure::root);
  }
}

TEST(DenHartog, ContinuousThroughCriticalDamping) {
  // X0 is smooth in xi: across xi = 2 +- 1e-9 it changes by |dX0/dxi| 2e-9 < 1e-8.
  const cr::DenHartog a = cr::den_hartog({1.0, 1.5, 2.0 - 1e-9, 0.1, 0.1});
  const cr::DenHartog b = cr::den_hartog({1.0, 1.5, 2.0, 0.1, 0.1});
  const cr::DenHartog c = cr::den_hartog({1.0, 1.5, 2.0 + 1e-9, 0.1, 0.1});
  EXPECT_NEAR(a.amplitude, b.amplitude, 1e-8);
  EXPECT_NEAR(c.amplitude, b.amplitude, 1e-8);
  EXPECT_NEAR(a.phase, b.phase, 1e-8);
}

TEST(DenHartog, FailedConditionsAreRealStops) {
  // Above the boundary the closed form still returns a number, but RK4 from its start shows the
  // velocity turning negative inside the half-period: condition (2) is a real sign change.
  const auto min_velocity = [](const cr::OscillatorParameters& p, const cr::DenHartog& d) {
    const Slide1d s{p.beta, p.Omega, p.xi, p.mu_k, 1.0, d.phi_min};
    double vmin = INFINITY;
    const double h = pi / p.Omega;
    s.integrate({-d.amplitude, 0.0}, h, 4000, [&](double t, const Y& y) {
      if (t < h * (1 - 1e-3)) vmin = std::min(vmin, y[1]);
    });
    return vmin;
  };
  // Omega 0.7, xi 0.5, boundary 0.41425: a stop at the turning point (x'' < 0 at the start).
  const cr::OscillatorParameters above{1.0, 0.7, 0.5, 0.43, 0.43};
  const cr::DenHartog d = cr::den_hartog(above);
  EXPECT_EQ(d.failed_condition, cr::DenHartogFailure::velocity_sign);
  EXPECT_FALSE(d.turning_ok);
  EXPECT_LT(d.turning_force, above.mu_s);
  EXPECT_LT(min_velocity(above, d), 0.0);
  // xi = 0, Omega = 0.4: the boundary 0.1439 lies below the turning-point bound 0.1769; at 0.16
  // the turning point is fine but x' dips below zero inside the half-period.
  const cr::OscillatorParameters dip{1.0, 0.4, 0.0, 0.16, 0.16};
  const cr::DenHartog e = cr::den_hartog(dip);
  EXPECT_EQ(e.failed_condition, cr::DenHartogFailure::velocity_sign);
  EXPECT_TRUE(e.turning_ok);
  EXPECT_LT(min_velocity(dip, e), 0.0);
  // mu_s > mu_k: the motion sticks at the turning point although x' would keep its sign.
  const cr::DenHartog base = cr::den_hartog({1.0, 1.3, 0.2, 0.3, 0.3});
  const cr::DenHartog sticky = cr::den_hartog({1.0, 1.3, 0.2, 0.3, base.turning_force + 0.01});
  EXPECT_EQ(sticky.failed_condition, cr::DenHartogFailure::turning_point);
  EXPECT_DOUBLE_EQ(sticky.amplitude, base.amplitude);
  EXPECT_TRUE(cr::den_hartog({1.0, 1.3, 0.2, 0.3, base.turning_force - 0.01}).exists);
}

TEST(DenHartog, FailureNames) {
  EXPECT_EQ(cr::to_string(cr::DenHartogFailure::none), "none");
  EXPECT_EQ(cr::to_string(cr::DenHartogFailure::root), "root");
  EXPECT_EQ(cr::to_string(cr::DenHartogFailure::velocity_sign), "velocity_sign");
  EXPECT_EQ(cr::to_string(cr::DenHartogFailure::turning_point), "turning_point");
}
