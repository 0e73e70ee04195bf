// Scene files: TOML (toml++ 3) -> Scene, then the value rules. Format: docs/scene-files.md.
//
// Two stages, one set of rules: parse_scene() checks the structure (known keys, required keys,
// types) while it fills a Scene, then runs the same validate() that validate_scene() runs on a
// scene built in code. The parse stage hands the validator the TOML spelling of keys that have
// more than one (xi vs xi_x/xi_y, beta vs harmonics[i].beta) and where each value stood, so that
// every message names the key as written in the file and its line.
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/printable.hpp"
#include "coulomb2d/scene_document.hpp"

#include <toml++/toml.h>

#include "coulomb2d/series_csv.hpp"
#include "toml_guard.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <variant>

namespace coulomb2d {

namespace {

constexpr double max_mag = scene_max_magnitude;
constexpr double max_time = scene_max_run_time;
constexpr std::size_t max_harmonics = 1000;

// ---- what each key allows (shared by the type checks of the parser and the value checks) ----
const std::string nonneg = "a finite number >= 0 and <= 1e12";
const std::string positive = "a finite number > 0 and <= 1e12";
const std::string any_finite = "a finite number with magnitude <= 1e12";
const std::string beta_allowed =
    "a finite number with magnitude <= 1e12 (a negative beta is a phase shift of pi)";
const std::string omega_allowed = "a finite number > 0 and <= 1e12 (0 only when beta = 0)";
const std::string time_allowed = "a finite number > 0 and <= 1e9";
const std::string periods_allowed = "a finite number > 0 (the run may last at most 1e9 time units)";
const std::string rtol_allowed = "a finite number with 0 < rtol < 1";
const std::string atol_allowed = "a finite number > 0";
const std::string dt_allowed = "a finite number > 0, at most the run length";
const std::string theta_allowed = "a finite number in [0.5, 1]";
const std::string stick_speed_allowed = "a finite number in (0, 1)";
const std::string stick_min_allowed = "a finite number in [0, 1)";
const std::string max_steps_allowed = "an integer >= 1";
const std::string model_allowed = "one of \"xia\", \"xia-isotropic\", \"exact\", \"moreau\"";
const std::string method_allowed =
    "one of \"auto\", \"dopri5\", \"rk4\", \"rosenbrock4\", \"event\", \"moreau\"";
const std::string resultant_allowed = "one of \"consistent\", \"literal\"";

// ---- the keys allowed at each place ----
const std::vector<std::string> top_keys{"title", "system", "forcing", "start", "run"};
const std::vector<std::string> system_keys{"xi", "xi_x", "xi_y", "mu_s", "mu_k"};
const std::vector<std::string> forcing_keys{"x", "y"};
const std::vector<std::string> axis_keys{
    "beta", "Omega", "phi", "phi_deg", "harmonics", "series", "column", "interpolation", "extend"};
const std::vector<std::string> term_keys{"beta", "Omega", "phi", "phi_deg"};
const std::vector<std::string> start_keys{"x", "y", "vx", "vy"};
const std::vector<std::string> run_keys{"model",
                                        "method",
                                        "alpha",
                                        "stick_resultant",
                                        "periods",
                                        "period",
                                        "duration",
                                        "rtol",
                                        "atol",
                                        "dt",
                                        "theta",
                                        "stick_speed",
                                        "stick_min_duration",
                                        "max_steps"};

std::string join(const std::vector<std::string>& words, std::string_view sep = ", ") {
  std::string s;
  for (const std::string& w : words) {
    if (!s.empty()) s += sep;
    s += w;
  }
  return s;
}

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string in_quotes(std::string_view s) {
  return "\"" + printable(s) + "\"";
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
  case toml::node_type::string:
    return "a string";
  case toml::node_type::integer:
    return "an integer";
  case toml::node_type::floating_point:
    return "a float";
  case toml::node_type::boolean:
    return "a boolean";
  case toml::node_type::date:
    return "a date";
  case toml::node_type::time:
    return "a time";
  case toml::node_type::date_time:
    return "a date-time";
  case toml::node_type::array:
    return "an array";
  case toml::node_type::table:
    return "a table";
  case toml::node_type::none:
    break;
  }
  return "nothing";
}

// A TOML value as it could be written in the file (for "key = value" in messages).
std::string value_text(const toml::node& n) {
  if (const auto* s = n.as_string()) return in_quotes(s->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return number_text(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  std::ostringstream os;
  if (const auto* d = n.as_date())
    os << *d;
  else if (const auto* t = n.as_time())
    os << *t;
  else if (const auto* dt = n.as_date_time())
    os << *dt;
  else if (n.is_array())
    os << "[...]";
  else if (n.is_table())
    os << "{...}";
  return printable(os.str());
}

// ---- where things stand, and how messages are made ----

struct Context {
  std::string file; // as named in messages
  std::map<std::string, toml::source_position> where;
  // The TOML spelling of fields that have more than one.
  std::string xi_x_key = "system.xi_x";
  std::string xi_y_key = "system.xi_y";
  bool harmonics_syntax[2] = {false, false};
  // Keys set by an override, and its name ("--duration"): messages say where a value came from.
  struct Origin {
    std::string name;    // "--duration"
    std::string typed;   // the value as typed, or as printed when not given
    std::string printed; // " = VALUE" as the rules print it
  };
  std::map<std::string, Origin> origin;
  // A file that does not name run.model: the default, exact, is named in method messages.
  bool model_defaulted = false;

  std::string label() const {
    return file.empty() ? std::string("<scene>") : printable(file, 4096);
  }
  std::string prefix(const std::string& key) const {
    std::string p = label();
    if (const auto it = where.find(key); it != where.end() && it->second.line > 0)
      p += ":" + std::to_string(it->second.line) + ":" + std::to_string(it->second.column);
    return p + ": ";
  }
  // `rest` follows the key: " = VALUE: must be ..." or ": missing ...".
  [[noreturn]] void fail(const std::string& key, const std::string& rest,
                         const std::string& allowed = {}) const {
    // Keys from the file may be long or hold any character: key() is what the message shows.
    const std::string shown = printable(key, 200);
    const auto o = origin.find(key);
    if (o == origin.end()) throw SceneError(file, shown, prefix(key) + shown + rest, allowed);
    // Set by an override: its name and value as typed first, the key after, e.g.
    // `scene.toml: --alpha = -1e-300 (run.alpha): must be ...`.
    const Origin& from = o->second;
    const bool has_value = rest.rfind(from.printed, 0) == 0;
    throw SceneError(file, shown,
                     prefix(key) + printable(from.name, 80) +
                         (has_value ? " = " + printable(from.typed, 200) : std::string()) + " (" +
                         shown + ")" + (has_value ? rest.substr(from.printed.size()) : rest),
                     allowed);
  }
  void note(const std::string& key, const toml::source_region& r) { where.emplace(key, r.begin); }
};

// One key segment as TOML writes it: bare when it can be, else quoted ("" for the empty key).
std::string segment(std::string_view key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
  return bare ? std::string(key) : "\"" + std::string(key) + "\"";
}

std::string dotted(const std::string& path, std::string_view key) {
  return path.empty() ? segment(key) : path + "." + segment(key);
}

// The section a key belongs to when it is not allowed where it stands ("alpha" in [system]).
std::optional<std::string> home_of(std::string_view key) {
  const std::pair<const char*, const std::vector<std::string>*> sections[] = {
      {"the top level", &top_keys},
      {"[system]", &system_keys},
      {"[forcing.x] / [forcing.y]", &axis_keys},
      {"[start]", &start_keys},
      {"[run]", &run_keys}};
  for (const auto& [name, keys] : sections)
    if (std::find(keys->begin(), keys->end(), key) != keys->end()) return name;
  return std::nullopt;
}

// A hint in the paper's vocabulary for a key the scene does not know (before "did you mean": the
// nearest key by spelling is the wrong one for `mu`, which is 2 edits from `xi`). `path` is the
// table the key stands in; `value` its value, quoted in the hint when it is a number.
std::optional<std::string> paper_hint(const std::string& path, std::string_view key,
                                      const toml::node& value) {
  std::string k(key);
  std::transform(k.begin(), k.end(), k.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  std::optional<double> v;
  if (const auto* i = value.as_integer()) v = static_cast<double>(i->get());
  if (const auto* f = value.as_floating_point()) v = f->get();
  const auto is = [&](std::initializer_list<const char*> names) {
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return k == n; });
  };
  const std::string V = v ? number_text(*v) : "...";
  const std::string twice = v ? number_text(2 * *v) : "2 zeta";
  const bool sys = path == "system" || path.empty();
  const std::string in = path.empty() ? "in [system], " : "";
  const bool axis =
      path == "forcing.x" || path == "forcing.y" ||
      (path.rfind("forcing.", 0) == 0 && path.find(".harmonics[") != std::string::npos);
  const char* convert = "the scene is dimensionless (m = k = N = 1): convert physical values as "
                        "in docs/scene-files.md, \"Physical quantities\"";
  if (sys && (is({"zeta", "zeta_x", "zeta_y"}))) {
    const std::string xi = "xi" + k.substr(4);
    return in + "write " + xi + " = " + V + " if this is the paper's caption zeta (the captions " +
           "of Figs. 6-7 write zeta for xi; docs/physics.md, errata 10), or " + xi + " = " + twice +
           " if it is a damping ratio (xi = c / sqrt(k m) = 2 zeta)";
  }
  if (sys && is({"mu", "mu_0", "mu_c", "mu_coulomb", "friction"}))
    return in + "Coulomb friction has two coefficients: write mu_k = " + V +
           " (kinetic); mu_s (static) defaults to mu_k";
  if (sys && is({"mu_kinetic", "mu_dynamic", "mu_d", "mu_kin"})) return in + "write mu_k = " + V;
  if (sys && is({"mu_static", "mu_st", "mu_stat"})) return in + "write mu_s = " + V;
  if (sys && is({"c", "damping", "m", "mass", "k", "stiffness", "n", "normal_force"}))
    return std::string(convert) + " (xi = c / sqrt(k m))";
  if (axis && is({"f0", "f", "amplitude", "force"}))
    return std::string("write beta = F0 / N (the dimensionless amplitude); ") + convert;
  if (axis && key == "omega")
    return std::string(
        "did you mean 'Omega'? (the dimensionless frequency, Omega = omega sqrt(m/k) "
        "for a physical omega in rad/s)");
  if (axis && is({"phase", "phi_rad"}))
    return std::string("write phi (radians, a number or a string such as \"pi/4\") or phi_deg "
                       "(degrees)");
  for (const char* base : {"beta", "omega", "phi", "phi_deg"})
    for (const char* ax : {"x", "y"})
      if (k == std::string(base) + "_" + ax && (axis || path == "forcing" || path.empty())) {
        const std::string name = std::string(key.substr(0, key.size() - 2));
        return "write " + name + " = " + V + " in [forcing." + ax + "] (the table names the axis)";
      }
  if (path == "start" && is({"x0", "y0", "vx0", "vy0"}))
    return "write " + std::string(key.substr(0, key.size() - 1)) + " = " + V;
  if (path == "run" && is({"t", "t_end", "tmax", "t_max", "time", "end", "length"}))
    return std::string("write duration = ") + V +
           " (time units) or periods = ... (statistics periods)";
  return std::nullopt;
}

// Unknown keys first, before any value is read: a misspelt required key reads as a misspelling,
// not as a missing key. The first unknown key in file order is reported.
void check_keys(Context& c, const toml::table& t, const std::string& path, const std::string& place,
                const std::vector<std::string>& allowed) {
  const toml::key* first = nullptr;
  const toml::node* value = nullptr;
  for (auto&& [k, v] : t) {
    if (std::find(allowed.begin(), allowed.end(), k.str()) != allowed.end()) continue;
    const auto& b = k.source().begin;
    if (!first || b.line < first->source().begin.line ||
        (b.line == first->source().begin.line && b.column < first->source().begin.column)) {
      first = &k;
      value = &v;
    }
  }
  if (!first) return;
  const std::string key = dotted(path, first->str());
  c.note(key, first->source());
  std::string rest = ": unknown key";
  if (const auto h = paper_hint(path, first->str(), *value)) {
    rest += "; " + *h;
  } else if (const auto m = closest_match(first->str(), allowed)) {
    rest += "; did you mean '" + *m + "'?";
  } else if (const auto home = home_of(first->str())) {
    rest += "; '" + std::string(first->str()) + "' belongs in " + *home;
  }
  rest += " (" + place + " allows: " + join(allowed) + ")";
  c.fail(key, rest, join(allowed));
}

[[noreturn]] void wrong_type(Context& c, const std::string& key, const toml::node& n,
                             const std::string& allowed) {
  c.note(key, n.source());
  c.fail(key, " = " + value_text(n) + ": wrong type (" + type_name(n) + "); must be " + allowed,
         allowed);
}

[[noreturn]] void missing(Context& c, const toml::table& t, const std::string& key,
                          const std::string& allowed, const std::string& why = {}) {
  c.note(key, t.source());
  c.fail(key,
         ": missing required key" + (why.empty() ? "" : " (" + why + ")") + "; must be " + allowed,
         allowed);
}

std::optional<double> number(Context& c, const toml::table& t, const std::string& path,
                             std::string_view name, const std::string& allowed) {
  const toml::node* n = t.get(name);
  if (!n) return std::nullopt;
  const std::string key = dotted(path, name);
  c.note(key, n->source());
  if (const auto* i = n->as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n->as_floating_point()) return f->get();
  wrong_type(c, key, *n, allowed);
}

std::optional<std::string> string(Context& c, const toml::table& t, const std::string& path,
                                  std::string_view name, const std::string& allowed) {
  const toml::node* n = t.get(name);
  if (!n) return std::nullopt;
  const std::string key = dotted(path, name);
  c.note(key, n->source());
  if (const auto* s = n->as_string()) return s->get();
  wrong_type(c, key, *n, allowed);
}

std::optional<long long> integer(Context& c, const toml::table& t, const std::string& path,
                                 std::string_view name, const std::string& allowed) {
  const toml::node* n = t.get(name);
  if (!n) return std::nullopt;
  const std::string key = dotted(path, name);
  c.note(key, n->source());
  if (const auto* i = n->as_integer()) return static_cast<long long>(i->get());
  wrong_type(c, key, *n, allowed + " (written without a decimal point or exponent)");
}

const toml::table* table(Context& c, const toml::table& t, const std::string& path,
                         std::string_view name, const std::string& what) {
  const toml::node* n = t.get(name);
  if (!n) return nullptr;
  const std::string key = dotted(path, name);
  c.note(key, n->source());
  if (const auto* tt = n->as_table()) return tt;
  wrong_type(c, key, *n, what);
}

// An enumeration value: one of `names`, with a hint for near misses.
[[noreturn]] void bad_name(Context& c, const std::string& key, const std::string& value,
                           const std::vector<std::string>& names, const std::string& allowed) {
  std::string rest = " = " + in_quotes(value) + ": must be " + allowed;
  if (const auto m = closest_match(value, names)) rest += "; did you mean '" + *m + "'?";
  c.fail(key, rest, allowed);
}

// ---- the value rules ----

void check(const Context& c, const std::string& key, double v, bool ok, const std::string& allowed,
           const std::string& why = {}) {
  if (std::isfinite(v) && ok) return;
  c.fail(key, " = " + number_text(v) + ": must be " + allowed + (why.empty() ? "" : "; " + why),
         allowed);
}

std::vector<Method> methods_for(Model m) {
  if (m == Model::exact) return {Method::automatic, Method::event, Method::moreau};
  return {Method::automatic, Method::dopri5, Method::rk4, Method::rosenbrock4};
}

std::string method_list(Model m) {
  std::vector<std::string> names;
  for (Method x : methods_for(m)) names.push_back("\"" + std::string(to_string(x)) + "\"");
  return join(names);
}

void validate(const Scene& s, const Context& c) {
  // [system]
  const System& sys = s.system;
  check(c, c.xi_x_key, sys.xi_x, sys.xi_x >= 0 && sys.xi_x <= max_mag, nonneg);
  check(c, c.xi_y_key, sys.xi_y, sys.xi_y >= 0 && sys.xi_y <= max_mag, nonneg);
  check(c, "system.mu_k", sys.mu_k, sys.mu_k >= 0 && sys.mu_k <= max_mag, nonneg);
  if (!(std::isfinite(sys.mu_s) && sys.mu_s >= sys.mu_k && sys.mu_s <= max_mag))
    check(c, "system.mu_s", sys.mu_s, false,
          "a finite number >= mu_k (" + number_text(sys.mu_k) + ") and <= 1e12",
          "static friction is never below kinetic friction");

  // [forcing.x], [forcing.y]
  const AxisForcing* axes[2] = {&s.forcing.x, &s.forcing.y};
  for (int a = 0; a < 2; ++a) {
    const auto& terms = axes[a]->harmonics();
    const std::string axis = a == 0 ? "forcing.x" : "forcing.y";
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const Harmonic& h = terms[i];
      const std::string base = c.harmonics_syntax[a] || terms.size() != 1
                                   ? axis + ".harmonics[" + std::to_string(i) + "]."
                                   : axis + ".";
      check(c, base + "beta", h.beta, std::abs(h.beta) <= max_mag, beta_allowed);
      const bool omega_ok = (h.beta != 0.0 ? h.Omega > 0 : h.Omega >= 0) && h.Omega <= max_mag;
      check(c, base + "Omega", h.Omega, omega_ok, omega_allowed,
            h.beta != 0.0 && h.Omega <= 0
                ? "a forced term (beta = " + number_text(h.beta) + ") needs a frequency Omega > 0"
                : std::string());
      check(c, base + "phi", h.phi, std::abs(h.phi) <= max_mag, any_finite);
    }
  }

  // [start]
  const char* start_names[4] = {"start.x", "start.y", "start.vx", "start.vy"};
  for (std::size_t i = 0; i < 4; ++i)
    check(c, start_names[i], s.start[i], std::abs(s.start[i]) <= max_mag, any_finite);

  // [run]
  const RunSettings& r = s.run;
  if (to_string(r.model) == "?")
    c.fail("run.model", ": not a known model; must be " + model_allowed);
  if (to_string(r.method) == "?")
    c.fail("run.method", ": not a known method; must be " + method_allowed);
  if (to_string(r.stick_resultant) == "?")
    c.fail("run.stick_resultant", ": not a known reading; must be " + resultant_allowed);
  check(c, "run.alpha", r.alpha, r.alpha > 0 && r.alpha <= max_mag, positive);
  check(c, "run.periods", r.periods, r.periods > 0, periods_allowed);
  if (r.period)
    check(c, "run.period", *r.period, *r.period > 0 && *r.period <= max_time, time_allowed);
  if (r.duration)
    check(c, "run.duration", *r.duration, *r.duration > 0 && *r.duration <= max_time, time_allowed);
  if (r.rtol) check(c, "run.rtol", *r.rtol, *r.rtol > 0 && *r.rtol < 1, rtol_allowed);
  if (r.atol) check(c, "run.atol", *r.atol, *r.atol > 0, atol_allowed);
  check(c, "run.dt", r.dt, r.dt > 0, dt_allowed);
  check(c, "run.theta", r.theta, r.theta >= 0.5 && r.theta <= 1, theta_allowed);
  check(c, "run.stick_speed", r.stick_speed, r.stick_speed > 0 && r.stick_speed < 1,
        stick_speed_allowed);
  check(c, "run.stick_min_duration", r.stick_min_duration,
        r.stick_min_duration >= 0 && r.stick_min_duration < 1, stick_min_allowed);
  if (r.max_steps < 1)
    c.fail("run.max_steps", " = " + std::to_string(r.max_steps) + ": must be " + max_steps_allowed,
           max_steps_allowed);

  // The method must fit the model.
  const auto fits = methods_for(r.model);
  if (std::find(fits.begin(), fits.end(), r.method) == fits.end()) {
    const std::string allowed = method_list(r.model);
    const std::string model = "\"" + std::string(to_string(r.model)) + "\"";
    c.fail("run.method",
           " = \"" + std::string(to_string(r.method)) + "\": does not fit model " + model +
               (c.model_defaulted ? " (the default: the scene names no run.model; give "
                                    "run.model = \"xia\" for Xia's model)"
                                  : "") +
               "; must be one of " + allowed +
               " (dopri5, rk4, rosenbrock4 integrate the xia models; event and moreau solve the "
               "exact model)",
           allowed);
  }

  // The statistics period and the run length.
  const std::optional<double> T = statistics_period(s);
  const char* series_key = s.forcing.x.series()   ? "forcing.x.series"
                           : s.forcing.y.series() ? "forcing.y.series"
                                                  : nullptr;
  if (!T && !r.duration && series_key)
    c.fail("run.period",
           std::string(": missing: time-series forcing (") + series_key +
               ") has no period; give run.period (the statistics period, a finite number > 0) or "
               "run.duration (the run length)",
           time_allowed);
  if (!T && !r.duration) {
    std::vector<std::string> w;
    for (const AxisForcing* ax : axes)
      for (double o : ax->frequencies()) w.push_back(number_text(o));
    c.fail("run.period",
           ": missing: the forcing frequencies (Omega = " + join(w) +
               ") have no common period within 1000 cycles of the slowest one; give run.period "
               "(the statistics period, a finite number > 0) or run.duration (the run length)",
           time_allowed);
  }
  const double length = r.duration ? *r.duration : r.periods * *T;
  if (!r.duration && !(length <= max_time))
    c.fail("run.periods",
           " = " + number_text(r.periods) + ": the run would last " + number_text(length) +
               " time units (" + number_text(r.periods) + " periods of " + number_text(*T) +
               "); at most 1e9 time units are allowed: lower run.periods or run.period, or give "
               "run.duration",
           periods_allowed);
  // A series must cover the run, t = 0 ... length, unless the scene extends it.
  for (int a = 0; a < 2; ++a) {
    const Series* ser = axes[a]->series();
    if (!ser || ser->extension() != Series::Extension::none) continue;
    const std::string axis = a == 0 ? "forcing.x" : "forcing.y";
    const std::string extend =
        "give " + axis + ".extend = \"hold\" (its end values), \"zero\" or \"periodic\"";
    const std::string span = "t = " + number_text(ser->begin()) + " ... " + number_text(ser->end());
    if (ser->begin() > 0)
      c.fail(axis + ".series",
             ": the series starts at t = " + number_text(ser->begin()) +
                 ", after the run starts (t = 0); " + extend + ", or start the series at t <= 0",
             "a series that covers the run, t = 0 ... its end, or " + axis + ".extend");
    if (!(length <= ser->end()))
      c.fail(r.duration ? "run.duration" : "run.periods",
             ": the run lasts " + number_text(length) + " time units (t = 0 ... " +
                 number_text(length) + "), longer than the series of " + axis + " (" + span +
                 "); shorten the run or " + extend,
             "a run no longer than the forcing series, or " + axis + ".extend");
  }
  const Method m = effective_method(r);
  if ((m == Method::rk4 || m == Method::moreau) && !(r.dt <= length))
    c.fail("run.dt",
           " = " + number_text(r.dt) + ": must be at most the run length (" + number_text(length) +
               " time units) for the fixed-step method " + std::string(to_string(m)),
           dt_allowed);
}

// ---- angles: phi in radians (a number, or a multiple of pi as a string), or phi_deg ----

const std::string angle_allowed =
    "a finite number of radians with magnitude <= 1e12, or a string N*pi/M such as \"pi/4\", "
    "\"-pi/2\", \"3*pi/4\", \"2pi\" (N, M integers from 1 to 1e9)";
const std::string degrees_allowed = "a finite number of degrees with magnitude <= 1e12";

// "[-]pi", "[-]N*pi", "[-]Npi", "[-]pi/M", "[-]N*pi/M" (blanks around * and / allowed), exactly:
// the value is N * pi / M in double precision, as `N * M_PI / M` in C or Python; nullopt for any
// other text.
std::optional<double> pi_multiple(std::string_view s) {
  std::size_t i = 0;
  const auto blanks = [&] {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  };
  const auto integer = [&]() -> std::optional<double> {
    const std::size_t b = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9' && i - b < 10) ++i;
    if (i == b || (i < s.size() && s[i] >= '0' && s[i] <= '9')) return std::nullopt;
    double v = 0;
    for (std::size_t k = b; k < i; ++k) v = 10 * v + (s[k] - '0');
    if (v < 1 || v > 1e9) return std::nullopt;
    return v;
  };
  blanks();
  double sign = 1;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) sign = s[i++] == '-' ? -1 : 1;
  blanks();
  double N = 1, M = 1;
  if (i < s.size() && s[i] >= '0' && s[i] <= '9') {
    const auto n = integer();
    if (!n) return std::nullopt;
    N = *n;
    blanks();
    if (i < s.size() && s[i] == '*') ++i, blanks();
  }
  if (s.substr(i, 2) != "pi") return std::nullopt;
  i += 2;
  blanks();
  if (i < s.size() && s[i] == '/') {
    ++i;
    blanks();
    const auto m = integer();
    if (!m) return std::nullopt;
    M = *m;
    blanks();
  }
  if (i != s.size()) return std::nullopt;
  return sign * (N * std::numbers::pi / M);
}

