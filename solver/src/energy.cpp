// energy_balance: the work-energy identity of a solution with 8-point Gauss-Legendre quadrature
// of the quintic Hermite dense output on every sample interval (exact for polynomials of degree
// 15, so its error is far below the interpolation error of the dense output).
#include "coulomb2d/energy.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "coulomb2d/trajectory.hpp"
#include "coulomb2d/xia_model.hpp"

namespace coulomb2d {

namespace {

// Nodes and weights of 8-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 4> gl_x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                     0.9602898564975363};
constexpr std::array<double, 4> gl_w{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};

} // namespace

EnergyBalance energy_balance(const Scene& scene, const Solution& sol, double t0, double t1) {
  EnergyBalance b;
  if (sol.samples.size() < 2) return b;
  t0 = std::max(t0, sol.samples.front().t);
  t1 = std::min(t1, sol.samples.back().t);
  b.t0 = t0;
  b.t1 = t1;
  if (!(t1 > t0)) return b;
  const System& sys = scene.system;
  const bool exact = scene.run.model == Model::exact;
  const XiaParameters xia{sys, scene.run.alpha, scene.run.model == Model::xia_isotropic,
                          scene.run.stick_resultant};
  // power terms at one time inside the interval [a, b]
  const auto add = [&](const Sample& a, const Sample& c, double t, double w) {
    const State s = interpolate_in(a, c, t);
    const Vec2 q = position(s), v = velocity(s);
    const Vec2 F = scene.forcing.value(t);
    b.work_forcing += w * dot(F, v);
    b.viscous += w * (sys.xi_x * v.x * v.x + sys.xi_y * v.y * v.y);
    const double speed = norm(v);
    const double P = exact ? sys.mu_k * speed : dot(xia_forces(xia, F, q, v).friction, v);
    b.friction += w * P;
    b.slip_path += w * speed;
  };
  const auto& S = sol.samples;
  for (std::size_t i = 0; i + 1 < S.size(); ++i) {
    const double lo = std::max(S[i].t, t0), hi = std::min(S[i + 1].t, t1);
    if (!(hi > lo)) continue; // zero-length intervals (switches) and intervals outside
    const double m = 0.5 * (lo + hi), r = 0.5 * (hi - lo);
    for (std::size_t k = 0; k < gl_x.size(); ++k) {
      add(S[i], S[i + 1], m - r * gl_x[k], r * gl_w[k]);
      add(S[i], S[i + 1], m + r * gl_x[k], r * gl_w[k]);
    }
  }
  const State s0 = interpolate(sol, t0), s1 = interpolate(sol, t1);
  const auto half_sq = [](Vec2 a) { return 0.5 * dot(a, a); };
  b.delta_kinetic = half_sq(velocity(s1)) - half_sq(velocity(s0));
  b.delta_potential = half_sq(position(s1)) - half_sq(position(s0));
  b.residual = b.work_forcing - (b.delta_kinetic + b.delta_potential + b.viscous + b.friction);
  b.scale = std::abs(b.work_forcing) + std::abs(b.delta_kinetic) + std::abs(b.delta_potential) +
            b.viscous + std::abs(b.friction);
  return b;
}

} // namespace coulomb2d
