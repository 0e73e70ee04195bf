#!/usr/bin/env bash
# The long fuzz run of the stress label (fuzz/stress.cmake): builds the libFuzzer targets in their
# own clang build folder, then runs scene_fuzz and series_fuzz, one worker each, for the given
# seconds. Fails when either finds a crash, a sanitizer report, a leak, a timeout or a broken
# invariant (the input is then in ARTIFACTS/: add it to tests/scene/invalid with a manifest line,
# docs/scene-files.md "Fuzzing the parser").
# Usage: run_long.sh SOURCE_DIR WORK_DIR SCENE_SECONDS SERIES_SECONDS
set -euo pipefail
src=$1 work=$2 scene_s=$3 series_s=$4
mkdir -p "$work/artifacts" "$work/scene-corpus" "$work/series-corpus"
rm -f "$work/artifacts"/* # this run's findings only (the corpora are kept)
build=$work/build
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$src" -B "$build" -DCOULOMB2D_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$work/configure.log"
fi
cmake --build "$build" --target scene_fuzz series_fuzz -j2 >"$work/build.log"
status=0
run() { # name seconds corpus [options and seed folders...]; prints libFuzzer's closing count
  local name=$1 seconds=$2 corpus=$3
  shift 3
  echo "$name: $seconds s, one worker"
  # The corpus folder comes first: libFuzzer writes the inputs it finds into the first folder
  # only, and the others (the source tree's seeds) must stay untouched.
  if ! "$build/fuzz/$name" -max_total_time="$seconds" -timeout=10 -max_len=4096 \
    -artifact_prefix="$work/artifacts/" -print_final_stats=1 "$corpus" "$@" \
    >"$work/$name.log" 2>&1; then
    status=1
    echo "$name FOUND A FAILURE: see $work/$name.log and $work/artifacts/" >&2
    grep -E "ERROR|runtime error|broken invariant|Test unit written" "$work/$name.log" >&2 || true
  fi
  grep -E "^Done [0-9]+ runs" "$work/$name.log" || true
}
run scene_fuzz "$scene_s" "$work/scene-corpus" -dict="$src/fuzz/scene.dict" "$src/tests/scene/invalid"
run series_fuzz "$series_s" "$work/series-corpus" "$src/fuzz/series_seeds" "$src/tests/scene/data"
[ "$status" -eq 0 ] || ls "$work/artifacts"
exit $status
