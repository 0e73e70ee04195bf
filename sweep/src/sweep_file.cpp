// Sweep files: TOML (toml++ 3) -> Sweep. Format: docs/sweeps.md. The base scene is read by the
// scene reader (read_scene / parse_scene); so is every point (point_scene.cpp).
#include "coulomb2d/sweep/sweep_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include "coulomb2d/printable.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/sweep/rows.hpp"
#include "scene_keys.hpp"
#include "toml_guard.hpp"

namespace coulomb2d::sweep {

namespace fs = std::filesystem;

std::size_t Sweep::size() const {
  std::size_t n = 1;
  for (const Axis& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::size_t> Sweep::position(std::size_t index) const {
  std::vector<std::size_t> pos(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    pos[a] = index % axes[a].values.size();
    index /= axes[a].values.size();
  }
  return pos;
}

std::vector<double> Sweep::values(std::size_t index) const {
  const auto pos = position(index);
  std::vector<double> v(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) v[a] = axes[a].values[pos[a]];
  return v;
}

namespace {

const std::vector<std::string> top_keys{"title", "scene", "what", "axis", "map"};
const std::vector<std::string> axis_keys{"key", "keys", "values", "from", "to", "count", "scale"};
const std::vector<std::string> map_keys{"refine", "fields", "max_edges"};
constexpr std::size_t max_axes = 16;
constexpr long long max_count = 1'000'000;

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

// Where things stand in the sweep file, and the messages.
struct Context {
  std::string file;
  std::string label() const { return file.empty() ? "<sweep>" : printable(file, 4096); }
  std::string at(const toml::source_region& r) const {
    std::string p = label();
    if (r.begin.line > 0)
      p += ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
    return p + ": ";
  }
  [[noreturn]] void fail(const toml::source_region& r, const std::string& key,
                         const std::string& rest, const std::string& allowed = {}) const {
    const std::string shown = printable(key, 200);
    throw SceneError(file, shown, at(r) + shown + rest, allowed);
  }
};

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
  case toml::node_type::array:
    return "an array";
  case toml::node_type::table:
    return "a table";
  default:
    return "a date or time";
  }
}

void check_keys(const Context& c, const toml::table& t, const std::string& path,
                const std::vector<std::string>& allowed) {
  for (auto&& [k, v] : t) {
    if (std::find(allowed.begin(), allowed.end(), k.str()) != allowed.end()) continue;
    std::string rest = ": unknown key";
    if (const auto m = closest_match(k.str(), allowed)) rest += "; did you mean '" + *m + "'?";
    rest += " (" + (path.empty() ? std::string("the top level") : "[" + path + "]") +
            " of a sweep file allows: " + join(allowed) + ")";
    c.fail(k.source(), path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()),
           rest, join(allowed));
  }
}

std::optional<double> number(const Context& c, const toml::table& t, const std::string& key,
                             std::string_view name, const std::string& allowed) {
  const toml::node* n = t.get(name);
  if (!n) return std::nullopt;
  double v = 0;
  if (const auto* i = n->as_integer())
    v = static_cast<double>(i->get());
  else if (const auto* f = n->as_floating_point())
    v = f->get();
  else
    c.fail(n->source(), key, ": wrong type (" + type_name(*n) + "); must be " + allowed, allowed);
  if (!std::isfinite(v)) c.fail(n->source(), key, " = " + number_text(v) + ": must be " + allowed);
  return v;
}

std::optional<long long> integer(const Context& c, const toml::table& t, const std::string& key,
                                 std::string_view name, const std::string& allowed) {
  const toml::node* n = t.get(name);
  if (!n) return std::nullopt;
  if (const auto* i = n->as_integer()) return i->get();
  c.fail(n->source(), key,
         ": wrong type (" + type_name(*n) + "); must be " + allowed +
             " (written without a decimal point or exponent)",
         allowed);
}

std::optional<std::string> string(const Context& c, const toml::table& t, const std::string& key,
                                  std::string_view name, const std::string& allowed) {
  const toml::node* n = t.get(name);
  if (!n) return std::nullopt;
  if (const auto* s = n->as_string()) return s->get();
  c.fail(n->source(), key, ": wrong type (" + type_name(*n) + "); must be " + allowed, allowed);
}

// lin: from + (to - from) i/(count - 1); log: from (to/from)^(i/(count - 1)); both end exactly
// at `to`.
std::vector<double> range(double from, double to, std::size_t count, bool log) {
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    v[i] = log ? std::exp(std::log(from) + (std::log(to) - std::log(from)) * f)
               : from + (to - from) * f;
  }
  v.front() = from;
  if (count > 1) v.back() = to;
  return v;
}

