// Does Xia's regularised model converge to the exact Coulomb law as alpha grows, and how fast?
// (Not a figure of the paper: the paper's Fig. 3 implies that the regularised friction curve
// approaches the set-valued law; this asks whether the motion does.)
//
// Scenes in three classes, by the exact motion's steady orbit: no stops; stops with mu_s = mu_k;
// stops with mu_s > mu_k. The paper's scenes (Fig. 5 left; Figs. 6, 7 left; Fig. 8) and random
// scenes drawn with a fixed seed (xi_x != xi_y, unequal frequencies on a 0.1 grid, a random
// phase), accepted into a class by their exact orbit. For each scene, both weightings (per
// velocity component, Eqs. 25-26, and isotropic, sech(alpha |v|)) at each alpha give an
// integrator-converged answer (alpha_points.hpp: the integrator tolerance refined, dopri5 and
// rosenbrock4 cross-checked, until the answer stops changing; an unconverged point, or one whose
// error is below 1e-8 of the orbit size, is reported and left out of the fits). The model's error
// is max(|max|x| - exact|, |max|y| - exact|) against the exact event solver's steady orbit (rtol
// 1e-12), itself checked against the independent reference of tests/independent (events, sticks,
// amplitudes within both sides' error estimates: independent_check.hpp). Per scene: the fitted rate
// err ~ alpha^p over the converged points from alpha 1e2 on, with its standard error, and the ratio
// of the error at the largest converged alpha to the error at alpha 1e3 (a model converging at any
// rate alpha^-0.3 or faster loses at least half of it over three decades).
//
// Default (label reproduction): one random scene per class and Fig. 8, alpha 1e2, 3e2, 1e3.
// --full (label slow): the paper's scenes and three random scenes per class, alpha 1e1 ... 1e7.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <sstream>

#include "alpha_points.hpp"
#include "figures.hpp"
#include "independent_check.hpp"
#include "motion_law.hpp"
#include "scene_runs.hpp"

