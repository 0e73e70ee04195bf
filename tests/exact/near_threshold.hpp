#pragma once
// Scenes at the breakaway threshold (issue 20, "Stick-slip at the breakaway threshold"): forcing
// whose largest |F(t)| exceeds mu_s by a fraction delta, with mu_k = mu_s / ratio. A mass at rest
// at the origin feels F_in = F(t) (docs/physics.md, the exact law): it breaks away where |F|
// first reaches mu_s and slides with an excess |F_in| - mu_k of at most mu_s (delta + 1 - 1/ratio),
// so its speed stays ~ that excess times the time |F| spends above mu_k, and its deceleration
// ~ mu_k - |F_in| is tiny as well. Shared by tests/exact (a few scenes) and tests/stress (the
// grid).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "coulomb2d/scene.hpp"

namespace coulomb2d::test {

struct ThresholdBase {
  std::string name;
  bool line = false; ///< collinear forcing from rest: the motion is 1-D (the analytic solver)
  double xi = 1.0;
  std::vector<Harmonic> x, y; ///< the forcing before scaling
  double period = 0.0;        ///< T: the forcing's common period; a run lasts 2 T
};

/// The bases. rising-line: F = A (1 - cos(0.1 t)) along 30 degrees (a force that rises slowly
/// from 0 to its peak 2 A at t = 10 pi); rising-turn: F = (a sin(0.1 t), b cos(0.1 t)) with
/// b < a (|F| rises from b to a while F turns: a 2-D start); fig6/fig7left/fig8: the paper's
/// forcings (docs/physics.md; Figs. 6, 7 left, 8 with their xi); fig4-line: collinear harmonic
/// forcing on the line (0.6, 0.8) (Fig. 4-like, xi 0.5, Omega 0.5).
inline std::vector<ThresholdBase> threshold_bases() {
  constexpr double pi = std::numbers::pi;
  const double c = std::cos(pi / 6), s = std::sin(pi / 6);
  std::vector<ThresholdBase> b;
  b.push_back({"rising-line",
               true,
               1.0,
               {{c, 0.0, 0.0}, {-c, 0.1, 0.0}},
               {{s, 0.0, 0.0}, {-s, 0.1, 0.0}},
               2 * pi / 0.1});
  b.push_back({"rising-turn", false, 1.0, {{1.0, 0.1, -pi / 2}}, {{0.6, 0.1, 0.0}}, 2 * pi / 0.1});
  b.push_back({"fig6", false, 1.0, {{0.5, 0.2, 0.0}}, {{0.5, 0.2, pi / 4}}, 2 * pi / 0.2});
  b.push_back({"fig7left", false, 0.5, {{0.4, 0.3, 0.0}}, {{0.3, 0.2, 0.0}}, 20 * pi});
  b.push_back({"fig8", false, 1.0, {{0.5, 0.5, 0.0}}, {{0.3, 0.7, 0.0}}, 20 * pi});
  b.push_back({"fig4-line", true, 0.5, {{0.3, 0.5, 0.0}}, {{0.4, 0.5, 0.0}}, 2 * pi / 0.5});
  return b;
}

/// max |F(t)| over [0, T]: 8192 samples, then golden-section refinement around the largest
/// (|F| is smooth; the refinement brackets the sampled maximum by one sample on each side).
inline double peak_force(const Forcing& f, double T) {
  constexpr int n = 8192;
  double best = -1.0, tb = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = T * i / n, m = norm(f.value(t));
    if (m > best) {
      best = m;
      tb = t;
    }
  }
  double a = tb - T / n, b = tb + T / n;
  for (int k = 0; k < 200 && b - a > 1e-15 * T; ++k) {
    const double m1 = a + 0.381966011250105 * (b - a), m2 = a + 0.618033988749895 * (b - a);
    if (norm(f.value(m1)) > norm(f.value(m2)))
      b = m2;
    else
      a = m1;
  }
  return std::max(best, norm(f.value(0.5 * (a + b))));
}

/// The base's forcing scaled so that max |F| = mu_s (1 + delta); mu_s = 0.4, mu_k = mu_s / ratio;
/// the exact model with the event method; 2 periods; rest at the origin.
inline Scene threshold_scene(const ThresholdBase& base, double delta, double ratio) {
  Scene s;
  s.title = base.name;
  s.forcing.x = AxisForcing(base.x);
  s.forcing.y = AxisForcing(base.y);
  const double mu_s = 0.4;
  const double k = mu_s * (1.0 + delta) / peak_force(s.forcing, base.period);
  std::vector<Harmonic> x = base.x, y = base.y;
  for (Harmonic& h : x) h.beta *= k;
  for (Harmonic& h : y) h.beta *= k;
  s.forcing.x = AxisForcing(x);
  s.forcing.y = AxisForcing(y);
  s.system.xi_x = base.xi;
  s.system.xi_y = base.xi;
  s.system.mu_s = mu_s;
  s.system.mu_k = mu_s / ratio;
  s.run.model = Model::exact;
  s.run.method = Method::event;
  s.run.duration = 2.0 * base.period;
  return s;
}

/// The first time in [0, t_max] where |F(t)| >= mu_s (a mass at rest at the origin breaks away
/// there: F_in = F): 0 when |F(0)| > mu_s, else the first sign change of |F| - mu_s on 65536
/// samples per period T, bisected to 4e-16 relative. Negative when there is none.
inline double first_breakaway(const Forcing& f, double mu_s, double T, double t_max) {
  const auto g = [&](double t) { return norm(f.value(t)) - mu_s; };
  if (g(0.0) > 0.0) return 0.0;
  const double h = T / 65536.0;
  for (double a = 0.0; a < t_max; a += h) {
    double b = std::min(a + h, t_max);
    if (g(b) < 0.0) continue;
    double lo = a;
    for (int k = 0; k < 200 && b - lo > 4e-16 * b; ++k) {
      const double m = 0.5 * (lo + b);
      (g(m) < 0.0 ? lo : b) = m;
    }
    return b;
  }
  return -1.0;
}

} // namespace coulomb2d::test
