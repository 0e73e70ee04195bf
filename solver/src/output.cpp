// summary_json and write_trajectory_csv (output.hpp).
#include "coulomb2d/output.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace coulomb2d {

namespace {
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
} // namespace

nlohmann::json summary_json(const Scene& scene, const Solution& sol, const Analysis& an,
                            bool detailed) {
  using nlohmann::json;
  const RunSettings& run = scene.run;
  const Method method = effective_method(run);
  json j;
  j["title"] = scene.title;
  j["scene"] = scene.source.string();
  j["model"] = std::string(to_string(run.model));
  j["method"] = std::string(to_string(method));
  j["solver"] = sol.solver;
  j["status"] = std::string(to_string(sol.status));
  j["message"] = sol.message;
  json settings;
  if (run.model != Model::exact) {
    settings["alpha"] = run.alpha;
    settings["stick_resultant"] = std::string(to_string(run.stick_resultant));
    settings["stick_speed"] = run.stick_speed;
    settings["stick_min_duration"] = run.stick_min_duration;
  }
  if (method == Method::rk4 || method == Method::moreau) settings["dt"] = run.dt;
  if (method == Method::moreau) settings["theta"] = run.theta;
  if (method == Method::dopri5 || method == Method::rosenbrock4 || method == Method::event) {
    settings["rtol"] = effective_rtol(run);
    settings["atol"] = effective_atol(run);
  }
  j["settings"] = settings;
  j["period"] = an.period ? json(*an.period) : json();
  j["periods"] = an.periods;
  j["window"] = {an.window.begin, an.window.end};
  j["steady"] = an.steady;
  j["steady_residual"] = number(an.steady_residual);
  j["max_abs_x"] = an.max_abs_x;
  j["max_abs_y"] = an.max_abs_y;
  j["stops_per_period"] = an.stops_per_period;
  j["stops_x_per_period"] = an.stops_x_per_period;
  j["stops_y_per_period"] = an.stops_y_per_period;
  j["stops_per_x_cycle"] = number(an.stops_per_x_cycle);
  j["stops_per_y_cycle"] = number(an.stops_per_y_cycle);
  j["events_per_period"] = an.events_per_period;
  j["stick_fraction"] = an.stick_fraction;
  j["stick_speed_threshold"] = an.stick_speed;
  j["max_friction"] = an.max_friction;
  j["limit_friction"] = scene.system.mu_s;
  j["orbit"] = an.shape.orbit;
  j["orbit_shape"] = {{"extent", an.shape.extent},
                      {"line_residual", number(an.shape.line_residual)},
                      {"ellipse_residual", number(an.shape.ellipse_residual)},
                      {"axis_ratio", number(an.shape.axis_ratio)}};
  const State fs = sol.samples.empty() ? scene.start : sol.samples.back().state;
  j["final_state"] = {sol.t_end, fs[ix], fs[iy], fs[ivx], fs[ivy]};
  j["stats"] = {{"steps", sol.stats.steps},
                {"rejected", sol.stats.rejected},
                {"rhs_calls", sol.stats.rhs_calls},
                {"events", sol.stats.events}};
  if (detailed) {
    json sticks = json::array();
    for (const StickInterval& s : an.stick_intervals)
      sticks.push_back(
          {{"begin", s.begin}, {"end", s.end}, {"x", s.position.x}, {"y", s.position.y}});
    j["stick_intervals"] = sticks;
    json all = json::array();
    for (const StickInterval& s : sol.stick_intervals)
      all.push_back({{"begin", s.begin}, {"end", s.end}, {"x", s.position.x}, {"y", s.position.y}});
    j["all_stick_intervals"] = all;
    json events = json::array();
    for (const Event& e : sol.events)
      events.push_back({{"kind", std::string(to_string(e.kind))},
                        {"t", e.t},
                        {"x", e.position.x},
                        {"y", e.position.y}});
    j["events"] = events;
  }
  return j;
}

void write_trajectory_csv(const std::filesystem::path& file, const Solution& sol) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(file.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + file.string());
  std::fputs("t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode\n", f.get());
  for (const Sample& s : sol.samples)
    std::fprintf(f.get(), "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", s.t, s.state[ix],
                 s.state[iy], s.state[ivx], s.state[ivy], s.friction.x, s.friction.y, s.theta,
                 static_cast<int>(s.mode));
  if (std::ferror(f.get())) throw std::runtime_error("error writing " + file.string());
}

} // namespace coulomb2d
