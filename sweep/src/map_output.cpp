// The files and the figure of a regime map (map_output.hpp).
#include "coulomb2d/sweep/map_output.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "coulomb2d/sweep/rows.hpp"

namespace coulomb2d::sweep {

namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& f, const std::string& text) {
  std::ofstream out(f, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + f.string());
}

std::string num(double v) {
  return std::isfinite(v) ? number_text(v) : "NaN";
}

// Text inside a single-quoted gnuplot string: printable ASCII, ' doubled (gnuplot's escape in
// single quotes), without backquotes, backslashes, @ and $ (command substitution, escapes and
// macros), so that a title from a sweep file is only a title.
std::string gp_text(const std::string& s) {
  std::string t;
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\'') {
      t += "''";
      continue;
    }
    const bool safe =
        u >= 0x20 && u < 0x7f && std::string_view("\"`\\@$").find(ch) == std::string_view::npos;
    t += safe ? ch : '_';
  }
  return t;
}

// The cell around each value of an axis: halfway to the neighbours (geometric on a log axis).
std::vector<std::pair<double, double>> cells(const Axis& a) {
  const auto& v = a.values;
  const bool log = a.scale == "log";
  const auto half = [&](double x, double y) { return log ? std::sqrt(x * y) : 0.5 * (x + y); };
  std::vector<std::pair<double, double>> c(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    double lo, hi;
    if (v.size() == 1) {
      lo = log ? v[0] / 1.1 : v[0] - 0.5;
      hi = log ? v[0] * 1.1 : v[0] + 0.5;
    } else {
      lo = k > 0 ? half(v[k - 1], v[k])
                 : (log ? v[0] * v[0] / half(v[0], v[1]) : 2 * v[0] - half(v[0], v[1]));
      hi = k + 1 < v.size()
               ? half(v[k], v[k + 1])
               : (log ? v[k] * v[k] / half(v[k - 1], v[k]) : 2 * v[k] - half(v[k - 1], v[k]));
    }
    c[k] = {lo, hi};
  }
  return c;
}

std::string axis_label(const Axis& a) {
  std::string l;
  for (const std::string& k : a.keys) l += (l.empty() ? "" : " = ") + k;
  return gp_text(l);
}

} // namespace

