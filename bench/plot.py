#!/usr/bin/env python3
"""Plots and tables from work_precision's JSON (issue 6). Python 3 stdlib + the gnuplot program.

    bench/plot.py BENCHMARK.json [--out DIR]        (default DIR: build/bench)

Reads the 'min' aggregate of every case (the minimum over repetitions; plain runs when there is no
aggregate) and writes into DIR, each figure as .dat + .gp + .png (pngcairo) + .svg:
  wp_<scene>              work-precision: error against CPU time per period, log-log; per method
                          every finished configuration (points) and its Pareto front (line)
  error_vs_alpha_<scene>  the smallest error of each Xia integrator at each alpha, fitted rate
  steps_vs_alpha_<scene>  steps per period against alpha per integrator (stiffness growth)
  cost_vs_alpha_<scene>   CPU time per period against alpha per integrator
and choose.md / choose.json (the cheapest measured configuration per target error and scene),
floors.md / floors.json (issue 6's floors, computed from the same measurements).

A case's name is model/method/key:value[/key:value]/scene:NAME; error is the final-state error
(max-norm over x, y, x', y' at t_end against the scene's truth); a failed run (status != 0) has
error NaN: it is listed with its status and never counts as reaching an accuracy.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

TARGETS = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10]
STATUS = {0: "finished", 1: "step_underflow", 2: "step_budget", 3: "non_finite", 4: "chattering"}
METHOD_ORDER = ["exact/event", "exact/analytic1d", "exact/moreau", "xia/dopri5",
                "xia/rosenbrock4", "xia/rk4"]
STYLE = {  # gnuplot line colour and point type per method
    "exact/event": ("#000000", 7), "exact/analytic1d": ("#7f3fbf", 5),
    "exact/moreau": ("#d62728", 9), "xia/dopri5": ("#1f77b4", 6),
    "xia/rosenbrock4": ("#2ca02c", 4), "xia/rk4": ("#ff7f0e", 8),
}


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def parse_name(name):
    """model/method/k:v/.../scene:S -> dict, or None."""
    parts = name.split("/")
    if len(parts) < 4 or not parts[-1].startswith("scene:"):
        return None
    settings = {}
    for p in parts[2:-1]:
        k, _, v = p.partition(":")
        settings[k] = v
    return {"model": parts[0], "method": parts[1], "key": parts[0] + "/" + parts[1],
            "settings": settings, "scene": parts[-1][len("scene:"):]}


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def load(path):
    with open(path, encoding="utf-8") as f:
        data = json.load(f)  # Google Benchmark writes NaN for NaN counters: json accepts it
    bms = data.get("benchmarks", [])
    aggs = [b for b in bms if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "min"]
    chosen = {}
    if aggs:
        for b in aggs:
            chosen[b.get("run_name", b["name"])] = b
    else:  # no repetitions: the fastest of the plain runs of a case
        for b in bms:
            if b.get("run_type", "iteration") != "iteration":
                continue
            n = b.get("run_name", b["name"])
            if n not in chosen or b.get("cpu_per_period", math.inf) < chosen[n].get("cpu_per_period", math.inf):
                chosen[n] = b
    cases = []
    for name, b in chosen.items():
        p = parse_name(name)
        if p is None:
            continue
        c = dict(p)
        c["name"] = name
        for k in ("cpu_per_period", "error", "err_final", "err_amp", "err_stick", "status", "steps",
                  "rejected", "rhs_calls", "events", "steps_per_period", "periods"):
            c[k] = b.get(k, math.nan)
        c["status"] = int(c["status"]) if finite(c["status"]) else -1
        if c["status"] != 0:
            c["error"] = math.nan
        c["alpha"] = num(p["settings"].get("alpha"))
        s = p["settings"]
        c["setting_key"] = "rtol" if "rtol" in s else ("dt" if "dt" in s else "tol")
        c["setting"] = num(s.get(c["setting_key"]))
        c["label"] = b.get("label", "")
        cases.append(c)
    return data, cases


def ok(c):
    return c["status"] == 0 and finite(c["error"]) and finite(c["cpu_per_period"])


def ms(seconds):
    return seconds * 1e3


def fmt_time(seconds):
    if not finite(seconds):
        return "-"
    if seconds >= 1:
        return f"{seconds:.3g} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.3g} ms"
    return f"{seconds * 1e6:.3g} µs"


def fit_slope(xs, ys):
    """Least-squares slope of log10 y against log10 x (None with fewer than 2 points)."""
    pts = [(math.log10(x), math.log10(y)) for x, y in zip(xs, ys) if finite(x) and finite(y) and x > 0 and y > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def pareto(points):
    """points: (time, error, ...) -> the front: increasing time, strictly decreasing error."""
    front = []
    for p in sorted(points, key=lambda q: (q[0], q[1])):
        if not front or p[1] < front[-1][1]:
            front.append(p)
    return front


# ------------------------------------------------------------------------------------------------
class Figure:
    """One diagram: blocks of (x, y[, label]) rows written to .dat, a .gp script, PNG and SVG."""

    def __init__(self, out, stem, title, xlabel, ylabel, logx=True, logy=True):
        self.out, self.stem, self.title = out, stem, title
        self.xlabel, self.ylabel, self.logx, self.logy = xlabel, ylabel, logx, logy
        self.blocks = []  # (title, rows, style)
        self.extra = []

    def add(self, title, rows, style):
        rows = [r for r in rows if finite(r[0]) and finite(r[1]) and (not self.logx or r[0] > 0)
                and (not self.logy or r[1] > 0)]
        if rows:
            self.blocks.append((title, rows, style))

    def write(self, gnuplot):
        if not self.blocks:
            return False
        dat = self.out / f"{self.stem}.dat"
        with open(dat, "w", encoding="utf-8") as f:
            f.write(f"# {self.title}\n# columns: {self.xlabel} | {self.ylabel} | case\n")
            for i, (t, rows, _) in enumerate(self.blocks):
                if i:
                    f.write("\n\n")
                f.write(f"# block {i}: {t}\n")
                for r in rows:
                    f.write(f"{r[0]:.9g} {r[1]:.9g} {r[2] if len(r) > 2 else '-'}\n")
        plots = []
        for i, (t, _, style) in enumerate(self.blocks):
            t = t.replace('"', "'")
            plots.append(f"'{self.stem}.dat' index {i} using 1:2 {style} title \"{t}\"")
        body = "\n".join([
            f"set title \"{self.title}\" noenhanced",
            f"set xlabel \"{self.xlabel}\" noenhanced",
            f"set ylabel \"{self.ylabel}\" noenhanced",
            "set logscale x" if self.logx else "unset logscale x",
            "set logscale y" if self.logy else "unset logscale y",
            "set format x '10^{%L}'" if self.logx else "",
            "set format y '10^{%L}'" if self.logy else "",
            "set grid",
            "set key outside right top noenhanced",
            *self.extra,
            "plot " + ", \\\n     ".join(plots),
        ])
        gp = self.out / f"{self.stem}.gp"
        with open(gp, "w", encoding="utf-8") as f:
            f.write(f"# {self.title}: render with gnuplot {self.stem}.gp (in this folder)\n")
            f.write("set terminal pngcairo size 1100,700 font ',11'\n")
            f.write(f"set output '{self.stem}.png'\n")
            f.write(body + "\n")
            f.write("set terminal svg size 1100,700 dynamic font ',11'\n")
            f.write(f"set output '{self.stem}.svg'\n")
            f.write("replot\nunset output\n")
        if gnuplot:
            r = subprocess.run([gnuplot, gp.name], cwd=self.out, capture_output=True, text=True)
            if r.returncode != 0:
                sys.stderr.write(f"plot.py: gnuplot {gp} failed:\n{r.stderr}\n")
                return False
        return True


def style(key, kind):
    colour, pt = STYLE.get(key, ("#555555", 1))
    if kind == "points":
        return f"with points pt {pt} ps 0.8 lc rgb '{colour}'"
    if kind == "front":
        return f"with linespoints lw 2 pt {pt} ps 1.1 lc rgb '{colour}'"
    return f"with linespoints lw 1.5 pt {pt} lc rgb '{colour}'"


def methods_in(cases):
    keys = {c["key"] for c in cases}
    return [k for k in METHOD_ORDER if k in keys] + sorted(keys - set(METHOD_ORDER))


def xia_series(cases, scene, key, pick):
    """alpha -> case chosen by pick(list of cases at that alpha)."""
    by_alpha = {}
    for c in cases:
        if c["scene"] == scene and c["key"] == key and c["alpha"]:
            by_alpha.setdefault(c["alpha"], []).append(c)
    out = []
    for a in sorted(by_alpha):
        c = pick(by_alpha[a])
        if c is not None:
            out.append((a, c))
    return out


def best_error(cs):
    good = [c for c in cs if ok(c)]
    return min(good, key=lambda c: c["error"]) if good else None


def at_setting(value):
    def pick(cs):
        m = [c for c in cs if c["setting"] is not None and math.isclose(c["setting"], value, rel_tol=1e-9)]
        return m[0] if m else None
    return pick


def rk4_largest_stable(cs):
    good = [c for c in cs if ok(c)]
    return max(good, key=lambda c: c["setting"]) if good else None


def ref_rtol(cases, scene, key):
    """The tolerance used for the cost/steps-against-alpha curves: 1e-8 when measured."""
    rs = sorted({c["setting"] for c in cases if c["scene"] == scene and c["key"] == key and c["setting"]})
    if not rs:
        return None
    return min(rs, key=lambda r: abs(math.log10(r) + 8))


# ------------------------------------------------------------------------------------------------
def figures(cases, out, gnuplot):
    scenes = sorted({c["scene"] for c in cases})
    fits = {}
    for s in scenes:
        sc = [c for c in cases if c["scene"] == s]
        # work-precision
        f = Figure(out, f"wp_{s}", f"work-precision, scene {s}", "CPU time per period [ms]",
                   "final-state error (max-norm)")
        for key in methods_in(sc):
            pts = [(ms(c["cpu_per_period"]), c["error"], c["name"]) for c in sc if c["key"] == key and ok(c)]
            if key.startswith("xia/"):
                f.add(f"{key} (all alpha, tol)", pts, style(key, "points"))
                f.add(f"{key} front", pareto(pts), style(key, "front"))
            else:  # the sweep in the order of its setting (tolerance or dt), loose to tight
                cs = sorted((c for c in sc if c["key"] == key and ok(c)),
                            key=lambda c: -(c["setting"] or 0))
                f.add(key, [(ms(c["cpu_per_period"]), c["error"], c["name"]) for c in cs], style(key, "line"))
        f.write(gnuplot)
        # error against alpha, with the fitted rate
        f = Figure(out, f"error_vs_alpha_{s}", f"Xia's model against the exact model, scene {s}",
                   "alpha", "smallest final-state error over the tolerances")
        for key in [k for k in methods_in(sc) if k.startswith("xia/")]:
            ser = xia_series(sc, s, key, best_error)
            xs = [a for a, _ in ser]
            ys = [c["error"] for _, c in ser]
            p = fit_slope(xs, ys)
            fits.setdefault(s, {})[key] = {"rate": p, "alphas": xs, "errors": ys}
            rate = f"rate {p:.2f}" if p is not None else "rate -"
            f.add(f"{key} ({rate})", [(a, c["error"], c["name"]) for a, c in ser], style(key, "line"))
        f.write(gnuplot)
        # steps and cost per period against alpha
        fs = Figure(out, f"steps_vs_alpha_{s}", f"steps per period against alpha, scene {s}",
                    "alpha", "steps per period")
        fc = Figure(out, f"cost_vs_alpha_{s}", f"CPU time per period against alpha, scene {s}",
                    "alpha", "CPU time per period [ms]")
        for key in [k for k in methods_in(sc) if k.startswith("xia/")]:
            if key == "xia/rk4":
                ser = xia_series(sc, s, key, rk4_largest_stable)
                what = "largest dt that finished"
            else:
                r = ref_rtol(sc, s, key)
                ser = xia_series(sc, s, key, at_setting(r)) if r else []
                what = f"rtol {r:g}" if r else ""
                # failed runs (step budget) are shown at their budget in the steps plot
            fs.add(f"{key} ({what})", [(a, c["steps_per_period"], c["name"]) for a, c in ser],
                   style(key, "line"))
            fc.add(f"{key} ({what})", [(a, ms(c["cpu_per_period"]), c["name"]) for a, c in ser if ok(c)],
                   style(key, "line"))
        fs.write(gnuplot)
        fc.write(gnuplot)
    return fits


# ------------------------------------------------------------------------------------------------
def cheapest(cs, target):
    good = [c for c in cs if ok(c) and c["error"] <= target]
    return min(good, key=lambda c: c["cpu_per_period"]) if good else None


def cheapest_reliable(cs, target):
    """The cheapest run that meets the target together with every tighter setting (rtol or dt) of
    its method and alpha: not a lucky cancellation at one tolerance (the error need not fall
    monotonically with the tolerance)."""
    good = []
    for c in cs:
        if not (ok(c) and c["error"] <= target and c["setting"] is not None):
            continue
        tighter = [d for d in cs if d["key"] == c["key"] and d["alpha"] == c["alpha"]
                   and d["setting"] is not None and d["setting"] < c["setting"]]
        if all(ok(d) and d["error"] <= target for d in tighter):
            good.append(c)
    return min(good, key=lambda c: c["cpu_per_period"]) if good else None


def choose(cases, out):
    scenes = sorted({c["scene"] for c in cases})
    table = {}
    for s in scenes:
        sc = [c for c in cases if c["scene"] == s]
        rows = []
        for t in TARGETS:
            row = {"target": t}
            for label, pool in (("any", sc), ("xia", [c for c in sc if c["model"] == "xia"])):
                c = cheapest(pool, t)
                row[label] = None if c is None else {
                    "name": c["name"], "cpu_per_period_s": c["cpu_per_period"], "error": c["error"],
                    "steps_per_period": c["steps_per_period"]}
            rows.append(row)
        table[s] = rows
    with open(out / "choose.json", "w", encoding="utf-8") as f:
        json.dump({"targets": TARGETS, "error": "final-state error (max-norm of x, y, x', y' at t_end)",
                   "time": "CPU seconds per simulated period, minimum over repetitions",
                   "scenes": table}, f, indent=1)
    lines = ["# What to choose for which accuracy", "",
             "The cheapest measured configuration whose final-state error (max-norm of x, y, x', y' at the "
             "end of the run, against the scene's truth) is at most the target; CPU time per simulated "
             "period, minimum over repetitions. \"Xia\" is the cheapest configuration of the regularised "
             "model (Xia's law, any integrator, alpha and tolerance). `-`: no measured configuration "
             "reaches the target.", ""]
    for s in scenes:
        lines += [f"## scene {s}", "", "| target error | cheapest | time/period | error | cheapest Xia | time/period | error |",
                  "|---|---|---|---|---|---|---|"]
        for row in table[s]:
            cells = [f"{row['target']:.0e}"]
            for label in ("any", "xia"):
                c = row[label]
                cells += ["-", "-", "-"] if c is None else [
                    f"`{c['name'].rsplit('/scene:', 1)[0]}`", fmt_time(c["cpu_per_period_s"]), f"{c['error']:.1e}"]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    (out / "choose.md").write_text("\n".join(lines), encoding="utf-8")
    return table


# ------------------------------------------------------------------------------------------------
def floor1_row(scene, ev, xi, ratio, met):
    """A row of floor 1's table: the event run, the Xia run, their time ratio, met."""
    return (f"| {scene} | {ev['name'].split('/scene')[0] if ev else 'none'} | {fmt_time(ev['cpu_per_period']) if ev else '-'} "
            f"| {xi['name'].split('/scene')[0] if xi else 'none reaches 1e-4'} | {fmt_time(xi['cpu_per_period']) if xi else '-'} "
            f"| {f'{ratio:.3g}' if ratio else '-'} | {'yes' if met else 'NO'} |")


