// The orbit solver against marching (issue 15, "Speed"): on two lightly damped scenes of the exact
// law, the cost of the periodic orbit to residual 1e-10 (periodic_orbit: a 3-period march, then
// Newton on P(s) - s) against marching from rest until steady_residual = |s(t) - s(t - T)| is
// 1e-10, both at the same integration tolerance (rtol 1e-11, atol rtol/100). Both are run in each
// iteration, side by side, and the ratios are counters of the same row:
//   orbit_ms, march_ms, time_ratio = march/orbit; orbit_rhs, march_rhs, rhs_ratio;
//   orbit_residual, march_residual, march_periods, |s*_orbit - s_march| at the window start, and
//   the orbit's spectral radius rho (a march's transient decays like rho^n: it sets march_periods).
// Scenes: the rotating-force circle (beta 0.5, Omega 0.2, mu 0.4, xi 0.02) and the stick-slip
// orbit of Fig. 6's forcing (beta 0.5, Omega 0.2, phi_y = pi/4, mu 0.4) with xi 0.05.
// Run: build/bench/orbits_bench --benchmark_filter=. (Iterations(1): a march takes seconds).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/scene.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

namespace {

using namespace coulomb2d;
constexpr double pi = std::numbers::pi;
constexpr double rtol = 1e-11, target = 1e-10;

Scene scene_of(double xi, double phi_y, double Omega = 0.2) {
  Scene s;
  s.system.xi_x = xi;
  s.system.xi_y = xi;
  s.system.mu_s = 0.4;
  s.system.mu_k = 0.4;
  s.forcing.x = AxisForcing::harmonic(0.5, Omega, 0.0);
  s.forcing.y = AxisForcing::harmonic(0.5, Omega, phi_y);
  s.run.model = Model::exact;
  s.run.rtol = rtol;
  return s;
}

double dist(const State& a, const State& b) {
  double r = 0.0;
  for (int i = 0; i < 4; ++i) r += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(r);
}

struct March {
  double residual = INFINITY, periods = 0.0;
  std::int64_t rhs = 0;
  State state{};
  bool ok = true;
};

// From rest, chunks of `chunk` periods until the last period's |s(t) - s(t - T)| <= target; at
// most 2000 periods. A chunk is two solve() runs, chunk - 1 periods and then one, each from the
// last end state (whole periods: the forcing phase is the same at each start), and the residual
// is the difference of the two end states: no dense output enters it (the 1-D solver's samples at
// T/64 interpolate to ~1e-10 only, which held a march near a flip above the target for good).
March march(const Scene& scene, double T, int chunk) {
  March m;
  State s = scene.start;
  const auto run = [&](double periods) {
    Scene c = scene;
    c.start = s;
    c.run.duration = periods * T;
    SolveOptions so;
    so.record_from = periods * T * (1.0 - 1e-9); // the end state only
    const Solution sol = solve(c, so);
    if (!sol.ok() || sol.samples.empty()) return false;
    m.rhs += sol.stats.rhs_calls;
    m.periods += periods;
    s = sol.samples.back().state;
    return true;
  };
  while (m.residual > target && m.periods < 2000) {
    if (chunk > 1 && !run(chunk - 1)) {
      m.ok = false;
      break;
    }
    const State before = s;
    if (!run(1)) {
      m.ok = false;
      break;
    }
    m.residual = dist(s, before);
  }
  m.state = s;
  return m;
}

void side_by_side(benchmark::State& st, const Scene& scene, int chunk, bool probes = true) {
  const double T = statistics_period(scene).value();
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    orbits::OrbitOptions o;
    o.residual_tolerance = target;
    o.samples = false;
    if (!probes) o.transverse_sizes = {}; // a line orbit's 2-D probes not asked
    const orbits::PeriodicOrbit orb = orbits::periodic_orbit(scene, o);
    const auto t1 = std::chrono::steady_clock::now();
    const March m = march(scene, T, chunk);
    const auto t2 = std::chrono::steady_clock::now();
    if (!orb.converged || !m.ok || m.residual > target) {
      st.SkipWithError(orb.converged ? ("the march did not reach 1e-10 in 2000 periods (residual " +
                                        std::to_string(m.residual) + ")")
                                           .c_str()
                                     : orb.message.c_str());
      return;
    }
    const double orbit_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double march_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    st.counters["orbit_ms"] = orbit_ms;
    st.counters["march_ms"] = march_ms;
    st.counters["time_ratio"] = march_ms / orbit_ms;
    st.counters["orbit_rhs"] = static_cast<double>(orb.stats.rhs_calls);
    st.counters["march_rhs"] = static_cast<double>(m.rhs);
    st.counters["rhs_ratio"] = static_cast<double>(m.rhs) /
                               static_cast<double>(std::max<std::int64_t>(1, orb.stats.rhs_calls));
    st.counters["orbit_residual"] = orb.residual;
    st.counters["march_residual"] = m.residual;
    st.counters["march_periods"] = m.periods;
    st.counters["orbit_periods"] = orb.stats.periods_integrated;
    st.counters["fixed_point_vs_march"] = dist(orb.fixed_point, m.state);
    st.counters["stops_per_period"] = orb.stops_per_period;
    st.counters["spectral_radius"] = orb.spectral_radius; // the transient decays like rho^n
  }
}

} // namespace

