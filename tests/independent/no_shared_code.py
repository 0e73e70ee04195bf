#!/usr/bin/env python3
"""The independent reference shares no code with the solver library (tests/independent/lib).

Two checks, both of which fail on a single offending line or symbol:
  1. link level: `nm -C` of the library archive lists no symbol, defined or undefined, in the
     namespace coulomb2d:: outside coulomb2d::independent:: (a call of Forcing::value, solve,
     exact::Recorder, ... would be an undefined symbol there);
  2. source level (inline code leaves no symbol): the library's sources include no project header
     but coulomb2d/scene.hpp (the Scene as plain data) and their own, and use none of the inline
     helpers that scene.hpp brings along (Vec2 and its norm/dot/cross/rotated, position,
     velocity, make_state) nor the forcing's evaluators (value/rate/operator() of AxisForcing or
     Forcing, which only nm could see).
Usage: no_shared_code.py LIBRARY_ARCHIVE SOURCE_DIR
"""
import pathlib
import re
import subprocess
import sys


def symbols(archive):
    out = subprocess.run(["nm", "-C", archive], check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        m = re.match(r"^[0-9a-fA-F]*\s+([A-Za-z])\s+(.+)$", line)
        if m:
            yield m.group(2)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def main():
    archive, source_dir = sys.argv[1], pathlib.Path(sys.argv[2])
    problems = []
    for sym in symbols(archive):
        if sym.startswith("coulomb2d::") and not sym.startswith("coulomb2d::independent::"):
            problems.append(f"{archive}: symbol of the solver: {sym}")
    allowed_includes = {"coulomb2d/scene.hpp", "coulomb2d/independent/reference.hpp"}
    helpers = r"(?<![\w.:>])(Vec2|norm|dot|cross|rotated|position|velocity|make_state|input_force|solve\w*)\s*[({]"
    evaluators = (r"\bforcing\s*\.\s*(?:(?:x|y)\s*\.\s*)?"
                  r"(value|rate|max_frequency|amplitude_bound|frequencies|next_breakpoint)\s*\("
                  r"|\bforcing\s*\.\s*(x|y)\s*\(")
    files = sorted(p for p in source_dir.rglob("*") if p.suffix in {".cpp", ".hpp"})
    if not files:
        problems.append(f"{source_dir}: no sources found")
    for path in files:
        text = path.read_text()
        for inc in re.findall(r'#include\s+"([^"]+)"', text):
            if inc.startswith("coulomb2d/") and inc not in allowed_includes:
                problems.append(f"{path}: includes the project header {inc}")
        code = strip_comments(text)
        for m in re.finditer(helpers, code):
            problems.append(f"{path}: uses the solver's inline helper {m.group(1)}")
        for m in re.finditer(evaluators, code):
            problems.append(f"{path}: evaluates the solver's forcing: {m.group(0)}")
        for m in re.finditer(r"\bcoulomb2d::(?!independent\b)(\w+)", code):
            if m.group(1) not in {"Scene", "System", "Forcing", "AxisForcing", "Harmonic", "State"}:
                problems.append(f"{path}: uses coulomb2d::{m.group(1)}")
    for p in problems:
        print(p)
    print(f"no_shared_code: {len(files)} source files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
