#!/usr/bin/env bash
# Configures and builds the Release tree in build/ (2 parallel jobs: the machine has 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release
