// Work-precision benchmarks (issue 6): what each accuracy costs, for every way coulomb2d solves
// the 2-D Coulomb friction oscillator, measured against one trusted truth per scene.
//
// Cases are named model/method/setting[/setting]/scene:NAME, e.g.
//   xia/dopri5/alpha:1e4/rtol:1e-8/scene:circle      Xia's model, adaptive explicit
//   xia/rosenbrock4/alpha:1e6/rtol:1e-8/scene:fig6   Xia's model, the stiff integrator
//   xia/rk4/alpha:1e3/dt:1e-3/scene:fig4             Xia's model, fixed step
//   exact/event/tol:1e-10/scene:fig6                 exact model, 2-D event-driven solver
//   exact/moreau/dt:1e-4/scene:circle                exact model, Moreau-Jean time-stepping
//   exact/analytic1d/tol:-/scene:fig4                exact model, 1-D closed-form slides
//
// Per case: CPU time per simulated period (counter cpu_per_period, seconds; the minimum over
// repetitions is the "min" aggregate), the errors against the truth (error = err_final, the
// max-norm of state(t_end) - truth(t_end) over (x, y, x', y'); err_amp = max over both axes of
// |max |x| - truth| over the last period; err_stick = |stick fraction - truth|), steps, rejected,
// rhs_calls, events (and their values per period) and status (0 finished, else the Status code).
// A failed run records NaN errors and its status: it is never dropped.
//
// Flags of our own (the rest goes to Google Benchmark):
//   --grid=full|smoke      the full grid (default) or a thin one that runs in seconds
// Defaults injected before the user's flags (which override them):
//   full:  --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true
//          --benchmark_min_time=0.05 --benchmark_report_aggregates_only
//   smoke: --benchmark_repetitions=2 --benchmark_min_time=0.001 --benchmark_report_aggregates_only
// The full grid's repetitions run in random order across all cases, so that the machine's drift
// (measured: the same case 20 % apart between runs of the same build) does not land on one side
// of a comparison: the ratios in the floors compare minima taken over the same stretch of time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <regex>
#include <string>
#include <string_view>
#include <vector>

#include <benchmark/benchmark.h>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/independent/reference.hpp"
#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/reference/two_stop.hpp"
#include "coulomb2d/solve.hpp"