Axis read_axis(const Context& c, const toml::table& t, const std::string& path) {
  check_keys(c, t, path, axis_keys);
  Axis axis;
  const std::string key_allowed = "a scene key such as \"forcing.x.Omega\" (docs/sweeps.md)";
  const toml::node* one = t.get("key");
  const toml::node* many = t.get("keys");
  if (one && many)
    c.fail(one->source(), path + ".key", ": give key = \"...\" or keys = [...], not both");
  if (!one && !many)
    c.fail(t.source(), path + ".keys",
           ": missing: an axis names the scene keys it moves, key = \"system.mu_k\" or keys = "
           "[\"forcing.x.Omega\", \"forcing.y.Omega\"]");
  if (one) {
    axis.keys.push_back(*string(c, t, path + ".key", "key", key_allowed));
  } else {
    const toml::array* arr = many->as_array();
    if (!arr || arr->empty())
      c.fail(many->source(), path + ".keys", ": must be a non-empty array of scene keys");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::node& el = *arr->get(i);
      if (!el.as_string())
        c.fail(el.source(), path + ".keys[" + std::to_string(i) + "]",
               ": wrong type (" + type_name(el) + "); must be " + key_allowed);
      axis.keys.push_back(el.as_string()->get());
    }
  }
  const toml::node* values = t.get("values");
  const bool ranged = t.get("from") || t.get("to") || t.get("count") || t.get("scale");
  if (values && ranged)
    c.fail(values->source(), path + ".values",
           ": give values = [...] or from, to, count (and scale), not both");
  if (values) {
    const toml::array* arr = values->as_array();
    if (!arr || arr->empty() || arr->size() > static_cast<std::size_t>(max_count))
      c.fail(values->source(), path + ".values",
             ": must be an array of 1 to 1000000 finite numbers");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::node& el = *arr->get(i);
      const std::string k = path + ".values[" + std::to_string(i) + "]";
      double v = 0;
      if (const auto* n = el.as_integer())
        v = static_cast<double>(n->get());
      else if (const auto* f = el.as_floating_point())
        v = f->get();
      else
        c.fail(el.source(), k, ": wrong type (" + type_name(el) + "); must be a finite number");
      if (!std::isfinite(v)) c.fail(el.source(), k, " = " + number_text(v) + ": must be finite");
      axis.values.push_back(v);
    }
    axis.scale = "list";
    return axis;
  }
  const std::string finite = "a finite number";
  const auto from = number(c, t, path + ".from", "from", finite);
  const auto to = number(c, t, path + ".to", "to", finite);
  const auto count = integer(c, t, path + ".count", "count", "an integer from 1 to 1000000");
  const auto scale = string(c, t, path + ".scale", "scale", "\"lin\" or \"log\"");
  if (!from || !to || !count)
    c.fail(t.source(),
           path + (!from ? ".from"
                   : !to ? ".to"
                         : ".count"),
           ": missing: an axis gives values = [...] or from, to and count (scale \"lin\" by "
           "default, or \"log\")");
  if (*count < 1 || *count > max_count)
    c.fail(t.get("count")->source(), path + ".count",
           " = " + std::to_string(*count) + ": must be an integer from 1 to 1000000");
  if (*count == 1 && *from != *to)
    c.fail(t.get("count")->source(), path + ".count",
           " = 1: a single value needs from = to (or values = [...])");
  axis.scale = scale.value_or("lin");
  if (axis.scale != "lin" && axis.scale != "log") {
    std::string rest = " = \"" + printable(axis.scale, 80) + "\": must be \"lin\" or \"log\"";
    if (const auto m = closest_match(axis.scale, {"lin", "log"}))
      rest += "; did you mean '" + *m + "'?";
    c.fail(t.get("scale")->source(), path + ".scale", rest, "lin | log");
  }
  if (axis.scale == "log" && !(*from > 0 && *to > 0))
    c.fail(t.get(*from > 0 ? "to" : "from")->source(), path + (*from > 0 ? ".to" : ".from"),
           " = " + number_text(*from > 0 ? *to : *from) + ": a log axis needs from > 0 and to > 0");
  axis.values = range(*from, *to, static_cast<std::size_t>(*count), axis.scale == "log");
  return axis;
}

