#!/usr/bin/env bash
# The test command: install what is missing, build, run every test that CI runs, then the unit
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer (CMakePresets.json "asan").
# The default set includes the labels `package` (cmake --install into a temporary prefix, build
# and run examples/cpp against it, import the installed Python module) and `python` (pytest of
# the module). Labels left out here (run them by hand): slow, stress, fuzz, browser, peer, mutation.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
ctest --test-dir build --output-on-failure -j2 -LE 'slow|stress|fuzz|browser|peer|mutation'
cmake --preset asan >/dev/null
cmake --build --preset asan --target solver_tests scene_tests exact_tests reference_tests \
  extremes_tests forcing_tests agreement_tests outputs_tests independent_tests sweep_tests \
  recording_tests
ctest --preset asan -L unit -j2