namespace coulomb2d::repro {

namespace {

constexpr double pi = std::numbers::pi;

// A small deterministic generator (splitmix64), so the scenes do not depend on the standard
// library's distributions.
struct Rng {
  std::uint64_t s;
  double uniform(double a, double b) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return a + (b - a) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

enum class Class { no_stops, stops_equal, stops_static_above };
const char* class_name(Class c) {
  switch (c) {
  case Class::no_stops:
    return "no stops";
  case Class::stops_equal:
    return "stops, mu_s = mu_k";
  case Class::stops_static_above:
    return "stops, mu_s > mu_k";
  }
  return "?";
}
const char* class_key(Class c) {
  switch (c) {
  case Class::no_stops:
    return "no_stops";
  case Class::stops_equal:
    return "stops_equal";
  case Class::stops_static_above:
    return "stops_static_above";
  }
  return "?";
}

struct Case {
  std::string name;
  Class cls;
  Scene scene;
  Run exact;
};

// Periods for the transient exp(-xi_min t / 2) to fall below 1e-10: t > 46 / xi_min, at least 3.
// With friction the approach to the steady orbit can be slower than the linear oscillator's
// (Fig. 6: the periodic residual falls ~100x per period of 31.4, a rate of 0.15 against xi/2 =
// 0.5): steady_run() doubles the run until the exact orbit is steady.
double transient_periods(const Scene& s) {
  const double T = statistics_period(s).value_or(2 * pi);
  return std::max(3.0, std::ceil(46.0 / (std::min(s.system.xi_x, s.system.xi_y) * T)) + 1.0);
}

// The exact run of the scene, its run length doubled (up to 64 periods) until it is steady; the
// scene's run.periods is set to that length (the Xia runs use it too).
Run steady_run(Scene& s) {
  s.run.periods = transient_periods(s);
  Run e = run(s.title, s);
  while (e.sol.ok() && !e.an.steady && s.run.periods < 64) {
    s.run.periods = std::min(64.0, 2 * s.run.periods);
    e = run(s.title, s);
  }
  return e;
}

Scene random_scene(Rng& g, Class cls) {
  Scene s;
  s.system.xi_x = g.uniform(0.4, 1.2);
  s.system.xi_y = g.uniform(0.4, 1.2);
  const double grid[] = {0.2, 0.3, 0.4, 0.5, 0.6};
  const double Ox = grid[static_cast<int>(g.uniform(0, 5)) % 5];
  const double Oy = grid[static_cast<int>(g.uniform(0, 5)) % 5];
  if (cls == Class::no_stops) { // strong forcing, weak friction
    s.system.mu_k = g.uniform(0.05, 0.15);
    s.forcing.x = AxisForcing::harmonic(g.uniform(0.6, 1.0), Ox, 0.0);
    s.forcing.y = AxisForcing::harmonic(g.uniform(0.6, 1.0), Oy, g.uniform(0, 2 * pi));
  } else {
    s.system.mu_k = g.uniform(0.15, 0.4);
    s.forcing.x = AxisForcing::harmonic(g.uniform(0.3, 0.9), Ox, 0.0);
    s.forcing.y = AxisForcing::harmonic(g.uniform(0.3, 0.9), Oy, g.uniform(0, 2 * pi));
  }
  s.system.mu_s =
      cls == Class::stops_static_above ? s.system.mu_k * g.uniform(1.15, 1.5) : s.system.mu_k;
  s.run.model = Model::exact;
  return s;
}

// The first scenes of the seeded sequence whose exact steady orbit falls into the class.
std::vector<Case> random_cases(Class cls, int n, std::uint64_t seed) {
  std::vector<Case> out;
  Rng g{seed};
  for (int tries = 0; tries < 400 && static_cast<int>(out.size()) < n; ++tries) {
    Scene s = random_scene(g, cls);
    s.title = std::string("random_") + class_key(cls) + "_" + std::to_string(out.size() + 1);
    const Run e = steady_run(s);
    if (!e.sol.ok() || !e.an.steady) continue;
    const bool stops = e.an.stops_per_period > 0;
    if ((cls == Class::no_stops) == stops) continue;
    if (stops && e.an.stick_fraction < 0.02) continue; // a stop must be more than a touch
    out.push_back({s.title, cls, s, e});
  }
  return out;
}

Case paper_case(const ReproOptions& o, const std::string& file, Class cls) {
  Scene s = with_model(load_scene(o, file), Model::exact);
  const std::string name = "paper_" + file.substr(0, file.find('.'));
  s.title = name;
  const Run e = steady_run(s); // the steady orbit, not the figure's long run
  return {name, cls, s, e};
}

json scene_json(const Case& c) {
  const auto& fx = c.scene.forcing.x.harmonics().at(0);
  const auto& fy = c.scene.forcing.y.harmonics().at(0);
  return {{"name", c.name},
          {"class", class_name(c.cls)},
          {"xi_x", c.scene.system.xi_x},
          {"xi_y", c.scene.system.xi_y},
          {"mu_s", c.scene.system.mu_s},
          {"mu_k", c.scene.system.mu_k},
          {"beta_x", fx.beta},
          {"Omega_x", fx.Omega},
          {"phi_x", fx.phi},
          {"beta_y", fy.beta},
          {"Omega_y", fy.Omega},
          {"phi_y", fy.phi},
          {"periods", c.scene.run.periods},
          {"exact_max_abs_x", c.exact.an.max_abs_x},
          {"exact_max_abs_y", c.exact.an.max_abs_y},
          {"exact_stops_per_period", c.exact.an.stops_per_period},
          {"exact_stick_fraction", c.exact.an.stick_fraction}};
}

struct Series1 {
  std::vector<double> alpha, err;
};

} // namespace

int reproduce_alpha_convergence(const ReproOptions& options) {
  Results res(
      "alpha_convergence", "Xia's model against the exact law as alpha grows, per scene class",
      "(Not a figure of the paper.) Section 4.1: the hyperbolic-secant weight is 'introduced to "
      "deal with the transition of the friction force from the static to the kinetic state'; "
      "Fig. 3 shows the friction curve approaching the set-valued law as alpha grows.",
      "Whether the motion of Xia's regularised model approaches the exact motion as alpha "
      "grows, how fast, and where it does not, per scene class (no stops; stops with mu_s = "
      "mu_k; stops with mu_s > mu_k), for the per-component weight of Eqs. (25)-(26) and the "
      "isotropic weight sech(alpha |v|). Only integrator-converged answers count.",
      options);
  const bool full = options.full;
  const std::vector<double> alphas =
      full ? std::vector<double>{10, 1e2, 3e2, 1e3, 1e4, 1e5, 1e6, 1e7}
           : std::vector<double>{1e2, 3e2, 1e3};
  res.assumption("error", "max(|max|x| - exact|, |max|y| - exact|) of the steady orbit",
                 "The steady amplitudes are what a user reads off a run; the exact reference is "
                 "the event solver at rtol 1e-12 (its error is far below the models').",
                 "Stick fractions and stop counts are recorded beside it.");
  res.assumption("random scenes",
                 "seed 20260301 (no stops), 20260302 (mu_s = mu_k), 20260303 (mu_s > mu_k)",
                 "xi_x, xi_y in [0.4, 1.2] drawn separately; Omega_x, Omega_y in {0.2, ..., 0.6}; "
                 "beta in [0.3, 0.9] ([0.6, 1] without stops); mu_k in [0.15, 0.4] ([0.05, 0.15] "
                 "without stops); mu_s = mu_k or mu_k x [1.15, 1.5]; phi_y in [0, 2 pi).",
                 "A scene joins a class by its exact steady orbit (stops per period > 0 with a "
                 "stick fraction of at least 0.02, or none).");
  res.assumption("alphas", alphas, "Decades (and half decades) from the smooth to the sharp law.",
                 full ? "The full study." : "The default run stops at 1e3; --full goes to 1e7.");

  // ---- the scenes
  std::vector<Case> cases;
  const int n_random = full ? 3 : 1;
  for (auto [cls, seed] : {std::pair{Class::no_stops, 20260301ull},
                           {Class::stops_equal, 20260302ull},
                           {Class::stops_static_above, 20260303ull}})
    for (Case& c : random_cases(cls, n_random, seed)) cases.push_back(std::move(c));
  if (full) {
    cases.push_back(paper_case(options, "fig5_left.toml", Class::no_stops));
    cases.push_back(paper_case(options, "fig6.toml", Class::stops_equal));
    cases.push_back(paper_case(options, "fig7_left.toml", Class::stops_equal));
  }
  cases.push_back(paper_case(options, "fig8.toml", Class::stops_static_above));
  json scenes = json::array();
  for (const Case& c : cases) {
    // The exact reference itself: the law read from its motion (xi_x != xi_y on the random
    // scenes, so a damping bug shows).
    check_motion_law(res, "alpha_convergence_" + c.name, c.exact);
    // and its events, sticks and amplitudes (the errors below are measured against them) against
    // the independent reference of tests/independent
    check_independent(res, "alpha_convergence_" + c.name, c.exact);
    res.check_true("alpha_convergence_" + c.name + "_exact_steady",
                   c.exact.sol.ok() && c.exact.an.steady, Kind::quantitative,
                   "the exact reference (" + c.exact.sol.solver + ") finished steady: residual " +
                       fmt(c.exact.an.steady_residual, 2));
    scenes.push_back(scene_json(c));
  }
  res.extra()["scenes"] = scenes;

  // ---- the sweeps
  json rows = json::array();
  Progress progress("alpha points", static_cast<int>(cases.size() * 2 * alphas.size()));
  std::map<std::string, Series1> series; // "<case>|<model>" -> converged points
  for (const Case& c : cases)
    for (Model m : {Model::xia, Model::xia_isotropic}) {
      // Larger alpha is harder for the integrator: once a point has not converged (the runs
      // are not steady, or the rungs disagree), or its error is below what the ladder resolves,
      // the larger alphas of that scene and weight are not run, and are recorded as skipped.
      std::string stopped;
      for (double a : alphas) {
        json r;
        if (!stopped.empty()) {
          r = {{"alpha", a},
               {"model", std::string(to_string(m))},
               {"integrator_converged", false},
               {"error_resolved", false},
               {"finished", false},
               {"verdict", "skipped: " + stopped},
               {"err_amplitude", nullptr},
               {"runs", json::array()}};
        } else {
          const AlphaPoint p =
              converged_point(c.scene, c.exact, m, a, default_ladder(a, full), c.scene.run.periods);
          r = p.to_json();
          if (p.resolved) {
            series[c.name + "|" + std::string(to_string(m))].alpha.push_back(a);
            series[c.name + "|" + std::string(to_string(m))].err.push_back(p.err);
          } else if (p.converged) {
            stopped = "at alpha " + fmt(a) +
                      " the error was already below what the integrators "
                      "resolve (1e-8 of the orbit size)";
          } else {
            stopped = "alpha " + fmt(a) + " was not integrator-converged";
          }
        }
        r["scene"] = c.name;
        r["class"] = class_name(c.cls);
        const std::string what = c.name + " " + std::string(to_string(m)) + " alpha " + fmt(a) +
                                 ": " +
                                 (r["err_amplitude"].is_number()
                                      ? "error " + fmt(r["err_amplitude"].get<double>(), 3) + " "
                                      : std::string()) +
                                 "(" + r["verdict"].get<std::string>() + ")";
        rows.push_back(std::move(r));
        if (full)
          progress.step(what);
        else
          res.note(what);
      }
    }
  res.convergence()["points"] = rows;

  // ---- per scene and model: the rate and the end-to-end ratio
  json fits = json::array();
  for (const Case& c : cases)
    for (Model m : {Model::xia, Model::xia_isotropic}) {
      const std::string key = c.name + "|" + std::string(to_string(m));
      const Series1& s = series[key];
      std::vector<double> a, e;
      for (std::size_t i = 0; i < s.alpha.size(); ++i)
        if (s.alpha[i] >= 1e2) a.push_back(s.alpha[i]), e.push_back(s.err[i]);
      const RateFit f = fit_rate(a, e);
      double e3 = NAN, e_top = NAN, a_top = NAN;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] == 1e3) e3 = e[i];
        e_top = e[i];
        a_top = a[i];
      }
      int converged = 0, total = 0;
      for (const auto& r : rows)
        if (r["scene"] == c.name && r["model"] == std::string(to_string(m))) {
          ++total;
          converged += r["integrator_converged"].get<bool>() ? 1 : 0;
        }
      fits.push_back(
          {{"scene", c.name},
           {"class", class_name(c.cls)},
           {"model", std::string(to_string(m))},
           {"slope", std::isfinite(f.slope) ? json(f.slope) : json()},
           {"slope_stderr", std::isfinite(f.stderr_slope) ? json(f.stderr_slope) : json()},
           {"fit_points", f.points},
           {"largest_converged_alpha", std::isfinite(a_top) ? json(a_top) : json()},
           {"err_at_1e3", std::isfinite(e3) ? json(e3) : json()},
           {"err_at_largest", std::isfinite(e_top) ? json(e_top) : json()},
           {"ratio_largest_to_1e3",
            std::isfinite(e3) && std::isfinite(e_top) ? json(e_top / e3) : json()},
           {"converged_points", converged},
           {"points", total}});
      res.note(c.name + " " + std::string(to_string(m)) + ": slope " + fmt(f.slope, 3) + " +- " +
               fmt(f.stderr_slope, 2) + " over " + std::to_string(f.points) +
               " points; error at 1e3 " + fmt(e3, 3) + ", at " + fmt(a_top) + " " + fmt(e_top, 3) +
               " (" + std::to_string(converged) + "/" + std::to_string(total) + " converged)");
    }
  res.convergence()["fits"] = fits;

  // ---- what the sweeps establish, per scene class. Per scene and weight, over the resolved
  // points from alpha 1e2 on: `rises`, the steps where the error grows by more than 10 %; the
  // last decade's ratio err(a_top) / err(a_top / 10) (a model converging like alpha^-0.3 or
  // faster loses at least half of its error per decade, so a ratio >= 0.5 from 1e5 on is a
  // plateau); the fitted slope with its standard error.
  struct Shape {
    int rises = 0, steps = 0;
    double last_decade = NAN, a_top = NAN, slope = NAN, se = NAN;
  };
  std::map<std::string, Shape> shapes;
  for (const Case& c : cases)
    for (Model m : {Model::xia, Model::xia_isotropic}) {
      const std::string key = c.name + "|" + std::string(to_string(m));
      const Series1& s = series[key];
      Shape sh;
      std::vector<double> a, e;
      for (std::size_t i = 0; i < s.alpha.size(); ++i)
        if (s.alpha[i] >= 1e2) a.push_back(s.alpha[i]), e.push_back(s.err[i]);
      for (std::size_t i = 1; i < a.size(); ++i) {
        ++sh.steps;
        if (e[i] > 1.1 * e[i - 1]) ++sh.rises;
      }
      if (a.size() >= 2 && std::abs(a.back() / a[a.size() - 2] - 10.0) < 1e-9) {
        sh.a_top = a.back();
        sh.last_decade = e.back() / e[e.size() - 2];
      }
      const RateFit f = fit_rate(a, e);
      sh.slope = f.slope;
      sh.se = f.stderr_slope;
      shapes[key] = sh;
    }
  for (auto& f : fits) {
    const Shape& sh = shapes[f["scene"].get<std::string>() + "|" + f["model"].get<std::string>()];
    f["last_decade_ratio"] = std::isfinite(sh.last_decade) ? json(sh.last_decade) : json();
    f["last_decade_top_alpha"] = std::isfinite(sh.a_top) ? json(sh.a_top) : json();
    f["rises_over_10_percent"] = sh.rises;
    f["steps"] = sh.steps;
  }
  res.convergence()["fits"] = fits;
  const std::string P = "alpha_convergence_";
  auto key_of = [](const Case& c, Model m) { return c.name + "|" + std::string(to_string(m)); };
  // Every claim rests also on its scenes' exact reference being right.
  auto add_reference = [&](std::vector<std::string>& v, const Case& c) {
    for (const char* k : {"_exact_steady", "_friction_law_sliding"}) v.push_back(P + c.name + k);
    for (auto& n : independent_check_names(P + c.name)) v.push_back(std::move(n));
  };
  if (full) {
    std::vector<std::string> c1{P + "xia_levels_off_with_stops"}, c2,
        c3{P + "static_above_isotropic_rises_somewhere"};
    int stop_scenes = 0, levelling = 0;
    std::string c1_text, c2_text, c3_text;
    int above_scenes = 0, above_rising = 0;
    for (const Case& c : cases) {
      if (c.cls == Class::no_stops) continue;
      const Shape& x = shapes[key_of(c, Model::xia)];
      const bool flat = x.a_top >= 1e5 && x.last_decade >= 0.5;
      stop_scenes += 1;
      levelling += flat ? 1 : 0;
      add_reference(c1, c);
      c1_text += (c1_text.empty() ? "" : "; ") + c.name + " " + fmt(x.last_decade, 2) + " (" +
                 fmt(x.a_top) + (flat ? ", levels off)" : ")");
      const Shape& i = shapes[key_of(c, Model::xia_isotropic)];
      if (c.cls == Class::stops_equal) {
        const std::string n2 = P + c.name + "_xia-isotropic_converges";
        res.check_at_most(n2, i.slope + 2 * i.se, -1.0, Kind::claim,
                          "isotropic weight: fitted slope " + fmt(i.slope, 3) + " +- " +
                              fmt(i.se, 2) +
                              " of the resolved points from alpha 1e2 on; slope "
                              "+ 2 stderr at most -1");
        c2.push_back(n2);
        add_reference(c2, c);
        c2_text +=
            (c2_text.empty() ? "" : "; ") + c.name + " " + fmt(i.slope, 2) + " +- " + fmt(i.se, 1);
      } else {
        add_reference(c3, c);
        ++above_scenes;
        above_rising += i.rises > 0 ? 1 : 0;
        c3_text += (c3_text.empty() ? "" : "; ") + c.name + ": slope " + fmt(i.slope, 2) +
                   ", rises " + std::to_string(i.rises) + "/" + std::to_string(i.steps);
      }
    }
    // A general statement ("it converges") is refuted by one scene where it does not.
    res.check_at_least(P + "xia_levels_off_with_stops", static_cast<double>(levelling), 1.0,
                       Kind::claim,
                       "scenes with stops (of " + std::to_string(stop_scenes) +
                           ") where the per-component error levels off: its last resolved decade "
                           "(ending at alpha 1e5 or later) keeps at least half of the error (a "
                           "convergence like alpha^-0.3 or faster would lose half)");
    res.check_at_least(P + "static_above_isotropic_rises_somewhere",
                       static_cast<double>(above_rising), 1.0, Kind::claim,
                       "scenes with mu_s > mu_k (of " + std::to_string(above_scenes) +
                           ") whose isotropic error grows by more than 10 % somewhere between "
                           "resolved points from alpha 1e2 on");
    res.claim(
        {"(finding) Xia's per-component model converges to the exact motion as alpha grows",
         "implied (Fig. 3: the friction curve approaches the set-valued law)",
         std::to_string(levelling) + " of " + std::to_string(stop_scenes) +
             " scenes with stops level off; the last resolved decade's error ratio: " + c1_text,
         "Where a velocity component passes zero its own weight sech(alpha v_i) is 1 however "
         "large alpha is: that component feels static friction while the mass slides "
         "(docs/physics.md §errata 6), a defect that does not shrink with alpha.",
         c1, false});
    res.claim(
        {"The isotropic variant converges where the motion has stops and mu_s = mu_k",
         "implied (Fig. 3)", "fitted slopes " + c2_text,
         "With sech(alpha |v|) the static branch acts only while the speed is below ~1/alpha, "
         "a window that shrinks with alpha.",
         c2});
    res.claim({"(finding) The isotropic variant converges where the motion has stops and "
               "mu_s > mu_k",
               "implied (Fig. 3)",
               std::to_string(above_rising) + " of " + std::to_string(above_scenes) +
                   " scenes have an error that grows somewhere: " + c3_text,
               "With mu_s > mu_k the error falls slowly, and not at every step on every scene.", c3,
               false});
  } else {
    // The default run stops at alpha 1e3: what it can establish.
    std::vector<std::string> d2;
    std::string d2_text;
    for (const Case& c : cases) {
      const Shape& i = shapes[key_of(c, Model::xia_isotropic)];
      const std::string n = P + c.name + "_xia-isotropic_falls_every_step";
      res.check(n, i.steps >= 2 ? static_cast<double>(i.rises) : std::nan(""), 0.0, 0.0,
                Kind::claim,
                "isotropic weight: steps between resolved points from alpha 1e2 on where the "
                "error grows by more than 10 % (of " +
                    std::to_string(i.steps) + ")");
      d2.push_back(n);
      add_reference(d2, c);
      d2_text += (d2_text.empty() ? "" : "; ") + c.name + " slope " + fmt(i.slope, 2);
    }
    std::vector<std::string> d1{P + "paper_fig8_xia_grows_1e2_to_1e3"};
    for (const Case& c : cases)
      if (c.name == "paper_fig8") add_reference(d1, c);
    const Series1& f8 = series["paper_fig8|xia"];
    double e2 = NAN, e3 = NAN;
    for (std::size_t i = 0; i < f8.alpha.size(); ++i) {
      if (f8.alpha[i] == 1e2) e2 = f8.err[i];
      if (f8.alpha[i] == 1e3) e3 = f8.err[i];
    }
    res.check_at_least(P + "paper_fig8_xia_grows_1e2_to_1e3", e3 / e2, 1.0, Kind::claim,
                       "per-component weight on Fig. 8: error at alpha 1e3 (" + fmt(e3, 3) +
                           ") over the error at 1e2 (" + fmt(e2, 3) + ")");
    res.claim({"(finding) Xia's per-component model converges to the exact motion as alpha grows",
               "implied (Fig. 3: the friction curve approaches the set-valued law)",
               "on Fig. 8 its error grows from " + fmt(e2, 2) + " at alpha 1e2 to " + fmt(e3, 2) +
                   " at 1e3",
               "The per-component weight (docs/physics.md §errata 6). The full study (--full, to "
               "alpha 1e7) shows where the error levels off.",
               d1, false});
    res.claim({"The isotropic variant's error falls from alpha 1e2 to 1e3 on every scene",
               "implied (Fig. 3)", d2_text,
               "The default run's range; the full study goes to 1e7 (with mu_s > mu_k it then "
               "falls slowly and not at every step).",
               d2});
  }

  // ---- figure: error against alpha, one panel per class
  DataFile d(res.out() / "alpha_convergence.dat");
  std::vector<std::tuple<int, Class, std::string, Model>> blocks;
  for (const Case& c : cases)
    for (Model m : {Model::xia, Model::xia_isotropic}) {
      const int i = d.block(c.name + " " + std::string(to_string(m)),
                            "alpha err_converged err_not_converged");
      for (const auto& r : rows) {
        if (r["scene"] != c.name || r["model"] != std::string(to_string(m))) continue;
        const double e = r["err_amplitude"].is_number() ? r["err_amplitude"].get<double>() : NAN;
        const bool ok = r["integrator_converged"].get<bool>();
        d.row({r["alpha"].get<double>(), ok && e > 0 ? e : NAN, !ok && e > 0 ? e : NAN});
      }
      blocks.emplace_back(i, c.cls, c.name, m);
    }
  d.write();
  std::ostringstream gp;
  gp << "set multiplot layout 1,3 title \"Xia's model against the exact law: "
        "max(|{/Symbol D}max|x||, |{/Symbol D}max|y||) of the steady orbit, integrator-converged "
        "points (open: not converged)\"\n"
     << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\n"
     << "set key outside bottom center horizontal font ',7'\nset xlabel '{/Symbol a}'\n"
     << "set ylabel 'amplitude error'\n";
  for (Class cls : {Class::no_stops, Class::stops_equal, Class::stops_static_above}) {
    gp << "set title '" << class_name(cls) << "' noenhanced\nplot ";
    bool first = true;
    int color = 0;
    for (const auto& [i, k, name, m] : blocks) {
      if (k != cls) continue;
      const bool iso = m == Model::xia_isotropic;
      gp << (first ? "" : ", ") << "'" << d.name() << "' index " << i << " u 1:2 w lp lc " << color
         << (iso ? " dt 2 pt 5" : " pt 7") << " t '" << name << (iso ? " isotropic" : " per-comp.")
         << "' noenhanced, '' index " << i << " u 1:3 w p lc " << color << (iso ? " pt 4" : " pt 6")
         << " ps 1.5 notitle";
      first = false;
      if (iso) ++color;
    }
    gp << "\n";
  }
  render(res, "alpha_convergence", gp.str(), 1800, 620,
         "The amplitude error of Xia's model (per-component weight: solid; isotropic: dashed) "
         "against alpha, per scene class; open markers: the integrator did not converge.");
  return res.finish();
}

} // namespace coulomb2d::repro
