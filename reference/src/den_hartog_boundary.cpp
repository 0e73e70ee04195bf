// Den Hartog's boundary (chart) by scan and bisection of the existence test.
#include "coulomb2d/reference/den_hartog_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "coulomb2d/reference/linear_flow.hpp"

namespace coulomb2d::reference {

namespace {
constexpr double pi = std::numbers::pi;

DenHartog at_ratio(double Omega, double xi, double r) {
  return den_hartog({1.0, Omega, xi, r, r});
}
} // namespace

BoundaryPoint den_hartog_boundary_point(double Omega, double xi) {
  if (xi == 0.0 && Omega == 1.0) return {0.25 * pi, DenHartogFailure::root, false};
  // Condition (1) fails for r > r_root = P Omega/|a2| (beta = 1).
  const auto a = den_hartog_coefficients(Omega, xi);
  const double P = linear_response(Omega, xi).gain;
  double r_max = 4.0;
  if (!std::isfinite(a[1])) return {0.0, DenHartogFailure::root, false};
  if (a[1] != 0.0) r_max = std::min(r_max, P * Omega / std::abs(a[1]));
  // Scan for the largest existing grid point, then bisect the step of `exists` above it.
  constexpr int n = 256;
  double lo = 0.0, hi = r_max;
  bool found_failure = false;
  for (int k = n; k >= 1; --k) {
    const double r = r_max * k / n;
    if (at_ratio(Omega, xi, r).exists) {
      lo = r;
      break;
    }
    hi = r;
    found_failure = true;
  }
  if (!found_failure) return {r_max, DenHartogFailure::root, false};
  if (lo == 0.0 && !at_ratio(Omega, xi, 0.0).exists) return {0.0, DenHartogFailure::root, false};
  for (int i = 0; i < 200 && std::nextafter(lo, hi) < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (at_ratio(Omega, xi, mid).exists ? lo : hi) = mid;
  }
  // Which condition fails just above: at a relative offset 1e-9, far above round-off (at one ulp
  // above, conditions (2) and (3) coincide when (3) binds and round-off decides).
  const DenHartog above = at_ratio(Omega, xi, std::max(hi, lo * (1.0 + 1e-9) + 1e-12));
  return {lo, above.failed_condition,
          above.failed_condition != DenHartogFailure::root && !above.turning_ok};
}

double den_hartog_boundary(double Omega, double xi) {
  return den_hartog_boundary_point(Omega, xi).mu_over_beta;
}

double undamped_turning_point_boundary(double Omega) {
  // r_3 = Omega^2 |V| / sqrt(1 + U^2 Omega^4) = Omega^2 / hypot(1 - Omega^2, U Omega^2 (1 -
  // Omega^2)); at Omega = 1, U (1 - Omega^2) -> 4/pi and r_3 -> pi/4.
  if (Omega == 1.0) return 0.25 * pi;
  const double one_minus = (1.0 - Omega) * (1.0 + Omega);
  const double U = std::tan(0.5 * pi / Omega) / Omega;
  return Omega * Omega / std::hypot(one_minus, U * Omega * Omega * one_minus);
}

std::vector<BoundaryRow> den_hartog_chart(const std::vector<double>& Omegas,
                                          const std::vector<double>& xis) {
  std::vector<BoundaryRow> rows;
  rows.reserve(Omegas.size() * xis.size());
  for (const double xi : xis)
    for (const double Omega : Omegas) {
      const BoundaryPoint b = den_hartog_boundary_point(Omega, xi);
      rows.push_back({Omega, xi, b.mu_over_beta, b.failed_above, b.turning_point_fails_above});
    }
  return rows;
}

std::vector<BoundaryRow> den_hartog_chart() {
  std::vector<double> Omegas;
  for (int i = 0; i <= 56; ++i) Omegas.push_back((20.0 + 5.0 * i) / 100.0);
  return den_hartog_chart(Omegas, {0.0, 0.1, 0.5, 1.0});
}

} // namespace coulomb2d::reference