// Degrees to radians. A whole number of degrees d is the fraction p/q = d/180 in lowest terms,
// and p * pi / q as pi_multiple computes it (phi_deg = 45 is bit for bit phi = "pi/4");
// otherwise d * pi / 180.
double radians_of_degrees(double d) {
  if (d == std::floor(d) && std::abs(d) <= 1e15) {
    const auto p = static_cast<long long>(d);
    const long long g = std::gcd(p < 0 ? -p : p, 180LL);
    if (g > 0) return static_cast<double>(p / g) * std::numbers::pi / static_cast<double>(180 / g);
  }
  return d * std::numbers::pi / 180.0;
}

std::optional<double> angle(Context& c, const toml::table& t, const std::string& path) {
  const toml::node* rad = t.get("phi");
  const toml::node* deg = t.get("phi_deg");
  const std::string rad_key = dotted(path, "phi"), deg_key = dotted(path, "phi_deg");
  if (rad && deg) {
    c.note(deg_key, deg->source());
    c.fail(deg_key, ": give either phi (radians) or phi_deg (degrees), not both", "phi or phi_deg");
  }
  if (rad) {
    c.note(rad_key, rad->source());
    if (const auto* str = rad->as_string()) {
      if (const auto v = pi_multiple(str->get())) return v;
      c.fail(rad_key,
             " = " + in_quotes(str->get()) + ": not a multiple of pi; must be " + angle_allowed,
             angle_allowed);
    }
    return number(c, t, path, "phi", angle_allowed);
  }
  if (deg) {
    const auto d = number(c, t, path, "phi_deg", degrees_allowed);
    if (!(std::isfinite(*d) && std::abs(*d) <= max_mag))
      c.fail(deg_key, " = " + number_text(*d) + ": must be " + degrees_allowed, degrees_allowed);
    return radians_of_degrees(*d);
  }
  return std::nullopt;
}