namespace {

using namespace coulomb2d;
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Settings formatted as in the names: 1e-8, 5e-3, 1e4.
std::string sci(double v) {
  const int e = static_cast<int>(std::floor(std::log10(v) + 1e-9));
  const double m = v / std::pow(10.0, e);
  char buf[32];
  if (std::abs(m - std::round(m)) < 1e-9)
    std::snprintf(buf, sizeof buf, "%de%d", static_cast<int>(std::round(m)), e);
  else
    std::snprintf(buf, sizeof buf, "%.3ge%d", m, e);
  return buf;
}

// ---------------------------------------------------------------------------------------------
// The truth of a scene at the end of its run, and over its last period.
struct Truth {
  State final{};               ///< state at t_end
  double amp_x = not_a_number; ///< max |x| over the last period
  double amp_y = not_a_number; ///< max |y| over the last period
  double stick_fraction = 0;   ///< time at rest / period over the last period
  std::string source;          ///< where it comes from
  std::string spread;          ///< an estimate of its own error (event truths)
};

struct BenchScene {
  std::string name;
  Scene scene;
  double period = 0.0; ///< statistics period T
  Truth truth;
};

Scene base_scene(std::string title, double xi, double mu, Harmonic fx, Harmonic fy,
                 double periods) {
  Scene s;
  s.title = std::move(title);
  s.system = System{.xi_x = xi, .xi_y = xi, .mu_k = mu, .mu_s = mu};
  s.forcing.x = AxisForcing({fx});
  s.forcing.y = AxisForcing({fy});
  s.run.periods = periods;
  return s;
}

Solution run_event(Scene scene, double rtol, const SolveOptions& opt) {
  scene.run.model = Model::exact;
  scene.run.method = Method::event;
  scene.run.rtol = rtol;
  scene.run.atol.reset();
  return solve_exact_event(scene, opt);
}

SolveOptions last_period(const Scene& scene, double T) {
  SolveOptions opt;
  opt.record_from = std::max(0.0, run_duration(scene) - T);
  return opt;
}

double state_error(const State& a, const State& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < 4; ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

// The truth tolerance of the independent reference (its estimate at 1e-13: 3e-15 ... 5e-15 on
// Figs. 6 and 7-left), and the event solver's tightest setting (its truth check).
constexpr double truth_rtol = 1e-13;

/// Circle (Fig. 5 values with Omega = 0.2): beta_x = beta_y = 0.5, phi_y = pi/2, Omega 0.2, xi 1,
/// mu 0.4. The forcing is beta (cos Omega t, -sin Omega t), a clockwise rotating force: the
/// closed form (reference::rotating_circle, written for the counter-clockwise force) mirrored in
/// x: z = x + i y = A exp(-i (Omega t - delta)). 10 periods (issue 3's speed floor): the
/// transient decays at least like exp(-xi t / 2) = exp(-157), far below round-off.
BenchScene circle_scene() {
  const double beta = 0.5, Omega = 0.2, xi = 1.0, mu = 0.4;
  BenchScene b;
  b.name = "circle";
  b.scene = base_scene("circle: rotating force, exact circular orbit", xi, mu, {beta, Omega, 0.0},
                       {beta, Omega, pi / 2}, 10.0);
  b.period = 2 * pi / Omega;
  const auto c = reference::rotating_circle(beta, Omega, xi, mu, mu);
  const double t = run_duration(b.scene), ph = Omega * t - c.phase;
  b.truth.final = {c.radius * std::cos(ph), -c.radius * std::sin(ph),
                   -c.radius * Omega * std::sin(ph), -c.radius * Omega * std::cos(ph)};
  b.truth.amp_x = b.truth.amp_y = c.radius;
  b.truth.stick_fraction = 0.0;
  b.truth.source = "closed form (reference::rotating_circle), A = " + std::to_string(c.radius);
  return b;
}

/// Fig. 4: mu 0.4, beta 0.4/0.2, Omega 0.7, xi 0.5, phases 0: collinear forcing from rest, the
/// 1-D oscillator along d = (0.4, 0.2)/|.| with beta_z = sqrt(0.2). Truth: the two-stop orbit
/// (reference::two_stop, piecewise-analytic shooting) when it exists, else the 1-D analytic
/// solver. 20 periods: the transient has decayed (checked in main(): the analytic solver meets
/// the two-stop state to round-off).
BenchScene fig4_scene() {
  const double bx = 0.4, by = 0.2, Omega = 0.7, xi = 0.5, mu = 0.4;
  BenchScene b;
  b.name = "fig4";
  b.scene = base_scene("Fig. 4: collinear forcing, two stops", xi, mu, {bx, Omega, 0.0},
                       {by, Omega, 0.0}, 20.0);
  b.period = 2 * pi / Omega;
  const double bz = std::hypot(bx, by);
  const Vec2 d{bx / bz, by / bz};
  const reference::OscillatorParameters p{bz, Omega, xi, mu, mu};
  const auto ts = reference::two_stop(p);
  if (ts.exists) {
    const auto z = reference::two_stop_state(p, ts, run_duration(b.scene));
    b.truth.final = {z[0] * d.x, z[0] * d.y, z[1] * d.x, z[1] * d.y};
    b.truth.amp_x = ts.stick_position * d.x;
    b.truth.amp_y = ts.stick_position * d.y;
    b.truth.stick_fraction = ts.stick_fraction;
    b.truth.source =
        "two-stop orbit (reference::two_stop), Z = " + std::to_string(ts.stick_position) +
        ", stick fraction = " + std::to_string(ts.stick_fraction);
  } else {
    Scene s = b.scene;
    s.run.model = Model::exact;
    s.run.method = Method::event;
    const Solution sol = solve_exact_analytic_1d(s, last_period(s, b.period));
    const Analysis a = analyse(s, sol);
    b.truth.final = sol.samples.back().state;
    b.truth.amp_x = a.max_abs_x;
    b.truth.amp_y = a.max_abs_y;
    b.truth.stick_fraction = a.stick_fraction;
    b.truth.source = "1-D analytic solver (no two-stop orbit: " + ts.reason + ")";
  }
  return b;
}

/// Truth of a 2-D scene without closed form: the independent reference (tests/independent: a
/// second implementation of the exact law that shares no code with the solvers, GSL's bsimp in
/// the Sundman time) at rtol truth_rtol; its own error estimate (the distance to its run at
/// rtol/10) is the context truth_spread:NAME. It meets the closed forms of the circle and of
/// Fig. 4's two-stop orbit (context truth_check:*:independent_final_error), and the event solver
/// at its tightest tolerance is compared with it (truth_check:NAME:event2d_rtol_1e-13_final_error):
/// until this truth, that run was the truth of Figs. 6 and 7-left, a distance to itself.
void independent_truth(BenchScene& b) {
  const double t_end = run_duration(b.scene);
  independent::Options o;
  o.rtol = truth_rtol;
  o.window_begin = t_end - b.period;
  const independent::Orbit r = independent::integrate(b.scene, t_end, o);
  if (!r.ok) {
    std::fprintf(stderr, "work_precision: truth of %s: the independent reference failed: %s\n",
                 b.name.c_str(), r.message.c_str());
    b.truth.final.fill(not_a_number);
    b.truth.source = "none: the independent reference failed: " + r.message;
    return;
  }
  b.truth.final = r.final_state;
  b.truth.amp_x = r.max_abs_x;
  b.truth.amp_y = r.max_abs_y;
  double rest = 0.0;
  for (const auto& st : r.stick_intervals)
    rest += std::max(0.0, std::min(st.end, t_end) - std::max(st.begin, o.window_begin));
  b.truth.stick_fraction = rest / b.period;
  b.truth.source = "independent reference (tests/independent) at rtol " + sci(truth_rtol);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%.3e (its estimate of the final-state error; amplitudes %.3e, event times %.3e)",
                r.error_estimate.final_state, r.error_estimate.amplitude,
                r.error_estimate.event_time);
  b.truth.spread = buf;
}

/// Fig. 6: xi 1, mu 0.4, beta 0.5/0.5, Omega 0.2, phi_y = pi/4; 5 periods.
BenchScene fig6_scene() {
  BenchScene b;
  b.name = "fig6";
  b.scene = base_scene("Fig. 6: elliptic orbit, two stops per cycle", 1.0, 0.4, {0.5, 0.2, 0.0},
                       {0.5, 0.2, pi / 4}, 5.0);
  b.period = 2 * pi / 0.2;
  independent_truth(b);
  return b;
}

/// Fig. 7 left: xi 0.5, mu 0.4, beta 0.4/0.3, Omega 0.3/0.2, phases 0 (T = 20 pi); 3 periods.
BenchScene fig7_scene() {
  BenchScene b;
  b.name = "fig7left";
  b.scene =
      base_scene("Fig. 7 left: two frequencies", 0.5, 0.4, {0.4, 0.3, 0.0}, {0.3, 0.2, 0.0}, 3.0);
  b.period = 20 * pi;
  independent_truth(b);
  return b;
}

// ---------------------------------------------------------------------------------------------
enum class Runner { xia, event, analytic1d, moreau };

struct Case {
  std::string name;
  const BenchScene* scene = nullptr;
  Runner runner = Runner::xia;
  RunSettings run;
};

Solution run_case(const Case& c, const Scene& scene, const SolveOptions& opt) {
  switch (c.runner) {
  case Runner::xia:
    return solve_xia(scene, opt);
  case Runner::event:
    return solve_exact_event(scene, opt);
  case Runner::analytic1d:
    return solve_exact_analytic_1d(scene, opt);
  case Runner::moreau:
    return solve_exact_moreau(scene, opt);
  }
  return {};
}

// Progress on stderr (issue 19: long commands say how far they are): repetition i of n (n =
// cases x repetitions), the elapsed time and an estimate of the rest (elapsed / i x (n - i)),
// every 2 s and at the end. Google Benchmark calls bench_case several times per repetition while
// it settles the iteration count, and accepts a call as the repetition's result once its timed
// loop lasted min_time (it reuses the count for later repetitions): a call whose loop lasted
// min_time counts as one repetition done.
struct Progress {
  long long total = 0, done = 0;
  double min_time = 0.0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last = start;
  void tick(const std::string& name, double seconds) {
    if (seconds < min_time || done >= total) return; // (a few extra calls pass min_time)
    ++done;
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(2) && done < total) return;
    last = now;
    const double el = std::chrono::duration<double>(now - start).count();
    const double left =
        done < total ? el / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
    std::fprintf(stderr,
                 "[work_precision] repetition %lld of %lld (%s), elapsed %.0f s, about %.0f s "
                 "left\n",
                 std::min(done, total), total, name.c_str(), el, left);
  }
};
Progress progress;

