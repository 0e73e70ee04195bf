// map_denhartog (issue 16): the regime map of the 1-D oscillator
//   x'' + xi x' + x + mu sgn(x') = beta cos(Omega t),   mu_s = mu_k = mu, beta = 1,
// over (Omega, mu/beta): where the steady motion from rest is non-stop, has two stops per period,
// more, or never starts -- Den Hartog's chart (1931) computed by the exact solver and refined by
// bisection on the edges of the grid cells. Checked against closed forms wherever a boundary is
// refined:
//  - the non-stop boundary is Den Hartog's existence boundary (reference boundary: 0.4142 at
//    Omega 0.7, 0.5367 at Omega 1 for xi = 0.5), to 1e-8;
//  - the rest boundary is mu/beta = 1: from rest at the origin the input force is
//    beta cos(Omega t), which reaches mu_s iff beta > mu_s (docs/physics.md, the exact law).
// A second map at light damping (xi = 0.05) shows the motions with more stops.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "figures.hpp"
#include "map_common.hpp"

namespace coulomb2d::repro {

namespace {

std::string sweep_text(double xi, const std::string& run_length, double omega_from, double omega_to,
                       int omega_count, int r_count) {
  std::ostringstream s;
  s << "title = \"Den Hartog's regime map: 1-D, xi = " << xi << ", mu_s = mu_k, beta = 1\"\n"
    << "[scene]\ntitle = \"1-D oscillator (Eq. 32)\"\n"
    << "[scene.system]\nxi = " << xi << "\nmu_k = 0.3\nmu_s = 0.3\n"
    << "[scene.forcing.x]\nbeta = 1.0\nOmega = 1.0\n"
    << "[scene.run]\nmodel = \"exact\"\n"
    << run_length << "\n"
    << "[[axis]]\nkey = \"forcing.x.Omega\"\nfrom = " << omega_from << "\nto = " << omega_to
    << "\ncount = " << omega_count << "\n"
    << "[[axis]]\nkeys = [\"system.mu_k\", \"system.mu_s\"]\nfrom = 0.0\nto = 1.2\ncount = "
    << r_count << "\n"
    << "[map]\nrefine = 1e-9\nfields = [\"stops_per_period\", \"stick_fraction\", "
       "\"max_abs_x\"]\n";
  return s.str();
}

// The closed-form curves drawn over the regime panel (map.dat index 2 and 3).
sweep::MapExtras closed_form_overlay(double xi, double omega_from, double omega_to) {
  sweep::MapExtras e;
  std::ostringstream d;
  d << "# index 2: Den Hartog's boundary (closed form), Omega mu/beta\n";
  for (int k = 0; k <= 300; ++k) {
    const double Om = omega_from + (omega_to - omega_from) * k / 300.0;
    d << Om << ' ' << reference::den_hartog_boundary(Om, xi) << '\n';
  }
  d << "\n\n# index 3: rest boundary mu/beta = 1 (closed form)\n"
    << omega_from << " 1\n"
    << omega_to << " 1\n";
  e.dat_blocks = d.str();
  e.regime_plot = ", 'map.dat' index 2 u 1:2 w l lw 1.5 lc rgb '#1f78b4' t 'Den Hartog (closed "
                  "form)', 'map.dat' index 3 u 1:2 w l lw 1.5 dt 2 lc rgb '#1f78b4' t 'mu_s = "
                  "beta'";
  return e;
}

struct BoundaryChecks {
  double nonstop_max = 0.0; ///< max distance of a refined non-stop point from the closed form
  std::size_t nonstop_points = 0;
  double rest_max = 0.0;
  std::size_t rest_points = 0;
  std::size_t grid_mismatches = 0; ///< grid points whose regime contradicts Den Hartog's test
  int max_regime = 0;
  std::size_t unresolved = 0; ///< boundary edges whose bisection stopped at a failed run
};

// Compares a map's refined boundary points and its grid with the closed forms.
BoundaryChecks compare(const MapRun& r, double xi) {
  BoundaryChecks c;
  const auto nonstop = boundary_between(
      r.map, [](int g) { return g == 0; }, [](int g) { return g > 0; });
  for (const sweep::BoundaryPoint& p : nonstop) {
    double d;
    if (p.axis == 1) {
      // At fixed Omega the boundary is mu/beta = den_hartog_boundary(Omega, xi).
      d = std::abs(p.mid() - reference::den_hartog_boundary(p.fixed, xi));
    } else {
      // At fixed mu/beta: the Omega where the closed-form boundary crosses it, on the grid edge.
      const double a = r.sweep.values(p.a)[0], b = r.sweep.values(p.b)[0];
      const double root = bisect_root(
          [&](double Om) { return reference::den_hartog_boundary(Om, xi) - p.fixed; }, a, b);
      d = std::abs(p.mid() - root); // NaN (fails) when the closed form does not cross the edge
    }
    c.nonstop_max = std::isnan(d) || std::isnan(c.nonstop_max) ? NAN : std::max(c.nonstop_max, d);
  }
  c.nonstop_points = nonstop.size();
  const auto rest = boundary_between(
      r.map, [](int g) { return g == sweep::regime_rest; }, [](int g) { return g >= 0; });
  for (const sweep::BoundaryPoint& p : rest)
    c.rest_max = std::max(c.rest_max, p.axis == 1 ? std::abs(p.mid() - 1.0) : NAN);
  c.rest_points = rest.size();
  for (const sweep::BoundaryPoint& p : r.map.boundary) c.unresolved += p.unresolved;
  for (std::size_t i = 0; i < r.map.grid.size(); ++i) {
    const auto v = r.sweep.values(i);
    const double mu = v[1];
    const bool exists = reference::den_hartog({1.0, v[0], xi, mu, mu}).exists;
    if ((r.map.regimes[i] == 0) != exists) ++c.grid_mismatches;
    c.max_regime = std::max(c.max_regime, r.map.regimes[i]);
  }
  return c;
}

} // namespace

int reproduce_map_denhartog(const ReproOptions& options) {
  Results res("map_denhartog",
              "Den Hartog's regime map: non-stop, two stops, more, rest over (Omega, mu/beta)",
              "The 1-D friction oscillator of Eq. (32) (Section 5.1) with mu_s = mu_k: the steady "
              "motion reached from rest, classed by its stick intervals per period, over the "
              "forcing frequency and the friction-to-force ratio. Den Hartog (1931) charted where "
              "the non-stop motion exists; the map shows what happens elsewhere.",
              "The exact solver's regime map over (Omega, mu/beta), its boundaries refined by "
              "bisection, meets Den Hartog's closed-form non-stop boundary and the closed-form "
              "rest boundary mu_s = beta to 1e-8 wherever a boundary is refined.",
              options);
  const bool full = options.full;
  const double xi = 0.5;
  res.assumption("scene", "beta = 1, mu_s = mu_k = mu, rest at the origin, exact model",
                 "The map's vertical axis is mu/beta = mu.", "mu_s > mu_k moves the boundaries.");
  res.assumption("periods", 40,
                 "xi = 0.5 damps a transient by exp(-0.25 t); 40 periods are >= 250 time units "
                 "(Omega <= 1) and the runs' periodic residual says steady.",
                 "A point that is not steady is its own regime ('not steady') on the map.");
  res.assumption("stick", "a stop is a stick interval of positive length (exact model: v == 0)",
                 "docs/physics.md: zero-duration reversals are not stops.", "");

  // --- xi = 0.5: the map ---
  const double o0 = full ? 0.1 : 0.2, o1 = 3.0;
  const int on = full ? 291 : 29, rn = full ? 121 : 13; // steps of 0.01 (full) or 0.1
  const MapRun m = run_map(
      res, "map_xi_0.5", sweep_text(xi, "periods = 40", o0, o1, on, rn),
      closed_form_overlay(xi, o0, o1),
      "The regime map at xi = 0.5 (mu_s = mu_k, beta = 1): the exact solver's steady motion from "
      "rest on a grid, boundary points refined by bisection (black dots), Den Hartog's "
      "closed-form boundary (blue) and mu_s = beta (dashed); then stops per period, stick "
      "fraction and max |x|.");
  const BoundaryChecks c = compare(m, xi);
  res.extra()["map_xi_0.5"] = m.summary;
  res.check_at_most("map_denhartog_nonstop_boundary_vs_closed_form", c.nonstop_max, 1e-8,
                    Kind::quantitative,
                    "max over " + std::to_string(c.nonstop_points) +
                        " refined non-stop/stop boundary points of the distance (in the "
                        "edge's parameter) to Den Hartog's boundary (reference boundary); "
                        "brackets are 1e-9 of the axis span");
  std::size_t columns = 0; // Omega columns that hold both regimes
  const std::size_t n1 = m.sweep.axes[1].values.size();
  for (std::size_t i = 0; i * n1 < m.map.regimes.size(); ++i) {
    bool zero = false, stops = false;
    for (std::size_t j = 0; j < n1; ++j) {
      zero |= m.map.regimes[i * n1 + j] == 0;
      stops |= m.map.regimes[i * n1 + j] > 0;
    }
    columns += zero && stops;
  }
  res.check_at_least("map_denhartog_nonstop_boundary_points", static_cast<double>(c.nonstop_points),
                     static_cast<double>(columns), Kind::quantitative,
                     "refined non-stop boundary points: at least one per Omega column "
                     "holding both regimes (" +
                         std::to_string(columns) + ")");
  res.check_at_most("map_denhartog_rest_boundary_vs_closed_form", c.rest_max, 1e-8,
                    Kind::quantitative,
                    "max over " + std::to_string(c.rest_points) +
                        " refined rest boundary points of |mu/beta - 1| (the mass at "
                        "rest at the origin breaks away iff beta > mu_s)");
  res.check("map_denhartog_unresolved_boundary_points", static_cast<double>(c.unresolved), 0.0, 0.0,
            Kind::quantitative, "boundary edges whose bisection stopped at a failed run");
  res.check("map_denhartog_grid_vs_existence", static_cast<double>(c.grid_mismatches), 0.0, 0.0,
            Kind::quantitative,
            "grid points where 'non-stop' on the map disagrees with Den Hartog's existence "
            "test (reference den_hartog(...).exists), of " +
                std::to_string(m.map.grid.size()));
  std::vector<std::string> checks{
      "map_denhartog_nonstop_boundary_vs_closed_form", "map_denhartog_nonstop_boundary_points",
      "map_denhartog_rest_boundary_vs_closed_form", "map_denhartog_unresolved_boundary_points",
      "map_denhartog_grid_vs_existence"};
  // The two values quoted in the issue, at the grid columns Omega = 0.7 and 1.
  for (double Om : {0.7, 1.0}) {
    const std::string name = "map_denhartog_boundary_Omega_" + fmt(Om);
    checks.push_back(name);
    double found = NAN;
    for (const sweep::BoundaryPoint& p : m.map.boundary)
      if (p.axis == 1 && std::abs(p.fixed - Om) < 1e-9 && p.regime_lo == 0 && p.regime_hi > 0)
        found = p.mid();
    const double quoted = Om == 0.7 ? 0.4142 : 0.5367;
    res.check(name, found, quoted, 5e-5, Kind::quantitative,
              "the refined boundary at Omega = " + fmt(Om) + " against the quoted " + fmt(quoted) +
                  " (4 digits: tolerance half a unit of the last)");
  }
  const std::string counts = regime_counts(m.map);
  res.claim({"Den Hartog's non-stop boundary is where the motion from rest starts to stop",
             "Den Hartog (1931), reference boundary: 0.4142 at Omega 0.7, 0.5367 at Omega 1",
             "refined boundary within " + fmt(c.nonstop_max, 3) + " of the closed form at " +
                 std::to_string(c.nonstop_points) + " points; rest boundary within " +
                 fmt(c.rest_max, 3) + " of mu/beta = 1; grid: " + counts,
             "Above the boundary the motion has " +
                 std::string(c.max_regime <= 2 ? "exactly two stops per period up to mu/beta = 1 "
                                                 "(no motion with more stops appears at xi = 0.5 "
                                                 "on this grid)"
                                               : "two or more stops per period") +
                 "; at mu/beta >= 1 the mass never leaves rest.",
             checks});

  // --- xi = 0.05: light damping, more stops at low frequency ---
  const double l0 = 0.05, l1 = 1.0;
  const MapRun light =
      run_map(res, "map_xi_0.05",
              sweep_text(0.05, "duration = 1500", l0, l1, full ? 96 : 20, full ? 121 : 13),
              closed_form_overlay(0.05, l0, l1),
              "The regime map at light damping, xi = 0.05 (runs of 1500 time units: the "
              "transient decays like exp(-0.025 t)): at low frequency the motion stops more than "
              "twice per period.");
  const BoundaryChecks cl = compare(light, 0.05);
  res.extra()["map_xi_0.05"] = light.summary;
  res.check_at_most("map_denhartog_light_nonstop_boundary_vs_closed_form", cl.nonstop_max, 1e-8,
                    Kind::quantitative,
                    "xi = 0.05: max over " + std::to_string(cl.nonstop_points) +
                        " refined non-stop boundary points");
  res.check_at_most("map_denhartog_light_rest_boundary_vs_closed_form", cl.rest_max, 1e-8,
                    Kind::quantitative,
                    "xi = 0.05: max over " + std::to_string(cl.rest_points) +
                        " refined rest boundary points of |mu/beta - 1|");
  res.check("map_denhartog_light_grid_vs_existence", static_cast<double>(cl.grid_mismatches), 0.0,
            0.0, Kind::quantitative,
            "xi = 0.05: grid points contradicting Den Hartog's existence test");
  res.check_at_least(
      "map_denhartog_light_more_stops", cl.max_regime, 4.0, Kind::claim,
      "xi = 0.05: the most stops per period on the grid (Den Hartog: motions with several stops "
      "per half cycle at low frequency and light damping)");
  res.claim({"At light damping and low frequency the motion stops more than twice per period",
             "Den Hartog (1931)",
             "xi = 0.05: up to " + std::to_string(cl.max_regime) +
                 " stops per period; grid: " + regime_counts(light.map),
             "At xi = 0.05 the grid holds motions with four and more stops per period, and its "
             "boundaries meet the closed forms.",
             {"map_denhartog_light_nonstop_boundary_vs_closed_form",
              "map_denhartog_light_rest_boundary_vs_closed_form",
              "map_denhartog_light_grid_vs_existence", "map_denhartog_light_more_stops"}});
  return res.finish();
}

} // namespace coulomb2d::repro