// ---- the structure ----

AxisForcing read_axis(Context& c, const toml::table& t, const std::string& path, bool& syntax) {
  check_keys(c, t, path, "[" + path + "]", axis_keys);
  // A time series: series = "F.csv" (relative to the scene file), the column of F when the file
  // has several, the interpolation, the extension beyond the samples; it stands alone on its axis.
  const std::string series_allowed =
      "a CSV file name (rows t,F or t,F1,F2,...; docs/scene-files.md)";
  const std::string column_allowed =
      "a column of the series file: its header name (a string) or its number (2 for the first "
      "column after the time)";
  const std::string extend_allowed = "one of \"hold\", \"zero\", \"periodic\"";
  const auto series = string(c, t, path, "series", series_allowed);
  const auto how = string(c, t, path, "interpolation", "\"linear\" or \"cubic\"");
  const auto extend = string(c, t, path, "extend", extend_allowed);
  const toml::node* column = t.get("column");
  for (const auto& [k, given] : {std::pair{"interpolation", how.has_value()},
                                 {"column", column != nullptr},
                                 {"extend", extend.has_value()}})
    if (given && !series)
      c.fail(dotted(path, k), ": applies to a time series; give series = \"F.csv\"",
             "only with series");
  if (series) {
    const std::string key = dotted(path, "series");
    for (const char* k : {"beta", "Omega", "phi", "phi_deg", "harmonics"})
      if (t.get(k))
        c.fail(key,
               std::string(": a time series cannot be combined with ") + k + " in [" + path + "]",
               "series alone");
    SeriesFile src;
    if (how && *how == "cubic") {
      src.interpolation = Series::Interpolation::cubic;
    } else if (how && *how != "linear") {
      bad_name(c, dotted(path, "interpolation"), *how, {"linear", "cubic"},
               "one of \"linear\", \"cubic\"");
    }
    if (extend) {
      if (*extend == "hold")
        src.extension = Series::Extension::hold;
      else if (*extend == "zero")
        src.extension = Series::Extension::zero;
      else if (*extend == "periodic")
        src.extension = Series::Extension::periodic;
      else
        bad_name(c, dotted(path, "extend"), *extend, {"hold", "zero", "periodic"}, extend_allowed);
    }
    const std::string column_key = dotted(path, "column");
    if (column) {
      c.note(column_key, column->source());
      if (const auto* name = column->as_string()) {
        src.column_name = name->get();
        if (src.column_name.empty())
          c.fail(column_key, " = \"\": must be " + column_allowed, column_allowed);
      } else if (const auto* i = column->as_integer()) {
        if (i->get() < 1 || i->get() > 1'000'000)
          c.fail(column_key, " = " + std::to_string(i->get()) + ": must be " + column_allowed,
                 column_allowed);
        src.column_number = static_cast<int>(i->get());
      } else {
        wrong_type(c, column_key, *column, column_allowed);
      }
    }
    src.file = *series;
    if (src.file.is_relative() && !c.file.empty())
      src.file = std::filesystem::path(c.file).parent_path() / src.file;
    try {
      return AxisForcing({}, std::make_shared<const Series>(read_series_csv(src)));
    } catch (const SeriesError& e) {
      if (e.about_column()) {
        if (!column) c.note(column_key, t.source());
        c.fail(column_key,
               (column ? " = " + value_text(*column) : std::string(": missing")) + ": " + e.what(),
               column_allowed);
      }
      c.fail(key, " = \"" + printable(*series, 200) + "\": " + e.what(), series_allowed);
    } catch (const std::exception& e) {
      c.fail(key, " = \"" + printable(*series, 200) + "\": " + e.what(), series_allowed);
    }
  }
  const auto beta = number(c, t, path, "beta", beta_allowed);
  const auto Omega = number(c, t, path, "Omega", omega_allowed);
  const auto phi = angle(c, t, path);
  const toml::node* h = t.get("harmonics");
  if (!h) {
    if (!beta) missing(c, t, dotted(path, "beta"), beta_allowed, "or give harmonics = [...]");
    if (!Omega) missing(c, t, dotted(path, "Omega"), omega_allowed);
    return AxisForcing::harmonic(*beta, *Omega, phi.value_or(0.0));
  }
  const std::string key = dotted(path, "harmonics");
  c.note(key, h->source());
  const std::string terms_allowed =
      "an array of 1 to 1000 tables { beta = ..., Omega = ..., phi = ... }";
  if (beta || Omega || phi)
    c.fail(key,
           ": harmonics = [...] cannot be combined with beta, Omega, phi or phi_deg in [" + path +
               "]; put every term in the list",
           terms_allowed);
  const toml::array* arr = h->as_array();
  if (!arr) wrong_type(c, key, *h, terms_allowed);
  if (arr->empty() || arr->size() > max_harmonics)
    c.fail(key, ": has " + std::to_string(arr->size()) + " terms; must be " + terms_allowed,
           terms_allowed);
  syntax = true;
  std::vector<Harmonic> terms;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& el = *arr->get(i);
    const std::string p = key + "[" + std::to_string(i) + "]";
    c.note(p, el.source());
    const toml::table* term = el.as_table();
    if (!term) wrong_type(c, p, el, "a table { beta = ..., Omega = ..., phi = ... }");
    check_keys(c, *term, p, "a harmonics term", term_keys);
    const auto b = number(c, *term, p, "beta", beta_allowed);
    const auto w = number(c, *term, p, "Omega", omega_allowed);
    const auto f = angle(c, *term, p);
    if (!b) missing(c, *term, p + ".beta", beta_allowed);
    if (!w) missing(c, *term, p + ".Omega", omega_allowed);
    terms.push_back(Harmonic{*b, *w, f.value_or(0.0)});
  }
  return AxisForcing(std::move(terms));
}

