#!/usr/bin/env bash
# The test command: install what is missing, build, run every test that CI runs.
# Labels left out here (run them by hand): slow, stress, fuzz, browser, peer.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
ctest --test-dir build --output-on-failure -j2 -LE 'slow|stress|fuzz|browser|peer'
