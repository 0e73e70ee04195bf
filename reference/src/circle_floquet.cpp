// The circle's Floquet multipliers (circle_floquet.hpp).
#include "coulomb2d/reference/circle_floquet.hpp"

#include <gsl/gsl_poly.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "coulomb2d/reference/circle.hpp"

namespace coulomb2d::reference {

CircleFloquet circle_floquet(double beta, double Omega, double xi, double mu_k) {
  CircleFloquet r;
  const Circle c = rotating_circle(beta, Omega, xi, mu_k, mu_k);
  if (!c.exists || !(c.radius > 0.0) || !std::isfinite(c.radius)) return r;
  r.exists = true;
  r.radius = c.radius;
  const double k = mu_k / (c.radius * Omega), cc = 1.0 - Omega * Omega;
  r.k = k;
  // l^4 + (2 xi + k) l^3 + [2 c + xi (xi + k) + 4 Omega^2] l^2 + (2 xi + k)(c + 2 Omega^2) l
  //   + c^2 + Omega^2 xi (xi + k)
  const double a[5] = {cc * cc + Omega * Omega * xi * (xi + k),
                       (2.0 * xi + k) * (cc + 2.0 * Omega * Omega),
                       2.0 * cc + xi * (xi + k) + 4.0 * Omega * Omega, 2.0 * xi + k, 1.0};
  double z[8];
  gsl_poly_complex_workspace* w = gsl_poly_complex_workspace_alloc(5);
  gsl_poly_complex_solve(a, 5, w, z);
  gsl_poly_complex_workspace_free(w);
  for (int i = 0; i < 4; ++i) r.exponents[i] = {z[2 * i], z[2 * i + 1]};
  std::sort(r.exponents.begin(), r.exponents.end(),
            [](auto x, auto y) { return x.real() > y.real(); });
  const double T = 2.0 * std::numbers::pi / Omega;
  for (int i = 0; i < 4; ++i) r.multipliers[i] = std::exp(r.exponents[i] * T);
  std::sort(r.multipliers.begin(), r.multipliers.end(),
            [](auto x, auto y) { return std::abs(x) > std::abs(y); });
  r.log_determinant = -(2.0 * xi + k) * T;
  return r;
}

} // namespace coulomb2d::reference
