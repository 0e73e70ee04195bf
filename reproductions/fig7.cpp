// Fig. 7: different frequencies on the two axes. Left, Omega 0.3 / 0.2: "two and three stops per
// cycle"; right, Omega_y = 0.15: "two and four stops per cycle along x and y directions".
// The paper does not say how it counts. We count stops (stick intervals of the whole mass, and
// of each velocity component alone) in the common period T and test four readings side by side:
//   A  whole-mass stops per period;
//   B  component stops per period (x' alone, y' alone);
//   C  whole-mass stops per forcing cycle of each axis (docs/physics.md §errata 11);
//   D  component stops per forcing cycle of its own axis.
#include <cmath>
#include <numbers>
#include <string>

#include "figures.hpp"
#include "independent_check.hpp"
#include "scene_runs.hpp"
#include "stability.hpp"

namespace coulomb2d::repro {

namespace {

struct Readings {
  double A, Bx, By, Cx, Cy, Dx, Dy;
};
Readings readings_of(const Run& r) {
  const StopCounts c = stop_counts(r);
  return {c.whole, c.x, c.y, c.per_x_cycle, c.per_y_cycle, c.x_per_x_cycle, c.y_per_y_cycle};
}
json readings_json(const Readings& r) {
  return {{"A_whole_per_period", r.A},        {"B_x_component_per_period", r.Bx},
          {"B_y_component_per_period", r.By}, {"C_whole_per_x_cycle", r.Cx},
          {"C_whole_per_y_cycle", r.Cy},      {"D_x_component_per_x_cycle", r.Dx},
          {"D_y_component_per_y_cycle", r.Dy}};
}
std::string pair(double a, double b) {
  return fmt(a) + " and " + fmt(b);
}

void one_side(Results& res, const std::string& side, const std::string& file, double px, double py,
              double pinned_A, double alpha, json& table) {
  const SceneRuns S = run_all(res, "fig7 " + side, file, alpha);
  check_runs_finished(res, "fig7_" + side, S);
  add_stability(res, "fig7_" + side, S); // issue 15: the orbit's multipliers
  const Readings e = readings_of(S.exact), x = readings_of(S.xia), i = readings_of(S.iso),
                 l = readings_of(S.literal);
  table[side] = {{"paper", {{"x", px}, {"y", py}}},
                 {"exact", readings_json(e)},
                 {"xia", readings_json(x)},
                 {"xia_isotropic", readings_json(i)},
                 {"xia_literal_rk4", readings_json(l)}};
  const std::string p = "fig7_" + side;
  res.note(side + " readings (exact): A " + fmt(e.A) + ", B " + pair(e.Bx, e.By) + ", C " +
           pair(e.Cx, e.Cy) + ", D " + pair(e.Dx, e.Dy) + "; xia: A " + fmt(x.A) + ", B " +
           pair(x.Bx, x.By) + ", C " + pair(x.Cx, x.Cy) + ", D " + pair(x.Dx, x.Dy));
  // The paper's count in reading C (the one that reproduces it), for the exact model and Xia's.
  res.check(p + "_exact_stops_per_x_cycle_C", e.Cx, px, 1e-12, Kind::claim,
            "reading C (whole-mass stops per forcing cycle of the axis): stops per period (" +
                fmt(e.A) + ") / x-cycles in it");
  res.check(p + "_exact_stops_per_y_cycle_C", e.Cy, py, 1e-12, Kind::claim,
            "reading C (whole-mass stops per forcing cycle of the axis): stops per period / "
            "y-cycles in it");
  res.check(p + "_xia_stops_per_x_cycle_C", x.Cx, px, 1e-12, Kind::claim,
            "reading C (whole-mass stops per forcing cycle of the axis) for Xia's model (alpha " +
                fmt(alpha) + ")");
  res.check(p + "_xia_stops_per_y_cycle_C", x.Cy, py, 1e-12, Kind::claim,
            "reading C (whole-mass stops per forcing cycle of the axis) for Xia's model");
  res.check(p + "_exact_stop_count_two_ways", e.A, S.exact.an.stops_per_period, 0.0,
            Kind::quantitative,
            "the reproduction's count of the stick intervals beginning in the common period "
            "against the analysis' stops_per_period (two counts of the same intervals)");
  // Independent evidence for the counts: the second implementation of the exact law
  // (tests/independent) on the same scene, its events, sticks and amplitudes against the exact
  // solver's to both sides' error estimates, and reading C of its own stops.
  const IndependentComparison ind = check_independent(res, p, S.exact);
  const StopCounts ce = stop_counts(S.exact);
  res.check(p + "_independent_stops_per_x_cycle_C", ind.stops_in_window / ce.x_cycles, px, 1e-12,
            Kind::claim,
            "reading C of the independent reference: its whole-mass stops beginning in the "
            "common period (" +
                fmt(ind.stops_in_window) + ") / x-cycles in it");
  res.check(p + "_independent_stops_per_y_cycle_C", ind.stops_in_window / ce.y_cycles, py, 1e-12,
            Kind::claim,
            "reading C of the independent reference: its whole-mass stops per period / y-cycles "
            "in it");
  // The other readings give other numbers; what they give is the program's own output, pinned.
  res.pin(p + "_exact_reading_A_whole_per_period", e.A, pinned_A, 0.0,
          "reading A (whole-mass stops per period) gives one number, not the paper's pair " +
              pair(px, py));
  res.pin(p + "_exact_reading_B_x_component_per_period", e.Bx, pinned_A, 0.0,
          "reading B (one velocity component's stops per period): x' alone vanishes " + fmt(e.Bx) +
              " times per period, not " + fmt(px));
  res.pin(p + "_exact_reading_B_y_component_per_period", e.By, pinned_A, 0.0,
          "reading B (one velocity component's stops per period): y' alone vanishes " + fmt(e.By) +
              " times per period, not " + fmt(py));
  res.check_true(p + "_exact_reading_D_matches_C",
                 std::abs(e.Dx - e.Cx) <= 1e-9 && std::abs(e.Dy - e.Cy) <= 1e-9, Kind::claim,
                 "reading D (component stops per own cycle) = " + pair(e.Dx, e.Dy) +
                     " equals reading C for the exact model: both velocity components vanish "
                     "only together here (each stop is a whole-mass stop)");
  res.claim({side == "left" ? "Two and three stops per cycle (Fig. 7 left)"
                            : "Two and four stops per cycle along x and y (Fig. 7 right)",
             pair(px, py),
             "exact: whole-mass stops per common period " + fmt(e.A) +
                 "; whole-mass stops per forcing cycle of x and of y " + pair(e.Cx, e.Cy) +
                 "; stops of x' alone and of y' alone per period " + pair(e.Bx, e.By) +
                 "; stops of x' per x-cycle and of y' per y-cycle " + pair(e.Dx, e.Dy) +
                 ". Xia alpha 1e3: per period " + fmt(x.A) + ", per cycle of x and of y " +
                 pair(x.Cx, x.Cy) + ", x' per x-cycle and y' per y-cycle " + pair(x.Dx, x.Dy),
             "The paper's numbers are the whole-mass stops in the common period divided by the "
             "number of forcing cycles of each axis in it (docs/physics.md §errata "
             "11), at every phase phi_y tried; they are not counts of distinct stops of each "
             "velocity component. Each counted stop is a true stick (at rest, |F_in| <= mu_s, "
             "breakaway at mu_s, read from the motion), and the independent reference (a second "
             "implementation of the exact law) finds the same stops at the same times.",
             with_independent_checks(
                 p, {p + "_exact_stops_per_x_cycle_C", p + "_exact_stops_per_y_cycle_C",
                     p + "_exact_stop_count_two_ways", p + "_independent_stops_per_x_cycle_C",
                     p + "_independent_stops_per_y_cycle_C", p + "_exact_at_rest_in_sticks",
                     p + "_exact_sticks_within_mu_s", p + "_exact_breakaway_at_mu_s",
                     p + "_paper_pair_at_every_phase"})});
  res.readings()["fig7_" + side] = reading_comparison(S);
  scene_panels(res, S, "fig7_" + side,
               "Fig. 7 " + side + ": {/Symbol W}_x = 0.3, {/Symbol W}_y = " +
                   (side == "left" ? std::string("0.2") : std::string("0.15")),
               "Fig. 7 " + side +
                   ": displacements, phase diagrams, orbit, friction locus, "
                   "friction direction angle and |F_mu| over the common period; exact, Xia alpha "
                   "1e3 and isotropic overlaid.");
  if (side == "left")
    convergence_study(res, "fig7", load_scene(res.options(), file), S.exact, alpha, 1.0, 4.0);
}

// The phases are not in the caption (docs/physics.md §errata 10). With Omega_x != Omega_y a shift
// of time changes both, so the steady orbits form a one-parameter family: phi_y swept with phi_x =
// 0 covers it. The exact model's reading-C counts per phase (no expectation: a measurement of what
// the unstated phases could change).
json phase_sweep(Results& res, const std::string& side, const std::string& file, double px,
                 double py, std::string& summary) {
  json rows = json::array();
  int same = 0, n = 0;
  const Scene base = with_model(load_scene(res.options(), file), Model::exact);
  for (const double k : {0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75}) {
    Scene s = base;
    Harmonic h = s.forcing.y.harmonics().at(0);
    h.phi = k * std::numbers::pi;
    s.forcing.y = AxisForcing({h});
    const Run r = run("fig7 " + side + " phi_y " + fmt(k) + " pi", s);
    const StopCounts c = stop_counts(r);
    const bool ok = r.sol.ok();
    const bool match =
        ok && std::abs(c.per_x_cycle - px) <= 1e-9 && std::abs(c.per_y_cycle - py) <= 1e-9;
    same += match;
    ++n;
    rows.push_back({{"phi_y_over_pi", k},
                    {"status", std::string(to_string(r.sol.status))},
                    {"whole_mass_stops_per_period", c.whole},
                    {"C_per_x_cycle", c.per_x_cycle},
                    {"C_per_y_cycle", c.per_y_cycle},
                    {"paper_pair_reproduced", match}});
    summary +=
        (summary.empty() ? "" : ", ") + fmt(k) + " pi: " + pair(c.per_x_cycle, c.per_y_cycle);
  }
  res.note(side + " phase sweep (exact, reading C, phi_y = k pi): " + summary + " — the paper's " +
           pair(px, py) + " at " + std::to_string(same) + " of " + std::to_string(n) + " phases");
  summary = "reading C (whole-mass stops per forcing cycle of each axis) at phi_y = " + summary +
            " (" + std::to_string(same) + " of " + std::to_string(n) + " phases give the paper's " +
            pair(px, py) + ")";
  res.check("fig7_" + side + "_paper_pair_at_every_phase", same, n, 0.0, Kind::claim,
            "phases not in the caption: reading C of the exact model gives the paper's " +
                pair(px, py) + " at " + std::to_string(same) + " of the " + std::to_string(n) +
                " phases phi_y = k pi/4 (every run finished)");
  return rows;
}

} // namespace

int reproduce_fig7(const ReproOptions& options) {
  Results res(
      "fig7", "Multiple stops per cycle: Omega 0.3 / 0.2 and 0.3 / 0.15",
      "Fig. 7. Left: two and three-stops per cycle: mu_s = mu_k = 0.4, beta_x = 0.4, beta_y = "
      "0.3, Omega_x = 0.3 and Omega_y = 0.2, zeta_x = zeta_y = 0.5; Right: two and four-stops "
      "per cycle along x and y directions, respectively: the parameters are same as the left "
      "except for the Omega_y = 0.15.",
      "With different frequencies on the two axes the mass sticks several times in the common "
      "period. We count the stops in four readings and test which one gives the paper's 'two "
      "and three' and 'two and four'.",
      options);
  const double alpha = 1000.0;
  std::string left_sweep, right_sweep;
  res.extra()["phase_sensitivity"] = {
      {"left", phase_sweep(res, "left", "fig7_left.toml", 2, 3, left_sweep)},
      {"right", phase_sweep(res, "right", "fig7_right.toml", 2, 4, right_sweep)}};
  res.assumption("phases", {{"phi_x", 0.0}, {"phi_y", 0.0}},
                 "Not in the caption; zero as in Section 5.3 (docs/physics.md §errata 10).",
                 "Swept with the exact model (phi_x = 0; with unequal frequencies phi_y alone "
                 "spans the steady orbits; results.json phase_sensitivity). Left: " +
                     left_sweep + ". Right: " + right_sweep + ".");
  res.assumption("zeta in the caption", "xi = 0.5",
                 "The captions of Figs. 6-7 write zeta for the xi of Eqs. (10)-(12).",
                 "Reading it as the damping ratio would mean xi = 1: a different scene.");
  res.assumption("alpha", alpha,
                 "Not in the paper; 1e3 gives the exact stop counts (convergence study).",
                 "The alpha sweep of the convergence study lists the stop count per alpha.");
  res.assumption(
      "stop threshold (Xia)", "speed < 1e-3 of the peak speed for >= 1e-3 T",
      "docs/physics.md §errata 9: a smooth model never has v == 0; the analysis' default.",
      "The exact model needs no threshold (v == 0 exactly).");
  json table = json::object();
  one_side(res, "left", "fig7_left.toml", 2, 3, 6, alpha, table); // 6 stops in T = 20 pi (measured)
  one_side(res, "right", "fig7_right.toml", 2, 4, 4, alpha, table); // 4 in T = 2 pi/0.15 (measured)
  res.extra()["stop_readings"] = table;
  res.readings()["stop_count_readings"] = table;
  res.readings()["summary"] =
      "Stop-count readings: C (whole-mass stops per forcing cycle of each axis) reproduces "
      "'two and three' and 'two and four'; A and B do not. The literal stick resultant (rk4 dt "
      "1e-3) chatters at rest: see xia_literal_rk4 in each table.";
  return res.finish();
}

} // namespace coulomb2d::repro
