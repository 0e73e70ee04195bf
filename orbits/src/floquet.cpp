// Floquet multipliers (eigenvalues of the monodromy) and the kind of the critical one.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "coulomb2d/orbits/periodic_orbit.hpp"

namespace coulomb2d::orbits {

namespace {

template <int N> std::vector<std::complex<double>> eig(const Eigen::Matrix<double, N, N>& A) {
  std::vector<std::complex<double>> out;
  if (!A.allFinite()) return out;
  const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> es(A, false);
  for (int i = 0; i < N; ++i) out.push_back(es.eigenvalues()[i]);
  std::stable_sort(out.begin(), out.end(),
                   [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  return out;
}

} // namespace

std::vector<std::complex<double>> floquet_multipliers(const Mat4& M) {
  Eigen::Matrix4d A;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A(i, j) = M[i][j];
  return eig<4>(A);
}

std::vector<std::complex<double>> eigenvalues2(const Mat2& M) {
  Eigen::Matrix2d A;
  A << M[0][0], M[0][1], M[1][0], M[1][1];
  return eig<2>(A);
}

CriticalKind critical_kind(const std::vector<std::complex<double>>& mu, double near) {
  if (mu.empty()) return CriticalKind::none;
  const std::complex<double> m = mu.front(); // the largest modulus
  if (std::abs(m) < 1.0 - near) return CriticalKind::none;
  // a complex pair: the imaginary part beyond round-off of the modulus
  if (std::abs(m.imag()) > 1e-9 * std::max(1.0, std::abs(m))) return CriticalKind::neimark_sacker;
  return m.real() > 0.0 ? CriticalKind::fold : CriticalKind::period_doubling;
}

std::string_view to_string(CriticalKind k) {
  switch (k) {
  case CriticalKind::none:
    return "none";
  case CriticalKind::fold:
    return "fold";
  case CriticalKind::period_doubling:
    return "period_doubling";
  case CriticalKind::neimark_sacker:
    return "neimark_sacker";
  case CriticalKind::neutral:
    return "neutral";
  }
  return "none";
}

std::string_view to_string(OrbitStatus s) {
  switch (s) {
  case OrbitStatus::converged:
    return "converged";
  case OrbitStatus::not_converged:
    return "not_converged";
  case OrbitStatus::failed:
    return "failed";
  }
  return "failed";
}

} // namespace coulomb2d::orbits
