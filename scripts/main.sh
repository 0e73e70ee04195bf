#!/usr/bin/env bash
# The main job: install what is missing, build, run every reproduction, write the report.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
out=out
mkdir -p "$out"
if [ -x build/bin/reproduce_all ] || ls build/reproductions/fig* >/dev/null 2>&1; then
  ctest --test-dir build -L reproduction --output-on-failure -j2 || echo "some reproduction checks failed: see the report"
  [ -f report/make_report.py ] && python3 report/make_report.py --build build --out report/generated
else
  # Until the reproductions exist: run the example scenes.
  for s in examples/*.toml; do
    name=$(basename "$s" .toml)
    rm -rf "$out/$name"
    build/bin/coulomb2d run "$s" --out "$out/$name"
  done
fi
