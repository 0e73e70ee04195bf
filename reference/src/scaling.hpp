#pragma once
// Scaled arithmetic for the closed forms. The 1-D and the circular problems are homogeneous of
// degree one in the forces and positions: with x = s u,
//   u'' + xi u' + u + (mu_k/s) sgn(u') = (beta/s) cos(Omega t),
// so a solution for (beta, mu_k, mu_s) is s times the solution for (beta, mu_k, mu_s)/s, with
// the same phases and times. Solving at s = a power of two near the largest force makes the
// scaling exact (no rounding) and keeps every intermediate (beta^2, P^2 - m^2, ...) far from
// overflow and underflow: Den Hartog said "no solution" for beta >= ~1e154 (overflow of a
// square) and was wrong for beta ~ 1e-300 (underflow).
#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace coulomb2d::reference::detail {

/// A power of two within a factor 2 of the largest finite |v| (1 when all are 0 or not finite).
inline double force_scale(std::initializer_list<double> values) {
  double m = 0.0;
  for (double v : values)
    if (std::isfinite(v)) m = std::max(m, std::abs(v));
  if (!(m > 0.0)) return 1.0;
  int e = 0;
  std::frexp(m, &e); // m = f 2^e, 0.5 <= f < 1
  return std::ldexp(1.0, e);
}

} // namespace coulomb2d::reference::detail