MapSettings read_map(const Context& c, const toml::table& t, What what) {
  check_keys(c, t, "map", map_keys);
  MapSettings m;
  // an orbit map draws the stability too
  if (what == What::orbit)
    m.fields = {"stops_per_period", "stick_fraction", "max_abs_x", "spectral_radius", "stable"};
  if (const auto v = number(c, t, "map.refine", "refine", "a finite number in [0, 0.5)")) {
    if (!(*v >= 0 && *v < 0.5))
      c.fail(t.get("refine")->source(), "map.refine",
             " = " + number_text(*v) + ": must be a finite number in [0, 0.5)");
    m.refine = *v;
  }
  if (const auto v = integer(c, t, "map.max_edges", "max_edges", "an integer >= 0")) {
    if (*v < 0)
      c.fail(t.get("max_edges")->source(), "map.max_edges",
             " = " + std::to_string(*v) + ": must be an integer >= 0");
    m.max_edges = static_cast<std::size_t>(*v);
  }
  if (const toml::node* f = t.get("fields")) {
    const toml::array* arr = f->as_array();
    if (!arr) c.fail(f->source(), "map.fields", ": must be an array of summary field names");
    m.fields.clear();
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::node& el = *arr->get(i);
      if (!el.as_string())
        c.fail(el.source(), "map.fields[" + std::to_string(i) + "]",
               ": wrong type (" + type_name(el) + "); must be a summary field name");
      const std::string& name = el.as_string()->get();
      const auto& known = point_fields(what);
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string rest = " = \"" + printable(name, 80) + "\": not a summary field";
        if (const auto near = closest_match(name, known)) rest += "; did you mean '" + *near + "'?";
        c.fail(el.source(), "map.fields[" + std::to_string(i) + "]",
               rest + " (allowed: " + join(known) + ")", join(known));
      }
      m.fields.push_back(name);
    }
  }
  return m;
}

std::string read_text(const fs::path& file, const std::string& what, std::size_t max_bytes,
                      const std::function<void(const std::string&)>& fail) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) fail("it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(std::strerror(errno));
  std::string text;
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      fail("larger than " + std::to_string(max_bytes >> 10) + " KiB; " + what);
  }
  if (in.bad()) fail(std::strerror(errno));
  return text;
}

} // namespace

std::string message_from_key(const SceneError& e) {
  const std::string w = e.what();
  const std::size_t at = w.find(": " + e.key());
  return at == std::string::npos ? w : w.substr(at + 2);
}