void bench_case(benchmark::State& st, const Case& c) {
  Scene scene = c.scene->scene;
  const double periods = scene.run.periods;
  scene.run = c.run;
  scene.run.periods = periods;
  const SolveOptions opt = last_period(scene, c.scene->period);
  const double t_end = run_duration(scene);
  Solution sol;
  const auto loop_start = std::chrono::steady_clock::now();
  for (auto _ : st) {
    sol = Solution{}; // free the previous run before the next one
    sol = run_case(c, scene, opt);
    benchmark::ClobberMemory(); // (DoNotOptimize(double&) of benchmark 1.7 miscompiles with g++ 12)
  }
  progress.tick(
      c.name, std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count());
  const bool ok = sol.ok() && !sol.samples.empty() &&
                  std::abs(sol.t_end - t_end) <= 1e-9 * std::max(1.0, t_end);
  double err_final = not_a_number, err_amp = not_a_number, err_stick = not_a_number;
  if (ok) {
    const Truth& tr = c.scene->truth;
    err_final = state_error(sol.samples.back().state, tr.final);
    const Analysis a = analyse(scene, sol);
    err_amp = std::max(std::abs(a.max_abs_x - tr.amp_x), std::abs(a.max_abs_y - tr.amp_y));
    err_stick = std::abs(a.stick_fraction - tr.stick_fraction);
  }
  using benchmark::Counter;
  st.counters["cpu_per_period"] =
      Counter(periods, Counter::kIsIterationInvariantRate | Counter::kInvert);
  st.counters["error"] = err_final;
  st.counters["err_final"] = err_final;
  st.counters["err_amp"] = err_amp;
  st.counters["err_stick"] = err_stick;
  st.counters["status"] =
      ok ? 0.0
         : (sol.ok() ? static_cast<double>(Status::non_finite) : static_cast<double>(sol.status));
  st.counters["steps"] = static_cast<double>(sol.stats.steps);
  st.counters["rejected"] = static_cast<double>(sol.stats.rejected);
  st.counters["rhs_calls"] = static_cast<double>(sol.stats.rhs_calls);
  st.counters["events"] = static_cast<double>(sol.stats.events);
  st.counters["steps_per_period"] = static_cast<double>(sol.stats.steps) / periods;
  st.counters["periods"] = periods;
  if (!ok) {
    char buf[128];
    std::snprintf(buf, sizeof buf, " (t_end %.17g of %.17g, last %.17g, %zu samples)", sol.t_end,
                  t_end, sol.samples.empty() ? -1.0 : sol.samples.back().t, sol.samples.size());
    st.SetLabel(std::string(to_string(sol.status)) + ": " + sol.message + buf);
  }
}

