// The extremes grid (issue 8, ctest label `stress`): every model x method at the extremes of
// each parameter, one factor at a time from a base scene. Every run must end with a status
// (finished, or failed with a reason) and a finite state; the physics at the extremes is checked.
// A run that ends on its step budget is reported as such (verdict "budget"), and is a failed
// check unless the case expects it (expects_budget: said why). Progress on stdout: case i of n,
// elapsed, estimated remaining.
// Writes stress.json and stress.md (the table of the report) into the folder given as argv[1].
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/run_budget.hpp"
#include "coulomb2d/solve.hpp"
#include "progress.hpp"

using namespace coulomb2d;
using nlohmann::json;
constexpr double pi = std::numbers::pi;

namespace {

struct Config {
  Model model;
  Method method;
  std::string name;
};
const std::vector<Config> configs = {
    {Model::xia, Method::dopri5, "xia/dopri5"},
    {Model::xia, Method::rosenbrock4, "xia/rosenbrock4"},
    {Model::xia, Method::rk4, "xia/rk4"},
    {Model::xia_isotropic, Method::dopri5, "xia-isotropic/dopri5"},
    {Model::exact, Method::event, "exact/event"},
    {Model::exact, Method::moreau, "exact/moreau"},
};

// The base: Fig. 6 (an ellipse with stops), 3 periods, alpha 1e3, dt 1e-3, a step budget.
Scene base() {
  Scene s;
  s.system = System{.xi_x = 1.0, .xi_y = 1.0, .mu_k = 0.4, .mu_s = 0.4};
  s.forcing.x = AxisForcing::harmonic(0.5, 0.2, 0.0);
  s.forcing.y = AxisForcing::harmonic(0.5, 0.2, pi / 4);
  s.run.alpha = 1e3;
  s.run.dt = 1e-3;
  s.run.periods = 3;
  s.run.max_steps = 3'000'000;
  return s;
}

struct Factor {
  std::string name;
  std::string value;
  std::function<void(Scene&)> apply;
  bool xia_only = false;
  bool fixed_step_only = false;
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::vector<Factor> factors() {
  std::vector<Factor> f;
  for (int e = 0; e <= 9; ++e) {
    const double a = std::pow(10.0, e);
    f.push_back({"alpha", num(a), [a](Scene& s) { s.run.alpha = a; }, true});
  }
  for (int e = 1; e <= 6; ++e) {
    const double dt = std::pow(10.0, -e);
    f.push_back({"dt", num(dt),
                 [dt, e](Scene& s) {
                   s.run.dt = dt;
                   if (e >= 5) s.run.periods = 0.5; // keeps 1e-6 within minutes
                 },
                 false, true});
  }
  for (double xi : {0.0, 10.0})
    f.push_back({"xi", num(xi), [xi](Scene& s) { s.system.xi_x = s.system.xi_y = xi; }});
  for (double mu : {0.0, 1e-9, 10.0})
    f.push_back({"mu", num(mu), [mu](Scene& s) { s.system.mu_s = s.system.mu_k = mu; }});
  for (double b : {0.0, 1e-12, 1e3})
    f.push_back({"beta", num(b), [b](Scene& s) {
                   s.forcing.x = AxisForcing::harmonic(b, 0.2, 0.0);
                   s.forcing.y = AxisForcing::harmonic(b, 0.2, pi / 4);
                 }});
  for (double O : {1e-3, 1.0, 50.0})
    f.push_back({"Omega", num(O), [O](Scene& s) {
                   s.forcing.x = AxisForcing::harmonic(0.5, O, 0.0);
                   s.forcing.y = AxisForcing::harmonic(0.5, O, pi / 4);
                   if (O < 0.01) s.run.periods = 0.1;
                 }});
  f.push_back({"mu_s/mu_k", "10", [](Scene& s) { s.system.mu_k = s.system.mu_s / 10; }});
  f.push_back({"undamped resonance", "xi=0, Omega=1, mu=0.2<pi/4*0.5", [](Scene& s) {
                 s.system = System{.xi_x = 0.0, .xi_y = 0.0, .mu_k = 0.2, .mu_s = 0.2};
                 s.forcing.x = AxisForcing::harmonic(0.5, 1.0, 0.0);
                 s.forcing.y = AxisForcing::harmonic(0.5, 1.0, pi / 4);
                 s.run.periods = 20;
               }});
  f.push_back({"long run", "1e4 periods", [](Scene& s) {
                 s.forcing.x = AxisForcing::harmonic(0.5, 1.0, 0.0);
                 s.forcing.y = AxisForcing::harmonic(0.5, 1.0, pi / 4);
                 s.run.periods = 1e4;
                 s.run.dt = 1e-2;
                 s.run.alpha = 1e2;
                 // The exact event solver needed ~4300 steps per period here at its default
                 // rtol 1e-12 with the rosenbrock4 creep after each breakaway (4.3e7 in all);
                 // with Radau IIA stiff steps 5.2e6. The budget also serves rk4 and Moreau.
                 s.run.max_steps = 100'000'000;
               }});
  return f;
}

struct Outcome {
  Solution sol;
  Analysis an;
  double seconds = 0;
};

Outcome run(const Scene& s) {
  SolveOptions o;
  const double T = statistics_period(s).value_or(1.0);
  o.record_from = std::max(0.0, run_duration(s) - 2 * T);
  const auto t0 = std::chrono::steady_clock::now();
  Outcome out{solve(s, o), {}, 0};
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.an = analyse(s, out.sol);
  return out;
}

bool finite_state(const Solution& sol) {
  for (const Sample& x : sol.samples)
    for (double v : x.state)
      if (!std::isfinite(v)) return false;
  return true;
}

// The cases that cannot finish within their step budget, and must end on it (with a status, in
// bounded time) rather than finish:
// - a certain step count above the budget (estimate_run, run_budget.hpp): a fixed step dt = 1e-6
//   over 3 periods of Fig. 6 is 9.4e7 steps of rk4 or Moreau, above 3e6 (`coulomb2d run` refuses
//   such a scene before it starts; the solver must stop it too);
// - Xia's model at alpha 1e9 in the explicit dopri5: the regularised friction's stiffness is
//   ~mu_k alpha / 2 = 2e8 near v = 0, so stability holds the step to ~3.3 / 2e8 = 1.6e-8 while the
//   mass is nearly at rest (a third of the run): ~2e9 steps, above 3e6 (rosenbrock4 finishes);
// - Xia's model at alpha 1e2 in rosenbrock4 over 1e4 periods: ~21 000 steps per period of Fig. 6
//   (41 914 for two, tests/recording/recording_test.cpp), ~2e8 in all; with the grid's 1e8 it
//   ran 751 s and ended on the budget. It gets a budget of 1e6 steps (~50 periods, seconds).
bool expects_budget(const Factor& f, const Config& c, const Scene& s) {
  if (f.name == "long run" && c.name == "xia/rosenbrock4") return true;
  if (f.name == "alpha" && f.value == "1e+09" && c.method == Method::dopri5) return true;
  return estimate_run(s, {}).steps > static_cast<double>(s.run.max_steps);
}

} // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : "stress";
  std::filesystem::create_directories(out);
  json rows = json::array(), checks = json::array();
  int failed_checks = 0;
  auto check = [&](const std::string& name, bool ok, const std::string& detail) {
    checks.push_back({{"name", name}, {"verdict", ok ? "pass" : "fail"}, {"detail", detail}});
    std::printf("%-70s %s  %s\n", name.c_str(), ok ? "pass" : "FAIL", detail.c_str());
    if (!ok) ++failed_checks;
  };
  std::string md = "| factor | value | model/method | solver | status | verdict | error vs exact | "
                   "steps | seconds |\n|---|---|---|---|---|---|---|---|---|\n";
  int cases = 0;
  for (const Factor& f : factors())
    for (const Config& c : configs)
      cases += !(f.xia_only && c.model == Model::exact) &&
               !(f.fixed_step_only && c.method != Method::rk4 && c.method != Method::moreau);
  stress::Progress progress(cases);
  for (const Factor& f : factors()) {
    Scene ref_scene = base();
    f.apply(ref_scene);
    ref_scene.run.model = Model::exact;
    ref_scene.run.method = Method::event;
    const Outcome ref = run(ref_scene);
    for (const Config& c : configs) {
      if (f.xia_only && c.model == Model::exact) continue;
      if (f.fixed_step_only && c.method != Method::rk4 && c.method != Method::moreau) continue;
      Scene s = base();
      f.apply(s);
      s.run.model = c.model;
      s.run.method = c.method;
      if (f.name == "long run" && c.name == "xia/rosenbrock4") s.run.max_steps = 1'000'000;
      const bool budget_expected = expects_budget(f, c, s);
      progress.next(f.name + "=" + f.value + " " + c.name);
      const Outcome o = c.name == "exact/event" ? ref : run(s);
      const bool finite = finite_state(o.sol);
      const double scale = std::max(ref.an.max_abs_x, 1e-300);
      const double err = ref.sol.ok() && o.sol.ok()
                             ? std::abs(o.an.max_abs_x - ref.an.max_abs_x) / scale
                             : std::nan("");
      // ok: relative error of the steady amplitude max|x| <= 1e-3 against the exact event
      // solver (or the exact solver itself); inaccurate: finished but farther; unverified:
      // finished, but the exact reference did not (its own row says why); failed: a status.
      std::string verdict = !o.sol.ok()               ? "failed"
                            : c.name == "exact/event" ? "ok"
                            : !ref.sol.ok()           ? "unverified"
                            : err <= 1e-3 || (ref.an.max_abs_x == 0 && o.an.max_abs_x == 0)
                                ? "ok"
                                : "inaccurate";
      if (!finite) verdict = "failed";
      const bool budget = o.sol.status == Status::step_budget;
      if (budget) verdict = budget_expected ? "budget (expected)" : "budget";
      rows.push_back({{"factor", f.name},
                      {"value", f.value},
                      {"config", c.name},
                      {"solver", o.sol.solver},
                      {"status", std::string(to_string(o.sol.status))},
                      {"message", o.sol.message},
                      {"verdict", verdict},
                      {"relative_error", std::isfinite(err) ? json(err) : json()},
                      {"max_abs_x", o.an.max_abs_x},
                      {"steady", o.an.steady},
                      {"steps", o.sol.stats.steps},
                      {"seconds", o.seconds}});
      char line[512];
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %s | %s | %s | %lld | %.3g |\n",
                    f.name.c_str(), f.value.c_str(), c.name.c_str(), o.sol.solver.c_str(),
                    std::string(to_string(o.sol.status)).c_str(), verdict.c_str(),
                    std::isfinite(err) ? num(err).c_str() : "-",
                    static_cast<long long>(o.sol.stats.steps), o.seconds);
      md += line;
      std::fputs(line, stdout);
      std::fflush(stdout);
      check(f.name + "=" + f.value + " " + c.name + ": a status and a finite state", finite,
            std::string(to_string(o.sol.status)) + " " + o.sol.message);
      check(f.name + "=" + f.value + " " + c.name +
                (budget_expected ? ": ends on its step budget (expected)"
                                 : ": does not end on its step budget"),
            budget == budget_expected,
            std::to_string(o.sol.stats.steps) + " steps of " + std::to_string(s.run.max_steps));
      // The physics at the extremes.
      if (f.name == "beta" && f.value == "0")
        check("beta=0 " + c.name + ": stays at rest", o.an.max_abs_x == 0 && o.an.max_abs_y == 0,
              num(o.an.max_abs_x));
      if (f.name == "mu" && f.value == "10")
        check("mu=10 " + c.name + ": never moves", o.an.max_abs_x == 0 && o.an.max_abs_y == 0,
              num(o.an.max_abs_x));
      if (f.name == "undamped resonance" && o.sol.ok())
        check("undamped resonance " + c.name + ": grows, not steady", !o.an.steady,
              "max|x| " + num(o.an.max_abs_x));
    }
    if (f.name == "mu" && f.value == "0") {
      // The linear oscillator: amplitude beta g on x (the ellipse's x semi-axis).
      const double O = 0.2, xi = 1.0;
      const double g = 1 / std::sqrt(std::pow(1 - O * O, 2) + std::pow(xi * O, 2));
      check("mu=0 exact/event: linear amplitude beta g (1e-9)",
            std::abs(ref.an.max_abs_x - 0.5 * g) <= 1e-9, num(ref.an.max_abs_x - 0.5 * g));
    }
  }
  std::ofstream(out / "stress.json") << json{{"rows", rows}, {"checks", checks}}.dump(1) << '\n';
  std::ofstream(out / "stress.md") << md;
  std::printf("%zu passed, %d failed\n", checks.size() - failed_checks, failed_checks);
  return failed_checks ? 1 : 0;
}
