// Scene runs with every model, stop counts and the standard panels (scene_runs.hpp).
#include "scene_runs.hpp"

#include "coulomb2d/energy.hpp"
#include "panels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace coulomb2d::repro {

StopCounts stop_counts(const Run& r) {
  StopCounts c;
  const Interval w = r.an.window;
  auto count = [&](auto const& v) {
    double n = 0;
    for (const auto& i : v)
      if (i.begin > w.begin && i.begin < w.end) ++n;
    return n;
  };
  c.whole = count(r.an.stick_intervals);
  c.x = count(r.an.stick_x);
  c.y = count(r.an.stick_y);
  const double T = w.length();
  auto cycles = [&](const AxisForcing& f) {
    const double O = f.max_frequency();
    return O > 0 ? T * O / (2 * std::numbers::pi) : NAN;
  };
  c.x_cycles = cycles(r.scene.forcing.x);
  c.y_cycles = cycles(r.scene.forcing.y);
  c.per_x_cycle = c.whole / c.x_cycles;
  c.per_y_cycle = c.whole / c.y_cycles;
  c.x_per_x_cycle = c.x / c.x_cycles;
  c.y_per_y_cycle = c.y / c.y_cycles;
  return c;
}

json stop_json(const StopCounts& c) {
  auto n = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return {{"whole_mass_per_period", c.whole},
          {"x_component_per_period", c.x},
          {"y_component_per_period", c.y},
          {"x_cycles_in_period", n(c.x_cycles)},
          {"y_cycles_in_period", n(c.y_cycles)},
          {"whole_mass_per_x_cycle", n(c.per_x_cycle)},
          {"whole_mass_per_y_cycle", n(c.per_y_cycle)},
          {"x_component_per_x_cycle", n(c.x_per_x_cycle)},
          {"y_component_per_y_cycle", n(c.y_per_y_cycle)}};
}

SceneRuns run_all(Results& res, const std::string& name, const std::string& file, double alpha) {
  SceneRuns s;
  s.name = name;
  s.file = file;
  s.alpha = alpha;
  const Scene base = load_scene(res.options(), file);
  s.exact = run(name + " exact", with_model(base, Model::exact));
  s.xia = run(name + " xia", with_model(base, Model::xia, alpha));
  s.iso = run(name + " xia-isotropic", with_model(base, Model::xia_isotropic, alpha));
  Scene lit = with_model(base, Model::xia, alpha);
  lit.run.stick_resultant = StickResultant::literal;
  lit.run.method = Method::rk4;
  lit.run.dt = 1e-3;
  s.literal = run(name + " xia literal", lit);
  for (const Run* r : {&s.exact, &s.xia, &s.iso, &s.literal}) {
    json e = scene_entry(*r, file);
    e["stops"] = stop_json(stop_counts(*r));
    res.scene(e);
    res.note(r->label + ": " + r->sol.solver + " " + std::string(to_string(r->sol.status)) + " " +
             r->sol.message + ", orbit " + r->an.shape.orbit + ", max|x| " + fmt(r->an.max_abs_x) +
             ", max|y| " + fmt(r->an.max_abs_y) + ", stops " + fmt(stop_counts(*r).whole) +
             ", stick " + fmt(r->an.stick_fraction) + ", " + fmt(r->seconds, 3) + " s");
  }
  return s;
}

void check_runs_finished(Results& res, const std::string& prefix, const SceneRuns& s) {
  for (const Run* r : {&s.exact, &s.xia, &s.iso}) {
    const std::string m(to_string(r->scene.run.model));
    res.check_true(prefix + "_" + m + "_finished", r->sol.ok(), Kind::quantitative,
                   r->sol.solver + ": " + std::string(to_string(r->sol.status)) + " " +
                       r->sol.message);
    res.check_true(prefix + "_" + m + "_steady", r->an.steady, Kind::quantitative,
                   "periodic residual |state(t_end) - state(t_end - T)| = " +
                       fmt(r->an.steady_residual) + " <= 1e-6 (1 + extent + max speed)");
  }
  check_invariants(res, prefix, s);
}