// ---------------------------------------------------------------------------------------------
struct Grid {
  std::vector<double> alphas, rtols_dopri5, rtols_rosenbrock, dts_rk4, rtols_event, dts_moreau;
};

Grid full_grid() {
  Grid g;
  for (int e = 1; e <= 8; ++e) g.alphas.push_back(std::pow(10.0, e));
  for (int e = 3; e <= 12; ++e) g.rtols_dopri5.push_back(std::pow(10.0, -e));
  // rosenbrock4 needs ~3x the steps per decade of rtol (measured): beyond 1e-8 it exhausts the
  // budget of 1e5 steps per period at every alpha on the circle (first full run), so the grid
  // stops there.
  for (int e = 3; e <= 8; ++e) g.rtols_rosenbrock.push_back(std::pow(10.0, -e));
  g.dts_rk4 = {1e-1, 1e-2, 1e-3, 1e-4};
  for (int e = 4; e <= 12; ++e) g.rtols_event.push_back(std::pow(10.0, -e));
  for (int e = 2; e <= 5; ++e)
    for (double m : {1.0, 0.5, 0.2})
      if (!(e == 5 && m < 1.0)) g.dts_moreau.push_back(m * std::pow(10.0, -e));
  return g;
}

Grid smoke_grid() {
  Grid g;
  g.alphas = {1e3};
  g.rtols_dopri5 = {1e-4, 1e-8};
  g.rtols_rosenbrock = {1e-6};
  g.dts_rk4 = {1e-2};
  g.rtols_event = {1e-6, 1e-10, 1e-12}; // (1e-12: the event solver's floor, check_floors.py)
  g.dts_moreau = {1e-2, 1e-3};
  return g;
}

