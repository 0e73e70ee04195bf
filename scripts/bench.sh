#!/bin/sh
# The full work-precision run (issue 6): builds work_precision in BUILD (default build), runs the
# full grid (every scene, method, alpha and tolerance; 3 repetitions in random order across the
# cases, the minimum reported) into
# BUILD/bench/benchmark.json, then bench/plot.py writes the diagrams, choose.md/choose.json and
# floors.md/floors.json into BUILD/bench/. Extra arguments go to work_precision (e.g.
# --benchmark_filter=scene:circle). Takes about 8 minutes (717 cases, 3 repetitions) on 2 shared cores.
set -eu
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" --target work_precision -j"$(nproc)"
mkdir -p "$BUILD/bench"
"$BUILD/bench/work_precision" --grid=full --benchmark_out="$BUILD/bench/benchmark.json" \
  --benchmark_out_format=json "$@" | tee "$BUILD/bench/benchmark.txt"
python3 bench/plot.py "$BUILD/bench/benchmark.json" --out "$BUILD/bench"
