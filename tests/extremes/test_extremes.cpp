// Numerical stability and physics at the extremes (issue 8): every model and method ends with a
// status, never NaN silently, and the physics at the extremes is checked, not just survival.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/solve.hpp"

using namespace coulomb2d;
constexpr double pi = std::numbers::pi;

namespace {

struct Config {
  Model model;
  Method method;
  const char* name;
};
const Config all_configs[] = {
    {Model::xia, Method::dopri5, "xia/dopri5"},
    {Model::xia, Method::rk4, "xia/rk4"},
    {Model::xia, Method::rosenbrock4, "xia/rosenbrock4"},
    {Model::xia_isotropic, Method::dopri5, "xia-isotropic/dopri5"},
    {Model::exact, Method::event, "exact/event"},
    {Model::exact, Method::moreau, "exact/moreau"},
};

Scene rotating(double beta, double Omega, double xi, double mu_s, double mu_k, const Config& c) {
  Scene s;
  s.system = System{.xi_x = xi, .xi_y = xi, .mu_k = mu_k, .mu_s = mu_s};
  s.forcing.x = AxisForcing::harmonic(beta, Omega, 0.0);
  s.forcing.y = AxisForcing::harmonic(beta, Omega, pi / 2);
  s.run.model = c.model;
  s.run.method = c.method;
  s.run.dt = 1e-2;
  s.run.periods = 3;
  return s;
}

void expect_finite(const Solution& sol, const char* name) {
  for (const Sample& x : sol.samples)
    for (double v : x.state) ASSERT_TRUE(std::isfinite(v)) << name << " t " << x.t;
}

} // namespace

TEST(Extremes, NoForcingStaysExactlyAtRest) {
  // beta = 0 from rest at the origin: F_in = 0, theta undetermined (Eq. 14), every force is 0.
  for (const Config& c : all_configs) {
    Scene s = rotating(0.0, 0.2, 0.5, 0.4, 0.4, c);
    const Solution sol = solve(s, {});
    ASSERT_TRUE(sol.ok()) << c.name << ": " << sol.message;
    for (const Sample& x : sol.samples)
      for (double v : x.state) ASSERT_EQ(v, 0.0) << c.name;
  }
}

TEST(Extremes, HugeFrictionNeverMoves) {
  // mu = 10 >> beta = 0.5 from rest: |F_in| = |F(t)| <= 0.71 < mu_s, the mass never moves
  // (exactly: the stuck branch gives zero acceleration in every model and method).
  for (const Config& c : all_configs) {
    Scene s = rotating(0.5, 0.2, 0.5, 10.0, 10.0, c);
    const Solution sol = solve(s, {});
    ASSERT_TRUE(sol.ok()) << c.name << ": " << sol.message;
    for (const Sample& x : sol.samples) {
      ASSERT_EQ(x.state[ix], 0.0) << c.name;
      ASSERT_EQ(x.state[iy], 0.0) << c.name;
    }
    EXPECT_EQ(analyse(s, sol).shape.orbit, "rest") << c.name;
  }
}

TEST(Extremes, NoFrictionIsTheLinearOscillator) {
  // mu = 0: every model is x'' + xi x' + x = F. Under the rotating force the steady orbit is the
  // circle of radius beta g. The run (12 periods of 2 pi / 1.3, xi = 1) leaves a transient of
  // exp(-0.5 * 58) ~ 3e-13. Tolerances: adaptive methods at their default rtol (1e-8 xia,
  // 1e-12 exact) -> 1e-6; rk4 at dt = 1e-2 has global error ~ dt^4 = 1e-8 -> 1e-6; Moreau-Jean
  // is first order: error ~ dt -> 2e-2 at dt = 1e-2.
  const double Omega = 1.3, xi = 1.0, beta = 0.5;
  const double g = 1.0 / std::sqrt(std::pow(1 - Omega * Omega, 2) + std::pow(xi * Omega, 2));
  for (const Config& c : all_configs) {
    Scene s = rotating(beta, Omega, xi, 0.0, 0.0, c);
    s.run.periods = 12;
    const Solution sol = solve(s, {});
    ASSERT_TRUE(sol.ok()) << c.name << ": " << sol.message;
    const Analysis an = analyse(s, sol);
    const double tol = c.method == Method::moreau ? 2e-2 : 1e-6;
    EXPECT_NEAR(an.max_abs_x, beta * g, tol) << c.name;
    EXPECT_NEAR(an.max_abs_y, beta * g, tol) << c.name;
  }
}