void check_invariants(Results& res, const std::string& prefix, const SceneRuns& s) {
  // Energy balance over each recorded period, with the friction power from the law at the
  // interpolated state (energy.hpp), so it tests the trajectory, not an identity. The residual is
  // the quadrature (Gauss-Legendre) of the trajectory's defect on its quintic Hermite dense
  // output, so it is bounded by the integration's accepted local errors and by the interpolant:
  //  - exact/event-2d: local errors below rtol = 1e-12 of the state per step, on an attracting
  //    orbit: tolerance rtol (measured 2.4e-15 on the circle ... 1.0e-13 on Fig. 7 right: the
  //    circle's slides are so smooth that the bound is 400x above; a-priori nothing tighter);
  //  - exact/analytic-1d: closed-form slides, so the interpolant is the limit: a quintic Hermite
  //    on the output grid h <= T/64 errs by h^6/46080 |x^(6)|, 1.6e-10 of the scale for Fig. 4
  //    (h = 0.14): tolerance 1e-9 (measured 5.4e-11);
  //  - Xia's models (dopri5, rtol 1e-8): local errors below rtol: tolerance 1e-8 (measured
  //    2.9e-13 on the circle ... 1.3e-10 on Fig. 4: the dense output of dopri5's steps resolves
  //    the smooth motion far better than rtol where the sech layer is not crossed).
  // The literal reading runs rk4 across its discontinuity: reported, not checked.
  auto tolerance = [](const Run& r) {
    if (r.sol.solver == "exact/event-2d") return 1e-12;
    if (r.sol.solver == "exact/analytic-1d") return 1e-9;
    return 1e-8;
  };
  for (const Run* r : {&s.exact, &s.xia, &s.iso, &s.literal}) {
    if (!r->sol.ok() || !r->an.period) continue;
    const double T = *r->an.period;
    double worst = 0.0;
    int periods = 0;
    for (double t1 = r->sol.t_end; t1 - T >= r->sol.t_begin - 1e-9 * T; t1 -= T, ++periods)
      worst = std::max(worst, std::abs(energy_balance(r->scene, r->sol, t1 - T, t1).relative()));
    if (periods == 0) worst = std::nan(""); // fails the check below: no period was recorded
    const std::string name = prefix + "_" + std::string(to_string(r->scene.run.model)) +
                             (r == &s.literal ? "_literal" : "") + "_energy_balance_per_period";
    if (r == &s.literal) {
      res.note(name + " " + fmt(worst, 3) + " over " + std::to_string(periods) +
               " periods (rk4 across the sign law: not checked)");
      res.extra()["energy_balance_literal"] = worst;
    } else {
      res.check_at_most(name, worst, tolerance(*r), Kind::quantitative,
                        "max over the recorded periods of |work - dE - dissipation| / scale (" +
                            r->sol.solver + ")");
    }
  }
  check_motion_law(res, prefix + "_exact", s.exact);
}

MotionLaw check_motion_law(Results& res, const std::string& prefix, const Run& r) {
  const MotionLaw m = motion_law(r.scene, r.sol, r.an.window);
  const std::string where = " (" + r.sol.solver + ", last period)";
  if (m.probes + m.probes_skipped > 0 || r.an.stick_fraction < 1.0) {
    // At least 16 probes, or the check fails: a law checked at no point is not checked.
    res.check_at_most(prefix + "_friction_law_sliding", m.probes >= 16 ? m.slide_ratio : NAN, 1.0,
                      Kind::quantitative,
                      "F_mu = F_in - x'' from the solver's own velocities (restarts from its "
                      "states, five-point central differences, h <= " +
                          fmt(m.h, 3) + ") against mu_k v/|v|: the largest deviation over " +
                          std::to_string(m.probes) + " probes is " + fmt(m.slide_dev, 3) +
                          " (angle " + fmt(m.slide_angle_dev, 3) + " rad, ||F_mu| - mu_k| " +
                          fmt(m.slide_magnitude_dev, 3) +
                          "); the value is the largest ratio of a probe's deviation to its own "
                          "error estimate |a(h) - a(2h)| + 6 eps |v|/h (largest estimate " +
                          fmt(m.difference_error, 3) + ")" + where);
  }
  if (m.stick_intervals > 0) {
    res.check(prefix + "_at_rest_in_sticks", m.stuck_motion, 0.0, 0.0, Kind::quantitative,
              "max |q - q_s| + |v| at the recorded states inside the " +
                  std::to_string(m.stick_intervals) + " stick intervals: exactly 0" + where);
    const double tol = m.event_force_tolerance;
    const std::string why = "; tolerance = max|dF/dt| (1e-14 + 4 ulp(t)) of the breakaway root "
                            "plus 8 eps (|F| + |q|) of round-off = " +
                            fmt(tol, 3);
    res.check_at_most(prefix + "_sticks_within_mu_s", m.stuck_excess, tol, Kind::quantitative,
                      "max over each stick interval (257 points and the ends) of |F(t) - q_s| - "
                      "mu_s: static friction can hold the mass there" +
                          why);
    res.check_at_most(prefix + "_stop_within_mu_s", m.stop_excess, tol, Kind::quantitative,
                      "max over the stops of |F_in| - mu_s at the start of the stick interval" +
                          why);
    if (m.breakaways > 0)
      res.check_at_most(prefix + "_breakaway_at_mu_s", m.breakaway_dev, tol, Kind::quantitative,
                        "max over the " + std::to_string(m.breakaways) +
                            " breakaways of ||F(t_b) - q_s| - mu_s|: the mass leaves rest exactly "
                            "when the input force reaches the static limit" +
                            why);
  }
  return m;
}

