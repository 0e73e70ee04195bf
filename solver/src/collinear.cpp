// collinear_direction(scene): the line of a scene whose motion provably stays 1-D.
// The motion stays on the line through the origin along d when the forcing vector is d times one
// scalar function of time, the start position and velocity lie on that line and the damping is
// isotropic: then the perpendicular component obeys a homogeneous linear ODE from zero data with
// friction along the line (docs/physics.md, "The exact isotropic Coulomb law").
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "coulomb2d/solve.hpp"

namespace coulomb2d {

namespace {

// The harmonics of one axis grouped by frequency: sum beta e^{i phi} per distinct Omega >= 0.
struct Phasor {
  double Omega = 0.0;
  std::complex<double> x{}, y{};
};

void add_axis(std::vector<Phasor>& out, const AxisForcing& axis, bool is_y) {
  for (Harmonic h : axis.harmonics()) {
    if (h.beta == 0.0) continue;
    if (h.Omega < 0.0) {
      h.Omega = -h.Omega;
      h.phi = -h.phi;
    } // cos(-W t + p) = cos(W t - p)
    // A constant term (Omega = 0) is the real number beta cos(phi).
    const std::complex<double> a = h.Omega == 0.0
                                       ? std::complex<double>(h.beta * std::cos(h.phi), 0.0)
                                       : std::polar(h.beta, h.phi);
    auto it = std::find_if(out.begin(), out.end(), [&](const Phasor& p) {
      return std::abs(p.Omega - h.Omega) <= 1e-12 * std::max(p.Omega, h.Omega);
    });
    if (it == out.end()) {
      out.push_back({h.Omega, {}, {}});
      it = out.end() - 1;
    }
    (is_y ? it->y : it->x) += a;
  }
}

bool on_line(Vec2 d, Vec2 a) {
  return std::abs(cross(d, a)) <= 1e-14 * (1.0 + norm(a));
}

} // namespace

std::optional<Vec2> collinear_direction(const Scene& scene) {
  if (!scene.system.isotropic_damping()) return std::nullopt;
  std::vector<Phasor> ph;
  add_axis(ph, scene.forcing.x, false);
  add_axis(ph, scene.forcing.y, true);
  const Vec2 q0 = position(scene.start), v0 = velocity(scene.start);

  Vec2 d{1.0, 0.0};
  double scale = 0.0;
  const Phasor* lead = nullptr;
  for (const Phasor& p : ph) {
    const double n = std::hypot(std::abs(p.x), std::abs(p.y));
    if (n > scale) {
      scale = n;
      lead = &p;
    }
  }
  if (lead) {
    // (X, Y) = a (dx, dy) with a complex and d real: X and Y in phase or in anti-phase.
    const std::complex<double> xy = lead->x * std::conj(lead->y);
    if (std::abs(xy.imag()) > 1e-12 * scale * scale) return std::nullopt;
    d = Vec2{std::abs(lead->x), xy.real() < 0.0 ? -std::abs(lead->y) : std::abs(lead->y)};
    d = d / norm(d);
    for (const Phasor& p : ph) // every phasor pair on the same real line
      if (std::abs(d.y * p.x - d.x * p.y) > 1e-12 * scale) return std::nullopt;
  } else if (norm(q0) > 0.0) {
    d = q0 / norm(q0); // unforced: the line through the start position
  } else if (norm(v0) > 0.0) {
    d = v0 / norm(v0);
  }
  if (!on_line(d, q0) || !on_line(d, v0)) return std::nullopt;
  if (d.x < 0.0 || (d.x == 0.0 && d.y < 0.0)) d = -d; // a canonical orientation
  return d;
}

} // namespace coulomb2d
