// The regime-map reproductions' shared pieces (map_common.hpp).
#include "map_common.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "coulomb2d/outputs/run_program.hpp"

namespace coulomb2d::repro {

MapRun run_map(Results& res, const std::string& name, const std::string& sweep_text,
               const sweep::MapExtras& extras, const std::string& caption) {
  const fs::path file = res.out() / (name + ".toml");
  std::ofstream(file) << sweep_text;
  MapRun r;
  r.sweep = sweep::read_sweep(file);
  r.settings = r.sweep.map.value_or(sweep::MapSettings{});
  const auto t0 = std::chrono::steady_clock::now();
  r.map = sweep::compute_map(r.sweep, r.settings);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.folder = name;
  fs::create_directories(res.out() / name);
  r.summary = sweep::write_map(r.sweep, r.settings, r.map, res.out() / name, extras);
  r.summary["seconds"] = r.seconds;
  const fs::path log = res.out() / name / "map.gnuplot.log";
  const outputs::ProgramResult plot =
      outputs::run_program({"gnuplot", "map.gp"}, res.out() / name, log);
  std::error_code ec;
  if (plot.ok() && fs::file_size(log, ec) == 0) fs::remove(log, ec);
  // The figure is a check: a map that cannot be drawn fails (as render() does for the figures).
  res.check_true(name + "_figure_drawn", plot.ok(), Kind::quantitative,
                 plot.ok() ? "gnuplot drew " + name + "/map.gp"
                           : "gnuplot did not draw " + name + "/map.gp: " + plot.error);
  if (plot.ok()) res.figure(name + "/map.png", name + "/map.svg", caption);
  const fs::path shown =
      res.options().destination.empty() ? file : res.options().destination / (name + ".toml");
  res.note(name + ": " + std::to_string(r.map.grid.size()) + " points, " +
           std::to_string(r.map.boundary.size()) + " boundary points (" +
           std::to_string(r.map.refinement_runs) + " runs), " + fmt(r.seconds, 3) +
           " s; rerun: coulomb2d map " + shown.string());
  return r;
}

std::vector<sweep::BoundaryPoint> boundary_between(const sweep::RegimeMap& m,
                                                   const std::function<bool(int)>& one,
                                                   const std::function<bool(int)>& other) {
  std::vector<sweep::BoundaryPoint> b;
  for (const sweep::BoundaryPoint& p : m.boundary)
    if ((one(p.regime_lo) && other(p.regime_hi)) || (other(p.regime_lo) && one(p.regime_hi)))
      b.push_back(p);
  return b;
}

std::string regime_counts(const sweep::RegimeMap& m) {
  std::map<int, std::size_t> n;
  for (int r : m.regimes) ++n[r];
  std::string s;
  for (const auto& [r, k] : n)
    s += (s.empty() ? "" : ", ") + sweep::regime_name(r) + " " + std::to_string(k);
  return s;
}

double bisect_root(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a), fb = f(b);
  if (!(fa * fb <= 0)) return std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (a + b);
    if (m == a || m == b) break;
    const double fm = f(m);
    if ((fm <= 0) == (fa <= 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
      fb = fm;
    }
  }
  return 0.5 * (a + b);
}

} // namespace coulomb2d::repro