// The corners of the orbit at its stick points: the angle between the direction of arrival (the
// velocity of the last recorded state before the stop) and of departure (the first after the
// breakaway), read at states whose speed is at least `frac` of the recorded peak speed. A smooth
// closed curve (an ellipse) has no corner: the angle would be 0 (or pi at a reversal). The
// smallest corner over the stick intervals of the window, folded into [0, pi/2].
double orbit_corner(const Run& r, double frac) {
  double v_peak = 0.0;
  for (const Sample& x : r.sol.samples) v_peak = std::max(v_peak, norm(velocity(x.state)));
  double corner = INFINITY;
  for (const StickInterval& k : r.sol.stick_intervals) {
    // every stick interval with recorded motion on both sides (the last two periods)
    if (k.begin <= r.sol.t_begin || k.end >= r.sol.t_end) continue;
    Vec2 arrive{}, leave{};
    for (const Sample& x : r.sol.samples) {
      const Vec2 v = velocity(x.state);
      if (norm(v) < frac * v_peak) continue;
      if (x.t < k.begin) arrive = v / norm(v);
      if (x.t > k.end && leave == Vec2{}) leave = v / norm(v);
    }
    if (arrive == Vec2{} || leave == Vec2{}) return NAN;
    const double phi = std::acos(std::clamp(dot(arrive, leave), -1.0, 1.0));
    corner = std::min(corner, std::min(phi, std::numbers::pi - phi));
  }
  return std::isfinite(corner) ? corner : NAN;
}

json reading_comparison(const SceneRuns& s) {
  auto one = [](const Run& r) {
    const StopCounts c = stop_counts(r);
    return json{{"solver", r.sol.solver},
                {"status", std::string(to_string(r.sol.status))},
                {"orbit", r.an.shape.orbit},
                {"max_abs_x", r.an.max_abs_x},
                {"max_abs_y", r.an.max_abs_y},
                {"stops_per_period", c.whole},
                {"stops_per_x_cycle", std::isfinite(c.per_x_cycle) ? json(c.per_x_cycle) : json()},
                {"stops_per_y_cycle", std::isfinite(c.per_y_cycle) ? json(c.per_y_cycle) : json()},
                {"stick_fraction", r.an.stick_fraction},
                {"steady", r.an.steady}};
  };
  return {{"exact", one(s.exact)},
          {"xia_consistent", one(s.xia)},
          {"xia_isotropic", one(s.iso)},
          {"xia_literal_rk4", one(s.literal)}};
}

void scene_panels(Results& res, const SceneRuns& s, const std::string& stem,
                  const std::string& title, const std::string& caption) {
  // The exact law is the reference: drawn on top of Xia's models (panels.hpp).
  scene_panels(res,
               {{&s.xia, "Xia {/Symbol a}=" + fmt(s.alpha) + " (stops thresholded)", false},
                {&s.iso, "Xia isotropic {/Symbol a}=" + fmt(s.alpha), false},
                {&s.exact, "exact law (" + s.exact.sol.solver + ")", true}},
               stem, title, caption);
}

} // namespace coulomb2d::repro
