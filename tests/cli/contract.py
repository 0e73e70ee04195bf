#!/usr/bin/env python3
"""The command-line contract of `coulomb2d`, as docs/outputs.md and the README document it: the
JSON summary of `run` (every key, its type, for every model), the --out folder (its files, the CSV
header and rows, summary.json = the summary plus the detail), bad input refused (exit 2, the file
and the key named, nothing written, no JSON on stdout), a run that does not finish (exit 1, null
statistics), the `reference` subcommands' JSON keys and their bounds. It checks the interface,
not the physics.

Usage: contract.py path/to/coulomb2d
"""
import csv
import json
import math
import os
import shutil
import sys

import clitest
from clitest import Checks, fig6, json_objects, one_json_object, run, write

exe = clitest.exe_arg(__doc__)
c = Checks()
tmp = clitest.temp_folder("coulomb2d-contract-")

NUM = (int, float)
STATUSES = {"finished", "step_underflow", "step_budget", "non_finite", "chattering"}
ORBITS = {"rest", "line", "circle", "ellipse", "curve"}
WINDOWS = {"last_period", "whole_run", "short_run", "none"}


def is_num(v):
    return isinstance(v, NUM) and not isinstance(v, bool) and math.isfinite(v)


def num_or_null(v):
    return v is None or is_num(v)


# key -> predicate, for a finished run over whole periods (docs/outputs.md, "The run summary")
SUMMARY = {
    "title": lambda v: isinstance(v, str),
    "scene": lambda v: isinstance(v, str),
    "model": lambda v: v in ("xia", "xia-isotropic", "exact"),
    "method": lambda v: v in ("dopri5", "rk4", "rosenbrock4", "event", "moreau"),
    "solver": lambda v: isinstance(v, str) and "/" in v,
    "status": lambda v: v == "finished",
    "message": lambda v: isinstance(v, str),
    "settings": lambda v: isinstance(v, dict),
    "period": is_num,
    "periods": is_num,
    "window_kind": lambda v: v == "last_period",
    "analysed": lambda v: isinstance(v, str) and v.startswith("the last period"),
    "window": lambda v: isinstance(v, list) and len(v) == 2 and all(map(is_num, v)) and v[0] < v[1],
    "window_periods": is_num,
    "steady": lambda v: isinstance(v, bool),
    "steady_residual": num_or_null,
    "max_abs_x": is_num,
    "max_abs_y": is_num,
    "stops_in_window": is_num,
    "stops_x_in_window": is_num,
    "stops_y_in_window": is_num,
    "events_in_window": is_num,
    "stops_per_period": is_num,
    "stops_x_per_period": is_num,
    "stops_y_per_period": is_num,
    "stops_per_x_cycle": num_or_null,
    "stops_per_y_cycle": num_or_null,
    "events_per_period": is_num,
    "stick_fraction": lambda v: is_num(v) and 0 <= v <= 1,
    "stick_speed_threshold": is_num,
    "max_friction": is_num,
    "limit_friction": is_num,
    "orbit": lambda v: v in ORBITS,
    "orbit_shape": lambda v: isinstance(v, dict) and set(v) == {"extent", "line_residual",
                                                               "ellipse_residual", "axis_ratio"},
    "t_end": is_num,
    "final_state": lambda v: isinstance(v, list) and len(v) == 5 and all(map(is_num, v)),
    "stats": lambda v: isinstance(v, dict) and all(isinstance(v.get(k), int) for k in
                                                   ("steps", "rejected", "rhs_calls", "events")),
    "replaced_invalid_utf8": lambda v: v == [],
}
DETAIL = {"stick_intervals", "all_stick_intervals", "events"}

