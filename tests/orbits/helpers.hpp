#pragma once
// Scenes and finite differences for the orbit tests.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/scene_file.hpp"

namespace orbit_test {

using namespace coulomb2d;
constexpr double pi = std::numbers::pi;

inline Scene repro_scene(const std::string& file, Model model = Model::exact) {
  Scene s = read_scene(std::string(COULOMB2D_SOURCE_DIR) + "/reproductions/scenes/" + file);
  s.run.model = model;
  s.run.method = Method::automatic;
  return s;
}

/// The rotating force beta (cos Omega t, sin Omega t) on the symmetric oscillator.
inline Scene circle_scene(double beta, double Omega, double xi, double mu) {
  Scene s;
  s.title = "rotating force";
  s.system.xi_x = xi;
  s.system.xi_y = xi;
  s.system.mu_s = mu;
  s.system.mu_k = mu;
  s.forcing.x = AxisForcing::harmonic(beta, Omega, 0.0);
  s.forcing.y = AxisForcing::harmonic(beta, Omega, -0.5 * pi);
  s.run.model = Model::exact;
  return s;
}

/// The 1-D oscillator x'' + xi x' + x + mu_k sgn(x') = beta cos(Omega t) (forcing along x).
inline Scene line_scene(double beta, double Omega, double xi, double mu_k, double mu_s) {
  Scene s;
  s.title = "1-D";
  s.system.xi_x = xi;
  s.system.xi_y = xi;
  s.system.mu_s = mu_s;
  s.system.mu_k = mu_k;
  s.forcing.x = AxisForcing::harmonic(beta, Omega, 0.0);
  s.run.model = Model::exact;
  return s;
}

inline Eigen::Matrix4d to_eigen(const orbits::Mat4& m) {
  Eigen::Matrix4d a;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a(i, j) = m[i][j];
  return a;
}

/// The fourth-order central difference of the period map's state (no Jacobian) at s:
/// (8 (P(s + h e_j) - P(s - h e_j)) - (P(s + 2h e_j) - P(s - 2h e_j))) / (12 h); its truncation
/// error is h^4 |P^(5)|/30.
inline Eigen::Matrix4d fd_jacobian(const Scene& scene, double t0, const State& s, double dur,
                                   double h, double rtol) {
  orbits::PeriodMapOptions o;
  o.rtol = rtol;
  o.jacobian = false;
  Eigen::Matrix4d J;
  for (int j = 0; j < 4; ++j) {
    std::array<State, 4> p;
    const double off[4] = {h, -h, 2 * h, -2 * h};
    for (int k = 0; k < 4; ++k) {
      State x = s;
      x[j] += off[k];
      p[k] = orbits::period_map(scene, t0, x, dur, o).state;
    }
    for (int i = 0; i < 4; ++i)
      J(i, j) = (8.0 * (p[0][i] - p[1][i]) - (p[2][i] - p[3][i])) / (12.0 * h);
  }
  return J;
}

/// The eigenvalues of a matrix by decreasing modulus.
inline std::vector<std::complex<double>> eig(const Eigen::Matrix4d& a) {
  const Eigen::EigenSolver<Eigen::Matrix4d> es(a, false);
  std::vector<std::complex<double>> v;
  for (int i = 0; i < 4; ++i) v.push_back(es.eigenvalues()[i]);
  std::sort(v.begin(), v.end(), [](auto x, auto y) { return std::abs(x) > std::abs(y); });
  return v;
}

} // namespace orbit_test
