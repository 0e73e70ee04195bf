// period_map(): the model's flow with its Jacobian (period_map.hpp).
#include "coulomb2d/orbits/period_map.hpp"

#include <cmath>

#include "coulomb2d/solve.hpp"
#include "flows.hpp"

namespace coulomb2d::orbits {

namespace {

AxisForcing shifted(const AxisForcing& a, double t_s) {
  std::vector<Harmonic> h = a.harmonics();
  for (Harmonic& k : h) k.phi += k.Omega * t_s; // cos(Omega (t + t_s) + phi)
  return AxisForcing(std::move(h));
}

} // namespace

Scene time_shifted(const Scene& scene, double t_s) {
  Scene out = scene;
  if (t_s == 0.0) return out;
  out.forcing.x = shifted(scene.forcing.x, t_s);
  out.forcing.y = shifted(scene.forcing.y, t_s);
  return out;
}

PeriodMapResult period_map(const Scene& scene, double t0, const State& s, double duration,
                           const PeriodMapOptions& options) {
  detail::FlowTolerances tol;
  tol.rtol = options.rtol.value_or(effective_rtol(scene.run));
  tol.atol = options.atol.value_or(options.rtol ? tol.rtol / 100.0 : effective_atol(scene.run));
  tol.jacobian = options.jacobian;
  if (!scene.forcing.harmonic_only()) {
    PeriodMapResult r;
    r.message = "the period map needs harmonic forcing (a time series has no phase shift)";
    return r;
  }
  if (scene.run.model != Model::exact) return detail::xia_flow(scene, t0, s, duration, tol);
  Scene probe = scene;
  probe.start = s;
  if (const auto d = collinear_direction(probe))
    return detail::exact_flow_line(scene, *d, t0, s, duration, tol);
  return detail::exact_flow_2d(scene, t0, s, duration, tol);
}

} // namespace coulomb2d::orbits
