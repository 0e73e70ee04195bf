// map_elliptic (issue 16; beyond the literature): the regime map of the 2-D oscillator under
// elliptic forcing, F = beta (cos(Omega t), cos(Omega t + dphi)), beta_x = beta_y = 1,
// mu_s = mu_k = mu, over the phase difference dphi = phi_y - phi_x from 0 (collinear: the 1-D
// oscillator with beta_z = sqrt 2, Eq. 32) to pi/2 (the rotating force of Fig. 5) against
// mu/beta, at fixed Omega and xi. Its edges and its rest boundary meet closed forms:
//  - dphi = 0: the non-stop boundary is Den Hartog's for beta_z = sqrt 2: mu = sqrt 2 r_DH;
//  - dphi = pi/2: the exact circle exists iff beta > mu_k and the mass starts iff beta > mu_s:
//    non-stop below mu/beta = 1, rest above; the circle's radius is the closed form's;
//  - for every dphi: from rest at the origin the input force is F(t), whose largest magnitude is
//    beta sqrt(1 + |cos dphi|) (|F|^2 = beta^2 (1 + cos(2 Omega t + dphi) cos dphi)): the mass
//    never moves iff mu_s >= beta sqrt(1 + |cos dphi|).
#include <cmath>
#include <numbers>
#include <sstream>

#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "figures.hpp"
#include "map_common.hpp"

