#pragma once
// The closed-form flow of the linear oscillator with constant friction, the building block of all
// piecewise-analytic references (Den Hartog, two-stop orbits, free decay):
//   x'' + xi x' + x = beta cos(Omega tau + theta) - mu_k sigma,   sigma = sgn(x') fixed on a slide.
// With y = (x, x') and A = [[0, 1], [-1, -xi]]:
//   y(tau) = p(tau) + Phi(tau) (y(0) - p(0)),   Phi(tau) = exp(A tau),
// where p is the particular (steady) solution
//   p(tau) = (P cos(Omega tau + theta - delta) - mu_k sigma, -P Omega sin(Omega tau + theta -
//   delta)), P = beta g, g = 1/sqrt((1 - Omega^2)^2 + (xi Omega)^2), delta = atan2(xi Omega, 1 -
//   Omega^2).
#include <array>

namespace coulomb2d::reference {

/// An angle wrapped into [0, 2 pi).
double wrap_2pi(double angle);

/// A 2x2 matrix, row major: {m00, m01, m10, m11}.
using Mat2 = std::array<double, 4>;
/// The state (x, x') of the 1-D oscillator.
using State1 = std::array<double, 2>;

/// Phi(tau) = exp(A tau), A = [[0, 1], [-1, -xi]], one formula for all damping cases:
///   (A + zeta I)^2 = (zeta^2 - 1) I  =>  Phi = e^{-zeta tau} [c(tau) I + s(tau) (A + zeta I)],
///   c = cos(w tau), s = sin(w tau)/w (w^2 = 1 - zeta^2 > 0), cosh/sinh for zeta > 1, c = 1, s =
///   tau at zeta = 1 (a Taylor series in (zeta^2 - 1) tau^2 near critical damping). zeta = xi/2.
Mat2 transition_matrix(double xi, double tau);

/// Steady response of x'' + xi x' + x = cos(Omega t): gain g and lag delta (g = inf at xi = 0,
/// Omega = 1).
struct Response {
  double gain; ///< g = 1/sqrt((1 - Omega^2)^2 + (xi Omega)^2)
  double lag;  ///< delta = atan2(xi Omega, 1 - Omega^2), in [0, pi]
};
Response linear_response(double Omega, double xi);

/// One slide of the 1-D oscillator: the closed-form solution of the linear ODE above from the
/// state y0 at local time 0, where the forcing phase is theta and the friction sign is sigma.
class Slide {
public:
  Slide(double beta, double Omega, double xi, double mu_k, double sigma, double theta, State1 y0);

  State1 state(double tau) const; ///< y(tau) = p(tau) + Phi(tau) (y0 - p(0))
  double
  acceleration(double tau) const; ///< x'' = beta cos(Omega tau + theta) - mu_k sigma - xi x' - x
  double jerk(double tau) const;  ///< x''' = -beta Omega sin(Omega tau + theta) - xi x'' - x'
  double input_force(double tau) const; ///< F_in = beta cos(Omega tau + theta) - xi x' - x (Eq. 23)
  /// xi = 0 and Omega = 1: the particular solution is the secular (beta tau/2) sin(tau + theta).
  bool resonant() const { return resonant_; }
  double Omega() const { return Omega_; }
  double scale() const; ///< |beta| + |x(0)| + mu_k: the size of the force terms, for round-off

private:
  State1 particular(double tau) const;
  double beta_, Omega_, xi_, mu_k_, sigma_, theta_;
  double P_, delta_;
  bool resonant_;
  State1 y0_, d0_; // d0 = y0 - p(0)
};

/// True when x'(tau) > 0 for all tau in (0, tau_end), for a slide that starts at rest (x'(0) = 0):
/// fails when x'' < 0 just after 0 (or x'' = 0 and x''' <= 0; x''(0) counts as 0 within 64 ulp of
/// the force terms, as at a breakaway with mu_s = mu_k), or when a local minimum of x' inside
/// (0, tau_end) (a zero of x'' where it rises, found on `samples` points and refined by TOMS 748)
/// is negative. Strict: a minimum exactly 0 is a zero-duration touch, not a sign change.
bool velocity_positive(const Slide& slide, double tau_end, int samples = 0);

/// The first zero of x' in (0, tau_max] of a slide that starts at rest with x' > 0 just after 0
/// (sampled on `samples` points, refined by TOMS 748); a negative value when there is none.
/// samples = 0: 64 + 128 per cycle of max(1, Omega) over the interval.
double first_velocity_zero(const Slide& slide, double tau_max, int samples = 0);

} // namespace coulomb2d::reference