// chunk 1: the march stops at the first period that meets 1e-10, but each restart costs the event
// solver's start (measured ~40 % more rhs per period on the circle); chunk 5: fewer restarts, up to
// 4 periods past the first that meets it. Both rows are given; neither is tuned.
BENCHMARK_CAPTURE(side_by_side, circle_xi_0_02_chunk_1, scene_of(0.02, -0.5 * pi), 1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, circle_xi_0_02_chunk_5, scene_of(0.02, -0.5 * pi), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, stick_slip_xi_0_05_chunk_1, scene_of(0.05, 0.25 * pi), 1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, stick_slip_xi_0_05_chunk_5, scene_of(0.05, 0.25 * pi), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The circle at xi 0.02 over Omega: the march needs ~ln(1e10)/(-ln rho) periods (rho the
// spectral radius, ~exp(-xi T/2) along the orbit), the orbit solver a fixed number (3 marching,
// 3-4 Newton maps, 1 description): the ratio grows with the number of periods a transient lasts.
BENCHMARK_CAPTURE(side_by_side, circle_xi_0_02_Omega_0_5_chunk_5, scene_of(0.02, -0.5 * pi, 0.5), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, circle_xi_0_02_Omega_1_chunk_5, scene_of(0.02, -0.5 * pi, 1.0), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, circle_xi_0_02_Omega_2_chunk_5, scene_of(0.02, -0.5 * pi, 2.0), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// The slowest stick-slip transient found on a 540-point orbit sweep at xi 0.05 (Omega 0.1 ... 1.2,
// mu_k 0.15 ... 0.35, mu_s 0.45, 0.6, phi_y 0.3 ... 1.3; Fig. 6's beta 0.5): Omega 0.1, mu_k
// 0.25, mu_s 0.6, phi_y 0.3, spectral radius 0.738 (two full stops per period collapse the state:
// on every other stick-slip point it was below 0.70).
Scene slow_stick_slip() {
  Scene s = scene_of(0.05, 0.3, 0.1);
  s.system.mu_k = 0.25;
  s.system.mu_s = 0.6;
  return s;
}
BENCHMARK_CAPTURE(side_by_side, stick_slip_slowest_xi_0_05_chunk_5, slow_stick_slip(), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// A 1-D two-stop orbit near its flip (beta 1 along x, xi 0.05, mu_k 0.3, mu_s 0.6): on a 51-point
// orbit sweep over Omega 0.3 ... 0.8 the in-line multiplier of P rises to +1 near Omega 0.534 (the
// half-period map's multiplier passes -1, as in Shaw's case, docs/orbits.md): 0.84 at Omega 0.50,
// 0.940 at 0.52, 0.970 at 0.525, 0.993 at 0.53. The march (the 1-D closed-form solver) needs
// ~ln(1e10)/(-ln rho) periods, the orbit solver a number that grows only with Newton's
// iterations; its cost includes the transverse probes (eight 2-D flows: the line orbit's
// directional information, docs/orbits.md) unless said.
Scene near_flip_1d(double Omega = 0.52) {
  Scene s;
  s.system.xi_x = s.system.xi_y = 0.05;
  s.system.mu_k = 0.3;
  s.system.mu_s = 0.6;
  s.forcing.x = AxisForcing::harmonic(1.0, Omega, 0.0);
  s.run.model = Model::exact;
  s.run.rtol = rtol;
  return s;
}
BENCHMARK_CAPTURE(side_by_side, stick_slip_1d_near_flip_xi_0_05_chunk_5, near_flip_1d(), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// Without the transverse probes (OrbitOptions::transverse_sizes empty): the in-line orbit and its
// in-line multipliers only, what the 1-D scene itself asks; at Omega 0.50, 0.52 and 0.525.
BENCHMARK_CAPTURE(side_by_side, stick_slip_1d_near_flip_xi_0_05_no_probes_chunk_5, near_flip_1d(),
                  5, false)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, stick_slip_1d_Omega_0_50_xi_0_05_no_probes_chunk_5,
                  near_flip_1d(0.50), 5, false)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, stick_slip_1d_Omega_0_525_xi_0_05_no_probes_chunk_5,
                  near_flip_1d(0.525), 5, false)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(side_by_side, stick_slip_1d_Omega_0_525_xi_0_05_chunk_5, near_flip_1d(0.525), 5)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