TEST(Extremes, UndampedResonanceGrowsWithoutBound) {
  // xi = 0, Omega = 1, mu < (pi/4) beta: per cycle the force puts in pi beta A and friction takes
  // 4 mu A, so dA = pi beta - 4 mu per cycle once the phase has locked (A grows linearly).
  // Over cycles 20..30 the exact solver must show this rate to 1% (the phase lock converges
  // like 1/A); the run is reported as not steady.
  const double beta = 0.5, mu = 0.2;
  Scene s;
  s.system = System{.xi_x = 0.0, .xi_y = 0.0, .mu_k = mu, .mu_s = mu};
  s.forcing.x = AxisForcing::harmonic(beta, 1.0, 0.0);
  s.run.model = Model::exact;
  auto amplitude_after = [&](double periods) {
    s.run.periods = periods;
    const Solution sol = solve(s, {});
    EXPECT_TRUE(sol.ok()) << sol.message;
    const Analysis an = analyse(s, sol);
    EXPECT_FALSE(an.steady);
    return an.max_abs_x;
  };
  const double rate = (amplitude_after(30) - amplitude_after(20)) / 10;
  EXPECT_NEAR(rate, pi * beta - 4 * mu, 0.01 * (pi * beta - 4 * mu));
  // Above the threshold mu > (pi/4) beta the amplitude stays bounded: steady.
  s.system = System{.xi_x = 0.0, .xi_y = 0.0, .mu_k = 0.45, .mu_s = 0.45};
  s.run.periods = 30;
  const Solution sol = solve(s, {});
  const Analysis an = analyse(s, sol);
  EXPECT_LT(an.max_abs_x, 10.0);
}

TEST(Extremes, StaticTenTimesKineticKeepsTheFrictionLaw) {
  // mu_s = 10 mu_k: the exact solvers keep |F_mu| <= mu_s always and |F_mu| = mu_k while
  // sliding (to round-off: 1e-12).
  for (const Config& c : all_configs) {
    if (c.model != Model::exact) continue;
    Scene s = rotating(0.5, 0.2, 0.5, 0.4, 0.04, c);
    s.forcing.y = AxisForcing::harmonic(0.3, 0.3, 0.0);
    s.run.periods = 2;
    const Solution sol = solve(s, {});
    ASSERT_TRUE(sol.ok()) << c.name << ": " << sol.message;
    int sliding = 0;
    for (const Sample& x : sol.samples) {
      const double F = norm(x.friction);
      ASSERT_LE(F, 0.4 * (1 + 1e-12)) << c.name << " t " << x.t;
      if (x.mode == Mode::slip && norm(velocity(x.state)) > 0) {
        ++sliding;
        ASSERT_NEAR(F, 0.04, 1e-12) << c.name << " t " << x.t;
      }
    }
    EXPECT_GT(sliding, 10) << c.name;
  }
}

TEST(Extremes, HugeAlphaEndsWithAStatus) {
  // alpha = 1e9: the sech transition is ~1e-9 wide in velocity. Explicit methods may exhaust
  // their step budget; whatever happens, the run ends with a status and a finite state.
  for (const Config& c : all_configs) {
    if (c.model == Model::exact) continue;
    Scene s = rotating(0.5, 0.2, 1.0, 0.4, 0.4, c);
    s.run.alpha = 1e9;
    s.run.periods = 1;
    s.run.max_steps = 200'000;
    const Solution sol = solve(s, {});
    EXPECT_TRUE(sol.status == Status::finished || sol.status == Status::step_budget ||
                sol.status == Status::step_underflow)
        << c.name << " " << to_string(sol.status);
    if (!sol.ok()) {
      EXPECT_FALSE(sol.message.empty());
    }
    expect_finite(sol, c.name);
  }
}

TEST(Extremes, LargeFixedStepsNeverGiveSilentNaN) {
  // dt = 1 and 3 (beyond rk4's stability limit ~2.8 for the undamped oscillator): the run either
  // finishes finite or reports non_finite; Moreau-Jean (implicit) stays finite.
  for (double dt : {1.0, 3.0})
    for (const Config& c : all_configs) {
      if (c.method != Method::rk4 && c.method != Method::moreau) continue;
      Scene s = rotating(0.5, 0.2, 0.0, 0.1, 0.1, c);
      s.run.dt = dt;
      s.run.periods = 20;
      const Solution sol = solve(s, {});
      if (sol.ok()) {
        expect_finite(sol, c.name);
      } else {
        EXPECT_EQ(sol.status, Status::non_finite) << c.name;
      }
      if (c.method == Method::moreau) {
        EXPECT_TRUE(sol.ok()) << c.name << " dt " << dt;
      }
    }
}

TEST(Extremes, HighAndLowFrequencies) {
  // Omega = 50 (displacements ~ beta / Omega^2 = 2e-4: the friction and the inertia dominate)
  // and Omega = 1e-3 (quasi-static: the mass follows F - mu_k with long sticks). Survival
  // checks: every method finishes with a finite state.
  for (double Omega : {1e-3, 50.0})
    for (const Config& c : all_configs) {
      Scene s = rotating(0.5, Omega, 0.5, 0.4, 0.4, c);
      s.run.periods = Omega < 1 ? 0.05 : 3;
      s.run.dt = 1e-3;
      const Solution sol = solve(s, {});
      EXPECT_TRUE(sol.ok()) << c.name << " Omega " << Omega << ": " << sol.message;
      expect_finite(sol, c.name);
    }
}
