#!/usr/bin/env python3
"""Mutation testing: apply each deliberate physics bug of mutants.json in turn, rebuild, run the CI
test command's ctest set, and print which tests caught it.

The mutants are data (mutants.json): an id, the component, what the bug breaks, and one or more
edits (file, the exact original text, its replacement). A mutant whose original text no longer
occurs exactly once is an error of this script (exit 2), not a survivor: re-target it.

The work happens on a copy of the working tree (WORK/src, synced file by file so that builds stay
incremental) built in WORK/build (Release, warnings not fatal), so that the sources being edited
and the developer's own build are never touched. First the unmutated copy is built and tested
(the baseline: a test failing there cannot catch anything); then each mutant is applied, built,
tested with `ctest -LE 'slow|stress|fuzz|browser|peer|mutation'` (the ctest part of
scripts/test.sh; not the sanitizer part), and restored.

Usage: mutate.py [--work DIR] [--only ID,ID] [--list] [--jobs N] [--json FILE]
Exit: 0 every mutant caught, 1 a mutant survived, 2 a mutant no longer applies or does not build.
"""
import argparse
import json
import pathlib
import re
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
LABELS_LEFT_OUT = "slow|stress|fuzz|browser|peer|mutation"


def edits_of(m):
    return m.get("edits") or [{k: m[k] for k in ("file", "original", "replacement")}]


def tree_files():
    out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout.split("\n")
    return [f for f in out if f and (ROOT / f).is_file()]


def sync(src):
    """Copy changed files only (new mtime), so that make rebuilds just what changed."""
    n = 0
    for f in tree_files():
        a, b = ROOT / f, src / f
        data = a.read_bytes()
        if not b.exists() or b.read_bytes() != data:
            b.parent.mkdir(parents=True, exist_ok=True)
            b.write_bytes(data)
            shutil.copymode(a, b)
            n += 1
    return n


def run(cmd, log, timeout=None):
    with open(log, "w") as out:
        p = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, timeout=timeout)
    return p.returncode


def failed_tests(log):
    names = []
    seen = False
    for line in pathlib.Path(log).read_text(errors="replace").splitlines():
        if line.startswith("The following tests FAILED"):
            seen = True
            continue
        m = re.match(r"^\s*\d+ - (.+?) \(([^)]*)\)\s*$", line)
        if seen and m:
            names.append(f"{m.group(1)}" + ("" if m.group(2) == "Failed" else f" [{m.group(2)}]"))
    return names


def build(build_dir, jobs, log):
    return run(["cmake", "--build", str(build_dir), "-j", str(jobs)], log)


def test(build_dir, jobs, log):
    run(["ctest", "--test-dir", str(build_dir), "-j", str(jobs), "-LE", LABELS_LEFT_OUT,
         "--timeout", "300"], log, timeout=7200)
    return failed_tests(log)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--work", default=str(ROOT / "build-mutation"))
    ap.add_argument("--only", default="")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", default="")
    args = ap.parse_args()
    mutants = json.loads((pathlib.Path(__file__).parent / "mutants.json").read_text())
    if args.only:
        want = set(args.only.split(","))
        unknown = want - {m["id"] for m in mutants}
        if unknown:
            print(f"mutate.py: unknown mutant ids: {', '.join(sorted(unknown))}")
            return 2
        mutants = [m for m in mutants if m["id"] in want]
    if args.list:
        for m in mutants:
            print(f"{m['id']:30s} {m['component']:26s} {m['breaks']}")
        return 0
    work = pathlib.Path(args.work)
    src, bdir, logs = work / "src", work / "build", work / "logs"
    for d in (src, bdir, logs):
        d.mkdir(parents=True, exist_ok=True)
    t_start = time.time()
    print(f"mutate.py: {sync(src)} files synced into {src}", flush=True)
    # every mutant must apply to the current sources before anything is built
    errors = []
    for m in mutants:
        for e in edits_of(m):
            n = (src / e["file"]).read_text().count(e["original"]) if (src / e["file"]).exists() else -1
            if n != 1:
                errors.append(f"{m['id']}: the original text occurs {n} times in {e['file']} (must be 1)")
    if errors:
        print("mutate.py: mutants that no longer apply (re-target them in mutants.json):")
        print("\n".join("  " + x for x in errors))
        return 2
    if not (bdir / "CMakeCache.txt").exists():
        rc = run(["cmake", "-S", str(src), "-B", str(bdir), "-DCMAKE_BUILD_TYPE=Release",
                  "-DCOULOMB2D_WERROR=OFF"], logs / "configure.log")
        if rc:
            print(f"mutate.py: configure failed, see {logs / 'configure.log'}")
            return 2
    if build(bdir, args.jobs, logs / "baseline-build.log"):
        print(f"mutate.py: the unmutated copy does not build, see {logs / 'baseline-build.log'}")
        return 2
    baseline = set(test(bdir, args.jobs, logs / "baseline-test.log"))
    print(f"mutate.py: baseline: {len(baseline)} failing tests"
          + (f" ({', '.join(sorted(baseline))}: they cannot catch anything)" if baseline else ""),
          flush=True)
    results = []
    for i, m in enumerate(mutants, 1):
        t0 = time.time()
        originals = {}
        for e in edits_of(m):
            path = src / e["file"]
            originals.setdefault(path, path.read_text())
        try:
            for e in edits_of(m):
                path = src / e["file"]
                path.write_text(path.read_text().replace(e["original"], e["replacement"], 1))
            log_b, log_t = logs / f"{m['id']}-build.log", logs / f"{m['id']}-test.log"
            if build(bdir, args.jobs, log_b):
                caught, status = [], "does not build"
                errors.append(f"{m['id']}: does not build (see {log_b})")
            else:
                caught = [t for t in test(bdir, args.jobs, log_t) if t not in baseline]
                status = "killed" if caught else "SURVIVED"
        finally:
            for path, text in originals.items():
                path.write_text(text)
        results.append({"id": m["id"], "component": m["component"], "breaks": m["breaks"],
                        "status": status, "caught_by": caught})
        el = time.time() - t_start
        print(f"[mutate {i}/{len(mutants)}] {m['id']}: {status}, {len(caught)} tests "
              f"({time.time() - t0:.0f} s; elapsed {el / 60:.1f} min, about "
              f"{el / i * (len(mutants) - i) / 60:.0f} min left)", flush=True)
    # restore the build to the unmutated sources
    build(bdir, args.jobs, logs / "restore-build.log")
    killed = sum(r["status"] == "killed" for r in results)
    print("\n| mutant | component | what it breaks | caught by |")
    print("|---|---|---|---|")
    for r in results:
        shown = ", ".join(r["caught_by"][:4]) + (f" (+{len(r['caught_by']) - 4} more)" if len(r["caught_by"]) > 4 else "")
        print(f"| {r['id']} | {r['component']} | {r['breaks']} | "
              f"{'**' + r['status'] + '**' if r['status'] != 'killed' else str(len(r['caught_by'])) + ': ' + shown} |")
    print(f"\nmutate.py: {killed} of {len(results)} mutants caught ({100.0 * killed / max(1, len(results)):.0f} %), "
          f"{time.time() - t_start:.0f} s")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps({"killed": killed, "total": len(results),
                                                       "mutants": results}, indent=1))
    if errors:
        print("\n".join("mutate.py: " + x for x in errors))
        return 2
    return 0 if killed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
