#!/usr/bin/env python3
"""ctest report_real: write the report from the real build folder's reproductions and check it.

    python3 report/tests/report_real.py --build BUILD --out DIR

Exit code 77 (ctest: skipped) when the build has no reproductions/*/results.json yet.
"""

import argparse
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import check_report  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True, type=Path)
    ap.add_argument("--out", required=True, type=Path)
    a = ap.parse_args()
    found = sorted((a.build / "reproductions").glob("*/results.json"))
    if not found:
        print(f"report_real: SKIP: no {a.build}/reproductions/*/results.json yet; "
              f"run the reproductions first (ctest --test-dir {a.build} -L reproduction)")
        return 77
    print("report_real: results from " + ", ".join(p.parent.name for p in found))
    r = subprocess.run([sys.executable, str(HERE.parent / "make_report.py"), "--build", str(a.build),
                        "--out", str(a.out), "--strict"])
    if r.returncode != 0:
        print("report_real: make_report.py --strict failed (see the problems above)")
        return 1
    errors = check_report.check_report(a.out, a.build)
    for e in errors:
        print(f"report_real: {e}")
    if errors:
        print(f"report_real: {len(errors)} problem(s) in {a.out}")
        return 1
    print(f"report_real: {a.out}/index.html is consistent with {a.build}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
