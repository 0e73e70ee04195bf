// Continuation against marching (issue 16, "Speed"): the frequency response over Omega 0.1 ... 3
// (about 200 points) by coulomb2d::continuation, against marching each of the same Omegas from rest
// until steady_residual = |s(t) - s(t - T)| <= 1e-10 (one period per solve, at most 2000),
// side by side in one run, at the same integration tolerance (the exact law's default rtol 1e-12).
// Counters: points, cont_ms, march_ms, time_ratio = march/cont, cont_rhs, march_rhs, rhs_ratio,
// march_periods (total).
// Scenes: Fig. 5 (left)'s rotating force (xi 1) and a 1-D Den Hartog case (xi 0.5), and both at
// light damping (xi 0.02, xi 0.05), where marching needs hundreds of periods per Omega.
// Run: build/bench/continuation_bench --benchmark_filter=. (Iterations(1): each row takes seconds).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "coulomb2d/continuation/orbit_branch.hpp"
#include "coulomb2d/solve.hpp"

namespace {

using namespace coulomb2d;
constexpr double target = 1e-10;

Scene circle(double Omega) { // Fig. 5 (left)'s rotating force, exact law
  Scene s;
  s.system.xi_x = s.system.xi_y = 1.0;
  s.system.mu_s = s.system.mu_k = 0.4;
  s.forcing.x = AxisForcing::harmonic(0.5, Omega, 0.0);
  s.forcing.y = AxisForcing::harmonic(0.5, Omega, std::numbers::pi / 2);
  s.run.model = Model::exact;
  return s;
}

Scene line(double Omega) { // 1-D, xi 0.5, mu/beta 0.4 (two stops below Omega 0.68)
  Scene s;
  s.system.xi_x = s.system.xi_y = 0.5;
  s.system.mu_s = s.system.mu_k = 0.4;
  s.forcing.x = AxisForcing::harmonic(1.0, Omega, 0.0);
  s.run.model = Model::exact;
  return s;
}

// The same two at light damping, where a transient lasts hundreds of periods (the case the
// continuation is for): the circle at xi 0.02 (its transient decays like exp(-0.01 t) along the
// orbit), the line at xi 0.05.
Scene circle_light(double Omega) {
  Scene s = circle(Omega);
  s.system.xi_x = s.system.xi_y = 0.02;
  return s;
}

// Lighter still: the march's periods per Omega grow like 1/xi, the continuation's cost does not
// (it never integrates a transient): the ratio against xi, for the circle.
Scene circle_xi_0_01(double Omega) {
  Scene s = circle(Omega);
  s.system.xi_x = s.system.xi_y = 0.01;
  return s;
}
Scene circle_xi_0_005(double Omega) {
  Scene s = circle(Omega);
  s.system.xi_x = s.system.xi_y = 0.005;
  return s;
}

Scene line_light(double Omega) {
  Scene s = line(Omega);
  s.system.xi_x = s.system.xi_y = 0.05;
  return s;
}

double dist(const State& a, const State& b) {
  double r = 0.0;
  for (int i = 0; i < 4; ++i) r += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(r);
}

struct March {
  double periods = 0.0;
  std::int64_t rhs = 0;
  bool ok = true;
};

// One period per solve() from the last end state: the residual |s(t) - s(t - T)| from two end
// states (no dense output: the 1-D solver samples at T/64, whose interpolation alone errs ~1e-9).
March march(const Scene& scene) {
  const double T = statistics_period(scene).value();
  March m;
  State s = scene.start;
  double residual = INFINITY;
  while (residual > target && m.periods < 2000) {
    Scene c = scene;
    c.start = s;
    c.run.duration = T;
    SolveOptions so;
    so.record_from = T * (1.0 - 1e-9);
    const Solution sol = solve(c, so);
    if (!sol.ok()) {
      m.ok = false;
      break;
    }
    m.rhs += sol.stats.rhs_calls;
    m.periods += 1;
    residual = dist(sol.samples.back().state, s);
    s = sol.samples.back().state;
  }
  m.ok = m.ok && residual <= target;
  return m;
}

void side_by_side(benchmark::State& st, Scene (*scene)(double)) {
  for (auto _ : st) {
    continuation::OrbitBranchOptions o;
    o.from = 0.1;
    o.to = 3.0;
    o.step = 2.9 / 200.0;
    const auto t0 = std::chrono::steady_clock::now();
    const auto b = continuation::continue_orbits(scene, o);
    const auto t1 = std::chrono::steady_clock::now();
    if (!b.complete) {
      st.SkipWithError(b.message.c_str());
      return;
    }
    March total;
    for (const auto& p : b.points) {
      const March m = march(scene(p.param));
      total.rhs += m.rhs;
      total.periods += m.periods;
      total.ok = total.ok && m.ok;
    }
    const auto t2 = std::chrono::steady_clock::now();
    const double cont_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double march_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    st.counters["points"] = static_cast<double>(b.points.size());
    st.counters["cont_ms"] = cont_ms;
    st.counters["march_ms"] = march_ms;
    st.counters["time_ratio"] = march_ms / cont_ms;
    st.counters["cont_rhs"] = static_cast<double>(b.rhs_calls);
    st.counters["march_rhs"] = static_cast<double>(total.rhs);
    st.counters["rhs_ratio"] = static_cast<double>(total.rhs) / static_cast<double>(b.rhs_calls);
    st.counters["march_periods"] = total.periods;
    st.counters["march_all_reached"] = total.ok ? 1.0 : 0.0;
  }
}

void BM_FrequencyResponse_Circle(benchmark::State& st) {
  side_by_side(st, circle);
}
void BM_FrequencyResponse_DenHartog(benchmark::State& st) {
  side_by_side(st, line);
}

void BM_FrequencyResponse_Circle_xi_0_02(benchmark::State& st) {
  side_by_side(st, circle_light);
}
void BM_FrequencyResponse_DenHartog_xi_0_05(benchmark::State& st) {
  side_by_side(st, line_light);
}

BENCHMARK(BM_FrequencyResponse_Circle)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrequencyResponse_DenHartog)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrequencyResponse_Circle_xi_0_02)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrequencyResponse_DenHartog_xi_0_05)->Iterations(1)->Unit(benchmark::kMillisecond);
void BM_FrequencyResponse_Circle_xi_0_01(benchmark::State& st) {
  side_by_side(st, circle_xi_0_01);
}
void BM_FrequencyResponse_Circle_xi_0_005(benchmark::State& st) {
  side_by_side(st, circle_xi_0_005);
}
BENCHMARK(BM_FrequencyResponse_Circle_xi_0_01)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrequencyResponse_Circle_xi_0_005)->Iterations(1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
