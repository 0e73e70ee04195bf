// The exact circle under a rotating force.
#include "coulomb2d/reference/circle.hpp"

#include <cmath>
#include <limits>

#include "scaling.hpp"

namespace coulomb2d::reference {

namespace {

// K A^2 + 2 xi Omega mu_k A + mu_k^2 - beta^2 = 0, K = (1 - Omega^2)^2 + (xi Omega)^2
Circle circle_unit(double beta, double Omega, double xi, double mu_k, double mu_s) {
  Circle c{beta > mu_s, beta > mu_k, 0.0, std::numeric_limits<double>::quiet_NaN()};
  if (!c.exists) return c;
  const double re = (1.0 - Omega) * (1.0 + Omega);
  const double K = re * re + (xi * Omega) * (xi * Omega);
  const double b = xi * Omega * mu_k;
  const double c0 = (beta - mu_k) * (beta + mu_k); // beta^2 - mu_k^2 > 0
  // The positive root (-b + sqrt(b^2 + K c0))/K, written without cancellation.
  const double denom = b + std::sqrt(b * b + K * c0);
  if (!(denom > 0.0)) {
    // xi = 0, Omega = 1: the balance reads i mu_k = beta e^{i delta}, impossible for beta > mu_k;
    // the radius grows without bound (no steady circle).
    c.exists = false;
    c.radius = std::numeric_limits<double>::infinity();
    return c;
  }
  c.radius = c0 / denom;
  c.phase = std::atan2(xi * Omega * c.radius + mu_k, re * c.radius);
  return c;
}

} // namespace

Circle rotating_circle(double beta, double Omega, double xi, double mu_k, double mu_s) {
  // Homogeneous in (beta, mu_k, mu_s) and the radius (scaling.hpp): beta^2 - mu_k^2 overflowed
  // for beta >~ 1e154 (radius NaN).
  const double s = detail::force_scale({beta, mu_k, mu_s});
  Circle c = circle_unit(beta / s, Omega, xi, mu_k / s, mu_s / s);
  c.radius *= s;
  return c;
}

} // namespace coulomb2d::reference
