#pragma once
// Scene builders and small closed forms shared by the exact-model tests.
#include <cmath>
#include <numbers>
#include <vector>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d::test {

inline constexpr double pi = std::numbers::pi;

/// The exact model with the event method; forcing beta cos(Omega t + phi) per axis.
inline Scene exact_scene(double xi, double mu_s, double mu_k, double bx, double Ox, double px,
                         double by, double Oy, double py) {
  Scene s;
  s.title = "exact test scene";
  s.system = System{.xi_x = xi, .xi_y = xi, .mu_k = mu_k, .mu_s = mu_s};
  if (bx != 0.0) s.forcing.x = AxisForcing::harmonic(bx, Ox, px);
  if (by != 0.0) s.forcing.y = AxisForcing::harmonic(by, Oy, py);
  s.run.model = Model::exact;
  s.run.method = Method::event;
  return s;
}

/// The radius of the exact circle under a rotating force (docs/physics.md, Fig. 5):
/// [(1 - W^2)^2 + (xi W)^2] A^2 + 2 xi W mu_k A + mu_k^2 - beta^2 = 0, the positive root.
inline double circle_radius(double xi, double mu_k, double beta, double W) {
  const double a = (1.0 - W * W) * (1.0 - W * W) + xi * W * xi * W;
  const double b = 2.0 * xi * W * mu_k;
  const double c = mu_k * mu_k - beta * beta;
  return (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
}

} // namespace coulomb2d::test
