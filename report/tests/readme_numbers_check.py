#!/usr/bin/env python3
"""Negative cases for report/readme_numbers.py: a README whose generated block was edited by
hand, a block without its markers and a build without results must each be caught; a block
written by --write must pass --check. Prints one line per case; exit 1 when a case misbehaves."""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

TOOL = Path(__file__).resolve().parent.parent / "readme_numbers.py"


def run(build: Path, readme: Path, *mode: str) -> int:
    return subprocess.run([sys.executable, str(TOOL), "--build", str(build), "--readme",
                           str(readme), *mode], capture_output=True, text=True).returncode


def main() -> int:
    bad = 0
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        build = d / "build"
        (build / "reproductions" / "fig6").mkdir(parents=True)
        results = {"figure": "fig6", "failed": 0, "checks": [{"name": "a", "verdict": "pass"}],
                   "regression_pins": [],
                   "claims": [{"claim": "Two stops per cycle", "paper": "2",
                               "ours": "exact 2, residual 0.0330 and 4.4e-13",
                               "verdict": "reproduced", "checks": [{"name": "a"}],
                               "failed_checks": []}]}
        (build / "reproductions" / "fig6" / "results.json").write_text(json.dumps(results))
        readme = d / "README.md"
        readme.write_text("intro\n<!-- readme_numbers:begin figure-table -->\nold\n"
                          "<!-- readme_numbers:end figure-table -->\nrest\n")

        def expect(what, got, want):
            nonlocal bad
            ok = got == want
            bad += 0 if ok else 1
            print(f"{'ok  ' if ok else 'FAIL'} {what}: exit {got} (expected {want})")

        expect("stale block", run(build, readme, "--check"), 1)
        expect("--write", run(build, readme, "--write"), 0)
        text = readme.read_text()
        expect("written block", run(build, readme, "--check"), 0)
        expect("round-off numbers shown as a bound", 0 if "≤ 1e-10" in text and "4.4e-13" not in text else 1, 0)
        readme.write_text(text.replace("0.0330", "0.0331"))
        expect("a number edited by hand", run(build, readme, "--check"), 1)
        readme.write_text(text.replace("<!-- readme_numbers:end figure-table -->", ""))
        expect("a missing marker", run(build, readme, "--check"), 1)
        expect("no results at all", run(d / "empty", readme, "--check"), 77)
    print(f"readme_numbers_check: {7 - bad} of 7 cases as expected")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
