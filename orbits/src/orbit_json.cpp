// The JSON of `coulomb2d orbit --json` (orbit_json.hpp).
#include "coulomb2d/orbits/orbit_json.hpp"

#include <cmath>

namespace coulomb2d::orbits {

namespace {

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}
nlohmann::json state_json(const State& s) {
  return {number(s[0]), number(s[1]), number(s[2]), number(s[3])};
}
nlohmann::json multipliers_json(const std::vector<std::complex<double>>& mu) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : mu)
    a.push_back({{"re", number(m.real())}, {"im", number(m.imag())}, {"abs", number(std::abs(m))}});
  return a;
}
template <std::size_t N> nlohmann::json matrix_json(const std::array<std::array<double, N>, N>& m) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& row : m) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : row) r.push_back(number(v));
    a.push_back(r);
  }
  return a;
}

} // namespace

nlohmann::json orbit_json(const Scene& scene, const PeriodicOrbit& o) {
  nlohmann::json j;
  j["status"] = std::string(to_string(o.status));
  j["converged"] = o.converged;
  j["message"] = o.message;
  j["model"] = std::string(to_string(o.model));
  if (o.model != Model::exact) j["alpha"] = scene.run.alpha;
  j["solver"] = o.solver;
  j["multiple"] = o.multiple;
  j["period"] = number(o.period);
  j["window_start"] = number(o.window_start);
  j["fixed_point"] = state_json(o.fixed_point);
  j["section_time"] = number(o.section_time);
  j["section_state"] = state_json(o.section_state);
  j["residual"] = number(o.residual);
  j["residual_tolerance"] = number(o.residual_tolerance);
  j["residual_solver"] = number(o.residual_solver);
  j["newton_iterations"] = o.newton_iterations;
  j["multipliers"] = multipliers_json(o.multipliers);
  j["spectral_radius"] = number(o.spectral_radius);
  j["stable"] = o.stable;
  j["stability_margin"] = o.stability_margin;
  j["critical"] = std::string(to_string(o.critical));
  j["differentiable"] = o.differentiable;
  j["differentiable_reason"] = o.differentiable_reason;
  if (o.line) {
    nlohmann::json l;
    l["direction"] = {o.line->x, o.line->y};
    l["inline_block"] = matrix_json(o.inline_block);
    l["inline_multipliers"] = multipliers_json(o.inline_multipliers);
    nlohmann::json t = nlohmann::json::array();
    for (const auto& p : o.transverse)
      t.push_back({{"size", p.size},
                   {"block", matrix_json(p.block)},
                   {"growth", number(p.growth)},
                   {"inline_drift", number(p.inline_drift)},
                   {"displacement", number(p.displacement)},
                   {"ok", p.ok},
                   {"message", p.message}});
    l["transverse"] = t;
    l["transverse_continuous"] = o.transverse_continuous;
    j["line"] = l;
  } else {
    j["monodromy"] = matrix_json(o.monodromy);
  }
  j["stops_per_period"] = number(o.stops_per_period);
  j["full_stop"] = o.full_stop;
  j["stick_fraction"] = number(o.stick_fraction);
  j["max_abs_x"] = number(o.max_abs_x);
  j["max_abs_y"] = number(o.max_abs_y);
  j["max_radius"] = number(o.max_radius);
  j["dissipation_per_period"] = number(o.dissipation_per_period);
  j["stats"] = {{"rhs_calls", o.stats.rhs_calls},
                {"periods_integrated", number(o.stats.periods_integrated)},
                {"warmup_periods", number(o.stats.warmup_periods)},
                {"map_evaluations", o.stats.map_evaluations}};
  return j;
}

} // namespace coulomb2d::orbits