nlohmann::json write_map(const Sweep& s, const MapSettings& settings, const RegimeMap& m,
                         const fs::path& folder, const MapExtras& extras) {
  const std::size_t n1 = s.axes[1].values.size();
  // The grid's rows, as a sweep writes them.
  {
    std::string csv = csv_header(s) + "\n", jsonl;
    for (std::size_t i = 0; i < m.grid.size(); ++i) {
      const PointResult& r = m.grid[i];
      const Row row = make_row(s, i, r.status, r.message, r.summary ? &*r.summary : nullptr);
      csv += row.csv + "\n";
      jsonl += row.json + "\n";
    }
    write_file(folder / "grid.csv", csv);
    write_file(folder / "grid.jsonl", jsonl);
  }
  // The boundary.
  {
    std::string csv = "axis,a,b," + csv_field(s.axes[0].keys[0]) + "," +
                      csv_field(s.axes[1].keys[0]) +
                      ",lo,hi,regime_lo,regime_hi,regime_lo_name,regime_hi_name,evaluations,"
                      "third_regime,unresolved,why\n";
    for (const BoundaryPoint& p : m.boundary)
      csv += std::to_string(p.axis) + "," + std::to_string(p.a) + "," + std::to_string(p.b) + "," +
             num(p.x()) + "," + num(p.y()) + "," + num(p.lo) + "," + num(p.hi) + "," +
             std::to_string(p.regime_lo) + "," + std::to_string(p.regime_hi) + "," +
             csv_field(regime_name(p.regime_lo)) + "," + csv_field(regime_name(p.regime_hi)) + "," +
             std::to_string(p.evaluations) + "," + (p.third_regime ? "true" : "false") + "," +
             (p.unresolved ? "true" : "false") + "," + csv_field(p.why) + "\n";
    write_file(folder / "boundary.csv", csv);
  }
  // map.dat
  const auto cx = cells(s.axes[0]), cy = cells(s.axes[1]);
  {
    std::ostringstream d;
    d << "# index 0: grid cells\n# x y regime x_lo x_hi y_lo y_hi";
    for (const std::string& f : settings.fields) d << ' ' << f;
    d << '\n';
    for (std::size_t i = 0; i < m.grid.size(); ++i) {
      const std::size_t i0 = i / n1, i1 = i % n1;
      d << num(s.axes[0].values[i0]) << ' ' << num(s.axes[1].values[i1]) << ' ' << m.regimes[i]
        << ' ' << num(cx[i0].first) << ' ' << num(cx[i0].second) << ' ' << num(cy[i1].first) << ' '
        << num(cy[i1].second);
      for (const std::string& f : settings.fields) {
        const nlohmann::json& v =
            m.grid[i].summary ? summary_field(*m.grid[i].summary, f) : summary_field({}, f);
        d << ' '
          << (v.is_boolean()  ? (v.get<bool>() ? "1" : "0")
              : v.is_number() ? num(v.get<double>())
                              : std::string("NaN"));
      }
      d << '\n';
    }
    d << "\n\n# index 1: refined boundary points\n# x y regime_lo regime_hi unresolved\n";
    for (const BoundaryPoint& p : m.boundary)
      d << num(p.x()) << ' ' << num(p.y()) << ' ' << p.regime_lo << ' ' << p.regime_hi << ' '
        << (p.unresolved ? 1 : 0) << '\n';
    if (m.boundary.empty()) d << "NaN NaN 0 0 0\n";
    if (!extras.dat_blocks.empty()) d << "\n\n" << extras.dat_blocks;
    write_file(folder / "map.dat", d.str());
  }
  // map.gp
  const std::size_t panels = 1 + settings.fields.size();
  const std::size_t cols = panels < 2 ? 1 : 2, rows = (panels + cols - 1) / cols;
  const int width = static_cast<int>(620 * cols), height = static_cast<int>(500 * rows);
  std::ostringstream body;
  const std::string title = gp_text(extras.title.empty() ? s.title : extras.title);
  body << "set multiplot layout " << rows << "," << cols << " title '" << title << "' noenhanced\n"
       << "set xlabel '" << axis_label(s.axes[0]) << "' noenhanced\n"
       << "set ylabel '" << axis_label(s.axes[1]) << "' noenhanced\n"
       << (s.axes[0].scale == "log" ? "set logscale x\n" : "")
       << (s.axes[1].scale == "log" ? "set logscale y\n" : "") << "set xrange ["
       << num(cx.front().first) << ":" << num(cx.back().second) << "]\nset yrange ["
       << num(cy.front().first) << ":" << num(cy.back().second) << "]\n"
       << "set key bottom right opaque font ',8'\n"
       << "set title 'regime (stick intervals per period)'\n"
       << "set palette maxcolors 10\n"
       << "set palette defined (0 '#9e9e9e', 1 '#000000', 2 '#a6cee3', 3 '#ffffcc', 4 '#fee090', "
          "5 '#fdae61', 6 '#f46d43', 7 '#d73027', 8 '#a50026', 9 '#67001f')\n"
       << "set cbrange [-3.5:6.5]\n"
       << "set cbtics ('not steady' -3, 'failed' -2, 'rest' -1, 'non-stop' 0, '1' 1, '2' 2, '3' 3, "
          "'4' 4, '5' 5, '6+' 6)\n"
       << "plot 'map.dat' index 0 u 1:2:4:5:6:7:3 w boxxyerror fs solid 1.0 noborder lc palette "
          "notitle, 'map.dat' index 1 u 1:($5 > 0 ? NaN : $2) w p pt 7 ps 0.35 lc rgb 'black' t "
          "'refined boundary', 'map.dat' index 1 u 1:($5 > 0 ? $2 : NaN) w p pt 2 ps 1.2 lw 2 lc "
          "rgb '#e31a1c' t 'unresolved (a run failed)'"
       << extras.regime_plot << "\n";
  for (std::size_t f = 0; f < settings.fields.size(); ++f) {
    body << "set palette maxcolors 0\nset palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', "
            "3 '#5ec962', 4 '#fde725')\nset cbrange [*:*]\nset cbtics auto\nset title '"
         << gp_text(settings.fields[f]) << "' noenhanced\n"
         << "plot 'map.dat' index 0 u 1:2:4:5:6:7:" << 8 + f
         << " w boxxyerror fs solid 1.0 noborder lc palette notitle, 'map.dat' index 1 u 1:2 w p "
            "pt 7 ps 0.2 lc rgb 'white' notitle\n";
  }
  std::ostringstream gp;
  gp << "# " << title << "\n# Re-render: run `gnuplot map.gp` in this folder (data: map.dat).\n"
     << "set encoding utf8\nset terminal pngcairo size " << width << "," << height
     << " enhanced font 'Sans,9'\nset output 'map.png'\n"
     << body.str() << "unset multiplot\nset output\nreset\nset terminal svg size " << width << ","
     << height << " enhanced font 'Sans,9' background '#ffffff'\nset output 'map.svg'\n"
     << body.str() << "unset multiplot\nset output\n";
  write_file(folder / "map.gp", gp.str());

  nlohmann::json j;
  j["sweep"] = s.file.string();
  j["title"] = s.title;
  j["axes"] = nlohmann::json::array();
  for (const Axis& a : s.axes)
    j["axes"].push_back({{"keys", a.keys},
                         {"scale", a.scale},
                         {"count", a.values.size()},
                         {"from", a.values.front()},
                         {"to", a.values.back()}});
  std::map<std::string, std::size_t> counts;
  for (int r : m.regimes) ++counts[regime_name(r)];
  j["regimes"] = counts;
  j["points"] = m.grid.size();
  j["boundary_points"] = m.boundary.size();
  std::size_t unresolved = 0;
  for (const BoundaryPoint& p : m.boundary) unresolved += p.unresolved;
  j["unresolved_boundary_points"] = unresolved;
  j["refinement_runs"] = m.refinement_runs;
  j["refine"] = settings.refine;
  j["figure"] = {"map.png", "map.svg"};
  write_file(folder / "map.json", j.dump(2) + "\n");
  return j;
}

} // namespace coulomb2d::sweep
