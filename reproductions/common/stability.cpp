// The stability of a figure's orbit (stability.hpp).
#include "stability.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "coulomb2d/orbits/orbit_json.hpp"
#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/reference/circle_floquet.hpp"
#include "coulomb2d/reference/den_hartog_floquet.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

namespace coulomb2d::repro {

namespace {

json multipliers_json(const std::vector<std::complex<double>>& mu) {
  json a = json::array();
  for (const auto& m : mu) a.push_back({{"re", m.real()}, {"im", m.imag()}, {"abs", std::abs(m)}});
  return a;
}

// The largest distance between two multiplier sets, matched greedily.
double set_distance(const std::vector<std::complex<double>>& a,
                    std::vector<std::complex<double>> b) {
  double worst = 0.0;
  for (const auto& x : a) {
    if (b.empty()) return INFINITY;
    std::size_t best = 0;
    for (std::size_t j = 1; j < b.size(); ++j)
      if (std::abs(b[j] - x) < std::abs(b[best] - x)) best = j;
    worst = std::max(worst, std::abs(b[best] - x));
    b.erase(b.begin() + static_cast<long>(best));
  }
  return worst;
}

// The single harmonic of an axis (nullptr when not exactly one term).
const Harmonic* one_term(const AxisForcing& a) {
  return a.harmonics().size() == 1 && a.harmonic_only() ? a.harmonics().data() : nullptr;
}

// The rotating force: equal amplitudes and frequencies, phases pi/2 apart, isotropic damping.
bool rotating_force(const Scene& s) {
  const Harmonic *x = one_term(s.forcing.x), *y = one_term(s.forcing.y);
  if (!x || !y || !s.system.isotropic_damping()) return false;
  const double dphi = std::remainder(y->phi - x->phi, 2.0 * std::numbers::pi);
  return x->beta == y->beta && x->Omega == y->Omega &&
         std::abs(std::abs(dphi) - 0.5 * std::numbers::pi) < 1e-12;
}

// The 1-D oscillator along x: forcing on x only.
bool one_dimensional(const Scene& s) {
  return one_term(s.forcing.x) && s.forcing.y.unforced() && s.start[iy] == 0.0 &&
         s.start[ivy] == 0.0;
}

} // namespace

json add_stability(Results& res, const std::string& prefix, const Run& exact) {
  Scene scene = exact.scene;
  orbits::OrbitOptions o;
  o.samples = false;
  const auto orb = orbits::periodic_orbit(scene, o);
  json j = orbits::orbit_json(scene, orb);
  res.check_true(prefix + "_orbit_converged", orb.converged, Kind::quantitative,
                 "Newton on the period map from a 3-period marching run: residual " +
                     fmt(orb.residual, 3) + " (tolerance " + fmt(orb.residual_tolerance, 3) +
                     "), " + std::to_string(orb.newton_iterations) + " iterations; " + orb.message);
  if (!orb.converged) {
    res.extra()["stability"][prefix] = j;
    return j;
  }
  // The figure's run at its window start (0 mod k T): it marched to the orbit, if it is stable.
  const State x0 = interpolate(exact.sol, exact.an.window.begin);
  double d = 0.0;
  for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(x0[i] - orb.fixed_point[i]));
  // the run's own distance from periodicity bounds how far from the orbit it can be
  res.check_at_most(prefix + "_orbit_is_the_run's", d, 1e-9 + 10.0 * exact.an.steady_residual,
                    Kind::quantitative,
                    "max |fixed point - the exact run's state at its window start| (the run's "
                    "steady residual " +
                        fmt(exact.an.steady_residual, 3) +
                        " allows 10x that + 1e-9); stable: " + (orb.stable ? "yes" : "no"));
  if (orb.full_stop && !orb.line && orb.multipliers.size() == 4)
    res.check_at_most(prefix + "_orbit_zero_multipliers",
                      std::max(std::abs(orb.multipliers[2]), std::abs(orb.multipliers[3])), 1e-12,
                      Kind::quantitative,
                      "a full stop maps every nearby state onto the stop position: two multipliers "
                      "exactly 0 (the two smallest |mu|)");
  const System& sy = scene.system;
  if (rotating_force(scene)) {
    const Harmonic& h = *one_term(scene.forcing.x);
    const auto ref = reference::circle_floquet(h.beta, h.Omega, sy.xi_x, sy.mu_k);
    if (ref.exists) {
      const std::vector<std::complex<double>> r(ref.multipliers.begin(), ref.multipliers.end());
      // issue 15's 1e-9: the error converges like C rtol, C <= 644 measured over circles of
      // xi 0 ... 1 (tests/orbits/closed_form_test.cpp), i.e. <= 6.4e-10 at the default 1e-12
      res.check(prefix + "_circle_multipliers", set_distance(r, orb.multipliers), 0.0, 1e-9,
                Kind::quantitative,
                "all four multipliers against exp(l_i T) of the rotating frame's quartic "
                "(reference::circle_floquet), largest distance");
      j["closed_form_multipliers"] = multipliers_json(r);
      double det = 1.0;
      for (const auto& m : orb.multipliers) det *= std::abs(m);
      if (ref.log_determinant > -50.0)
        res.check(prefix + "_circle_liouville", std::log(det), ref.log_determinant,
                  1e-9 * std::abs(ref.log_determinant), Kind::quantitative,
                  "log |det M| against -(2 xi + mu_k/(A Omega)) T (Liouville)");
      else
        res.note(prefix + ": det M = exp(" + fmt(ref.log_determinant, 6) +
                 ") underflows the product of the computed multipliers: not compared");
    }
  }
  if (orb.line && one_dimensional(scene) && orb.stops_per_period == 0.0) {
    const Harmonic& h = *one_term(scene.forcing.x);
    const auto ref = reference::den_hartog_floquet({h.beta, h.Omega, sy.xi_x, sy.mu_k, sy.mu_s});
    if (ref.exists) {
      const auto& b = orb.inline_block;
      const double det = b[0][0] * b[1][1] - b[0][1] * b[1][0];
      // issue 15 asks 1e-9; closed-form slides and saltations: round-off, measured <= 2.7e-15
      res.check(prefix + "_den_hartog_det", det / ref.determinant - 1.0, 0.0, 1e-12,
                Kind::quantitative,
                "the in-line block's det against e^(-xi T) ((F_t - mu_k)/(F_t + mu_k))^2 "
                "(reference::den_hartog_floquet), relative; saltation factor " +
                    fmt(ref.saltation, 6));
    }
  }
  res.note(prefix + ": multipliers " + multipliers_json(orb.multipliers).dump() +
           ", spectral radius " + fmt(orb.spectral_radius, 6) + ", " +
           (orb.stable ? "stable" : "not stable") + " (" + orb.differentiable_reason + ")");
  res.extra()["stability"][prefix] = j;
  return j;
}

json add_stability(Results& res, const std::string& prefix, const SceneRuns& runs) {
  json j = add_stability(res, prefix, runs.exact);
  for (const Run* r : {&runs.xia, &runs.iso}) {
    orbits::OrbitOptions o;
    o.samples = false;
    const auto orb = orbits::periodic_orbit(r->scene, o);
    json x = {{"model", std::string(to_string(r->scene.run.model))},
              {"alpha", r->scene.run.alpha},
              {"converged", orb.converged},
              {"multipliers", multipliers_json(orb.multipliers)},
              {"spectral_radius", orb.spectral_radius},
              {"stable", orb.stable}};
    res.extra()["stability"][prefix]["xia_models"].push_back(x);
  }
  return res.extra()["stability"][prefix];
}

} // namespace coulomb2d::repro