try:
    # ---- run --json for every model
    scene6 = write(os.path.join(tmp, "fig6.toml"), fig6("exact", 4))
    for model in ("xia", "xia-isotropic", "exact", "moreau"):
        rc, out, err = run(exe, ["run", scene6, "--model", model, "--json"])
        js = one_json_object(out)
        if not c.check(f"run --model {model} --json: exit 0 and exactly one JSON object on stdout",
                       rc == 0 and js is not None, f"rc={rc} {(err or out).strip()[-200:]!r}"):
            continue
        missing = sorted(set(SUMMARY) - set(js))
        extra = sorted(set(js) - set(SUMMARY))
        c.check(f"run --model {model}: the documented keys, no others", not missing and not extra,
                f"missing {missing}, undocumented {extra}")
        bad = [k for k, ok in SUMMARY.items() if k in js and not ok(js[k])]
        c.check(f"run --model {model}: every value of its documented type", not bad,
                "; ".join(f"{k}={js[k]!r}" for k in bad))
        want = {"moreau": ("exact", "moreau")}.get(model, (model, None))
        c.check(f"run --model {model}: model {want[0]}" + (f", method {want[1]}" if want[1] else ""),
                js.get("model") == want[0] and (want[1] is None or js.get("method") == want[1]),
                f"{js.get('model')}, {js.get('method')}")
        c.check(f"run --model {model}: final_state[0] is t_end, the window ends there",
                js["final_state"][0] == js["t_end"] == js["window"][1])

    # ---- the human-readable output says what ran and what was analysed
    rc, out, err = run(exe, ["run", scene6, "--model", "xia"])
    c.check("run (human): names model, method and solver, the window, the stop threshold",
            rc == 0 and "model xia" in out and "solver xia/" in out and "analysed: the last period" in out
            and "thresholded" in out, out[-400:])
    rc, out, err = run(exe, ["run", scene6, "--model", "exact", "--periods", "0.5"])
    c.check("run --periods 0.5 (human): says half a period was analysed, no per-period numbers",
            rc == 0 and "0.5 of a period" in out and "stops in the window" in out
            and "stops/period" not in out, out[-400:])

    # ---- a short run and a run that does not finish
    rc, out, err = run(exe, ["run", scene6, "--duration", "3", "--json"])
    js = one_json_object(out) or {}
    c.check("run --duration 3 (0.095 period): window_kind short_run, per-period numbers null, "
            "counts of the window", rc == 0 and js.get("window_kind") == "short_run"
            and js.get("stops_per_period") is None and js.get("orbit") is None
            and is_num(js.get("stops_in_window")) and abs(js.get("window_periods", 0) - 3 / (10 * math.pi)) < 1e-12,
            str({k: js.get(k) for k in ("window_kind", "stops_per_period", "orbit", "window_periods")}))
    # 4000 steps: above the 3 200 that dopri5's largest step (2 pi/16) needs over 40 periods at
    # least (a budget below that is refused before the run, exit 2), far below the 31 229 it takes
    budget = write(os.path.join(tmp, "budget.toml"), fig6("xia", 40, "max_steps = 4000\n"))
    rc, out, err = run(exe, ["run", budget, "--json"])
    js = one_json_object(out) or {}
    nulls = ["max_abs_x", "max_abs_y", "stops_per_period", "stick_fraction", "orbit", "window",
             "steady_residual"]
    c.check("a run that stops at its step budget: exit 1, status step_budget, window_kind none, "
            "every statistic null (the record would have begun later), the final state the one "
            "reached at t_end",
            rc == 1 and js.get("status") == "step_budget" and js.get("window_kind") == "none"
            and all(js.get(k, 0) is None for k in nulls) and js.get("steady") is False
            and is_num(js.get("t_end")) and isinstance(js.get("final_state"), list)
            and js["final_state"][0] == js["t_end"] and 0 < js["t_end"] < 40 * 10 * math.pi,
            f"rc={rc} " + str({k: js.get(k) for k in nulls + ["final_state"]}))
    final_without_out = js.get("final_state")
    out_dir = os.path.join(tmp, "budget-out")
    rc, out, err = run(exe, ["run", budget, "--json", "--out", out_dir])
    js = one_json_object(out) or {}
    c.check("... with --out (streamed from t = 0): the same final state to the last bit, the "
            "statistics still null, summary.json written", rc == 1 and js.get("max_abs_x", 0) is None
            and isinstance(js.get("final_state"), list) and js["final_state"] == final_without_out
            and os.path.isfile(os.path.join(out_dir, "summary.json")), f"rc={rc} {js.get('final_state')}")

    # ---- --out
    out_dir = os.path.join(tmp, "out")
    rc, out, err = run(exe, ["run", scene6, "--model", "xia", "--out", out_dir, "--json"])
    files = sorted(os.listdir(out_dir)) if os.path.isdir(out_dir) else []
    c.check("run --out DIR: exit 0, DIR holds trajectory.csv, summary.json and the manifest",
            rc == 0 and files == [".coulomb2d-output", "summary.json", "trajectory.csv"], f"rc={rc} {files}")
    if "trajectory.csv" in files:
        with open(os.path.join(out_dir, "trajectory.csv"), newline="") as f:
            rows = list(csv.reader(f))
        c.check("trajectory.csv: header t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode",
                rows and rows[0] == ["t", "x", "y", "vx", "vy", "F_mu_x", "F_mu_y", "theta", "mode"],
                str(rows[:1]))
        body = rows[1:]
        ok_rows = all(len(r) == 9 and r[8] in ("0", "1") and all(_ is not None for _ in map(float, r[:8]))
                      for r in body)
        times = [float(r[0]) for r in body]
        c.check("trajectory.csv: rows of 9 numbers, mode 0 or 1, time non-decreasing from 0",
                len(body) > 100 and ok_rows and times == sorted(times) and times[0] == 0.0,
                f"{len(body)} rows")
    if "summary.json" in files:
        with open(os.path.join(out_dir, "summary.json"), encoding="utf-8") as f:
            detail = json.load(f)
        brief = one_json_object(out) or {}
        c.check("summary.json = the --json summary plus stick_intervals, all_stick_intervals, events",
                set(detail) == set(brief) | DETAIL and all(detail[k] == brief[k] for k in brief),
                f"extra {sorted(set(detail) - set(brief))}")
        if "trajectory.csv" in files:
            c.check("the CSV's last row is the summary's final_state",
                    [float(x) for x in body[-1][:5]] == detail["final_state"])
    with open(os.path.join(out_dir, ".coulomb2d-output"), encoding="utf-8") as f:
        c.check("the manifest names its writer and lists exactly the files",
                f.read() == "coulomb2d output folder, written by coulomb2d run\nsummary.json\ntrajectory.csv\n")

    # ---- bad input: exit 2, the file and the key named, nothing written, no JSON
    BAD = {
        "mu_s < mu_k": ("mu_s = 0.4", "mu_s = 0.1", "mu_s"),
        "misspelt key": ("mu_k = 0.4", "mu_kk = 0.4", "mu_kk"),
        "NaN": ("xi = 1.0", "xi = nan", "xi"),
        "negative alpha": ("alpha = 1000.0", "alpha = -5.0", "alpha"),
        "wrong type": ("beta = 0.5", 'beta = "half"', "beta"),
    }
    for i, (label, (a, b, key)) in enumerate(BAD.items()):
        path = write(os.path.join(tmp, f"bad-{i}.toml"), fig6("xia").replace(a, b, 1))
        out_dir = os.path.join(tmp, f"bad-out-{i}")
        rc, out, err = run(exe, ["run", path, "--out", out_dir, "--json"])
        msg = out + err
        left = [f for f in os.listdir(tmp) if f.startswith(f"bad-out-{i}")]
        c.check(f"bad input ({label}): exit 2, names the file and {key}, writes nothing, no JSON",
                rc == 2 and path in msg and key in msg and not left and not json_objects(out),
                f"rc={rc} left={left} {msg.strip()[:160]!r}")
    for args, needle in ((["--alpha", "-1e-300"], "--alpha = -1e-300"),
                         (["--periods", "0"], "--periods = 0"),
                         (["--out", ""], '--out ""'),
                         (["--model", "nope"], "--model = nope")):
        rc, out, err = run(exe, ["run", scene6, *args, "--json"])
        c.check(f"run {' '.join(args) or '(empty)'}: exit 2, echoes the value as typed",
                rc == 2 and needle in err and not json_objects(out), f"rc={rc} {err.strip()[:160]!r}")

    # ---- reference subcommands
    REF = [
        (["denhartog", "--beta", "1", "--Omega", "1.3", "--xi", "0.2", "--mu-k", "0.3"],
         {"exists": bool, "failed_condition": (str, type(None)), "amplitude": NUM, "phase": NUM,
          "phi_min": NUM, "turning_force": NUM}),
        (["boundary", "--Omega", "0.7", "--xi", "0.5"],
         {"mu_over_beta": NUM, "failed_above": str, "turning_point_fails_above": bool}),
        (["circle", "--beta", "0.5", "--Omega", "0.2", "--xi", "1", "--mu-k", "0.4"],
         {"moves": bool, "exists": bool, "radius": NUM, "phase": NUM}),
        (["two-stop", "--beta", "1", "--Omega", "0.5", "--xi", "0.5", "--mu-k", "0.3"],
         {"exists": bool, "stick_position": NUM, "stick_fraction": NUM, "breakaway_phase": NUM,
          "slide_time": NUM, "reason": str}),
        (["free-decay", "--x0", "3", "--xi", "0.1", "--mu-k", "0.2"],
         {"extremes": list, "half_period": NUM}),
    ]
    for args, keys in REF:
        rc, out, err = run(exe, ["reference", *args, "--json"])
        js = one_json_object(out) or {}
        bad = [k for k, t in keys.items() if k not in js or not isinstance(js[k], t)]
        c.check(f"reference {args[0]} --json: exit 0, keys {sorted(keys)} of their types",
                rc == 0 and not bad and set(js) == set(keys), f"rc={rc} bad {bad} got {sorted(js)}")
    rc, out, err = run(exe, ["reference", "chart", "--json"])
    try:
        rows = json.loads(out)
    except ValueError:
        rows = None
    c.check("reference chart --json: an array of rows {Omega, xi, mu_over_beta, failed_above, "
            "turning_point_fails_above}", rc == 0 and isinstance(rows, list) and rows and all(
                set(r) == {"Omega", "xi", "mu_over_beta", "failed_above", "turning_point_fails_above"}
                for r in rows))
    for args, needle in ((["denhartog", "--beta", "1", "--Omega", "1e85", "--xi", "0.2", "--mu-k", "0.3"], "--Omega"),
                         (["two-stop", "--beta", "1", "--Omega", "1e-6", "--xi", "0.5", "--mu-k", "0.3"], "--Omega"),
                         (["circle", "--beta", "1", "--Omega", "0.5", "--xi", "1e13", "--mu-k", "0.3"], "--xi"),
                         (["denhartog", "--beta", "-1e-300", "--Omega", "1", "--xi", "0.2", "--mu-k", "0.3"], "-1e-300")):
        rc, out, err = run(exe, ["reference", *args, "--json"], timeout=20)
        c.check(f"reference {' '.join(args)}: exit 2 naming {needle}, at once",
                rc == 2 and needle in err and not out.strip(), f"rc={rc} {err.strip()[:160]!r}")
    rc, out, err = run(exe, ["reference", "denhartog", "--beta", "1e155", "--Omega", "1.3", "--xi",
                             "0.2", "--mu-k", "3e154", "--json"])
    js = one_json_object(out) or {}
    c.check("reference denhartog at beta 1e155: exists, X0/beta as at beta 1 (scaled arithmetic)",
            rc == 0 and js.get("exists") is True and abs(js["amplitude"] / 1e155 - 1.06099863882083) < 1e-12,
            str(js))
finally:
    shutil.rmtree(tmp, ignore_errors=True)

sys.exit(c.finish())
