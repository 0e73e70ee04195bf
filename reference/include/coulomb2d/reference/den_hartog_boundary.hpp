#pragma once
// Den Hartog's boundary: the largest r = mu/beta (mu_s = mu_k = mu) for which the non-stop motion
// of den_hartog.hpp exists, as a function of (Omega, xi) -- Den Hartog's chart.
#include <vector>

#include "coulomb2d/reference/den_hartog.hpp"

namespace coulomb2d::reference {

struct BoundaryPoint {
  double mu_over_beta;           ///< the largest r with a non-stop motion
  DenHartogFailure failed_above; ///< the first condition that fails just above r
  /// Condition (3) also fails just above r: the boundary is a stop at the turning point. With
  /// mu_s = mu_k a failure of (3) makes x'' < 0 just after the turning point, so (2) fails first;
  /// false means the boundary is a stop inside the half-period.
  bool turning_point_fails_above;
};

/// The boundary by a scan of r in (0, r_max] (r_max: where the root of X0 becomes imaginary, at
/// most 4) followed by bisection of `den_hartog(...).exists` to a bracket of one ulp.
/// At xi = 0, Omega = 1 (no steady state) it returns the limit pi/4 (failed_above = root).
BoundaryPoint den_hartog_boundary_point(double Omega, double xi);
/// den_hartog_boundary_point(Omega, xi).mu_over_beta.
double den_hartog_boundary(double Omega, double xi);

/// The undamped (xi = 0) boundary of condition (3) alone, in closed form: with a1 = 0 and
/// beta cos(phi) = -X0 (1 - Omega^2), condition (3) reads X0 Omega^2 >= mu, i.e.
///   mu/beta <= Omega^2 |V| / sqrt(1 + U^2 Omega^4),  V = 1/(1 - Omega^2),
///   U = tan(pi/(2 Omega))/Omega = sin(pi/Omega)/(Omega (1 + cos(pi/Omega))).
/// It tends to pi/4 as Omega -> 1 and to 1/sqrt(1 + pi^2/4) as Omega -> infinity.
double undamped_turning_point_boundary(double Omega);

struct BoundaryRow {
  double Omega;
  double xi;
  double mu_over_beta;
  DenHartogFailure failed_above;
  bool turning_point_fails_above;
};

/// The chart: one row per (xi, Omega), xi outer.
std::vector<BoundaryRow> den_hartog_chart(const std::vector<double>& Omegas,
                                          const std::vector<double>& xis);
/// The default chart: Omega = 0.2, 0.25, ..., 3 and xi in {0, 0.1, 0.5, 1}.
std::vector<BoundaryRow> den_hartog_chart();

} // namespace coulomb2d::reference