Sweep parse_sweep(std::string_view text, const fs::path& name) {
  Context c{name.string()};
  if (const auto g = detail::toml_guard(text))
    throw SceneError(c.file, "(syntax)",
                     c.label() + ":" + std::to_string(g->line) + ":" + std::to_string(g->column) +
                         ": (syntax): " + g->why,
                     "a TOML 1.0 document");
  toml::table doc;
  try {
    doc = toml::parse(text, c.file);
  } catch (const toml::parse_error& e) {
    throw SceneError(c.file, "(syntax)",
                     c.at(e.source()) +
                         "(syntax): not valid TOML: " + printable(e.description(), 300),
                     "a TOML 1.0 document");
  }
  check_keys(c, doc, "", top_keys);
  Sweep s;
  s.file = name;
  s.title = string(c, doc, "title", "title", "a string").value_or("");

  if (const auto w = string(c, doc, "what", "what", "\"run\" or \"orbit\"")) {
    const toml::source_region& r = doc.get("what")->source();
    if (*w == "orbit") s.what = What::orbit;
    if (*w != "run" && *w != "orbit")
      c.fail(r, "what", " = \"" + printable(*w, 80) + "\": must be \"run\" or \"orbit\"",
             "\"run\" or \"orbit\"");
  }

  // The base scene: a path relative to the sweep file, or an inline [scene] table.
  const toml::node* sn = doc.get("scene");
  if (!sn)
    c.fail(doc.source(), "scene",
           ": missing: a sweep names its base scene, scene = \"scene.toml\" (relative to the "
           "sweep file) or an inline [scene] table");
  if (const auto* path = sn->as_string()) {
    fs::path file = path->get();
    if (file.is_relative() && !name.empty()) file = name.parent_path() / file;
    const auto fail_file = [&](const std::string& why) {
      c.fail(sn->source(), "scene",
             " = \"" + printable(path->get(), 400) + "\": cannot read the scene file " +
                 printable(file.string(), 400) + ": " + why,
             "a readable scene file");
    };
    s.base_text = read_text(file, "a scene file is a few hundred bytes of TOML",
                            scene_max_file_bytes, fail_file);
    s.base_name = file;
    s.base = parse_scene(s.base_text, file); // its own messages: the scene file, line, key
  } else if (const auto* table = sn->as_table()) {
    std::ostringstream os;
    os << *table;
    s.base_text = os.str();
    s.base_name = name;
    try {
      s.base = parse_scene(s.base_text, name);
    } catch (const SceneError& e) {
      // Name the place in the sweep file, not in the re-written table.
      const toml::node* at =
          e.key().front() == '(' ? nullptr : doc.at_path("scene." + e.key()).node();
      throw SceneError(c.file, "scene." + e.key(),
                       c.at(at ? at->source() : sn->source()) + "scene." + message_from_key(e),
                       e.allowed());
    }
  } else {
    c.fail(sn->source(), "scene",
           ": wrong type (" + type_name(*sn) + "); must be a scene file name or a [scene] table");
  }

  // The axes.
  const toml::node* an = doc.get("axis");
  const toml::array* axes = an ? an->as_array() : nullptr;
  if (!an)
    c.fail(doc.source(), "axis",
           ": missing: a sweep has one or more [[axis]] tables (key, values or from/to/count)");
  if (!axes || axes->empty() || axes->size() > max_axes || !axes->is_array_of_tables())
    c.fail(an->source(), "axis", ": must be 1 to 16 [[axis]] tables");
  std::vector<std::string> all_keys;
  for (std::size_t a = 0; a < axes->size(); ++a) {
    s.axes.push_back(
        read_axis(c, *axes->get_as<toml::table>(a), "axis[" + std::to_string(a) + "]"));
    for (const std::string& k : s.axes.back().keys) all_keys.push_back(k);
  }
  const toml::table base_table = toml::parse(s.base_text, s.base_name.string());
  std::vector<std::string> seen;
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    const toml::table& at = *axes->get_as<toml::table>(a);
    const toml::node* kn = at.get("key") ? at.get("key") : at.get("keys");
    for (std::size_t i = 0; i < s.axes[a].keys.size(); ++i) {
      const std::string& k = s.axes[a].keys[i];
      const std::string where =
          "axis[" + std::to_string(a) + "]." +
          (at.get("key") ? std::string("key") : "keys[" + std::to_string(i) + "]");
      const toml::source_region& r =
          kn->as_array() ? kn->as_array()->get(i)->source() : kn->source();
      if (!detail::is_sweepable(k)) {
        std::string rest = " = \"" + printable(k, 80) + "\": not a sweepable scene key";
        if (const auto m = closest_match(k, sweepable_keys()))
          rest += "; did you mean '" + *m + "'?";
        c.fail(r, where,
               rest + " (allowed: " + join(sweepable_keys()) +
                   ", forcing.x.harmonics[N].beta/Omega/phi and the same for y)",
               "a sweepable scene key");
      }
      if (std::find(seen.begin(), seen.end(), k) != seen.end())
        c.fail(r, where, " = \"" + k + "\": swept twice; a key belongs to one axis, once");
      if (const auto why = detail::structure_problem(base_table, k, all_keys))
        c.fail(r, where, " = \"" + k + "\": " + *why);
      seen.push_back(k);
    }
  }
  std::size_t points = 1;
  for (const Axis& ax : s.axes) {
    if (points > sweep_max_points / ax.values.size())
      c.fail(an->source(), "axis",
             ": more than " + std::to_string(sweep_max_points) +
                 " points (the product of the "
                 "axis lengths)");
    points *= ax.values.size();
  }

  if (const toml::node* mn = doc.get("map")) {
    const toml::table* mt = mn->as_table();
    if (!mt) c.fail(mn->source(), "map", ": wrong type (" + type_name(*mn) + "); must be a table");
    s.map = read_map(c, *mt, s.what);
  }
  return s;
}

