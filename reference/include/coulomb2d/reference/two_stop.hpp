#pragma once
// The symmetric two-stop steady orbit of the 1-D oscillator (paper Eq. 32), x(t + T/2) = -x(t):
// stuck at x = -Z until the breakaway phase theta_b = Omega t_b, where the input force reaches
// static friction,
//   (1)  beta cos(theta_b) + Z = mu_s,
// then a closed-form forward slide (linear_flow.hpp, sigma = +1) from (-Z, 0) that stops at
//   (2)  x(tau_s) = +Z,   (3)  x'(tau_s) = 0,
// after the slide time tau_s < T/2 = pi/Omega; it sticks at +Z until theta_b + pi, and so on.
// The unknowns (Z, theta_b, tau_s) solve (1)-(3) with GSL's hybrids, started from a scan of
// theta_b (Z from (1), tau_s the first zero of x', residual x(tau_s) - Z).
// Admissible when Z > 0, 0 < tau_s < pi/Omega, x' > 0 on (0, tau_s), the stop is a stick
// (|F_in| = |beta cos(theta) - Z| <= mu_s at the stop) and it lasts: |F_in| < mu_s on the stick
// until theta_b + pi (no earlier breakaway). Stick fraction f = 1 - tau_s Omega/pi.
#include <array>
#include <string>

#include "coulomb2d/reference/parameters.hpp"

namespace coulomb2d::reference {

struct TwoStop {
  bool exists;            ///< an admissible orbit was found
  double stick_position;  ///< Z (the mass sticks at -Z and +Z)
  double stick_fraction;  ///< time at rest / period = 1 - tau_s Omega/pi
  double breakaway_phase; ///< theta_b in [0, 2 pi): forcing phase Omega t at the breakaway from -Z
  double slide_time;      ///< tau_s: duration of one slide
  std::string reason;     ///< "ok", or why no admissible orbit was found
};

/// The two-stop orbit by piecewise-analytic shooting (Eqs. (1)-(3) above) with its admissibility.
/// Fields other than `exists` and `reason` are NaN when no candidate solved the system.
TwoStop two_stop(const OscillatorParameters&);

/// The orbit's state {x, x'} at time t for the forcing beta cos(Omega t) (NaN where not solved).
std::array<double, 2> two_stop_state(const OscillatorParameters&, const TwoStop&, double t);

} // namespace coulomb2d::reference
