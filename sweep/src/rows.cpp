// Rows of a sweep's output (rows.hpp).
#include "coulomb2d/sweep/rows.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace coulomb2d::sweep {

const std::vector<std::string>& summary_fields() {
  // In the order summary_json (solver/src/output.cpp) writes them; a test checks that this list
  // is every number and boolean of a real summary (tests/sweep/rows_test.cpp).
  static const std::vector<std::string> fields{"period",
                                               "periods",
                                               "window_periods",
                                               "steady",
                                               "steady_residual",
                                               "max_abs_x",
                                               "max_abs_y",
                                               "stops_in_window",
                                               "stops_x_in_window",
                                               "stops_y_in_window",
                                               "events_in_window",
                                               "stops_per_period",
                                               "stops_x_per_period",
                                               "stops_y_per_period",
                                               "stops_per_x_cycle",
                                               "stops_per_y_cycle",
                                               "events_per_period",
                                               "stick_fraction",
                                               "stick_speed_threshold",
                                               "max_friction",
                                               "limit_friction",
                                               "orbit_shape.extent",
                                               "orbit_shape.line_residual",
                                               "orbit_shape.ellipse_residual",
                                               "orbit_shape.axis_ratio",
                                               "t_end",
                                               "stats.steps",
                                               "stats.rejected",
                                               "stats.rhs_calls",
                                               "stats.events",
                                               "stats.stick_intervals",
                                               "stats.output_calls"};
  return fields;
}

const std::vector<std::string>& orbit_fields() {
  // In the order orbit_json (orbits/src/orbit_json.cpp) writes them; tests/sweep/orbit_point_test
  // checks that this list is every number and boolean of a real orbit's JSON (a line orbit's:
  // line.transverse_continuous; alpha, a setting, is left out as in summary_fields).
  static const std::vector<std::string> fields{"converged",
                                               "multiple",
                                               "period",
                                               "window_start",
                                               "section_time",
                                               "residual",
                                               "residual_tolerance",
                                               "residual_solver",
                                               "newton_iterations",
                                               "spectral_radius",
                                               "stable",
                                               "stability_margin",
                                               "differentiable",
                                               "line.transverse_continuous",
                                               "stops_per_period",
                                               "full_stop",
                                               "stick_fraction",
                                               "max_abs_x",
                                               "max_abs_y",
                                               "max_radius",
                                               "dissipation_per_period",
                                               "stats.rhs_calls",
                                               "stats.periods_integrated",
                                               "stats.warmup_periods",
                                               "stats.map_evaluations"};
  return fields;
}

const std::vector<std::string>& point_fields(What what) {
  return what == What::orbit ? orbit_fields() : summary_fields();
}

std::vector<std::string> columns(const Sweep& s) {
  std::vector<std::string> c{"index"};
  for (std::size_t a = 0; a < s.axes.size(); ++a) c.push_back("i" + std::to_string(a));
  for (const Axis& a : s.axes)
    for (const std::string& k : a.keys) c.push_back(k);
  c.push_back("status");
  c.push_back("message");
  for (const std::string& f : point_fields(s.what)) c.push_back(f);
  return c;
}

std::string csv_header(const Sweep& s) {
  std::string h;
  for (const std::string& c : columns(s)) h += (h.empty() ? "" : ",") + csv_field(c);
  return h;
}

std::string number_text(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("number_text: not finite");
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

namespace {

std::string json_string(std::string_view s) {
  std::string q = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      q += '\\';
      q += ch;
    } else if (u < 0x20) {
      constexpr char hex[] = "0123456789abcdef";
      q += "\\u00";
      q += hex[u >> 4];
      q += hex[u & 15];
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

// Messages may quote bytes from input files: printable ASCII only, the rest as \xNN, so that the
// CSV and the JSON line hold the same text and the JSON is valid UTF-8.
std::string printable(std::string_view s) {
  std::string p;
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u < 0x7f) {
      p += ch;
    } else {
      constexpr char hex[] = "0123456789abcdef";
      p += "\\x";
      p += hex[u >> 4];
      p += hex[u & 15];
    }
  }
  return p;
}

struct Line {
  std::string csv, json;
  void add(const std::string& name, const std::string& csv_text, const std::string& json_text) {
    if (!csv.empty()) csv += ',';
    csv += csv_text;
    json += json.size() <= 1 ? "" : ",";
    json += json_string(name) + ":" + json_text;
  }
};

Line identity(const Sweep& s, std::size_t index) {
  Line l;
  l.json = "{";
  l.add("index", std::to_string(index), std::to_string(index));
  const auto pos = s.position(index);
  for (std::size_t a = 0; a < pos.size(); ++a)
    l.add("i" + std::to_string(a), std::to_string(pos[a]), std::to_string(pos[a]));
  for (std::size_t a = 0; a < s.axes.size(); ++a)
    for (const std::string& k : s.axes[a].keys) {
      const std::string v = number_text(s.axes[a].values[pos[a]]);
      l.add(k, v, v);
    }
  return l;
}

} // namespace

std::string csv_identity(const Sweep& s, std::size_t index) {
  return identity(s, index).csv + ",";
}

std::string json_identity(const Sweep& s, std::size_t index) {
  return identity(s, index).json + ",";
}

const nlohmann::json& summary_field(const nlohmann::json& summary, const std::string& name) {
  static const nlohmann::json null;
  const nlohmann::json* j = &summary;
  std::size_t from = 0;
  for (std::size_t dot;; from = dot + 1) {
    dot = name.find('.', from);
    const std::string part = name.substr(from, dot == std::string::npos ? dot : dot - from);
    if (!j->is_object() || !j->contains(part)) return null;
    j = &(*j)[part];
    if (dot == std::string::npos) break;
  }
  return j->is_number() || j->is_boolean() ? *j : null;
}

Row make_row(const Sweep& s, std::size_t index, std::string_view status, std::string_view message,
             const nlohmann::json* summary) {
  Line l = identity(s, index);
  const std::string st = printable(status), msg = printable(message);
  l.add("status", csv_field(st), json_string(st));
  l.add("message", csv_field(msg), json_string(msg));
  for (const std::string& f : point_fields(s.what)) {
    const nlohmann::json& v = summary ? summary_field(*summary, f) : summary_field({}, f);
    if (v.is_boolean()) {
      const char* b = v.get<bool>() ? "true" : "false";
      l.add(f, b, b);
    } else if (v.is_number() && std::isfinite(v.get<double>())) {
      const std::string t = number_text(v.get<double>());
      l.add(f, t, t);
    } else {
      l.add(f, "", "null");
    }
  }
  return Row{index, std::move(l.csv), std::move(l.json) + "}"};
}

} // namespace coulomb2d::sweep
