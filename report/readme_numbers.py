#!/usr/bin/env python3
"""Render the README's generated blocks from the reproductions' results.json files.

    python3 report/readme_numbers.py --build build --check   # exit 1 when README.md differs
    python3 report/readme_numbers.py --build build --write   # rewrite the blocks in place

A block sits between two marker lines in README.md:

    <!-- readme_numbers:begin NAME -->
    ... generated, never edited by hand ...
    <!-- readme_numbers:end NAME -->

Blocks (each from BUILD/reproductions/<figure>/results.json, the default runs that CI makes):
  figure-table         one row per claim of every reproduction: the paper's statement, what we
                       measured (the claim's own text, with its numbers), the verdict computed
                       from the checks it names, and how many checks that is;
  alpha-convergence    Xia's convergence in alpha per scene class (alpha_convergence);
  alpha-convergence-full  the same from the full study (alpha_convergence-full, label slow):
                       checked only when those results exist, else reported as not checked.

Only values that do not depend on the machine are rendered: no timings, and numbers below 1e-10
(round-off level, whose last digits differ between CPUs) as "≤ 1e-10". Standard library only.
Exit codes: 0 the blocks agree (or were written), 1 a block differs or a marker is missing,
2 bad command line, 77 no results.json at all (nothing to compare: the reproductions have not run).
"""

from __future__ import annotations

import argparse
import difflib
import json
import math
import re
import sys
from pathlib import Path

ORDER = ["fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "denhartog", "beyond_timeseries",
         "alpha_convergence"]
CLASSES = ["no stops", "stops, mu_s = mu_k", "stops, mu_s > mu_k"]
MODELS = [("xia", "per-component weight (Eqs. 25-26)"), ("xia-isotropic", "isotropic weight")]


def load(build: Path, name: str):
    p = build / "reproductions" / name / "results.json"
    if not p.is_file():
        return None
    return json.loads(re.sub(r"(?<![\w\"])-NaN\b", "NaN", p.read_text(encoding="utf-8")))


# Numbers at round-off level differ in their last digits between machines (glibc's libm picks
# FMA code paths by CPU): the README shows them as a bound, the report shows the values.
_TINY = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?e-(\d+)\b")


def robust(text: str) -> str:
    return _TINY.sub(lambda m: "≤ 1e-10" if int(m.group(1)) > 10 else m.group(0), text)


def cell(s) -> str:
    return robust(str(s)).replace("|", "\\|").replace("\n", " ").strip()


def g(v, digits=2) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    return re.sub(r"e([+-])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2),
                  f"{v:.{digits}g}")


def figure_table(results: dict) -> str:
    lines = ["| reproduction | claim | the paper | measured | verdict (from its checks) |",
             "|---|---|---|---|---|"]
    for name in ORDER:
        r = results.get(name)
        if not r:
            continue
        for c in r.get("claims", []):
            checks = c.get("checks", [])
            failed = c.get("failed_checks", [])
            verdict = c.get("verdict", "?")
            if verdict == "documented discrepancy":
                verdict = "**documented discrepancy**"
            elif verdict == "fail":
                verdict = "**fail**: " + ", ".join(failed)
            lines.append(f"| {name} | {cell(c.get('claim'))} | {cell(c.get('paper'))} | "
                         f"{cell(c.get('ours'))} | {verdict} ({len(checks)} checks) |")
    pins = sum(len(r.get("regression_pins", [])) for r in results.values() if r)
    moved = sum(1 for r in results.values() if r for p in r.get("regression_pins", [])
                if p.get("status") != "held")
    checks = sum(len(r.get("checks", [])) for r in results.values() if r)
    failed = sum(int(r.get("failed", 0)) for r in results.values() if r)
    lines.append("")
    lines.append(f"{checks} checks, {failed} failed; {pins} regression pins (the program's own "
                 f"earlier output, deciding no verdict), {moved} moved.")
    return "\n".join(lines)


