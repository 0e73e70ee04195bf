#!/usr/bin/env bash
# The main job: install what is missing, build, run every reproduction (and the benchmark smoke
# grid, whose diagrams the report shows), write the report into report/generated/.
# The reproductions' own outputs (figures, results.json) land in build/reproductions/<figure>/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
status=0
ctest --test-dir build -L 'reproduction|benchmark' --output-on-failure -j2 || status=$?
python3 report/make_report.py --build build --out report/generated
echo "report: report/generated/index.html (Markdown twin: report/generated/README.md)"
if [ "$status" -ne 0 ]; then
  echo "some reproduction checks failed: the report lists them" >&2
fi
exit "$status"
