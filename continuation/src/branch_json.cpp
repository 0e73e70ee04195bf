// The branch as JSON (branch_json.hpp).
#include "coulomb2d/continuation/branch_json.hpp"

#include <cmath>

namespace coulomb2d::continuation {

namespace {

using json = nlohmann::json;

json number(double v) {
  return std::isfinite(v) ? json(v) : json();
}

json state_json(const State& s) {
  return json::array({number(s[0]), number(s[1]), number(s[2]), number(s[3])});
}

json point_json(const OrbitPoint& p) {
  json m = json::array();
  for (const auto& c : p.multipliers)
    m.push_back({{"re", number(c.real())}, {"im", number(c.imag())}, {"abs", number(std::abs(c))}});
  return {{"param", number(p.param)},
          {"period", number(p.period)},
          {"max_abs_x", number(p.max_abs_x)},
          {"max_abs_y", number(p.max_abs_y)},
          {"max_radius", number(p.max_radius)},
          {"phase", number(p.phase)},
          {"stops_per_period", number(p.stops_per_period)},
          {"stick_fraction", number(p.stick_fraction)},
          {"dissipation_per_period", number(p.dissipation_per_period)},
          {"slip_path_length", number(p.slip_path_length)},
          {"work_forcing", number(p.work_forcing)},
          {"viscous", number(p.viscous)},
          {"delta_energy", number(p.delta_energy)},
          {"energy_residual", number(p.energy_residual)},
          {"multipliers", m},
          {"spectral_radius", number(p.spectral_radius)},
          {"stable", p.stable},
          {"critical", p.critical},
          {"line", p.line},
          {"multipliers_of", p.line ? "the in-line block (a line orbit)" : "the monodromy"},
          {"differentiable", p.differentiable},
          {"differentiable_reason", p.differentiable_reason},
          {"section_time", number(p.section_time)},
          {"section_state", state_json(p.section_state)},
          {"fixed_point", state_json(p.fixed_point)},
          {"residual", number(p.residual)},
          {"fallback", p.fallback}};
}

} // namespace

json branch_json(const OrbitBranch& b, const std::vector<std::string>& keys, double from,
                 double to) {
  json points = json::array(), special = json::array();
  for (const OrbitPoint& p : b.points) points.push_back(point_json(p));
  for (const OrbitSpecialPoint& s : b.special_points)
    special.push_back({{"kind", s.kind},
                       {"param", number(s.param)},
                       {"bracket", number(s.bracket)},
                       {"resolved", s.resolved},
                       {"message", s.message},
                       {"after_point", s.after},
                       {"stops_before", number(s.stops_before)},
                       {"stops_after", number(s.stops_after)},
                       {"spectral_radius_before", number(s.radius_before)},
                       {"spectral_radius_after", number(s.radius_after)}});
  return {{"status", b.complete ? "complete" : "failed"},
          {"complete", b.complete},
          {"message", b.message},
          {"model", b.model},
          {"line", b.line},
          {"param", keys},
          {"from", number(from)},
          {"to", number(to)},
          {"points", points},
          {"special_points", special},
          {"stats",
           {{"points", b.points.size()},
            {"evaluations", b.stats.evaluations},
            {"parameter_columns", b.stats.parameter_columns},
            {"observations", b.stats.observations},
            {"fallbacks", b.stats.fallbacks},
            {"rejected_steps", b.stats.rejected_steps},
            {"rhs_calls", b.rhs_calls},
            {"seconds", number(b.seconds)}}}};
}

} // namespace coulomb2d::continuation
