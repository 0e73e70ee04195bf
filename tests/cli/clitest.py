"""The small harness of the command-line tests (standard library only): checks that print
`ok`/`FAIL`/`skip` lines and a closing `N passed, M failed, K skipped` line, where a skipped case is
counted and says why; running the command with a timeout; scene files in a temporary folder."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile


class Checks:
    def __init__(self):
        self.passed = self.failed = self.skipped = 0

    def check(self, label: str, cond: bool, detail: str = "") -> bool:
        cond = bool(cond)
        if cond:
            self.passed += 1
        else:
            self.failed += 1
        print(("ok    " if cond else "FAIL  ") + label + ("" if cond or not detail else f"  [{detail}]"),
              flush=True)
        return cond

    def skip(self, label: str, why: str):
        self.skipped += 1
        print(f"skip  {label}  [{why}]", flush=True)

    def finish(self) -> int:
        print(f"{self.passed} passed, {self.failed} failed, {self.skipped} skipped", flush=True)
        return 1 if self.failed else 0


def run(exe: str, args: list, timeout: float = 120, cwd=None):
    """(exit code, stdout, stderr); exit code None on a timeout."""
    try:
        r = subprocess.run([exe, *args], capture_output=True, timeout=timeout, cwd=cwd,
                           stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return None, "", f"timed out after {timeout} s"
    return (r.returncode, r.stdout.decode("utf-8", "replace"), r.stderr.decode("utf-8", "replace"))


def json_objects(stdout: str) -> list:
    """The JSON objects on stdout: the whole of it, or any line of it."""
    found = []
    for text in [stdout, *stdout.splitlines()]:
        try:
            v = json.loads(text)
        except ValueError:
            continue
        if isinstance(v, dict):
            found.append(v)
    return found


def one_json_object(stdout: str):
    """stdout parsed as exactly one JSON object (None when it is anything else)."""
    try:
        v = json.loads(stdout)
    except ValueError:
        return None
    return v if isinstance(v, dict) and stdout.strip().count("\n") == 0 else None


def temp_folder(prefix: str) -> str:
    return tempfile.mkdtemp(prefix=prefix)


def write(path, text: str):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def exe_arg(doc: str) -> str:
    if len(sys.argv) < 2:
        sys.exit(doc)
    exe = os.path.abspath(sys.argv[1])
    if not os.access(exe, os.X_OK):
        sys.exit(f"{exe} is not an executable")
    return exe


# Fig. 6 of the paper, short: mu_s = mu_k = 0.4, beta 0.5, Omega 0.2, xi 1, phi_y = pi/4.
FIG6 = """title = "Fig. 6"
[system]
xi = 1.0
mu_s = 0.4
mu_k = 0.4
[forcing.x]
beta = 0.5
Omega = 0.2
phi = 0.0
[forcing.y]
beta = 0.5
Omega = 0.2
phi = 0.7853981633974483
[run]
model = "MODEL"
alpha = 1000.0
periods = PERIODS
"""


def fig6(model: str = "exact", periods: float = 4, extra: str = "") -> str:
    return FIG6.replace("MODEL", model).replace("PERIODS", repr(periods)) + extra
