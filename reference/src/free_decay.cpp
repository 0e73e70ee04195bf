// Free decay with Coulomb and viscous friction: the recursion of the rest positions.
#include "coulomb2d/reference/free_decay.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace coulomb2d::reference {

double free_decay_half_period(double xi) {
  const double zeta = 0.5 * xi;
  if (zeta >= 1.0) return std::numeric_limits<double>::infinity();
  return std::numbers::pi / std::sqrt((1.0 - zeta) * (1.0 + zeta));
}

// x_{n+1} = sgn(x_n) [mu_k - (|x_n| - mu_k) q], q = exp(-zeta pi/omega_d)
std::vector<double> free_decay_extremes(double x0, double xi, double mu_k, double mu_s) {
  std::vector<double> x{x0};
  if (!(std::abs(x0) > mu_s)) return x;
  const double zeta = 0.5 * xi;
  if (zeta >= 1.0) { // no overshoot from rest: creeps to the kinetic equilibrium
    x.push_back(std::copysign(mu_k, x0));
    return x;
  }
  const double q = std::exp(-zeta * free_decay_half_period(xi));
  // Each swing loses at least 2 mu_k (mu_k > 0) or shrinks by q < 1 (xi > 0); at mu_k = xi = 0 the
  // motion never stops: cap the list.
  for (int n = 0; n < 100000; ++n) {
    const double xn = x.back();
    const double next = (xn > 0.0 ? 1.0 : -1.0) * (mu_k - (std::abs(xn) - mu_k) * q);
    x.push_back(next);
    if (std::abs(next) <= mu_s) break;
  }
  return x;
}

} // namespace coulomb2d::reference
