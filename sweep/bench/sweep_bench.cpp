// Speed of the parameter-space tools (issue 16, "Speed"): Google Benchmark.
//   BM_Sweep400/threads:N  a 400-point sweep (2-D elliptic forcing, exact model, 40 periods: the
//                          grid of the elliptic regime map, 20 x 20) into its CSV/JSON-lines files
//                          on N threads; the ratio N=1 / N=2 is the threads' speed-up;
//   BM_Point/<class>       one 1-D map point (scene read, run, summary) of the non-stop and the
//                          stick-slip class: 1 / time = points per second per core;
//   BM_RegimeMap200        the 200 x 200 1-D regime map (Omega 0.1 ... 3, mu/beta 0 ... 1.2,
//                          refine 1e-9) on all cores, once.
// Run: build/bin/sweep_bench --benchmark_filter=Sweep400 --benchmark_repetitions=3
//      --benchmark_enable_random_interleaving=true   (docs/sweeps.md, "Speed").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "coulomb2d/sweep/point.hpp"
#include "coulomb2d/sweep/regime_map.hpp"
#include "coulomb2d/sweep/run_sweep.hpp"

namespace fs = std::filesystem;
using namespace coulomb2d::sweep;

namespace {

const fs::path& scratch() {
  static const fs::path dir = [] {
    std::random_device rd;
    fs::path d = fs::temp_directory_path() / ("coulomb2d_sweep_bench_" + std::to_string(rd()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The sweeps are the examples' (examples/sweeps/), so that the benchmark runs what users run.
const fs::path examples = fs::path(COULOMB2D_SOURCE_DIR) / "examples" / "sweeps";

void BM_Sweep400(benchmark::State& st) {
  const Sweep s = read_sweep(examples / "elliptic_400.toml");
  SweepJob job;
  job.stem = scratch() / "sweep400";
  job.mode = OpenMode::overwrite;
  job.threads = static_cast<unsigned>(st.range(0));
  std::size_t points = 0;
  for (auto _ : st) {
    const SweepReport r = run_sweep(s, job);
    points += r.computed;
    if (!r.all_finished()) st.SkipWithError("a point did not finish");
  }
  st.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep400)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_Point(benchmark::State& st, double Omega, double r) {
  const Sweep m = read_sweep(examples / "denhartog_map_200.toml");
  const std::vector<double> v{Omega, r};
  const PointResult p = evaluate(m, v);
  st.SetLabel("regime " + regime_name(regime(p)));
  for (auto _ : st) benchmark::DoNotOptimize(evaluate(m, v));
  st.counters["points_per_s_per_core"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Point, non_stop, 1.5, 0.3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Point, stick_slip, 0.5, 0.6)->Unit(benchmark::kMillisecond);

void BM_RegimeMap200(benchmark::State& st) {
  const Sweep m = read_sweep(examples / "denhartog_map_200.toml");
  for (auto _ : st) {
    const RegimeMap map = compute_map(m, *m.map, 0);
    st.counters["grid_points"] = static_cast<double>(map.grid.size());
    st.counters["boundary_points"] = static_cast<double>(map.boundary.size());
    st.counters["refinement_runs"] = static_cast<double>(map.refinement_runs);
  }
}
BENCHMARK(BM_RegimeMap200)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

} // namespace

BENCHMARK_MAIN();
