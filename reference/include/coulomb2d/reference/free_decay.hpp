#pragma once
// Free decay (beta = 0) of x'' + xi x' + x + mu_k sgn(x') = 0 from rest at x0.
// A half-swing from rest at x_n (|x_n| > mu_s) slides towards the origin with friction
// +mu_k sgn(x_n): x - mu_k sgn(x_n) is a free damped oscillation from rest, so (underdamped, xi <
// 2) it comes to rest after pi/omega_d at
//   x_{n+1} = sgn(x_n) [mu_k - (|x_n| - mu_k) q],   q = exp(-zeta pi/omega_d),
// i.e. |x_{n+1}| = (|x_n| - mu_k) q - mu_k on the other side (docs/physics.md) while that is >= 0;
// when it is negative the mass stops on the same side, |x_{n+1}| < mu_k. It stays once |x_{n+1}| <=
// mu_s. Critically/over-damped (xi >= 2): the mass creeps monotonically to sgn(x0) mu_k, reached
// only as t -> infinity (no overshoot from rest).
#include <vector>

namespace coulomb2d::reference {

/// The successive rest positions (signed extremes) x0, x1, ..., the last one is where the mass
/// stays. {x0} alone when |x0| <= mu_s (it never starts).
std::vector<double> free_decay_extremes(double x0, double xi, double mu_k, double mu_s);

/// The half-swing duration pi/omega_d (omega_d = sqrt(1 - xi^2/4)); inf for xi >= 2.
double free_decay_half_period(double xi);

} // namespace coulomb2d::reference
