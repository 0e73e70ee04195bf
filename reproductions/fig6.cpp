// Fig. 6: equal frequencies, phi_y = pi/4 (Omega 0.2, beta 0.5, xi 1): the paper reports an
// elliptic orbit with two stops per cycle and a friction locus split into two arcs with a gap
// around F_mu_y = 0.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "coulomb2d/trajectory.hpp"
#include "figures.hpp"
#include "independent_check.hpp"
#include "scene_runs.hpp"
#include "stability.hpp"

namespace coulomb2d::repro {

namespace {

// The gaps of the friction locus on the limiting circle: the directions the sliding friction
// never takes over the last period (720 bins of the angle, 20001 points of the dense output).
json locus_gaps(const Run& r, int& straddling_Fy0) {
  constexpr int bins = 720;
  std::vector<bool> seen(bins, false);
  const Interval w = r.an.window;
  for (int j = 0; j <= 20000; ++j) {
    const double t = w.begin + w.length() * j / 20000;
    const State s = interpolate(r.sol, t);
    // exact: > 0; the sliding friction's direction is that of v (the law, verified from the
    // motion by fig6_exact_friction_law_sliding)
    if (norm(velocity(s)) <= r.an.stick_speed) continue;
    const Vec2 f = velocity(s);
    const double a = std::atan2(f.y, f.x) + std::numbers::pi; // [0, 2 pi]
    seen[std::min(bins - 1, static_cast<int>(a / (2 * std::numbers::pi) * bins))] = true;
  }
  json gaps = json::array();
  straddling_Fy0 = 0;
  int start = 0;
  while (start < bins && !seen[start]) ++start; // begin the scan on a visited bin
  if (start == bins) return gaps;
  for (int k = 1; k <= bins; ++k) {
    const int i = (start + k) % bins;
    if (seen[i]) continue;
    int n = 0;
    while (!seen[(i + n) % bins]) ++n;
    const double lo = (i * 2 * std::numbers::pi / bins) - std::numbers::pi;
    const double hi = lo + n * 2 * std::numbers::pi / bins;
    // F_mu_y = 0 on the circle: theta = 0 or pi (and -pi).
    bool crosses = false;
    for (double z : {-std::numbers::pi, 0.0, std::numbers::pi, 2 * std::numbers::pi})
      crosses = crosses || (lo <= z && z <= hi);
    straddling_Fy0 += crosses ? 1 : 0;
    gaps.push_back(
        {{"theta_from", lo}, {"theta_to", hi}, {"span", hi - lo}, {"crosses_F_mu_y_0", crosses}});
    k += n;
  }
  return gaps;
}

} // namespace

int reproduce_fig6(const ReproOptions& options) {
  Results res(
      "fig6", "phi_y = pi/4: the paper's elliptic orbit with two stops per cycle",
      "Fig. 6. Responses of the stick-slip state in which the orbit is elliptic: mu_s = mu_k = "
      "0.4, beta_x = beta_y = 0.5, Omega_x = Omega_y = 0.2, k_x = k_y = 1, zeta_x = zeta_y = 1, "
      "phi_x = 0, phi_y = pi/4.",
      "Equal frequencies with a phase difference other than pi/2: the paper says the orbit is "
      "an ellipse, the mass stops twice per cycle, and the friction locus is the limiting "
      "circle split into two arcs with gaps around F_mu_y = 0. We test each against the exact "
      "law.",
      options);
  const double alpha = 1000.0;
  res.assumption("zeta in the caption", "xi = 1",
                 "The caption writes zeta for the xi of Eqs. (10)-(12); Section 5.1 states "
                 "xi_x = xi_y = 1 for the same scene.",
                 "Reading it as the damping ratio would mean xi = 2 (critical): another scene.");
  res.assumption("alpha", alpha, "Not in the paper; see the convergence study.",
                 "Alpha sweep: amplitude and stick-fraction errors against alpha.");
  res.assumption("start", "rest at the origin", "Not stated.",
                 "The steady orbit is reached after a few periods (xi = 1).");
  const SceneRuns S = run_all(res, "fig6", "fig6.toml", alpha);
  check_runs_finished(res, "fig6", S);
  add_stability(res, "fig6", S); // issue 15: the orbit's multipliers
  const Run& E = S.exact;
  const StopCounts ce = stop_counts(E), cx = stop_counts(S.xia), ci = stop_counts(S.iso);
  res.check("fig6_exact_stops_per_cycle", ce.whole, 2.0, 0.0, Kind::claim,
            "'there exist two stops per cycle': whole-mass stick intervals per period");
  res.check("fig6_xia_stops_per_cycle", cx.whole, 2.0, 0.0, Kind::claim,
            "Xia's model, alpha 1e3, threshold 1e-3 of the peak speed");
  res.check("fig6_xia_isotropic_stops_per_cycle", ci.whole, 2.0, 0.0, Kind::claim,
            "isotropic variant");
  res.check("fig6_exact_stop_count_two_ways", ce.whole, E.an.stops_per_period, 0.0,
            Kind::quantitative,
            "the reproduction's count of the stick intervals beginning in the last period "
            "against the analysis' stops_per_period (two counts of the same intervals)");
  // Independent evidence for the count: the second implementation of the exact law
  // (tests/independent) on the same scene, its events, sticks and amplitudes against the exact
  // solver's to both sides' error estimates, and its own count of the stops.
  const IndependentComparison ind = check_independent(res, "fig6", E);
  res.check("fig6_independent_stops_per_cycle", ind.stops_in_window, 2.0, 0.0, Kind::claim,
            "'there exist two stops per cycle': the independent reference's whole-mass stick "
            "intervals beginning in the last period");
  res.note("exact orbit " + E.an.shape.orbit + ", ellipse residual " +
           fmt(E.an.shape.ellipse_residual, 4) + ", axis ratio " + fmt(E.an.shape.axis_ratio, 4));
  // Not an ellipse, shown two ways. (1) The orbit has corners at the stick points: the mass
  // arrives along one direction and, after the forcing has turned during the stick, leaves
  // along F_in at the breakaway. Read at states of 1e-2 and 1e-3 of the peak speed (the smaller
  // corner of the two), it must exceed 0.1 rad, far above how much the direction turns between
  // those states and the stick point. (2) The best-fit ellipse misses the orbit by 10 times the
  // classifier's threshold 1e-3 of the orbit size.
  const double corner = std::min(orbit_corner(E, 1e-2), orbit_corner(E, 1e-3));
  res.note("smallest corner at a stick point: " + fmt(corner, 4) + " rad (speeds 1e-2: " +
           fmt(orbit_corner(E, 1e-2), 4) + ", 1e-3: " + fmt(orbit_corner(E, 1e-3), 4) + ")");
  res.check_at_least("fig6_exact_corner_at_stick_points", corner, 0.1, Kind::claim,
                     "the smallest angle between the arrival and the departure direction at a "
                     "stick point, folded into [0, pi/2]: an ellipse has none");
  res.check_at_least("fig6_exact_ellipse_residual_far_above_threshold", E.an.shape.ellipse_residual,
                     1e-2, Kind::claim,
                     "largest distance of the exact orbit from its best-fit ellipse, relative to "
                     "the orbit size: at least 10x the classifier's ellipse threshold 1e-3");
  res.pin("fig6_exact_ellipse_residual", E.an.shape.ellipse_residual, 0.0330, 0.003,
          "the exact orbit's distance from its best ellipse, measured 0.0330 of its size");
  res.claim(
      {"The orbit is elliptic",
       "ellipse",
       "exact: '" + E.an.shape.orbit + "' - corners of " + fmt(corner, 3) +
           " rad and more at the stick points; best-fit ellipse residual " +
           fmt(E.an.shape.ellipse_residual, 3) + " (axis ratio " + fmt(E.an.shape.axis_ratio, 3) +
           "); Xia: '" + S.xia.an.shape.orbit + "' residual " +
           fmt(S.xia.an.shape.ellipse_residual, 3),
       "Ellipse-like to the eye, but not an ellipse: each stop freezes the mass while the "
       "forcing turns on, so the orbit has two corners (the stick points) and deviates from "
       "every ellipse by about 3% of its size. Only a motion without stops (like Fig. 5's "
       "circle) is an exact conic.",
       {"fig6_exact_corner_at_stick_points", "fig6_exact_ellipse_residual_far_above_threshold"},
       false});
  res.claim({"Two stops per cycle", "2",
             "exact " + fmt(ce.whole) + " (independent reference " + fmt(ind.stops_in_window) +
                 "), Xia " + fmt(cx.whole) + ", isotropic " + fmt(ci.whole),
             "Two stick intervals of positive length per forcing period, each a true stick: the "
             "mass at rest, the input force within mu_s, the breakaway when it reaches mu_s (all "
             "read from the motion). The independent reference (a second implementation of the "
             "exact law) finds the same stops at the same times.",
             with_independent_checks(
                 "fig6", {"fig6_exact_stops_per_cycle", "fig6_exact_stop_count_two_ways",
                          "fig6_independent_stops_per_cycle", "fig6_exact_at_rest_in_sticks",
                          "fig6_exact_sticks_within_mu_s", "fig6_exact_breakaway_at_mu_s"})});

  int straddle = 0;
  const json gaps = locus_gaps(E, straddle);
  res.extra()["friction_locus_gaps"] = gaps;
  res.note("gaps: " + gaps.dump());
  res.check("fig6_exact_friction_locus_arcs", static_cast<double>(gaps.size()), 2.0, 0.0,
            Kind::claim, "the circle is divided into two arcs: one gap per stick phase");
  res.check("fig6_exact_gaps_around_F_mu_y_0", straddle, 2.0, 0.0, Kind::claim,
            "each gap (the directions the sliding friction never takes) contains a direction "
            "with F_mu_y = 0 (theta = 0 or pi)");
  res.claim({"The friction locus is the circle split into two arcs with a gap around F_mu_y = 0",
             "two arcs, gaps around F_mu_y = 0",
             std::to_string(gaps.size()) + " gaps, " + std::to_string(straddle) +
                 " of them crossing F_mu_y = 0; sliding friction on the circle (from the motion), "
                 "inside it while stuck",
             "While stuck the friction equals the input force, inside the circle; it leaves "
             "the circle at the stop and returns at the breakaway.",
             {"fig6_exact_friction_locus_arcs", "fig6_exact_gaps_around_F_mu_y_0",
              "fig6_exact_friction_law_sliding", "fig6_exact_sticks_within_mu_s"}});
  res.extra()["stops"] = {
      {"exact", stop_json(ce)}, {"xia", stop_json(cx)}, {"xia_isotropic", stop_json(ci)}};
  res.readings()["fig6"] = reading_comparison(S);
  res.readings()["summary"] =
      "Literal stick resultant (rk4 dt 1e-3): stops per period " +
      fmt(stop_counts(S.literal).whole) + ", stick fraction " + fmt(S.literal.an.stick_fraction) +
      ", orbit " + S.literal.an.shape.orbit +
      ": the stuck mass is pushed and chatters, the two stick phases disappear.";
  scene_panels(res, S, "fig6", "Fig. 6: {/Symbol f}_y = {/Symbol p}/4, {/Symbol W} = 0.2",
               "Fig. 6: displacements, phase diagrams, orbit (ellipse-like with two corners at "
               "the stick points), friction locus (two arcs of the limit circle and the stuck "
               "phases inside), friction direction angle, |F_mu|.");
  convergence_study(res, "fig6", load_scene(options, "fig6.toml"), E, alpha, 2.0, 4.0);
  return res.finish();
}

} // namespace coulomb2d::repro