Sweep scene_axis(const fs::path& scene_file, const std::vector<std::string>& keys,
                 const std::string& flag) {
  const std::string name = printable(scene_file.string(), 4096);
  const auto fail_file = [&](const std::string& why) {
    throw SceneError(scene_file.string(), "(file)",
                     name + ": (file): cannot read the scene file: " + why, "a readable TOML file");
  };
  const std::string text = read_text(scene_file, "a scene file is a few hundred bytes of TOML",
                                     scene_max_file_bytes, fail_file);
  return scene_axis(text, scene_file, keys, flag);
}

Sweep scene_axis(std::string_view scene_text, const fs::path& name,
                 const std::vector<std::string>& keys, const std::string& flag,
                 const SceneOverrides& overrides) {
  Sweep s;
  s.file = name;
  s.base_name = name;
  s.base_text = std::string(scene_text);
  s.base_overrides = overrides;
  s.base = parse_scene(s.base_text, name, overrides);
  const std::string label = name.empty() ? std::string("<scene>") : printable(name.string(), 4096);
  const auto refuse = [&](const std::string& key, const std::string& why,
                          const std::string& allowed) {
    throw SceneError(name.string(), printable(key, 200),
                     label + ": " + flag + " " + printable(key, 200) + ": " + why, allowed);
  };
  if (keys.empty()) refuse("", "no scene key given", "a sweepable scene key");
  const toml::table base_table = toml::parse(s.base_text, name.string());
  std::vector<std::string> seen;
  for (const std::string& k : keys) {
    if (!detail::is_sweepable(k)) {
      std::string why = "not a sweepable scene key";
      if (const auto m = closest_match(k, sweepable_keys())) why += "; did you mean '" + *m + "'?";
      refuse(k,
             why + " (allowed: " + join(sweepable_keys()) +
                 ", forcing.x.harmonics[N].beta/Omega/phi and the same for y)",
             "a sweepable scene key");
    }
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
      refuse(k, "given twice", "each key once");
    if (const auto why = detail::structure_problem(base_table, k, keys))
      refuse(k, *why, "a key the scene's structure allows");
    // An override is applied after the axis values (point_scene): it would hide them.
    for (const SceneOverride& o : overrides)
      if (o.key == k)
        refuse(k, "is also set by " + printable(o.origin, 80) + "; the parameter moves it",
               "a key no override sets");
    seen.push_back(k);
  }
  s.axes.push_back(Axis{keys, {}, "list"});
  return s;
}

Sweep read_sweep(const fs::path& file) {
  const std::string name = file.string();
  const auto fail = [&](const std::string& why) {
    throw SceneError(name, "(file)",
                     (name.empty() ? std::string("<sweep>") : printable(name, 4096)) +
                         ": (file): cannot read the sweep file: " + why,
                     "a readable TOML file");
  };
  const std::string text =
      read_text(file, "a sweep file is a few kilobytes of TOML", sweep_max_file_bytes, fail);
  return parse_sweep(text, file);
}

} // namespace coulomb2d::sweep
