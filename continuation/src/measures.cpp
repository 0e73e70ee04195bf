// One period of an orbit measured (orbit_branch.hpp, measure_orbit): the slip path length and the
// energy balance from the orbit's own (PeriodicOrbit::energy), the phase lag from the first
// maximum of x on its samples.
#include <cmath>
#include <numbers>

#include "coulomb2d/continuation/orbit_branch.hpp"
#include "coulomb2d/trajectory.hpp"

namespace coulomb2d::continuation {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// The forcing axis that sets the phase: x when it is one harmonic, else y (nullopt: neither).
struct PhaseRef {
  int axis;
  double Omega, phi;
};
std::optional<PhaseRef> phase_reference(const Scene& scene) {
  for (int axis = 0; axis < 2; ++axis) {
    const AxisForcing& f = axis == 0 ? scene.forcing.x : scene.forcing.y;
    if (!f.harmonic_only()) continue;
    int forced = 0;
    Harmonic h{};
    for (const Harmonic& k : f.harmonics())
      if (k.beta != 0.0) {
        ++forced;
        h = k;
      }
    if (forced == 1 && h.Omega > 0.0) {
      // beta cos(Omega t + phi) with beta < 0 is |beta| cos(Omega t + phi + pi)
      return PhaseRef{axis, h.Omega, h.beta > 0.0 ? h.phi : h.phi + std::numbers::pi};
    }
  }
  return std::nullopt;
}

// The first time in the period where coordinate `axis` takes its maximum: the sample with the
// largest value, refined to the zero of the velocity in the adjacent intervals (bisection on
// the dense output); an event sample with zero velocity is the time itself.
double first_maximum_time(const std::vector<Sample>& S, int axis) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < S.size(); ++i)
    if (S[i].state[axis] > S[best].state[axis]) best = i;
  const double vb = S[best].state[2 + axis];
  if (vb == 0.0) return S[best].t;
  // the velocity changes sign from + to - around the maximum: in [best-1, best] if vb < 0,
  // else in [best, best+1]
  std::size_t i = vb < 0.0 ? (best > 0 ? best - 1 : best) : best;
  if (i + 1 >= S.size()) return S[best].t;
  const Sample &a = S[i], &b = S[i + 1];
  if (!(b.t > a.t)) return S[best].t;
  double lo = a.t, hi = b.t;
  const auto v = [&](double t) { return interpolate_in(a, b, t)[2 + axis]; };
  if (!(v(lo) >= 0.0 && v(hi) <= 0.0)) return S[best].t;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * (1.0 + std::abs(hi)); ++k) {
    const double m = 0.5 * (lo + hi);
    (v(m) >= 0.0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

} // namespace

double stops_per_period(const orbits::PeriodicOrbit& orbit) {
  const double T = orbit.period, eps = 1e-9 * T;
  std::vector<StickInterval> k;
  for (const StickInterval& s : orbit.stick_intervals)
    if (s.end > s.begin) k.push_back(s);
  if (k.size() == 1 && k.front().begin <= eps && k.front().end >= T - eps) return 0.0; // rest
  double n = static_cast<double>(k.size());
  // periodic: stuck at t0 is stuck at t0 + T, one stop seen in two pieces
  if (k.size() >= 2 && k.front().begin <= eps && k.back().end >= T - eps) n -= 1.0;
  return n;
}

void measure_orbit(const Scene& scene, const orbits::PeriodicOrbit& orbit, OrbitPoint& p) {
  p.stops_per_period = stops_per_period(orbit);
  p.max_abs_x = orbit.max_abs_x;
  p.max_abs_y = orbit.max_abs_y;
  p.max_radius = orbit.max_radius;
  const std::vector<Sample>& S = orbit.samples;
  if (S.size() < 2) {
    p.slip_path_length = p.dissipation_per_period = p.work_forcing = p.viscous = NAN;
    p.energy_residual = p.phase = NAN;
    return;
  }
  // The period's energy balance (the orbit's, energy_balance: 8-point Gauss-Legendre on each
  // sample interval, never across a switch).
  const EnergyBalance& e = orbit.energy;
  p.slip_path_length = e.slip_path;
  // Exact law: |F_mu| = mu_k while sliding, F_mu.v = 0 while stuck (v = 0): the friction work is
  // mu_k times the slip path. Xia's models have no such identity: their friction law's work.
  p.dissipation_per_period =
      scene.run.model == Model::exact ? scene.system.mu_k * e.slip_path : e.friction;
  p.work_forcing = e.work_forcing;
  p.viscous = e.viscous;
  p.delta_energy = e.delta_kinetic + e.delta_potential;
  p.energy_residual = p.work_forcing - p.viscous - p.dissipation_per_period - p.delta_energy;
  p.phase = NAN;
  if (const auto ref = phase_reference(scene)) {
    const double t_x = first_maximum_time(S, ref->axis);
    // the forcing's maximum: Omega t + phi = 0 (mod 2 pi)
    double lag = std::fmod(ref->Omega * t_x + ref->phi, two_pi);
    if (lag < 0.0) lag += two_pi;
    p.phase = lag;
  }
}

} // namespace coulomb2d::continuation
