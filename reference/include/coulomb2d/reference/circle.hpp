#pragma once
// The exact circular orbit of the symmetric 2-D oscillator (xi_x = xi_y, isotropic Coulomb
// friction) under the rotating force beta (cos Omega t, sin Omega t) (docs/physics.md, Fig. 5).
// With z = x + i y = A e^{i(Omega t - delta)} the speed is constant, friction is mu_k i z/|z|, and
//   [(1 - Omega^2) A + i (xi Omega A + mu_k)] = beta e^{i delta}
//   => [(1 - Omega^2)^2 + (xi Omega)^2] A^2 + 2 xi Omega mu_k A + mu_k^2 - beta^2 = 0,
//      delta = arg((1 - Omega^2) A + i (xi Omega A + mu_k)).
namespace coulomb2d::reference {

struct Circle {
  bool moves;    ///< from rest at the origin the mass breaks away: beta > mu_s (|F_in| = beta)
  bool exists;   ///< the circle exists: beta > mu_k (a positive root A); never at xi = 0, Omega = 1
  double radius; ///< A (0 when beta <= mu_k; inf at xi = 0, Omega = 1: unbounded growth)
  double phase;  ///< delta in [0, pi] (inside when xi > 0 or mu_k > 0): lag behind the force (NaN:
                 ///< no circle)
};

/// The circle's radius and lag (the quadratic above), existence and permanent stick from rest.
Circle rotating_circle(double beta, double Omega, double xi, double mu_k, double mu_s);

} // namespace coulomb2d::reference