// Step budgets: fixed-step methods take exactly duration/dt steps; adaptive ones get
// 1e5 steps per period, so that an explicit method at alpha 1e8 ends in about a second with
// status step_budget instead of running for hours.
constexpr double adaptive_steps_per_period = 1e5;

std::vector<Case> make_cases(const std::vector<BenchScene>& scenes, const Grid& g, bool smoke) {
  std::vector<Case> cases;
  for (const BenchScene& b : scenes) {
    const std::string sn = "/scene:" + b.name;
    const double periods = b.scene.run.periods;
    const auto budget_adaptive = static_cast<long long>(adaptive_steps_per_period * periods);
    const auto fixed_budget = [&](double dt) {
      return static_cast<long long>(std::ceil(periods * b.period / dt)) + 16;
    };
    std::vector<double> alphas = g.alphas;
    for (double alpha : alphas) {
      RunSettings r;
      r.model = Model::xia;
      r.alpha = alpha;
      r.max_steps = budget_adaptive;
      for (double rtol : g.rtols_dopri5) {
        r.method = Method::dopri5;
        r.rtol = rtol;
        cases.push_back(
            {"xia/dopri5/alpha:" + sci(alpha) + "/rtol:" + sci(rtol) + sn, &b, Runner::xia, r});
      }
      for (double rtol : g.rtols_rosenbrock) {
        r.method = Method::rosenbrock4;
        r.rtol = rtol;
        cases.push_back({"xia/rosenbrock4/alpha:" + sci(alpha) + "/rtol:" + sci(rtol) + sn, &b,
                         Runner::xia, r});
      }
      r.rtol.reset();
      for (double dt : g.dts_rk4) {
        r.method = Method::rk4;
        r.dt = dt;
        r.max_steps = fixed_budget(dt);
        cases.push_back(
            {"xia/rk4/alpha:" + sci(alpha) + "/dt:" + sci(dt) + sn, &b, Runner::xia, r});
      }
    }
    // The stiff integrator's growth with alpha, at one tolerance (the smoke grid too).
    if (smoke && b.name == "circle") {
      RunSettings r;
      r.model = Model::xia;
      r.method = Method::rosenbrock4;
      r.rtol = 1e-6;
      r.alpha = 1e6;
      r.max_steps = budget_adaptive;
      cases.push_back({"xia/rosenbrock4/alpha:1e6/rtol:1e-6" + sn, &b, Runner::xia, r});
    }
    {
      RunSettings r;
      r.model = Model::exact;
      r.method = Method::event;
      r.max_steps = budget_adaptive;
      for (double rtol : g.rtols_event) {
        r.rtol = rtol;
        cases.push_back({"exact/event/tol:" + sci(rtol) + sn, &b, Runner::event, r});
      }
      if (collinear_direction(b.scene)) {
        r.rtol.reset();
        cases.push_back({"exact/analytic1d/tol:-" + sn, &b, Runner::analytic1d, r});
      }
      r.method = Method::moreau;
      for (double dt : g.dts_moreau) {
        r.dt = dt;
        r.theta = 0.5;
        r.max_steps = fixed_budget(dt);
        cases.push_back({"exact/moreau/dt:" + sci(dt) + sn, &b, Runner::moreau, r});
      }
    }
  }
  return cases;
}

double min_of(const std::vector<double>& v) {
  double m = std::numeric_limits<double>::infinity();
  bool any = false;
  for (double x : v)
    if (!std::isnan(x)) {
      m = std::min(m, x);
      any = true;
    }
  return any ? m : not_a_number;
}

} // namespace

