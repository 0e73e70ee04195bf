#!/usr/bin/env python3
"""Which reproduction claims fail under each deliberate physics bug.

    python3 reproductions/tools/claims_under_mutation.py [--work DIR] [--only ID,ID] [--extra]

Reads the mutants of tests/mutation/mutants.json (id, file, exact original text, replacement;
see tests/mutation/mutate.py, which runs the whole CI test set on them), plus with --extra the
ones below that the reproductions' brief names and the list does not have (stops 1e-6 late).
Each mutant is applied to a copy of the tree (WORK/src, synced from this checkout), the
reproduction executables are rebuilt incrementally in WORK/build and run (default runs, not
--full) into WORK/out/<mutant>/<figure>; then the failing claims and checks are read from their
results.json. The baseline (no mutant) runs first: a claim failing there cannot catch anything.
Prints a Markdown table (mutant, what it breaks, claims failed, checks failed) and writes
WORK/claims_under_mutation.json. Exit 0 when every mutant fails at least one claim, else 1;
2 when a mutant no longer applies (its original text moved) or does not build.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIGURES = ["fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "denhartog", "beyond_timeseries",
           "alpha_convergence"]

# Mutants the brief asks for that tests/mutation/mutants.json has only in a stronger form.
EXTRA = [
    {"id": "event-stop-late-1e-6", "breaks": "extrapolated (turning) stops 1e-6 late",
     "file": "solver/src/exact_event.cpp",
     "original": "    t += stop.tau;\n    x = make_state(stop.q_stop, {});",
     "replacement": "    t += stop.tau + 1e-6;\n    x = make_state(stop.q_stop, {});"},
    {"id": "event-root-stop-late-1e-6", "breaks": "stops located by the root (straight stops) 1e-6 late",
     "file": "solver/src/exact_event.cpp",
     "original": "          t_stop = t + tau;", "replacement": "          t_stop = t + tau + 1e-6;"},
]


def edits_of(m):
    return m.get("edits") or [{k: m[k] for k in ("file", "original", "replacement")}]


def sync(src: pathlib.Path):
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, check=True,
                           capture_output=True, text=True).stdout.split("\n")
    for f in files:
        if not f or not (ROOT / f).is_file():
            continue
        d = src / f
        if d.is_file() and d.read_bytes() == (ROOT / f).read_bytes():
            continue
        d.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / f, d)


def build(src: pathlib.Path, bld: pathlib.Path) -> bool:
    if not (bld / "CMakeCache.txt").is_file():
        subprocess.run(["cmake", "-S", str(src), "-B", str(bld), "-DCMAKE_BUILD_TYPE=Release",
                        "-DCOULOMB2D_WERROR=OFF"], check=True, capture_output=True)
    r = subprocess.run(["cmake", "--build", str(bld), "-j2", "--target", *FIGURES],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-3000:] + r.stderr[-3000:])
    return r.returncode == 0


def run_all(bld: pathlib.Path, out: pathlib.Path) -> dict:
    res = {}
    for f in FIGURES:
        o = out / f
        if o.exists():
            shutil.rmtree(o)
        o.parent.mkdir(parents=True, exist_ok=True)  # --out refuses a missing parent folder
        r = subprocess.run([str(bld / "bin" / f), "--out", str(o)], capture_output=True,
                           text=True, timeout=1800)
        p = o / "results.json"
        if not p.is_file():
            res[f] = {"crashed": True, "claims": [], "checks": [],
                      "why": (r.stderr or r.stdout)[-400:]}
            continue
        j = json.loads(p.read_text())
        res[f] = {"claims": [c["claim"] for c in j.get("claims", []) if c.get("verdict") == "fail"],
                  "checks": [c["name"] for c in j.get("checks", []) if c.get("verdict") != "pass"],
                  "pins": [p["name"] for p in j.get("regression_pins", []) if p.get("status") != "held"]}
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--work", default=str(ROOT / "build-claims-mutation"))
    ap.add_argument("--only", default="")
    ap.add_argument("--extra", action="store_true", help="also the mutants listed in this script")
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    src, bld, out = work / "src", work / "build", work / "out"
    listing = ROOT / "tests/mutation/mutants.json"
    if not listing.is_file():
        print(f"claims_under_mutation: {listing} not found (tests/mutation, the mutation-testing "
              f"folder, is not in this checkout)", file=sys.stderr)
        return 2
    mutants = json.loads(listing.read_text())
    mutants = mutants["mutants"] if isinstance(mutants, dict) else mutants
    if a.extra:
        mutants = mutants + EXTRA
    if a.only:
        keep = set(a.only.split(","))
        mutants = [m for m in mutants if m["id"] in keep]
    sync(src)
    if not build(src, bld):
        print("the unmutated tree does not build", file=sys.stderr)
        return 2
    base = run_all(bld, out / "baseline")
    broken = {f: r.get("why", "") for f, r in base.items() if r.get("crashed")}
    if broken:
        # without a baseline every mutant would look caught
        for f, why in broken.items():
            print(f"baseline: {f} wrote no results.json: {why}", file=sys.stderr)
        return 2
    base_claims = {(f, c) for f, r in base.items() for c in r["claims"]}
    if base_claims:
        print(f"baseline: claims failing without a mutant: {sorted(base_claims)}", file=sys.stderr)
    table = []
    for m in mutants:
        originals = {}
        ok = True
        for e in edits_of(m):
            p = src / e["file"]
            text = originals.get(p) or p.read_text()
            originals.setdefault(p, text)
            if text.count(e["original"]) != 1:
                print(f"{m['id']}: its original text occurs {text.count(e['original'])} times in "
                      f"{e['file']}", file=sys.stderr)
                ok = False
        if not ok:
            return 2
        current = dict(originals)
        for e in edits_of(m):
            p = src / e["file"]
            current[p] = current[p].replace(e["original"], e["replacement"], 1)
        for p, t in current.items():
            p.write_text(t)
        try:
            if not build(src, bld):
                print(f"{m['id']}: does not build", file=sys.stderr)
                return 2
            r = run_all(bld, out / m["id"])
        finally:
            for p, t in originals.items():
                p.write_text(t)
        claims = [f"{f}: {c}" for f, x in r.items() for c in x["claims"] if (f, c) not in base_claims]
        checks = [f"{f}: {c}" for f, x in r.items() for c in x["checks"]]
        pins = [f"{f}: {c}" for f, x in r.items() for c in x.get("pins", [])]
        crashed = [f for f, x in r.items() if x.get("crashed")]
        table.append({"id": m["id"], "breaks": m.get("breaks", ""), "claims_failed": claims,
                      "checks_failed": checks, "pins_moved": pins, "crashed": crashed})
        print(f"# {m['id']}: {len(claims)} claims, {len(checks)} checks failed, {len(pins)} pins moved",
              file=sys.stderr, flush=True)
    build(src, bld)  # restored
    (work / "claims_under_mutation.json").write_text(json.dumps(table, indent=1))
    print("| mutant | what it breaks | claims failed | checks failed (first 6) | pins moved |")
    print("|---|---|---|---|---|")
    survived = 0
    for t in table:
        survived += 0 if t["claims_failed"] or t["crashed"] else 1
        claims = "; ".join(t["claims_failed"]) or ("**none**" if not t["crashed"] else "")
        if t["crashed"]:
            claims += f" (crashed: {', '.join(t['crashed'])})"
        checks = ", ".join(c.split(": ", 1)[1] for c in t["checks_failed"][:6])
        more = len(t["checks_failed"]) - 6
        print(f"| {t['id']} | {t['breaks']} | {claims} | {len(t['checks_failed'])}: {checks}"
              f"{f' (+{more})' if more > 0 else ''} | {len(t['pins_moved'])} |")
    print(f"\n{len(table) - survived} of {len(table)} mutants fail at least one claim")
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())
