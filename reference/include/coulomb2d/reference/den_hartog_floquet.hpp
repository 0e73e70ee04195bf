#pragma once
// The stability of Den Hartog's non-stop orbit (den_hartog.hpp) in closed form: its in-line
// monodromy over T = 2 pi/Omega is the product of two half-period slides exp(A h), h = pi/Omega
// (A = [[0, 1], [-1, -xi]], det = e^(-xi h)), and two reversals, each with the saltation matrix
// diag(1, (F_t - mu_k)/(F_t + mu_k)), F_t the net force at the reversal (DenHartog::turning_force:
// beta cos(phi_min) + X0). The symmetry x(t + T/2) = -x(t) makes both reversals alike, so
//   det M = e^(-xi T) ((F_t - mu_k)/(F_t + mu_k))^2,
// and M = (S Phi(h))^2 from the state just after a reversal (its multipliers are the squares of
// the eigenvalues of S Phi(h), the half-period map composed with x -> -x).
#include <array>
#include <complex>

#include "coulomb2d/reference/den_hartog.hpp"

namespace coulomb2d::reference {

struct DenHartogFloquet {
  bool exists = false;      ///< the non-stop orbit exists (den_hartog(p).exists)
  double determinant = 0.0; ///< e^(-xi T) ((F_t - mu_k)/(F_t + mu_k))^2
  double saltation = 0.0;   ///< (F_t - mu_k)/(F_t + mu_k)
  /// Eigenvalues of the half-period map S Phi(h) (with the reflection), by decreasing modulus;
  /// the multipliers are their squares.
  std::array<std::complex<double>, 2> half_period;
  std::array<std::complex<double>, 2> multipliers;
};

DenHartogFloquet den_hartog_floquet(const OscillatorParameters&);

} // namespace coulomb2d::reference
