// The in-line stability of Den Hartog's orbit (den_hartog_floquet.hpp).
#include "coulomb2d/reference/den_hartog_floquet.hpp"

#include <cmath>
#include <numbers>

#include "coulomb2d/reference/linear_flow.hpp"

namespace coulomb2d::reference {

DenHartogFloquet den_hartog_floquet(const OscillatorParameters& p) {
  DenHartogFloquet r;
  const DenHartog d = den_hartog(p);
  if (!d.exists) return r;
  r.exists = true;
  const double F = d.turning_force;
  r.saltation = (F - p.mu_k) / (F + p.mu_k);
  const double T = 2.0 * std::numbers::pi / p.Omega;
  r.determinant = std::exp(-p.xi * T) * r.saltation * r.saltation;
  // S Phi(h): Phi's second row scaled by the saltation factor
  const Mat2 f = transition_matrix(p.xi, std::numbers::pi / p.Omega);
  const double a = f[0], b = f[1], c = r.saltation * f[2], e = r.saltation * f[3];
  const double tr = a + e, det = a * e - b * c;
  const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr - 4.0 * det));
  std::complex<double> l1 = 0.5 * (tr + disc), l2 = 0.5 * (tr - disc);
  if (std::abs(l2) > std::abs(l1)) std::swap(l1, l2);
  r.half_period = {l1, l2};
  r.multipliers = {l1 * l1, l2 * l2};
  return r;
}

} // namespace coulomb2d::reference
