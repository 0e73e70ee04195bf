// summary_json and write_trajectory_csv (output.hpp).
#include "coulomb2d/output.hpp"

#include "coulomb2d/trajectory_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace coulomb2d {

namespace {
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

// The length of the valid UTF-8 sequence at the start of s (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), 0 when the first byte does not start one.
std::size_t utf8_sequence(std::string_view s) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const auto cont = [&](std::size_t i) { return i < s.size() && (b(i) & 0xC0) == 0x80; };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (!cont(1) || !cont(2)) return 0;
    if (c == 0xE0 && b(1) < 0xA0) return 0; // overlong
    if (c == 0xED && b(1) > 0x9F) return 0; // U+D800..U+DFFF
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (!cont(1) || !cont(2) || !cont(3)) return 0;
    if (c == 0xF0 && b(1) < 0x90) return 0; // overlong
    if (c == 0xF4 && b(1) > 0x8F) return 0; // above U+10FFFF
    return 4;
  }
  return 0;
}
} // namespace

std::string valid_utf8(std::string_view text, bool* replaced) {
  std::string out;
  out.reserve(text.size());
  while (!text.empty()) {
    const std::size_t n = utf8_sequence(text);
    if (n == 0) {
      out += "\xEF\xBF\xBD"; // U+FFFD REPLACEMENT CHARACTER
      if (replaced) *replaced = true;
      text.remove_prefix(1);
    } else {
      out.append(text.substr(0, n));
      text.remove_prefix(n);
    }
  }
  return out;
}

nlohmann::json summary_json(const Scene& scene, const Solution& sol, const Analysis& an,
                            bool detailed) {
  using nlohmann::json;
  const RunSettings& run = scene.run;
  const Method method = effective_method(run);
  // Text from the user (the scene's path, its title) or from the run may hold bytes that are not
  // UTF-8 (a Latin-1 file name): JSON cannot, so they are replaced by U+FFFD and the summary
  // lists the keys where that happened.
  json replaced = json::array();
  const auto text = [&](const char* key, std::string_view s) {
    bool r = false;
    std::string v = valid_utf8(s, &r);
    if (r) replaced.push_back(key);
    return v;
  };
  json j;
  j["title"] = text("title", scene.title);
  j["scene"] = text("scene", scene.source.string());
  j["model"] = std::string(to_string(run.model));
  j["method"] = std::string(to_string(method));
  j["solver"] = sol.solver;
  j["status"] = std::string(to_string(sol.status));
  j["message"] = text("message", sol.message);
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
  j["periods"] = number(an.periods);
  // What the statistics describe (analysis.hpp, WindowKind): with "none" every statistic is null.
  j["window_kind"] = std::string(to_string(an.window_kind));
  j["analysed"] = describe_window(scene, sol, an);
  j["window"] = an.window_kind == WindowKind::none ? json() : json{an.window.begin, an.window.end};
  j["window_periods"] = number(an.window_periods);
  j["steady"] = an.steady;
  j["steady_residual"] = number(an.steady_residual);
  j["max_abs_x"] = number(an.max_abs_x);
  j["max_abs_y"] = number(an.max_abs_y);
  j["stops_in_window"] = number(an.stops_in_window);
  j["stops_x_in_window"] = number(an.stops_x_in_window);
  j["stops_y_in_window"] = number(an.stops_y_in_window);
  j["events_in_window"] = number(an.events_in_window);
  j["stops_per_period"] = number(an.stops_per_period);
  j["stops_x_per_period"] = number(an.stops_x_per_period);
  j["stops_y_per_period"] = number(an.stops_y_per_period);
  j["stops_per_x_cycle"] = number(an.stops_per_x_cycle);
  j["stops_per_y_cycle"] = number(an.stops_per_y_cycle);
  j["events_per_period"] = number(an.events_per_period);
  j["stick_fraction"] = number(an.stick_fraction);
  j["stick_speed_threshold"] = number(an.stick_speed);
  j["max_friction"] = number(an.max_friction);
  j["limit_friction"] = scene.system.mu_s;
  j["orbit"] = an.shape.orbit.empty() ? json() : json(an.shape.orbit);
  j["orbit_shape"] = {{"extent", number(an.shape.extent)},
                      {"line_residual", number(an.shape.line_residual)},
                      {"ellipse_residual", number(an.shape.ellipse_residual)},
                      {"axis_ratio", number(an.shape.axis_ratio)}};
  // The state at the time reached (Solution::final_state: the solver's state at t_end whatever
  // was stored; a run that failed early reports where it got, never the start state as the end);
  // null when it is not finite.
  j["t_end"] = sol.t_end;
  const State& fs = sol.final_state;
  if (std::all_of(fs.begin(), fs.end(), [](double v) { return std::isfinite(v); }))
    j["final_state"] = {sol.t_end, fs[ix], fs[iy], fs[ivx], fs[ivy]};
  else
    j["final_state"] = json();
  j["stats"] = {{"steps", sol.stats.steps},
                {"rejected", sol.stats.rejected},
                {"rhs_calls", sol.stats.rhs_calls},
                {"events", sol.stats.events},
                {"stick_intervals", sol.stats.stick_intervals},
                {"output_calls", sol.stats.output_calls}};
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
  j["replaced_invalid_utf8"] = replaced;
  return j;
}

void write_trajectory_csv(const std::filesystem::path& file, const Solution& sol) {
  TrajectoryCsvWriter w(file); // (the rows a streamed run writes, trajectory_writer.hpp)
  for (const Sample& s : sol.samples) w.write(s);
  w.close();
}

} // namespace coulomb2d