def floors(cases, fits, out):
    scenes = sorted({c["scene"] for c in cases})
    res = {}
    md = ["# Work-precision floors (issue 6)", "",
          "All from one run of work_precision (the JSON this was made from); times are CPU time per "
          "simulated period, minimum over repetitions; only ratios within the run are meaningful.", ""]
    # 1. event at 1e-10 faster than the best regularised configuration at 1e-4
    md += ["## 1. The event solver at error 1e-10 against the best regularised configuration at 1e-4", "",
           "| scene | event at <= 1e-10 | time | best Xia at <= 1e-4 | time | Xia / event | met |",
           "|---|---|---|---|---|---|---|"]
    f1 = {}
    reliable_rows = []
    for s in scenes:
        sc = [c for c in cases if c["scene"] == s]
        ev = cheapest([c for c in sc if c["key"] == "exact/event"], 1e-10)
        xi = cheapest([c for c in sc if c["model"] == "xia"], 1e-4)
        if ev is None:
            met, ratio = False, None
        elif xi is None:
            met, ratio = True, None
        else:
            ratio = xi["cpu_per_period"] / ev["cpu_per_period"]
            met = ratio > 1
        f1[s] = {"event": ev and ev["name"], "event_time": ev and ev["cpu_per_period"],
                 "xia": xi and xi["name"], "xia_time": xi and xi["cpu_per_period"], "ratio": ratio, "met": met}
        md.append(floor1_row(s, ev, xi, ratio, met))
        # the same with runs whose tighter tolerances all meet the target as well
        evr = cheapest_reliable([c for c in sc if c["key"] == "exact/event"], 1e-10)
        xir = cheapest_reliable([c for c in sc if c["model"] == "xia"], 1e-4)
        rr = xir["cpu_per_period"] / evr["cpu_per_period"] if evr and xir else None
        f1[s]["reliable"] = {"event": evr and evr["name"], "event_time": evr and evr["cpu_per_period"],
                             "xia": xir and xir["name"], "xia_time": xir and xir["cpu_per_period"],
                             "ratio": rr, "met": bool(evr) and (xir is None or rr > 1)}
        reliable_rows.append(floor1_row(s, evr, xir, rr, f1[s]["reliable"]["met"]))
    md += ["", "The same with the cheapest run whose every tighter tolerance (same method and alpha) also "
           "meets the target, so that no single lucky tolerance decides:", "",
           "| scene | event at <= 1e-10 | time | best Xia at <= 1e-4 | time | Xia / event | met |",
           "|---|---|---|---|---|---|---|"] + reliable_rows
    res["event_1e-10_faster_than_xia_1e-4"] = f1
    # 2. Moreau order, event reaches 1e-12
    md += ["", "## 2. Moreau–Jean's order and the event solver's floor", "",
           "| scene | Moreau order (fit over dt) | local orders (each dt step) | met (1 ± 0.2) | event: smallest error | met (<= 1e-12) |",
           "|---|---|---|---|---|---|"]
    f2 = {}
    for s in scenes:
        mo = sorted([c for c in cases if c["scene"] == s and c["key"] == "exact/moreau" and ok(c)],
                    key=lambda c: -c["setting"])
        p = fit_slope([c["setting"] for c in mo], [c["error"] for c in mo])
        local = []
        for a, b in zip(mo, mo[1:]):
            if a["error"] > 0 and b["error"] > 0:
                local.append(math.log(a["error"] / b["error"]) / math.log(a["setting"] / b["setting"]))
        evs = [c["error"] for c in cases if c["scene"] == s and c["key"] == "exact/event" and ok(c)]
        emin = min(evs) if evs else None
        f2[s] = {"moreau_order": p, "local_orders": local, "moreau_dts": [c["setting"] for c in mo],
                 "moreau_errors": [c["error"] for c in mo], "order_met": p is not None and abs(p - 1) <= 0.2,
                 "event_min_error": emin, "event_met": emin is not None and emin <= 1e-12}
        md.append(f"| {s} | {f'{p:.3f}' if p is not None else '-'} | {', '.join(f'{q:.2f}' for q in local)} | "
                  f"{'yes' if f2[s]['order_met'] else 'NO'} | {f'{emin:.1e}' if emin is not None else '-'} | "
                  f"{'yes' if f2[s]['event_met'] else 'NO'} |")
    res["moreau_order_event_floor"] = f2
    # 3. cost growth per decade of alpha
    md += ["", "## 3. Cost per period against alpha (1e3 … 1e8)", "",
           "Growth factor per decade = (cost at the largest alpha / cost at 1e3)^(1/decades), over the "
           "alphas where the run finished; the largest single-decade factor beside it. Adaptive methods at "
           "rtol 1e-8; rk4 at the largest dt that finished.", "",
           "| scene | integrator | alphas finished | per decade | largest decade | met (< 2, stiff only) |",
           "|---|---|---|---|---|---|"]
    f3 = {}
    for s in scenes:
        sc = [c for c in cases if c["scene"] == s]
        for key in ("xia/rosenbrock4", "xia/dopri5", "xia/rk4"):
            if key == "xia/rk4":
                ser = xia_series(sc, s, key, rk4_largest_stable)
            else:
                r = ref_rtol(sc, s, key)
                ser = xia_series(sc, s, key, at_setting(r)) if r else []
            ser = [(a, c) for a, c in ser if 1e3 * 0.999 <= a <= 1e8 * 1.001]
            fin = [(a, c) for a, c in ser if ok(c)]
            all_fin = len(fin) == len(ser) and len(ser) >= 2
            if len(fin) >= 2:
                a0, c0 = fin[0]
                a1, c1 = fin[-1]
                dec = math.log10(a1 / a0)
                g = (c1["cpu_per_period"] / c0["cpu_per_period"]) ** (1 / dec)
                gmax = max((b[1]["cpu_per_period"] / a[1]["cpu_per_period"]) ** (1 / math.log10(b[0] / a[0]))
                           for a, b in zip(fin, fin[1:]))
            else:
                g = gmax = None
            if key != "xia/rosenbrock4" or len(ser) < 2:
                met = None  # measured and shown only (explicit), or not enough alphas measured
            else:
                met = g is not None and g < 2 and all_fin
            f3.setdefault(s, {})[key] = {"per_decade": g, "largest_decade": gmax,
                                         "alphas_finished": [a for a, _ in fin],
                                         "alphas_failed": [a for a, c in ser if not ok(c)],
                                         "cost": {f"{a:g}": c["cpu_per_period"] for a, c in fin}, "met": met}
            failed = [f"{a:g}" for a, c in ser if not ok(c)]
            md.append(f"| {s} | {key} | {len(fin)}/{len(ser)}{' (failed: ' + ', '.join(failed) + ')' if failed else ''} | "
                      f"{f'{g:.2f}×' if g else '-'} | {f'{gmax:.2f}×' if gmax else '-'} | "
                      f"{'-' if met is None else ('yes' if met else 'NO')} |")
    res["cost_growth_per_decade"] = f3
    # 4. 1-D analytic against 2-D event on the 1-D scene
    md += ["", "## 4. The 1-D analytic solver against the 2-D event solver (same answer: error <= 1e-10)", ""]
    f4 = {}
    for s in scenes:
        sc = [c for c in cases if c["scene"] == s]
        an = [c for c in sc if c["key"] == "exact/analytic1d" and ok(c)]
        if not an:
            continue
        an = an[0]
        ev = cheapest([c for c in sc if c["key"] == "exact/event"], max(1e-10, an["error"]))
        ratio = ev["cpu_per_period"] / an["cpu_per_period"] if ev else None
        f4[s] = {"analytic": an["name"], "analytic_time": an["cpu_per_period"], "analytic_error": an["error"],
                 "event": ev and ev["name"], "event_time": ev and ev["cpu_per_period"],
                 "event_error": ev and ev["error"], "ratio": ratio, "met": ratio is not None and ratio >= 10}
        md.append(f"- scene {s}: analytic1d {fmt_time(an['cpu_per_period'])} (error {an['error']:.1e}); "
                  + (f"cheapest event at the same accuracy `{ev['name'].split('/scene')[0]}` {fmt_time(ev['cpu_per_period'])} "
                     f"(error {ev['error']:.1e}): **{ratio:.3g}× faster**, {'met' if ratio >= 10 else 'NOT met'} (>= 10×)"
                     if ev else "no event configuration reaches that accuracy"))
    res["analytic1d_vs_event2d"] = f4
    # 5. issue 3: circle, the event solver at 1e-10 against Moreau reaching 1e-5. "At 1e-10" is
    # read as the error (as issue 6 words the same floor, and as Moreau's "reach 1e-5" is): the
    # cheapest event run with error <= 1e-10. The run at rtol 1e-10 is printed beside it: on this
    # attracting orbit the error is far below rtol (rtol 1e-5 already gives < 1e-10).
    md += ["", "## 5. Issue 3: circle, the event solver at error 1e-10 against Moreau–Jean reaching 1e-5", ""]
    f5 = {}
    sc = [c for c in cases if c["scene"] == "circle"]
    ev_err = cheapest([c for c in sc if c["key"] == "exact/event"], 1e-10)
    ev_tol = [c for c in sc if c["key"] == "exact/event" and c["setting"] and math.isclose(c["setting"], 1e-10) and ok(c)]
    ev_tol = ev_tol[0] if ev_tol else None
    mo = cheapest([c for c in sc if c["key"] == "exact/moreau"], 1e-5)
    mos = sorted([c for c in sc if c["key"] == "exact/moreau" and ok(c) and c["error"] > 0],
                 key=lambda c: -c["setting"])
    above = [c for c in mos if c["error"] > 1e-5]
    if mo and above and above[-1]["setting"] > mo["setting"]:
        # The cost at error exactly 1e-5, interpolated in log-log between the measured dt that
        # misses it and the one that reaches it: the grid point alone would overstate what
        # Moreau-Jean needs (the stricter reading; both are printed).
        a_, b_ = above[-1], mo
        w = math.log(1e-5 / a_["error"]) / math.log(b_["error"] / a_["error"])
        t_mo = math.exp(math.log(a_["cpu_per_period"]) + w * (math.log(b_["cpu_per_period"])
                                                             - math.log(a_["cpu_per_period"])))
        dt_mo = math.exp(math.log(a_["setting"]) + w * (math.log(b_["setting"]) - math.log(a_["setting"])))
        how = (f"interpolated in log-log between the measured `{a_['name'].split('/scene')[0]}` (error "
               f"{a_['error']:.1e}, {fmt_time(a_['cpu_per_period'])}) and `{b_['name'].split('/scene')[0]}` "
               f"(error {b_['error']:.1e}, {fmt_time(b_['cpu_per_period'])}): dt = {dt_mo:.2e}; the "
               f"measured grid point alone: {fmt_time(b_['cpu_per_period'])}")
    elif mo:
        t_mo = mo["cpu_per_period"]
        how = f"`{mo['name'].split('/scene')[0]}` (error {mo['error']:.1e}) measured"
    else:  # extrapolate with the fitted order from the smallest measured dt
        mos = sorted([c for c in sc if c["key"] == "exact/moreau" and ok(c)], key=lambda c: c["setting"])
        p = fit_slope([c["setting"] for c in mos], [c["error"] for c in mos])
        if mos and p:
            c0 = mos[0]
            dt_need = c0["setting"] * (1e-5 / c0["error"]) ** (1 / p)
            t_mo = c0["cpu_per_period"] * c0["setting"] / dt_need
            how = (f"extrapolated: no measured dt reaches 1e-5 (smallest dt {c0['setting']:g}: error "
                   f"{c0['error']:.1e}); with the fitted order {p:.2f} dt = {dt_need:.2e} is needed, "
                   f"time ∝ 1/dt")
        else:
            t_mo, how = None, "no Moreau measurement"
    if t_mo is not None:
        md.append(f"- Moreau–Jean at error 1e-5: {fmt_time(t_mo)} per period, {how}.")
    ratio = t_mo / ev_err["cpu_per_period"] if (t_mo and ev_err) else None
    ratio_tol = t_mo / ev_tol["cpu_per_period"] if (t_mo and ev_tol) else None
    if ev_err:
        md.append(f"- the event solver at error <= 1e-10: `{ev_err['name'].split('/scene')[0]}`, "
                  f"{fmt_time(ev_err['cpu_per_period'])} per period (error {ev_err['error']:.1e}). "
                  + (f"Ratio Moreau / event = **{ratio:.3g}** ({'met' if ratio > 100 else 'NOT met'}: > 100)"
                     if ratio else ""))
    if ev_tol:
        md.append(f"- the event solver at rtol 1e-10 (for comparison): {fmt_time(ev_tol['cpu_per_period'])} per "
                  f"period (error {ev_tol['error']:.1e})"
                  + (f": ratio {ratio_tol:.3g}" if ratio_tol else ""))
    f5 = {"reading": "event at error <= 1e-10 (cheapest run); Moreau at error 1e-5",
          "event": ev_err and ev_err["name"], "event_time": ev_err and ev_err["cpu_per_period"],
          "event_error": ev_err and ev_err["error"], "moreau_time": t_mo, "ratio": ratio, "how": how,
          "met": ratio is not None and ratio > 100,
          "event_at_rtol_1e-10": ev_tol and {"name": ev_tol["name"], "time": ev_tol["cpu_per_period"],
                                              "error": ev_tol["error"], "ratio": ratio_tol}}
    res["issue3_circle_event_vs_moreau"] = f5
    # error against alpha: the fitted rates
    md += ["", "## Xia's model: error against alpha (fitted rate of the smallest error over tolerances)", "",
           "| scene | integrator | rate | errors at alpha = 1e1 … |", "|---|---|---|---|"]
    for s in scenes:
        for key, v in fits.get(s, {}).items():
            rate = "-" if v["rate"] is None else f"{v['rate']:.2f}"
            md.append(f"| {s} | {key} | {rate} | "
                      + ", ".join(f"{a:g}: {e:.1e}" for a, e in zip(v["alphas"], v["errors"])) + " |")
    res["error_vs_alpha_rates"] = fits
    with open(out / "floors.json", "w", encoding="utf-8") as f:
        json.dump(res, f, indent=1, default=str)
    (out / "floors.md").write_text("\n".join(md) + "\n", encoding="utf-8")
    return res


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", help="work_precision --benchmark_out JSON")
    ap.add_argument("--out", default="build/bench", help="output folder (default build/bench)")
    ap.add_argument("--no-render", action="store_true", help="write .dat/.gp only, do not run gnuplot")
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    data, cases = load(a.json)
    if not cases:
        sys.stderr.write(f"plot.py: no work-precision cases in {a.json}\n")
        return 1
    gnuplot = None if a.no_render else shutil.which("gnuplot")
    if not a.no_render and gnuplot is None:
        sys.stderr.write("plot.py: gnuplot not found; writing .dat/.gp only\n")
    fits = figures(cases, out, gnuplot)
    choose(cases, out)
    floors(cases, fits, out)
    failed = [c for c in cases if c["status"] != 0]
    print(f"plot.py: {len(cases)} cases ({len(failed)} failed runs kept as NaN points) -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