void read_system(Context& c, const toml::table& t, System& sys) {
  check_keys(c, t, "system", "[system]", system_keys);
  const auto xi = number(c, t, "system", "xi", nonneg);
  const auto xi_x = number(c, t, "system", "xi_x", nonneg);
  const auto xi_y = number(c, t, "system", "xi_y", nonneg);
  if (xi && (xi_x || xi_y))
    c.fail("system.xi",
           ": give either xi (the same damping on both axes) or xi_x and xi_y, not both; each must "
           "be " +
               nonneg,
           nonneg);
  if (xi) {
    sys.xi_x = sys.xi_y = *xi;
    c.xi_x_key = c.xi_y_key = "system.xi";
  } else if (xi_x || xi_y) {
    if (!xi_x) missing(c, t, "system.xi_x", nonneg, "xi_x and xi_y go together, or give xi");
    if (!xi_y) missing(c, t, "system.xi_y", nonneg, "xi_x and xi_y go together, or give xi");
    sys.xi_x = *xi_x;
    sys.xi_y = *xi_y;
  }
  const auto mu_k = number(c, t, "system", "mu_k", nonneg);
  const auto mu_s = number(c, t, "system", "mu_s", "a finite number >= mu_k and <= 1e12");
  if (!mu_k) missing(c, t, "system.mu_k", nonneg, "the kinetic friction coefficient");
  sys.mu_k = *mu_k;
  sys.mu_s = mu_s.value_or(*mu_k);
}

