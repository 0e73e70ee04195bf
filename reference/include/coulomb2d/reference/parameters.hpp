#pragma once
// The 1-D oscillator of the references (paper Eq. 32, docs/physics.md):
//   x'' + xi x' + x + mu_k sgn(x') = beta cos(Omega t),   xi = 2 zeta (twice the damping ratio),
// stuck (x' == 0) while |F_in| = |beta cos(Omega t) - x| <= mu_s.
#include <string>

namespace coulomb2d::reference {

struct OscillatorParameters {
  double beta;  ///< forcing amplitude, >= 0
  double Omega; ///< forcing frequency, > 0
  double xi;    ///< viscous damping c/sqrt(k m) = 2 zeta, >= 0
  double mu_k;  ///< kinetic friction coefficient, >= 0
  double mu_s;  ///< static friction coefficient, >= mu_k
};

/// An empty string when the parameters are admissible (all finite, beta >= 0, Omega > 0, xi >= 0,
/// mu_k >= 0, mu_s >= mu_k); otherwise a message naming the first offending parameter.
std::string validate(const OscillatorParameters&);

} // namespace coulomb2d::reference
