// Den Hartog's non-stop solution and its existence test.
#include "coulomb2d/reference/den_hartog.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "coulomb2d/reference/linear_flow.hpp"
#include "scaling.hpp"

namespace coulomb2d::reference {

namespace {
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

} // namespace

std::string_view to_string(DenHartogFailure f) {
  switch (f) {
  case DenHartogFailure::none:
    return "none";
  case DenHartogFailure::root:
    return "root";
  case DenHartogFailure::velocity_sign:
    return "velocity_sign";
  case DenHartogFailure::turning_point:
    return "turning_point";
  }
  return "none";
}

std::array<double, 2> den_hartog_coefficients(double Omega, double xi) {
  // (I + Phi)^-1 = [[1 + Phi11, -Phi01], [-Phi10, 1 + Phi00]] / D,  (Phi - I) e1 = (Phi00 - 1,
  // Phi10)
  //   a1 = (Phi00 - Phi11 - 1 + det Phi)/D = (E^2 - 1 + 2 zeta E S/omega_d)/D,
  //   a2 = 2 Phi10/D = -2 E S/(omega_d D).
  const Mat2 f = transition_matrix(xi, pi / Omega);
  const double det = f[0] * f[3] - f[1] * f[2];
  const double D = (1.0 + f[0]) * (1.0 + f[3]) - f[1] * f[2];
  if (D == 0.0) return {nan, nan};
  return {(f[0] - f[3] - 1.0 + det) / D, 2.0 * f[2] / D};
}

// docs/physics.md: X0 = mu_k a1 + sqrt(P^2 - (mu_k a2/Omega)^2),
// psi = delta + atan2(mu_k a2/Omega, X0 - mu_k a1); at forces of order one (den_hartog scales).
static DenHartog den_hartog_unit(const OscillatorParameters& p) {
  DenHartog r{false, DenHartogFailure::root, nan, nan, nan, nan, nan, nan, false, false};
  const Response lin = linear_response(p.Omega, p.xi);
  const double h = pi / p.Omega;
  if (!std::isfinite(lin.gain)) {
    // xi = 0, Omega = 1: no steady state. Den Hartog's X0 ~ sqrt(beta^2/4 - 4 mu^2/pi^2)/|Omega -
    // 1| diverges for mu < (pi/4) beta; above, the root is imaginary near Omega = 1.
    r.amplitude = p.mu_k < 0.25 * pi * p.beta ? std::numeric_limits<double>::infinity() : nan;
    return r;
  }
  const double P = p.beta * lin.gain;
  double a1 = 0.0, a2 = 0.0;
  if (p.mu_k != 0.0) {
    const auto a = den_hartog_coefficients(p.Omega, p.xi);
    a1 = a[0];
    a2 = a[1];
    r.a1 = a1;
    r.a2 = a2;
    if (!std::isfinite(a1) || !std::isfinite(a2)) return r; // D = 0: xi = 0, Omega = 1/(2k+1)
  }
  const double m1 = p.mu_k * a1;
  const double m2 = p.mu_k * a2 / p.Omega;
  const double radicand =
      (P - std::abs(m2)) * (P + std::abs(m2)); // P^2 - m2^2 without cancellation
  if (radicand < 0.0) return r;
  const double X0 = m1 + std::sqrt(radicand);
  r.amplitude = X0;
  r.phase = wrap_2pi(lin.lag + std::atan2(m2, X0 - m1));
  r.phi_min = wrap_2pi(r.phase - pi);
  if (!(X0 > 0.0)) return r;

  const Slide slide(p.beta, p.Omega, p.xi, p.mu_k, 1.0, r.phi_min, {-X0, 0.0});
  r.velocity_ok = velocity_positive(slide, h);
  r.turning_force = p.beta * std::cos(r.phi_min) + X0; // F_in at x = -X0, x' = 0 (Eq. 23)
  r.turning_ok = r.turning_force >= p.mu_s;
  r.failed_condition = !r.velocity_ok  ? DenHartogFailure::velocity_sign
                       : !r.turning_ok ? DenHartogFailure::turning_point
                                       : DenHartogFailure::none;
  r.exists = r.failed_condition == DenHartogFailure::none;
  return r;
}

DenHartog den_hartog(const OscillatorParameters& p) {
  // Homogeneous in (beta, mu_k, mu_s) and the positions (scaling.hpp): solved at forces of order
  // one, the amplitude and the turning force scaled back exactly; phases and (a1, a2) unchanged.
  const double s = detail::force_scale({p.beta, p.mu_k, p.mu_s});
  DenHartog r = den_hartog_unit({p.beta / s, p.Omega, p.xi, p.mu_k / s, p.mu_s / s});
  r.amplitude *= s;
  r.turning_force *= s;
  return r;
}

std::array<double, 2> den_hartog_state(const OscillatorParameters& p, const DenHartog& d,
                                       double t) {
  if (!std::isfinite(d.amplitude) || !std::isfinite(d.phi_min)) return {nan, nan};
  const double h = pi / p.Omega;
  double s = std::fmod(t - d.phi_min / p.Omega, 2.0 * h);
  if (s < 0.0) s += 2.0 * h;
  const Slide forward(p.beta, p.Omega, p.xi, p.mu_k, 1.0, d.phi_min, {-d.amplitude, 0.0});
  if (s < h) return forward.state(s);
  const auto y = forward.state(s - h); // x(t + T/2) = -x(t)
  return {-y[0], -y[1]};
}

} // namespace coulomb2d::reference