void read_run(Context& c, const toml::table& t, RunSettings& r) {
  check_keys(c, t, "run", "[run]", run_keys);
  bool moreau_model = false;
  if (const auto m = string(c, t, "run", "model", model_allowed)) {
    if (*m == "moreau") {
      r.model = Model::exact;
      moreau_model = true;
    } else if (const auto pm = parse_model(*m)) {
      r.model = *pm;
    } else {
      bad_name(c, "run.model", *m, {"xia", "xia-isotropic", "exact", "moreau"}, model_allowed);
    }
  }
  if (const auto m = string(c, t, "run", "method", method_allowed)) {
    const auto pm = parse_method(*m);
    if (!pm)
      bad_name(c, "run.method", *m, {"auto", "dopri5", "rk4", "rosenbrock4", "event", "moreau"},
               method_allowed);
    if (moreau_model && *pm != Method::automatic && *pm != Method::moreau)
      c.fail("run.method",
             " = " + in_quotes(*m) +
                 ": does not fit model \"moreau\" (the exact model solved by Moreau-Jean time "
                 "stepping); must be one of \"auto\", \"moreau\"",
             "one of \"auto\", \"moreau\"");
    r.method = *pm;
  }
  if (moreau_model) r.method = Method::moreau;
  if (const auto v = number(c, t, "run", "alpha", positive)) r.alpha = *v;
  if (const auto v = string(c, t, "run", "stick_resultant", resultant_allowed)) {
    const auto p = parse_stick_resultant(*v);
    if (!p) bad_name(c, "run.stick_resultant", *v, {"consistent", "literal"}, resultant_allowed);
    r.stick_resultant = *p;
  }
  if (const auto v = number(c, t, "run", "periods", periods_allowed)) r.periods = *v;
  r.period = number(c, t, "run", "period", time_allowed);
  r.duration = number(c, t, "run", "duration", time_allowed);
  r.rtol = number(c, t, "run", "rtol", rtol_allowed);
  r.atol = number(c, t, "run", "atol", atol_allowed);
  if (const auto v = number(c, t, "run", "dt", dt_allowed)) r.dt = *v;
  if (const auto v = number(c, t, "run", "theta", theta_allowed)) r.theta = *v;
  if (const auto v = number(c, t, "run", "stick_speed", stick_speed_allowed)) r.stick_speed = *v;
  if (const auto v = number(c, t, "run", "stick_min_duration", stick_min_allowed))
    r.stick_min_duration = *v;
  if (const auto v = integer(c, t, "run", "max_steps", max_steps_allowed)) r.max_steps = *v;
}

} // namespace

int edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char ch) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  };
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: distance between the first i characters of a and the first j of b.
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::optional<std::string>
closest_match(std::string_view word, const std::vector<std::string>& candidates, int max_distance) {
  // Long garbage keys are never near misses; skip the quadratic distance for them.
  if (word.size() > 64) return std::nullopt;
  std::optional<std::string> best;
  int best_d = max_distance + 1;
  for (const std::string& cand : candidates) {
    const int dist = edit_distance(word, cand);
    if (dist < best_d) {
      best_d = dist;
      best = cand;
    }
  }
  return best;
}

// The overrides into the document, before its structure is read (scene_file.hpp, SceneOverride).
void apply_overrides(Context& c, toml::table& doc, const SceneOverrides& overrides) {
  const auto model_of = [](const toml::table& d) -> std::optional<std::string> {
    if (const auto* n = d.at_path("run.model").node(); n && n->is_string())
      return n->as_string()->get();
    return std::nullopt;
  };
  const std::optional<std::string> file_model = model_of(doc);
  bool method_overridden = false;
  for (const SceneOverride& o : overrides) method_overridden |= o.key == "run.method";
  for (const SceneOverride& o : overrides) {
    const std::string printed = std::visit(
        [](const auto& v) -> std::string {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, std::string>)
            return in_quotes(v);
          else if constexpr (std::is_same_v<V, bool>)
            return v ? "true" : "false";
          else if constexpr (std::is_same_v<V, long long>)
            return std::to_string(v);
          else
            return number_text(v);
        },
        o.value);
    c.origin[o.key] = {o.origin, o.typed.empty() ? printed : o.typed, " = " + printed};
    toml::table* t = &doc;
    std::string path;
    std::size_t start = 0;
    for (std::size_t dot; (dot = o.key.find('.', start)) != std::string::npos; start = dot + 1) {
      const std::string seg = o.key.substr(start, dot - start);
      path = path.empty() ? seg : path + "." + seg;
      toml::node* n = t->get(seg);
      if (!n) n = &t->insert_or_assign(seg, toml::table{}).first->second;
      if (!n->is_table()) {
        c.note(path, n->source());
        c.fail(path,
               " = " + value_text(*n) + ": is not a table, so " + printable(o.origin, 80) +
                   " cannot set " + printable(o.key, 200),
               "a table");
      }
      t = n->as_table();
    }
    const std::string last = o.key.substr(start);
    std::visit([&](const auto& v) { t->insert_or_assign(last, v); }, o.value);
    if (o.key == "run.model" && !method_overridden && model_of(doc) != file_model)
      if (toml::table* run = doc.get_as<toml::table>("run")) run->erase("method");
  }
}

