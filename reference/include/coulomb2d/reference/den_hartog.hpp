#pragma once
// Den Hartog's (1930/31) symmetric non-stop steady state of
//   x'' + xi x' + x + mu_k sgn(x') = beta cos(Omega t),   x(t + T/2) = -x(t),  T = 2 pi/Omega.
// On the half-period h = pi/Omega from the displacement minimum (x = -X0, x' = 0, forcing phase
// phi) the mass slides forward under x'' + xi x' + x = beta cos(Omega tau + phi) - mu_k and ends at
// (+X0, 0). With Phi = exp(A h) (linear_flow.hpp) and the steady solution P cos(. - delta):
//   (X0 + P cos(phi - delta), -P Omega sin(phi - delta)) = mu_k (a1, a2),
//   (a1, a2) = (I + Phi)^-1 (Phi - I) e1,   D = det(I + Phi) = 1 + 2 E C + E^2,
//   X0 = mu_k a1 + sqrt(P^2 - (mu_k a2/Omega)^2),
//   psi = delta + atan2(mu_k a2/Omega, X0 - mu_k a1)   (lag of x_max behind the force maximum),
//   phi = psi - pi                                     (forcing phase at x = -X0).
#include <array>
#include <string_view>

#include "coulomb2d/reference/parameters.hpp"

namespace coulomb2d::reference {

/// The existence conditions, in the order they are tested. With mu_s = mu_k a failure of (3) makes
/// x''(0+) = beta cos(phi) + X0 - mu_k < 0, so x' turns negative at once and (2) is reported; (3)
/// is reported alone only when mu_k <= beta cos(phi) + X0 < mu_s (see DenHartog::turning_ok).
enum class DenHartogFailure {
  none,
  root,          ///< (1) the square root is imaginary, X0 <= 0, or no steady state (D = 0)
  velocity_sign, ///< (2) x' changes sign inside the half-period (0, h)
  turning_point, ///< (3) at x = -X0 the input force beta cos(phi) + X0 stays below mu_s: it sticks
};
std::string_view to_string(DenHartogFailure); ///< "none", "root", "velocity_sign", "turning_point"

struct DenHartog {
  bool exists;                       ///< all three conditions hold
  DenHartogFailure failed_condition; ///< the first failing condition (none when it exists)
  double amplitude; ///< X0; NaN only when the square root is imaginary (inf: xi = 0, Omega = 1)
  double phase;     ///< psi in [0, 2 pi): lag of the displacement maximum behind the force maximum
  double phi_min;   ///< forcing phase Omega t at the displacement minimum (x = -X0, x' = 0)
  double a1;        ///< (I + Phi)^-1 (Phi - I) e1, first component
  double a2;        ///< second component
  double turning_force; ///< condition (3): beta cos(phi_min) + X0 (must be >= mu_s)
  bool velocity_ok;     ///< condition (2) on its own (false when (1) fails)
  bool turning_ok;      ///< condition (3) on its own (false when (1) fails)
};

/// Den Hartog's X0 and psi with the existence test (docs/physics.md, "Den Hartog's non-stop
/// solution").
DenHartog den_hartog(const OscillatorParameters&);

/// The non-stop steady state {x, x'} at time t for the forcing beta cos(Omega t): the closed-form
/// slide from (-X0, 0) at t_min = phi_min/Omega (mod T), and x(t + T/2) = -x(t) for the return.
/// NaN where the amplitude is not finite.
std::array<double, 2> den_hartog_state(const OscillatorParameters&, const DenHartog&, double t);

/// (a1, a2) = (I + Phi(h))^-1 (Phi(h) - I) e1, h = pi/Omega (NaN when D = det(I + Phi) = 0).
std::array<double, 2> den_hartog_coefficients(double Omega, double xi);

} // namespace coulomb2d::reference
