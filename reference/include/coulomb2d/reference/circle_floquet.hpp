#pragma once
// The Floquet multipliers of the exact circle under a rotating force (circle.hpp), in closed form.
// In the frame that rotates with the force, z = w e^{i Omega t}, the equation
//   w'' + (xi + 2 i Omega) w' + (1 - Omega^2 + i xi Omega) w + mu_k V/|V| = beta,  V = w' + i Omega
//   w,
// has the circle as the equilibrium w0 = A e^{-i delta} with V0 = i Omega w0. Linearised, V/|V|
// changes only by the part of dV along w0 (perpendicular to V0), divided by |V0| = A Omega; with
// u = (w0/A)(a + i b) and k = mu_k/(A Omega):
//   a'' + (xi + k) a' - 2 Omega b' + (1 - Omega^2) a - (xi + k) Omega b = 0,
//   b'' + xi b' + 2 Omega a' + (1 - Omega^2) b + xi Omega a = 0,
// whose exponents are the roots of the quartic
//   [l^2 + (xi + k) l + c][l^2 + xi l + c] + [2 Omega l + (xi + k) Omega][2 Omega l + xi Omega] =
//   0,
// c = 1 - Omega^2. Over T = 2 pi/Omega the lab frame's perturbation is the rotating frame's
// (e^{i Omega T} = 1), so the multipliers are exp(l_i T); their product is
// exp(-(2 xi + k) T) (Liouville: trace -(2 xi + k)). The same for the force rotating the other
// way (the mirror image y -> -y).
#include <array>
#include <complex>

namespace coulomb2d::reference {

struct CircleFloquet {
  bool exists = false;                             ///< the circle exists (beta > mu_k)
  double radius = 0.0;                             ///< A
  double k = 0.0;                                  ///< mu_k/(A Omega)
  std::array<std::complex<double>, 4> exponents;   ///< l_i, by decreasing real part
  std::array<std::complex<double>, 4> multipliers; ///< exp(l_i T), by decreasing modulus
  double log_determinant = 0.0;                    ///< -(2 xi + k) T
};

/// The multipliers of the circle of rotating_circle(beta, Omega, xi, mu_k, mu_k); the quartic's
/// roots by GSL's companion-matrix solver (gsl_poly_complex_solve).
CircleFloquet circle_floquet(double beta, double Omega, double xi, double mu_k);

} // namespace coulomb2d::reference
