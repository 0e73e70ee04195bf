#!/usr/bin/env python3
"""The accuracy floors of the smoke grid (bench_smoke fails when one is missed).

Errors against each scene's truth (work_precision.cpp; Figs. 6 and 7-left: the independent
reference), never times (speed lives in the benchmark's tables, not in a test). Each bound and the
error measured when it was set (smoke grid, this machine) -- the bounds sit within 100x of those:
  - the truths: the independent reference meets the closed forms (circle, Fig. 4's two-stop
    orbit) to <= 1e-13 (measured 1.1e-14, 1.6e-14) and estimates its own error on Figs. 6 and
    7-left at <= 1e-13 (4.6e-15, 3.1e-15);
  - every exact-model case finishes;
  - the event solver at rtol 1e-12 reaches error <= 1e-12 on every scene (issue 6's floor; measured
    1.5e-15 ... 6e-14), and at rtol 1e-10 final-state and amplitude errors <= 1e-10 (measured
    <= 3.3e-12);
  - the 1-D analytic solver on Fig. 4: <= 1e-13 (3.2e-15);
  - Moreau-Jean converges at least at first order between dt 1e-2 and 1e-3 on every scene:
    log10(err(1e-2)/err(1e-3)) >= 0.8 (measured 1.0, 1.86 (Fig. 4), 1.0, 0.98).
Usage: check_floors.py BENCHMARK_JSON
"""
import json
import math
import re
import sys


def main():
    data = json.load(open(sys.argv[1]))
    ctx = data.get("context", {})
    runs = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "min":
            runs[b["run_name"]] = b
    problems, lines = [], []

    def check(ok, what):
        lines.append(f"{'ok  ' if ok else 'MISS'} {what}")
        if not ok:
            problems.append(what)

    def ctx_value(key):
        v = ctx.get(key)
        try:
            return float(v.split()[0]) if v is not None else math.nan
        except ValueError:
            return math.nan

    scenes = sorted({re.sub(r".*/scene:", "", n) for n in runs})
    check(bool(scenes), f"the smoke grid has scenes ({', '.join(scenes)})")
    for s in ("circle", "fig4"):
        e = ctx_value(f"truth_check:{s}:independent_final_error")
        check(e <= 1e-13, f"{s}: the independent reference meets the closed form: {e:.2e} <= 1e-13")
    for s in ("fig6", "fig7left"):
        e = ctx_value(f"truth_spread:{s}")
        check(e <= 1e-13, f"{s}: the truth's own error estimate {e:.2e} <= 1e-13")
    for name, b in sorted(runs.items()):
        if name.startswith("exact/"):
            check(b.get("status") == 0, f"{name} finished (status {b.get('status')})")
    for s in scenes:
        def get(name):
            return runs.get(f"{name}/scene:{s}")
        for tol, bound in (("1e-12", 1e-12), ("1e-10", 1e-10)):
            b = get(f"exact/event/tol:{tol}")
            err = b["error"] if b else math.nan
            amp = b["err_amp"] if b else math.nan
            check(err <= bound, f"{s}: event solver at rtol {tol}: final-state error {err:.2e} <= {bound:g}")
            check(amp <= bound, f"{s}: event solver at rtol {tol}: amplitude error {amp:.2e} <= {bound:g}")
        a = get("exact/analytic1d/tol:-")
        if a:
            check(a["error"] <= 1e-13, f"{s}: 1-D analytic solver error {a['error']:.2e} <= 1e-13")
        m1, m2 = get("exact/moreau/dt:1e-2"), get("exact/moreau/dt:1e-3")
        order = math.log10(m1["error"] / m2["error"]) if m1 and m2 and m2["error"] > 0 else math.nan
        check(order >= 0.8, f"{s}: Moreau-Jean order between dt 1e-2 and 1e-3: {order:.2f} >= 0.8")
    print("\n".join(lines))
    print(f"check_floors: {len(lines) - len(problems)} met, {len(problems)} missed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