def alpha_block(r: dict, label: str) -> str:
    fits = r.get("convergence", {}).get("fits", [])
    points = r.get("convergence", {}).get("points", [])
    alphas = sorted({p["alpha"] for p in points})
    if not fits:
        return "(no fits in the results)"
    lines = [f"Integrator-converged points only ({label}: alpha {g(alphas[0])} … {g(alphas[-1])}; "
             f"error = max(|Δmax|x||, |Δmax|y||) of the steady orbit against the exact event "
             f"solver; rate = fitted slope of log error against log alpha from alpha 1e2 on, "
             f"± its standard error; last decade's ratio = error at the largest resolved alpha over the "
             f"error a decade below (about 1: levelled off); steps where it grows = by more than "
             f"10 % between resolved points from 1e2 on).",
             "",
             "| scene class | weight | scenes | rate from 1e2 | error at 1e3 | last decade's "
             "ratio (ending at alpha) | steps where it grows | points converged |",
             "|---|---|---|---|---|---|---|---|"]
    for cls in CLASSES:
        for model, mname in MODELS:
            rows = [f for f in fits if f["class"] == cls and f["model"] == model]
            if not rows:
                continue
            slopes = [f"{g(f['slope'], 2)} ± {g(f['slope_stderr'], 1)}" for f in rows]
            e3 = [f["err_at_1e3"] for f in rows if f.get("err_at_1e3") is not None]
            ratios = [f"{g(f.get('last_decade_ratio'), 2)} ({g(f.get('last_decade_top_alpha'), 1)})"
                      for f in rows]
            rises = [f"{f.get('rises_over_10_percent', '—')}/{f.get('steps', '—')}" for f in rows]
            conv = sum(f["converged_points"] for f in rows)
            tot = sum(f["points"] for f in rows)
            e3s = f"{g(min(e3))} … {g(max(e3))}" if e3 else "—"
            lines.append(f"| {cls} | {mname} | {len(rows)} | {'; '.join(slopes)} | {e3s} | "
                         f"{'; '.join(ratios)} | {'; '.join(rises)} | {conv}/{tot} |")
    claims = r.get("claims", [])
    if claims:
        lines.append("")
        for c in claims:
            lines.append(f"* {cell(c.get('claim'))}: **{c.get('verdict')}** — {cell(c.get('ours'))}")
    return "\n".join(lines)


def render(build: Path) -> tuple[dict, list[str]]:
    """The blocks that can be rendered, and the names of those that cannot (no results)."""
    results = {n: load(build, n) for n in ORDER}
    blocks, missing = {}, []
    if any(results.values()):
        blocks["figure-table"] = figure_table(results)
    else:
        missing.append("figure-table")
    if results.get("alpha_convergence"):
        blocks["alpha-convergence"] = alpha_block(results["alpha_convergence"], "default run")
    else:
        missing.append("alpha-convergence")
    full = load(build, "alpha_convergence-full")
    if full:
        blocks["alpha-convergence-full"] = alpha_block(full, "full study")
    else:
        missing.append("alpha-convergence-full")
    return blocks, missing


def marker(kind: str, name: str) -> str:
    return f"<!-- readme_numbers:{kind} {name} -->"


def splice(text: str, name: str, body: str) -> str | None:
    b, e = marker("begin", name), marker("end", name)
    i, j = text.find(b), text.find(e)
    if i < 0 or j < i:
        return None
    return text[: i + len(b)] + "\n" + body.rstrip("\n") + "\n" + text[j:]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", required=True, type=Path, help="the CMake build folder")
    ap.add_argument("--readme", type=Path, default=Path(__file__).resolve().parent.parent / "README.md")
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true", help="exit 1 when a block differs")
    mode.add_argument("--write", action="store_true", help="rewrite the blocks in README.md")
    mode.add_argument("--print", action="store_true", help="print the blocks")
    a = ap.parse_args(argv)
    blocks, missing = render(a.build)
    if not blocks:
        print(f"readme_numbers: no results.json under {a.build}/reproductions: nothing to compare "
              f"(run the reproductions first)", file=sys.stderr)
        return 77
    if a.print:
        for name, body in blocks.items():
            print(f"{marker('begin', name)}\n{body}\n{marker('end', name)}\n")
        return 0
    try:
        text = a.readme.read_text(encoding="utf-8")
    except OSError as e:
        print(f"readme_numbers: cannot read {a.readme}: {e}", file=sys.stderr)
        return 1
    new, problems, checked = text, [], []
    for name, body in blocks.items():
        spliced = splice(new, name, body)
        if spliced is None:
            problems.append(f"{a.readme}: no '{marker('begin', name)}' ... "
                            f"'{marker('end', name)}' markers")
            continue
        new = spliced
        checked.append(name)
    if a.write:
        if new != text:
            a.readme.write_text(new, encoding="utf-8")
        for p in problems:
            print(f"readme_numbers: {p}", file=sys.stderr)
        print(f"readme_numbers: wrote {len(checked)} block(s) into {a.readme}"
              + (f"; not written (no results): {', '.join(missing)}" if missing else ""))
        return 1 if problems else 0
    if new != text:
        diff = difflib.unified_diff(text.splitlines(), new.splitlines(), str(a.readme),
                                    "generated from the results", lineterm="")
        problems.append("the generated blocks differ from the current results "
                        "(python3 report/readme_numbers.py --build BUILD --write):\n"
                        + "\n".join(diff))
    for p in problems:
        print(f"readme_numbers: {p}", file=sys.stderr)
    print(f"readme_numbers: {len(checked)} block(s) checked, {len(problems)} problem(s); not "
          f"checked (no results): {', '.join(missing) if missing else 'none'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
