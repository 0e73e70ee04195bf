#pragma once
// Private helpers: bracketed scalar roots (Boost.Math TOMS 748) to full double precision.
#include <boost/math/tools/roots.hpp>
#include <cstdint>
#include <utility>

namespace coulomb2d::reference::detail {

/// The root of f in [lo, hi], where f(lo) and f(hi) have opposite signs (or one is 0).
template <class F> double bracketed_root(F f, double lo, double hi, double flo, double fhi) {
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  std::uintmax_t iterations = 200;
  const auto tol = boost::math::tools::eps_tolerance<double>(52);
  const auto [a, b] = boost::math::tools::toms748_solve(f, lo, hi, flo, fhi, tol, iterations);
  return 0.5 * (a + b);
}

} // namespace coulomb2d::reference::detail
