// Numerical stability and physics at the extremes (issue 8): every model and method ends with a
// status, never NaN silently, and the physics at the extremes is checked, not just survival.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {
// F(t) summed here from the harmonic terms (not the solver's Forcing::value).
Vec2 forcing_sum(const Scene& s, double t) {
  Vec2 F;
  for (const Harmonic& h : s.forcing.x.harmonics()) F.x += h.beta * std::cos(h.Omega * t + h.phi);
  for (const Harmonic& h : s.forcing.y.harmonics()) F.y += h.beta * std::cos(h.Omega * t + h.phi);
  return F;
}
// The scene restarted at t0 from `x`, for `d`: harmonic phases shifted by Omega t0.
Scene restart(Scene s, double t0, const State& x, double d) {
  auto shift = [&](const AxisForcing& a) {
    std::vector<Harmonic> hs = a.harmonics();
    for (Harmonic& h : hs) h.phi = std::fmod(h.phi + h.Omega * t0, 2 * pi);
    return AxisForcing(hs);
  };
  s.forcing.x = shift(s.forcing.x);
  s.forcing.y = shift(s.forcing.y);
  s.start = x;
  s.run.duration = d;
  s.run.period = d;
  return s;
}
} // namespace

TEST(Extremes, StaticTenTimesKineticKeepsTheFrictionLaw) {
  // mu_s = 10 mu_k: the exact solvers obey the law, read from the motion they produce (not from
  // the friction they record): F_mu = F_in - x'' (Eqs. 10-11, 23) has |F_mu| = mu_k along v while
  // sliding, and a mass at rest has |F_in| = |F(t) - q| <= mu_s.
  //  - event: x'' by the five-point central difference of the solver's own velocities, from
  //    restarts at its recorded states (durations h ... 4h, h = 1.5e-3 |v|/mu_k capped at 1e-3:
  //    truncation ~ mu_k (h mu_k/|v|)^4/30, round-off 6 eps |v|/h); each probe within its own
  //    error estimate |a(h) - a(2h)| + 6 eps |v|/h (a(2h) from v(c +- 2h), v(c +- 4h): eight
  //    restarts).
  //  - moreau: the impulse of each step from the scheme's own relation,
  //    p = v+ - v - h [F_theta - xi v_theta - q_theta], must be -h mu_k v+/|v+| while sliding and
  //    within h mu_s at rest, to round-off of (v+ - v)/h: 1e-12.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (const Config& c : all_configs) {
    if (c.model != Model::exact) continue;
    Scene s = rotating(0.5, 0.2, 0.5, 0.4, 0.04, c);
    s.forcing.y = AxisForcing::harmonic(0.3, 0.3, 0.0);
    s.run.periods = 2;
    const Solution sol = solve(s, {});
    ASSERT_TRUE(sol.ok()) << c.name << ": " << sol.message;
    const System& y = s.system;
    auto F_in = [&](const Scene& sc, double t, const State& x) {
      const Vec2 F = forcing_sum(sc, t);
      return Vec2{F.x - y.xi_x * x[ivx] - x[ix], F.y - y.xi_y * x[ivy] - x[iy]};
    };
    int sliding = 0, stuck = 0;
    double v_peak = 0;
    for (const Sample& x : sol.samples) v_peak = std::max(v_peak, norm(velocity(x.state)));
    for (std::size_t i = 0; i + 1 < sol.samples.size(); ++i) {
      const Sample& a = sol.samples[i];
      const Sample& b = sol.samples[i + 1];
      // at rest over [a.t, b.t] (a stick interval, not an instant of zero speed): static
      // friction holds F_in there (for moreau the step's impulse below says it, with the
      // scheme's F_theta)
      const bool rest = norm(velocity(a.state)) == 0.0 && norm(velocity(b.state)) == 0.0;
      if (rest && b.t > a.t) ++stuck;
      if (rest && b.t > a.t && c.method != Method::moreau) {
        for (const Sample* x : {&a, &b})
          ASSERT_LE(norm(forcing_sum(s, x->t) - position(x->state)), 0.4 * (1 + 1e-12))
              << c.name << " t " << x->t;
      }
      if (c.method == Method::moreau) {
        const double h = b.t - a.t, th = s.run.theta;
        if (!(h > 0)) continue;
        const Vec2 q = position(a.state), v = velocity(a.state), q1 = position(b.state),
                   v1 = velocity(b.state);
        const Vec2 Ft = (1 - th) * forcing_sum(s, a.t) + th * forcing_sum(s, b.t);
        const Vec2 vt = (1 - th) * v + th * v1, qt = (1 - th) * q + th * q1;
        const Vec2 p = v1 - v - h * Vec2{Ft.x - y.xi_x * vt.x - qt.x, Ft.y - y.xi_y * vt.y - qt.y};
        if (norm(v1) > 0.0 && norm(v) > 0.0) {
          ++sliding;
          ASSERT_LE(norm(p / h + y.mu_k * (v1 / norm(v1))), 1e-12) << c.name << " t " << b.t;
        } else {
          ASSERT_LE(norm(p) / h, 0.4 * (1 + 1e-12)) << c.name << " t " << b.t;
        }
        continue;
      }
      // event solver: probes at sliding samples (at least 0.1 of the peak speed) whose stencil
      // [t, t + 8h] meets no event
      const double speed = norm(velocity(a.state));
      if (speed < 0.1 * v_peak || b.t == a.t || (i > 0 && sol.samples[i - 1].t == a.t)) continue;
      const double h = std::min(1e-3, 1.5e-3 * speed / y.mu_k);
      bool clean = true;
      State v[9];
      v[0] = a.state;
      for (int k = 1; k <= 8 && clean; ++k) {
        const Solution r = solve(restart(s, a.t, a.state, k * h), {});
        clean = r.ok() && r.stats.events == 0 && r.samples.back().t == k * h;
        if (clean) v[k] = r.samples.back().state;
      }
      if (!clean) continue;
      auto d5 = [&](int j, double st, int p1, int m1, int p2, int m2) {
        return (8 * (v[p1][j] - v[m1][j]) - (v[p2][j] - v[m2][j])) / (12 * st);
      };
      const Vec2 a_h{d5(ivx, h, 5, 3, 6, 2), d5(ivy, h, 5, 3, 6, 2)};
      const Vec2 a_2h{d5(ivx, 2 * h, 6, 2, 8, 0), d5(ivy, 2 * h, 6, 2, 8, 0)};
      const double est = norm(a_h - a_2h) + 6 * eps * speed / h;
      const Vec2 vc = velocity(v[4]);
      const Vec2 Fmu = F_in(restart(s, a.t, a.state, 8 * h), 4 * h, v[4]) - a_h;
      ++sliding;
      EXPECT_LE(norm(Fmu - y.mu_k * (vc / norm(vc))), est) << c.name << " t " << a.t;
    }
    EXPECT_GT(sliding, 10) << c.name;
    EXPECT_GT(stuck, 2) << c.name;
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