int main(int argc, char** argv) {
  bool smoke = false;
  std::vector<char*> args{argv[0]};
  std::vector<std::string> owned;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a(argv[i]);
    if (a == "--grid=smoke")
      smoke = true;
    else if (a == "--grid=full")
      smoke = false;
    else if (a.starts_with("--grid=")) {
      std::fprintf(stderr, "work_precision: --grid must be full or smoke\n");
      return 2;
    }
  }
  owned.emplace_back(smoke ? "--benchmark_repetitions=2" : "--benchmark_repetitions=3");
  if (!smoke) owned.emplace_back("--benchmark_enable_random_interleaving=true");
  owned.emplace_back(smoke ? "--benchmark_min_time=0.001" : "--benchmark_min_time=0.05");
  owned.emplace_back("--benchmark_report_aggregates_only=true");
  for (auto& s : owned) args.push_back(s.data());
  for (int i = 1; i < argc; ++i)
    if (!std::string_view(argv[i]).starts_with("--grid=")) args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);

  // The scenes and their truths (computed once, outside any timing).
  std::vector<BenchScene> scenes;
  scenes.push_back(circle_scene());
  scenes.push_back(fig4_scene());
  scenes.push_back(fig6_scene());
  scenes.push_back(fig7_scene());

  // The truths checked: the independent reference against the closed forms of the circle and of
  // Fig. 4's two-stop orbit (it is the truth of Figs. 6 and 7-left), the event solver at its
  // tightest tolerance against every truth, and Fig. 4's two-stop state against the 1-D analytic
  // solver (transient decayed).
  benchmark::AddCustomContext("grid", smoke ? "smoke" : "full");
  for (const BenchScene& b : scenes) {
    benchmark::AddCustomContext("truth:" + b.name, b.truth.source);
    if (!b.truth.spread.empty())
      benchmark::AddCustomContext("truth_spread:" + b.name, b.truth.spread);
    const auto context = [&](const std::string& key, const State& s, const char* status) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.3e (status %s)", state_error(s, b.truth.final), status);
      benchmark::AddCustomContext("truth_check:" + b.name + ":" + key, buf);
    };
    // the event solver at its tightest tolerance against every truth
    const Solution ev = run_event(b.scene, truth_rtol, last_period(b.scene, b.period));
    State nan_state;
    nan_state.fill(not_a_number);
    context("event2d_rtol_1e-13_final_error",
            ev.samples.empty() ? nan_state : ev.samples.back().state,
            std::string(to_string(ev.status)).c_str());
    if (b.name == "circle" ||
        b.name == "fig4") { // the independent reference against the closed forms
      independent::Options o;
      o.rtol = truth_rtol;
      o.estimate_error = false;
      const auto r = independent::integrate(b.scene, run_duration(b.scene), o);
      context("independent_final_error", r.ok ? r.final_state : nan_state,
              r.ok ? "finished" : "failed");
    }
    if (b.name == "fig4") {
      Scene s = b.scene;
      s.run.model = Model::exact;
      const Solution an = solve_exact_analytic_1d(s, last_period(s, b.period));
      context("analytic1d_final_error", an.samples.empty() ? nan_state : an.samples.back().state,
              std::string(to_string(an.status)).c_str());
    }
  }

  static std::vector<Case> cases = make_cases(scenes, smoke ? smoke_grid() : full_grid(), smoke);
  const auto min_stat = [](const std::vector<double>& v) { return min_of(v); };
  for (const Case& c : cases) {
    benchmark::RegisterBenchmark(c.name.c_str(), [&c](benchmark::State& st) { bench_case(st, c); })
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", min_stat);
  }

  // Debian's libbenchmark is built without NDEBUG and prints "Library was built as DEBUG": that
  // is about the benchmark library, not this project's code (built Release, -O2).
  benchmark::AddCustomContext(
      "note", "'Library was built as DEBUG' below is about Debian's libbenchmark package, not "
              "coulomb2d (built Release, -O2): it does not affect the timings of our code");
  long long repetitions = 1;
  std::string filter;
  for (int i = 1; i < n; ++i) {
    const std::string_view a(args[i]);
    if (a.starts_with("--benchmark_repetitions="))
      repetitions = std::max(1LL, std::atoll(std::string(a.substr(24)).c_str()));
    if (a.starts_with("--benchmark_min_time="))
      progress.min_time = std::atof(std::string(a.substr(21)).c_str());
    if (a.starts_with("--benchmark_filter=")) filter = std::string(a.substr(19));
  }
  long long selected = 0; // the cases --benchmark_filter selects (a regex; '-' negates it)
  for (const Case& c : cases) {
    std::string f = filter;
    const bool negate = !f.empty() && f[0] == '-';
    if (negate) f.erase(0, 1);
    const bool match = f.empty() || f == "all" || std::regex_search(c.name, std::regex(f));
    selected += match != negate ? 1 : 0;
  }
  progress.total = selected * repetitions;
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
