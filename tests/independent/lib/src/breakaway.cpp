#include "breakaway.hpp"

#include <cmath>
#include <limits>

namespace coulomb2d::independent::detail {

namespace {

struct Search {
  const HarmonicForcing& F;
  double qx, qy, mu_s, M, margin, min_width;
  std::int64_t& calls;

  double g(double t) const {
    ++calls;
    const auto f = F.value(t);
    const double dx = f[0] - qx, dy = f[1] - qy;
    return dx * dx + dy * dy - mu_s * mu_s;
  }

  // The earliest point found in (a, b] with g > margin, given g(a) <= margin; `lo` is set to the
  // start of the last interval examined (g(lo) <= margin), which brackets the crossing.
  std::optional<double> first_above(double a, double b, double ga, double gb, double& lo,
                                    int depth = 0) const {
    if (depth > 200) return std::nullopt; // (unreachable: widths halve to adjacent doubles)
    if (std::max(ga, gb) + M * (b - a) * (b - a) / 8.0 <= margin) return std::nullopt;
    const double m = a + 0.5 * (b - a);
    if (b - a <= min_width || !(m > a && m < b)) { // (or adjacent doubles)
      if (gb > margin) {
        lo = a;
        return b;
      }
      return std::nullopt;
    }
    const double gm = g(m);
    if (auto p = first_above(a, m, ga, gm, lo, depth + 1)) return p;
    if (gm > margin) { // (only when the left half's search ended on a touch)
      lo = a;
      return m;
    }
    return first_above(m, b, gm, gb, lo, depth + 1);
  }
};

} // namespace

std::optional<double> breakaway_time(const HarmonicForcing& F, double qx, double qy, double mu_s,
                                     double t0, double t1, std::int64_t& calls) {
  const double q = std::hypot(qx, qy);
  if (F.max_frequency() == 0.0 || q + F.bound(0) < mu_s * (1.0 - 1e-12)) return std::nullopt;
  const double eps = std::numeric_limits<double>::epsilon();
  const double h = 1.0 / (16.0 * F.max_frequency());
  const double M = 2.0 * (F.bound(1) * F.bound(1) + (F.bound(0) + q) * F.bound(2));
  const Search s{F, qx, qy, mu_s, M, 64.0 * eps * std::max(mu_s * mu_s, 1e-300), 1e-13 * h, calls};
  double a = t0, ga = s.g(a);
  while (a < t1) {
    const double b = std::min(t1, a + h);
    const double gb = s.g(b);
    double lo = a;
    if (const auto p = s.first_above(a, b, std::min(ga, s.margin), gb, lo)) {
      // bisection of g = 0 on [lo, p] to adjacent doubles, ending on the side g >= 0
      double x0 = lo, x1 = *p;
      if (s.g(x0) >= 0.0) return x0;
      while (true) {
        const double m = x0 + 0.5 * (x1 - x0);
        if (m <= x0 || m >= x1) break;
        (s.g(m) >= 0.0 ? x1 : x0) = m;
      }
      return x1;
    }
    a = b;
    ga = gb;
  }
  return std::nullopt;
}

} // namespace coulomb2d::independent::detail