toml::table parse_scene_document(std::string_view toml_text, const std::filesystem::path& name) {
  Context c;
  c.file = name.string();
  if (toml_text.size() > scene_max_file_bytes)
    throw SceneError(c.file, "(file)",
                     c.label() + ": (file): larger than " +
                         std::to_string(scene_max_file_bytes >> 10) +
                         " KiB; a scene file is a few hundred bytes of TOML",
                     "a TOML file of at most 1 MiB");
  const auto syntax = [&](const detail::TomlPlace& at, const std::string& why) {
    return SceneError(c.file, "(syntax)",
                      c.label() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                          ": (syntax): " + why,
                      "a TOML 1.0 document");
  };
  // The lexer first (toml_guard.cpp): toml++ never sees what it cannot take safely, nor more
  // than the lexer has read as TOML.
  const detail::TomlScan scan = detail::scan_toml(toml_text, scene_max_depth);
  if (scan.refusal) throw syntax(scan.refusal_at, *scan.refusal);
  toml::table doc;
  try {
    doc = toml::parse(toml_text.substr(0, scan.parse_length), c.file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw syntax({b.line, b.column}, "not valid TOML: " + printable(e.description(), 300));
  }
  // toml++ accepted what the lexer does not take for TOML (up to that line): refuse it.
  if (scan.anomaly) throw syntax(scan.anomaly_at, *scan.anomaly);
  return doc;
}

Scene parse_scene(std::string_view toml_text, const std::filesystem::path& name,
                  const SceneOverrides& overrides) {
  return read_scene_document(parse_scene_document(toml_text, name), name, overrides);
}

Scene read_scene_document(toml::table doc, const std::filesystem::path& name,
                          const SceneOverrides& overrides) {
  Context c;
  c.file = name.string();
  apply_overrides(c, doc, overrides);
  c.model_defaulted = !doc.at_path("run.model");

  Scene s;
  s.source = name;
  check_keys(c, doc, "", "the top level", top_keys);
  if (const auto title = string(c, doc, "", "title", "a string")) s.title = *title;

  const toml::table* sys = table(c, doc, "", "system", "a table [system]");
  if (!sys)
    c.fail("system",
           ": missing required table [system]; a scene needs at least [system] with mu_k = ...",
           "a table [system]");
  read_system(c, *sys, s.system);

  if (const toml::table* f = table(c, doc, "", "forcing", "a table [forcing] with x and y")) {
    check_keys(c, *f, "forcing", "[forcing]", forcing_keys);
    if (const toml::table* x = table(c, *f, "forcing", "x", "a table [forcing.x]"))
      s.forcing.x = read_axis(c, *x, "forcing.x", c.harmonics_syntax[0]);
    if (const toml::table* y = table(c, *f, "forcing", "y", "a table [forcing.y]"))
      s.forcing.y = read_axis(c, *y, "forcing.y", c.harmonics_syntax[1]);
  }

  if (const toml::table* st = table(c, doc, "", "start", "a table [start]")) {
    check_keys(c, *st, "start", "[start]", start_keys);
    for (std::size_t i = 0; i < 4; ++i)
      if (const auto v = number(c, *st, "start", start_keys[i], any_finite)) s.start[i] = *v;
  }

  if (const toml::table* r = table(c, doc, "", "run", "a table [run]")) read_run(c, *r, s.run);

  validate(s, c);
  return s;
}

std::string read_scene_text(const std::filesystem::path& file) {
  const std::string name = file.string();
  const auto fail = [&](const std::string& why) -> std::string {
    throw SceneError(name, "(file)",
                     (name.empty() ? std::string("<scene>") : printable(name, 4096)) +
                         ": (file): cannot read the scene file: " + why,
                     "a readable TOML file");
  };
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return fail("it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(std::strerror(errno));
  std::string text;
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > scene_max_file_bytes)
      return fail("larger than " + std::to_string(scene_max_file_bytes >> 10) +
                  " KiB; a scene file is a few hundred bytes of TOML");
  }
  if (in.bad()) return fail(std::strerror(errno));
  return text;
}

Scene read_scene(const std::filesystem::path& file, const SceneOverrides& overrides) {
  return parse_scene(read_scene_text(file), file, overrides);
}

void validate_scene(const Scene& scene) {
  Context c;
  c.file = scene.source.string();
  validate(scene, c);
}

} // namespace coulomb2d
