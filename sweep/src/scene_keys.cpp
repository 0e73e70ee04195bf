// The sweepable scene keys and how a point's values are written into the base scene's table.
#include "scene_keys.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep {

const std::vector<std::string>& sweepable_keys() {
  // The numeric scalar keys of a scene file (docs/scene-files.md); run.max_steps (an integer) and
  // the strings (model, method, stick_resultant, series) are left out: a point is a number per
  // axis.
  static const std::vector<std::string> keys{
      "system.xi",       "system.xi_x",
      "system.xi_y",     "system.mu_s",
      "system.mu_k",     "forcing.x.beta",
      "forcing.x.Omega", "forcing.x.phi",
      "forcing.y.beta",  "forcing.y.Omega",
      "forcing.y.phi",   std::string(detail::phase_difference_key),
      "start.x",         "start.y",
      "start.vx",        "start.vy",
      "run.alpha",       "run.periods",
      "run.period",      "run.duration",
      "run.rtol",        "run.atol",
      "run.dt",          "run.theta",
      "run.stick_speed", "run.stick_min_duration"};
  return keys;
}

namespace detail {

namespace {

std::vector<std::string_view> split(std::string_view key) {
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  for (std::size_t dot; (dot = key.find('.', from)) != std::string_view::npos; from = dot + 1)
    parts.push_back(key.substr(from, dot - from));
  parts.push_back(key.substr(from));
  return parts;
}

// "harmonics[12]" -> 12; nullopt when the segment has no valid index.
std::optional<std::size_t> term_index(std::string_view segment) {
  constexpr std::string_view head = "harmonics[";
  if (segment.substr(0, head.size()) != head || segment.empty() || segment.back() != ']')
    return std::nullopt;
  const std::string_view digits = segment.substr(head.size(), segment.size() - head.size() - 1);
  std::size_t n = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size())
    return std::nullopt;
  return n;
}

bool has(const std::vector<std::string>& keys, std::string_view k) {
  return std::find(keys.begin(), keys.end(), k) != keys.end();
}

const toml::table* sub(const toml::table& t, std::string_view name) {
  const toml::node* n = t.get(name);
  return n ? n->as_table() : nullptr;
}

} // namespace

bool is_sweepable(std::string_view key) {
  if (has(sweepable_keys(), key)) return true;
  const auto parts = split(key);
  return parts.size() == 4 && parts[0] == "forcing" && (parts[1] == "x" || parts[1] == "y") &&
         term_index(parts[2]) && (parts[3] == "beta" || parts[3] == "Omega" || parts[3] == "phi");
}

void set_key(toml::table& scene, std::string_view key, double value) {
  const auto parts = split(key);
  toml::table* t = &scene;
  for (std::size_t p = 0; p + 1 < parts.size(); ++p) {
    if (const auto n = term_index(parts[p])) {
      toml::array* arr = t->get_as<toml::array>("harmonics");
      toml::table* term = arr && *n < arr->size() ? arr->get_as<toml::table>(*n) : nullptr;
      if (!term) throw std::logic_error("set_key: no term " + std::string(parts[p]));
      t = term;
      continue;
    }
    toml::node* n = t->get(parts[p]);
    if (!n) n = &t->insert_or_assign(parts[p], toml::table{}).first->second;
    t = n->as_table();
    if (!t) throw std::logic_error("set_key: " + std::string(parts[p]) + " is not a table");
  }
  t->insert_or_assign(parts.back(), value);
}

void apply_point(toml::table& scene, const std::vector<std::vector<std::string>>& keys,
                 const std::vector<double>& values) {
  std::optional<double> phase_difference;
  for (std::size_t a = 0; a < keys.size(); ++a)
    for (const std::string& k : keys[a]) {
      if (k == phase_difference_key)
        phase_difference = values[a];
      else
        set_key(scene, k, values[a]);
    }
  if (phase_difference) {
    // Eq. (12)'s phases: phi_y - phi_x = value, forcing.x.phi as it stands (default 0).
    double phi_x = 0.0;
    if (const toml::node* n = scene.at_path("forcing.x.phi").node()) {
      if (const auto v = n->value<double>()) phi_x = *v;
    }
    set_key(scene, "forcing.y.phi", phi_x + *phase_difference);
  }
}

std::optional<std::string> structure_problem(const toml::table& base, std::string_view key,
                                             const std::vector<std::string>& all_keys) {
  const auto parts = split(key);
  const toml::table* forcing = sub(base, "forcing");
  const auto axis_table = [&](std::string_view axis) {
    return forcing ? sub(*forcing, axis) : nullptr;
  };
  // A single-harmonic key needs an axis written as beta/Omega/phi: not harmonics, not a series.
  const auto single = [&](std::string_view axis) -> std::optional<std::string> {
    const std::string a = "forcing." + std::string(axis);
    const toml::table* t = axis_table(axis);
    if (t && t->get("harmonics"))
      return "the base scene gives " + a + " as harmonics = [...]; sweep " + a +
             ".harmonics[N].beta/Omega/phi instead";
    if (t && t->get("series")) return "the base scene forces " + a + " with a time series";
    const bool has_beta = (t && t->get("beta")) || has(all_keys, a + ".beta");
    const bool has_omega = (t && t->get("Omega")) || has(all_keys, a + ".Omega");
    if (!has_beta || !has_omega)
      return "the base scene has no forcing on " + a + " and the sweep does not set both " + a +
             ".beta and " + a + ".Omega";
    return std::nullopt;
  };
  if (key == phase_difference_key) {
    for (const char* axis : {"x", "y"})
      if (auto why = single(axis))
        return "forcing.phase_difference needs single harmonics: " + *why;
    if (has(all_keys, "forcing.y.phi"))
      return "forcing.phase_difference sets forcing.y.phi; do not sweep both";
    return std::nullopt;
  }
  if (parts.size() == 3 && parts[0] == "forcing") return single(parts[1]);
  if (parts.size() == 4 && parts[0] == "forcing") {
    const std::size_t n = *term_index(parts[2]);
    const toml::table* t = axis_table(parts[1]);
    const toml::array* arr = t ? t->get_as<toml::array>("harmonics") : nullptr;
    if (!arr || n >= arr->size() || !arr->get_as<toml::table>(n))
      return "the base scene has no term " + std::to_string(n) + " in forcing." +
             std::string(parts[1]) + ".harmonics";
    return std::nullopt;
  }
  if (parts[0] == "system") {
    const toml::table* sys = sub(base, "system");
    const bool base_xi = sys && sys->get("xi");
    const bool base_xi_axes = sys && (sys->get("xi_x") || sys->get("xi_y"));
    if (key == "system.xi" &&
        (base_xi_axes || has(all_keys, "system.xi_x") || has(all_keys, "system.xi_y")))
      return "system.xi and system.xi_x/xi_y exclude each other (the base scene or the sweep "
             "gives xi_x/xi_y)";
    if (key == "system.xi_x" || key == "system.xi_y") {
      if (base_xi) return "the base scene gives system.xi; sweep system.xi, or give xi_x and xi_y";
      const std::string other = key == "system.xi_x" ? "xi_y" : "xi_x";
      if (!(sys && sys->get(other)) && !has(all_keys, "system." + other))
        return "system.xi_x and system.xi_y go together: the base scene or the sweep must give "
               "system." +
               other;
    }
  }
  return std::nullopt;
}

} // namespace detail
} // namespace coulomb2d::sweep
