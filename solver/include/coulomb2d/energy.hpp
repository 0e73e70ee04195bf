#pragma once
// The energy balance of a solution over [t0, t1] (Eqs. 10-11 dotted with v):
//   work of the forcing = change of kinetic + potential energy + viscous + friction dissipation,
//   int F.v dt = [|v|^2/2 + |q|^2/2] + int (xi_x x'^2 + xi_y y'^2) dt + int F_mu.v dt.
// The integrals are Gauss-Legendre quadratures of the quintic Hermite dense output
// (trajectory.hpp) on each sample interval, never across a switch. The friction power comes from
// the friction LAW at the interpolated state, not from the recorded trajectory (otherwise the
// balance would be an identity): mu_k |v| for the exact model, xia_forces(...).friction . v for
// Xia's models.
#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d {

struct EnergyBalance {
  double t0 = 0.0, t1 = 0.0;
  double work_forcing = 0.0;    ///< int F . v dt
  double delta_kinetic = 0.0;   ///< |v(t1)|^2/2 - |v(t0)|^2/2
  double delta_potential = 0.0; ///< |q(t1)|^2/2 - |q(t0)|^2/2
  double viscous = 0.0;         ///< int xi_x x'^2 + xi_y y'^2 dt
  double friction = 0.0;        ///< int F_mu . v dt (the law)
  double slip_path = 0.0; ///< int |v| dt: the path length (exact law: friction = mu_k slip_path)
  /// work - (delta_kinetic + delta_potential + viscous + friction)
  double residual = 0.0;
  /// |work| + |delta_kinetic| + |delta_potential| + viscous + |friction|: the residual's scale
  double scale = 0.0;
  /// residual / scale, signed: compare its absolute value with a tolerance.
  double relative() const { return scale > 0.0 ? residual / scale : 0.0; }
};

/// The balance over [t0, t1] (clipped to the recorded range of the solution).
EnergyBalance energy_balance(const Scene&, const Solution&, double t0, double t1);

} // namespace coulomb2d
