// Xia's right-hand side F_r (Eqs. 19-27) recomputed here from the paper's equations, for both
// weightings (per component, Eqs. 25-26; isotropic, sech(alpha |v|): docs/physics.md, errata 6)
// and the consistent stick resultant (errata 5), against xia_forces(): the acceleration the
// integrators use, not an intermediate the code reports about itself.
#include <gtest/gtest.h>

#include <cmath>

#include "coulomb2d/xia_model.hpp"

namespace coulomb2d {
namespace {

struct V {
  double x, y;
};

// Eqs. (19)-(27) in the consistent reading, written out on their own:
//   F_in = F - xi v - q (Eq. 23); e = v/|v| (or F_in/|F_in| at v = 0, Eq. 14);
//   F_h = F_in - mu_k e (slip, Eqs. 19-20);
//   F_l = 0 while |F_in| <= mu_s, else F_in - mu_s F_in/|F_in| (stick, Eqs. 21-22 with errata 5);
//   F_r = w F_l + (1 - w) F_h per axis, w = sech(alpha v_i) or sech(alpha |v|).
V expected_Fr(double xi_x, double xi_y, double mu_s, double mu_k, double alpha, bool isotropic, V F,
              V q, V v) {
  const V Fin{F.x - xi_x * v.x - q.x, F.y - xi_y * v.y - q.y};
  const double sp = std::hypot(v.x, v.y), m = std::hypot(Fin.x, Fin.y);
  const V e = sp > 0 ? V{v.x / sp, v.y / sp} : V{Fin.x / m, Fin.y / m};
  const V Fh{Fin.x - mu_k * e.x, Fin.y - mu_k * e.y};
  const V Fl = m <= mu_s ? V{0, 0} : V{Fin.x - mu_s * Fin.x / m, Fin.y - mu_s * Fin.y / m};
  const double wx = 1.0 / std::cosh(alpha * (isotropic ? sp : v.x));
  const double wy = 1.0 / std::cosh(alpha * (isotropic ? sp : v.y));
  return {wx * Fl.x + (1 - wx) * Fh.x, wy * Fl.y + (1 - wy) * Fh.y};
}

TEST(XiaRightHandSide, MatchesEqs19To27) {
  // speeds where the weight is between 0 and 1 (alpha |v| ~ 0.3 ... 3), velocity not along F_in
  // (so that F_l != F_h even with mu_s = mu_k), |F_in| above and below mu_s; round-off of O(1)
  // terms: 1e-14 (observed ~1e-16).
  const V Fs[] = {{0.9, -0.4}, {0.2, 0.1}, {-1.3, 0.7}};
  const V vs[] = {{3e-4, -1e-4}, {-2e-3, 1.5e-3}, {1e-3, 0.0}, {0.0, -4e-4}};
  for (const bool iso : {false, true})
    for (const double mu_s : {0.3, 0.45})
      for (const V F : Fs)
        for (const V v : vs) {
          XiaParameters p;
          p.system.xi_x = 0.3;
          p.system.xi_y = 0.8;
          p.system.mu_s = mu_s;
          p.system.mu_k = 0.3;
          p.alpha = 1000.0;
          p.isotropic = iso;
          const V q{0.05, -0.02};
          const XiaForces f = xia_forces(p, {F.x, F.y}, {q.x, q.y}, {v.x, v.y});
          const V want = expected_Fr(0.3, 0.8, mu_s, 0.3, 1000.0, iso, F, q, v);
          EXPECT_NEAR(f.F_r.x, want.x, 1e-14) << iso << " " << mu_s << " " << v.x << " " << v.y;
          EXPECT_NEAR(f.F_r.y, want.y, 1e-14) << iso << " " << mu_s << " " << v.x << " " << v.y;
        }
}

} // namespace
} // namespace coulomb2d