namespace coulomb2d::repro {

namespace {
constexpr double Omega = 0.7, xi = 0.5;
constexpr int max_steps = 2'000'000; // run.max_steps: see its assumption
const double half_pi = std::numbers::pi / 2;
} // namespace

int reproduce_map_elliptic(const ReproOptions& options) {
  Results res(
      "map_elliptic",
      "Regime map under elliptic forcing: phase difference 0 ... pi/2 against mu/beta",
      "Beyond the paper: the 2-D oscillator of Eqs. (10)-(12) with equal amplitudes and "
      "frequencies on both axes and a phase difference between them, from collinear forcing "
      "(Fig. 4, Eq. 32) to the rotating force (Fig. 5), Omega = 0.7, xi = 0.5, mu_s = mu_k.",
      "The exact solver's regime map joins the 1-D map (dphi = 0) to the exact circle "
      "(dphi = pi/2); its edges and its rest boundary meet the closed forms to 1e-8.",
      options);
  const bool full = options.full;
  res.assumption("run.max_steps", max_steps,
                 "About 3.5 times the most work a run of the map takes: the bisection of the "
                 "dphi edge at mu/beta = 1 towards pi/2 (max |F| - mu_s = cos(dphi)/2 -> 0, "
                 "micro-slides at speeds ~1e-9 in every half period) reaches dphi = pi/2 - "
                 "9.8e-10 with 407 499 steps and 569 456 rejected steps (2.1 s); dphi = pi/2 - "
                 "7.8e-9 127 697 and 135 273; a grid point at most 41 351 and 2 815 (dphi = "
                 "pi/2 - 4e-6). A cost cap, not a tolerance: a run that needs more fails, and its "
                 "edge is counted unresolved.",
                 "The event solver's cost grows as the edge is approached (its approach to each "
                 "stop in the variable sigma and its Cartesian stiff steps below |v| ~ 1e-12): "
                 "a finer refine than 1e-9 would need a larger cap.");
  res.assumption("scene",
                 "beta_x = beta_y = 1, Omega_x = Omega_y = 0.7, xi = 0.5, phi_x = 0, mu_s = mu_k "
                 "= mu, rest at the origin, exact model, 40 periods",
                 "Fig. 4's Omega and xi; the phase difference is the sweep key "
                 "forcing.phase_difference (phi_y = phi_x + value).",
                 "Other Omega and xi move the boundaries.");
  std::ostringstream s;
  s << "title = \"Elliptic forcing: regime map over phi_y - phi_x and mu/beta (Omega = 0.7, xi = "
       "0.5)\"\n"
    << "[scene]\ntitle = \"2-D oscillator, elliptic forcing\"\n"
    << "[scene.system]\nxi = 0.5\nmu_k = 0.3\nmu_s = 0.3\n"
    << "[scene.forcing.x]\nbeta = 1.0\nOmega = 0.7\n[scene.forcing.y]\nbeta = 1.0\nOmega = 0.7\n"
    << "[scene.run]\nmodel = \"exact\"\nperiods = 40\nmax_steps = " << max_steps << "\n"
    << "[[axis]]\nkey = \"forcing.phase_difference\"\nfrom = 0.0\nto = 1.5707963267948966\n"
    << "count = " << (full ? 31 : 7) << "\n"
    << "[[axis]]\nkeys = [\"system.mu_k\", \"system.mu_s\"]\nfrom = 0.0\nto = 1.6\ncount = "
    << (full ? 81 : 9) << "\n"
    << "[map]\nrefine = 1e-9\nfields = [\"stops_per_period\", \"stick_fraction\", \"max_abs_x\", "
       "\"orbit_shape.axis_ratio\"]\n";
  sweep::MapExtras e;
  std::ostringstream d;
  d << "# index 2: rest boundary mu/beta = sqrt(1 + cos dphi) (closed form)\n";
  for (int k = 0; k <= 200; ++k) {
    const double p = half_pi * k / 200.0;
    d << p << ' ' << std::sqrt(1 + std::cos(p)) << '\n';
  }
  const double r_dh = reference::den_hartog_boundary(Omega, xi);
  d << "\n\n# index 3: the edges' closed forms: sqrt 2 Den Hartog at dphi = 0, 1 at pi/2\n"
    << "0 " << std::sqrt(2.0) * r_dh << "\n"
    << half_pi << " 1\n";
  e.dat_blocks = d.str();
  e.regime_plot = ", 'map.dat' index 2 u 1:2 w l lw 1.5 dt 2 lc rgb '#1f78b4' t 'rest boundary "
                  "(closed form)', 'map.dat' index 3 u 1:2 w p pt 6 ps 1.8 lw 2 lc rgb '#1f78b4' "
                  "t 'edges: 1-D and circle (closed forms)'";
  const MapRun m = run_map(res, "map_elliptic", s.str(), e,
                           "Regime map under elliptic forcing (beta_x = beta_y = 1, Omega = 0.7, "
                           "xi = 0.5, mu_s = mu_k): phase difference against mu/beta, boundary "
                           "points refined by bisection (black), the closed-form rest boundary "
                           "(dashed) and the edges' closed forms (circles); then stops per "
                           "period, stick fraction, max |x| and the orbit's axis ratio.");
  res.extra()["map"] = m.summary;

  // Edge dphi = 0: the 1-D map with beta_z = sqrt 2.
  double collinear = NAN;
  for (const sweep::BoundaryPoint& p : m.map.boundary)
    if (p.axis == 1 && p.fixed == 0.0 && p.regime_lo == 0 && p.regime_hi > 0)
      collinear = std::abs(p.mid() - std::sqrt(2.0) * r_dh);
  res.check_at_most(
      "map_elliptic_collinear_edge_vs_1d", collinear, 1e-8, Kind::quantitative,
      "dphi = 0: the refined non-stop boundary against sqrt 2 times Den Hartog's boundary at "
      "(Omega 0.7, xi 0.5) = " +
          fmt(std::sqrt(2.0) * r_dh, 12) + " (the collinear scene is the 1-D map's with beta_z)");

  // Edge dphi = pi/2: the exact circle.
  // (resolved points only: an unresolved one's bracket is wider than refined, and with none
  // the check fails on NaN)
  double rotating = NAN, radius = 0.0;
  std::size_t circles = 0;
  const std::size_t n1 = m.sweep.axes[1].values.size();
  for (const sweep::BoundaryPoint& p : m.map.boundary)
    if (p.axis == 1 && p.fixed == m.sweep.axes[0].values.back() && !p.unresolved &&
        ((p.regime_lo == 0 && p.regime_hi == sweep::regime_rest) ||
         (p.regime_hi == 0 && p.regime_lo == sweep::regime_rest)))
      rotating = std::isnan(rotating) ? std::abs(p.mid() - 1.0)
                                      : std::max(rotating, std::abs(p.mid() - 1.0));
  for (std::size_t j = 0; j < n1; ++j) {
    const std::size_t i = m.map.grid.size() - n1 + j; // the last column
    const double mu = m.sweep.values(i)[1];
    const auto c = reference::rotating_circle(1.0, Omega, xi, mu, mu);
    if (!c.moves || !m.map.grid[i].summary) continue;
    const double A = sweep::summary_field(*m.map.grid[i].summary, "max_abs_x").get<double>();
    radius = std::max(radius, std::abs(A - c.radius) / c.radius);
    ++circles;
  }
  res.check_at_most("map_elliptic_rotating_edge_vs_circle", rotating, 1e-8, Kind::quantitative,
                    "dphi = pi/2: the refined non-stop/rest boundary (its resolved points; none: "
                    "NaN, a failure) against mu/beta = 1 (the circle exists iff beta > mu_k, the "
                    "mass starts iff beta > mu_s)");
  res.check_at_most("map_elliptic_rotating_edge_circle_radius", radius, 1e-8, Kind::quantitative,
                    "dphi = pi/2: max |x| of the " + std::to_string(circles) +
                        " moving grid points against the circle's closed-form radius "
                        "(reference rotating_circle), relative");
  res.check_at_least("map_elliptic_rotating_edge_points", static_cast<double>(circles), 1.0,
                     Kind::quantitative, "moving grid points on the dphi = pi/2 edge");

  // The rest boundary everywhere.
  double rest_max = 0.0;
  const auto rest = boundary_between(
      m.map, [](int g) { return g == sweep::regime_rest; }, [](int g) { return g >= 0; });
  std::size_t unresolved = 0;
  std::string first_why;
  for (const sweep::BoundaryPoint& p : m.map.boundary)
    if (p.unresolved && unresolved++ == 0) first_why = p.why;
  for (const sweep::BoundaryPoint& p : rest) {
    if (p.unresolved) continue; // counted below; its bracket is wider than refined
    const double dist = p.axis == 1 ? std::abs(p.mid() - std::sqrt(1 + std::cos(p.fixed)))
                                    : std::abs(p.mid() - std::acos(p.fixed * p.fixed - 1));
    rest_max = std::max(rest_max, dist);
  }
  res.check_at_most("map_elliptic_rest_boundary_vs_closed_form", rest_max, 1e-8, Kind::quantitative,
                    "max over " + std::to_string(rest.size()) +
                        " rest boundary points (the resolved ones) of the distance to "
                        "mu/beta = sqrt(1 + cos dphi) (in the edge's parameter)");
  res.check("map_elliptic_unresolved_boundary_points", static_cast<double>(unresolved), 0.0, 0.0,
            Kind::quantitative,
            "boundary edges whose bisection stopped at a failed run (of " +
                std::to_string(m.map.boundary.size()) + ")" +
                (unresolved ? "; first: " + first_why : std::string()));
  res.check_at_least("map_elliptic_rest_boundary_points", static_cast<double>(rest.size()),
                     static_cast<double>(m.sweep.axes[0].values.size()), Kind::quantitative,
                     "rest boundary points: one per dphi column at least");

  // What the map shows, from its data: the stop band between the non-stop and the rest regions.
  std::ostringstream shows;
  shows << "grid: " << regime_counts(m.map) << ". Per dphi column, the largest mu/beta of a "
        << "non-stop point and the smallest of a rest point:";
  for (std::size_t i = 0; i < m.sweep.axes[0].values.size(); ++i) {
    double top_nonstop = NAN, low_rest = NAN;
    for (std::size_t j = 0; j < n1; ++j) {
      const double r = m.sweep.axes[1].values[j];
      const int g = m.map.regimes[i * n1 + j];
      if (g == 0) top_nonstop = r;
      if (g == sweep::regime_rest && std::isnan(low_rest)) low_rest = r;
    }
    shows << " dphi " << fmt(m.sweep.axes[0].values[i], 4) << ": " << fmt(top_nonstop, 3) << " / "
          << fmt(low_rest, 3) << ";";
  }
  res.note(shows.str());
  res.claim({"Elliptic forcing joins the 1-D regime map to the rotating-force circle",
             "beyond the paper (its Figs. 4 and 5 are the two edges)",
             "collinear edge within " + fmt(collinear, 3) +
                 " of sqrt 2 r_DH, rotating edge within " + fmt(rotating, 3) +
                 " of 1, rest boundary within " + fmt(rest_max, 3) + " of sqrt(1 + cos dphi); " +
                 shows.str(),
             "Between the edges the non-stop region grows from mu/beta = sqrt 2 r_DH to 1 and the "
             "band of motions with stops between it and the rest region narrows to nothing at the "
             "rotating force.",
             {"map_elliptic_collinear_edge_vs_1d", "map_elliptic_rotating_edge_vs_circle",
              "map_elliptic_rotating_edge_circle_radius", "map_elliptic_rotating_edge_points",
              "map_elliptic_rest_boundary_vs_closed_form",
              "map_elliptic_unresolved_boundary_points", "map_elliptic_rest_boundary_points"}});
  return res.finish();
}

} // namespace coulomb2d::repro
