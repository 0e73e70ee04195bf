// Regime maps: the grid, the regimes and the bisection of cell edges (regime_map.hpp).
#include "coulomb2d/sweep/regime_map.hpp"

#include <atomic>
#include <cmath>
#include <stdexcept>

#include "coulomb2d/sweep/progress.hpp"
#include "coulomb2d/sweep/rows.hpp"
#include "coulomb2d/sweep/runner.hpp"

namespace coulomb2d::sweep {

int regime(const PointResult& r) {
  if (r.status != "finished" || !r.summary) return regime_failed;
  const nlohmann::json& stick = summary_field(*r.summary, "stick_fraction");
  // a run's steady flag; an orbit is periodic by construction once Newton converged
  const nlohmann::json& steady = r.summary->contains("steady")
                                     ? summary_field(*r.summary, "steady")
                                     : summary_field(*r.summary, "converged");
  const nlohmann::json& stops = summary_field(*r.summary, "stops_per_period");
  if (!stick.is_number() || !stops.is_number()) return regime_failed;
  if (stick.get<double>() >= 1.0) return regime_rest;
  if (!steady.is_boolean() || !steady.get<bool>()) return regime_not_steady;
  // A steady motion repeats every period: its stops per period are a whole number.
  return static_cast<int>(std::lround(stops.get<double>()));
}

std::string regime_name(int r) {
  switch (r) {
  case regime_not_steady:
    return "not steady";
  case regime_failed:
    return "failed";
  case regime_rest:
    return "rest";
  case 0:
    return "non-stop";
  case 1:
    return "1 stop";
  default:
    return std::to_string(r) + " stops";
  }
}

namespace {

// Bisects the edge a-b of the grid along `axis` (see compute_map).
BoundaryPoint bisect(const Sweep& s, const RegimeMap& m, std::size_t a, std::size_t b,
                     std::size_t axis, double refine) {
  const Axis& ax = s.axes[axis];
  const bool log = ax.scale == "log";
  const double span = log ? std::abs(std::log(ax.values.back() / ax.values.front()))
                          : std::abs(ax.values.back() - ax.values.front());
  std::vector<double> v = s.values(a);
  BoundaryPoint p;
  p.axis = axis;
  p.a = a;
  p.b = b;
  p.fixed = v[1 - axis];
  p.lo = v[axis];
  p.hi = s.values(b)[axis];
  p.regime_lo = m.regimes[a];
  p.regime_hi = m.regimes[b];
  const auto width = [&] { return log ? std::abs(std::log(p.hi / p.lo)) : std::abs(p.hi - p.lo); };
  while (width() > refine * span) {
    const double mid = log ? std::sqrt(p.lo * p.hi) : 0.5 * (p.lo + p.hi);
    if (mid == p.lo || mid == p.hi) break; // one ulp apart
    v[axis] = mid;
    const PointResult run = evaluate(s, v);
    const int r = regime(run);
    ++p.evaluations;
    if (r == regime_failed) {
      p.unresolved = true;
      p.why = "at " + number_text(mid) + ": " + run.status + " " + run.message;
      break;
    }
    if (r == p.regime_lo) {
      p.lo = mid;
    } else {
      if (r != p.regime_hi) p.third_regime = true;
      p.hi = mid;
      p.regime_hi = r;
    }
  }
  return p;
}

} // namespace

RegimeMap compute_map(const Sweep& s, const MapSettings& settings, unsigned threads,
                      bool progress) {
  if (s.axes.size() != 2)
    throw std::invalid_argument(s.file.string() +
                                ": a regime map has exactly two [[axis]] "
                                "tables (horizontal, then vertical); this sweep has " +
                                std::to_string(s.axes.size()));
  RegimeMap m;
  const std::size_t n0 = s.axes[0].values.size(), n1 = s.axes[1].values.size();
  m.grid.resize(s.size());
  {
    Progress bar(s.size(), 0, progress);
    parallel_for(s.size(), threads, [&](std::size_t i) {
      m.grid[i] = evaluate(s, s.values(i));
      bar.tick();
    });
    bar.finish();
  }
  for (const PointResult& r : m.grid) m.regimes.push_back(regime(r));
  if (settings.refine <= 0) return m;

  // The edges whose ends differ in regime, in a fixed order: along axis 0, then along axis 1.
  struct Edge {
    std::size_t a, b, axis;
  };
  std::vector<Edge> edges;
  const auto differ = [&](std::size_t a, std::size_t b) {
    return m.regimes[a] != m.regimes[b] && m.regimes[a] != regime_failed &&
           m.regimes[b] != regime_failed;
  };
  for (std::size_t i = 0; i + 1 < n0; ++i)
    for (std::size_t j = 0; j < n1; ++j)
      if (differ(i * n1 + j, (i + 1) * n1 + j)) edges.push_back({i * n1 + j, (i + 1) * n1 + j, 0});
  for (std::size_t i = 0; i < n0; ++i)
    for (std::size_t j = 0; j + 1 < n1; ++j)
      if (differ(i * n1 + j, i * n1 + j + 1)) edges.push_back({i * n1 + j, i * n1 + j + 1, 1});
  if (settings.max_edges > 0 && edges.size() > settings.max_edges) edges.resize(settings.max_edges);
  m.boundary.resize(edges.size());
  Progress bar(edges.size(), 0, progress);
  parallel_for(edges.size(), threads, [&](std::size_t k) {
    m.boundary[k] = bisect(s, m, edges[k].a, edges[k].b, edges[k].axis, settings.refine);
    bar.tick();
  });
  bar.finish();
  for (const BoundaryPoint& p : m.boundary)
    m.refinement_runs += static_cast<std::size_t>(p.evaluations);
  return m;
}

} // namespace coulomb2d::sweep
