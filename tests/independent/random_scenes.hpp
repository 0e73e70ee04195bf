#pragma once
// Random stick-slip scenes of the exact model for the agreement tests (fixed seeds): damping
// xi_x, xi_y in [0.2, 1.2] (unequal), mu_k in [0.15, 0.4], mu_s = mu_k (1 + [0, 0.3]), per axis
// beta in [0.25, 0.8], Omega from {0.2, 0.3, 0.4, 0.5, 0.6, 0.7} (a common period exists), phase
// in [0, 2 pi); rest at the origin; 2 common periods. A scene without a stick interval in its last
// period is drawn again (is_stick_slip decides it from the independent reference).
#include <cmath>
#include <numbers>
#include <random>

#include "coulomb2d/scene.hpp"

namespace coulomb2d::test {

inline Scene random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double Omegas[] = {0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  Scene s;
  s.title = "random stick-slip scene";
  s.system.xi_x = 0.2 + u(rng);
  s.system.xi_y = 0.2 + u(rng);
  s.system.mu_k = 0.15 + 0.25 * u(rng);
  s.system.mu_s = s.system.mu_k * (1.0 + 0.3 * u(rng));
  const auto axis = [&] {
    const double beta = 0.25 + 0.55 * u(rng);
    const double Omega = Omegas[static_cast<int>(6.0 * u(rng)) % 6];
    return AxisForcing({Harmonic{beta, Omega, 2.0 * std::numbers::pi * u(rng)}});
  };
  s.forcing.x = axis();
  s.forcing.y = axis();
  s.run.model = Model::exact;
  s.run.method = Method::event;
  s.run.periods = 2;
  return s;
}

} // namespace coulomb2d::test
