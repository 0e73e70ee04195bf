#!/usr/bin/env python3
"""`coulomb2d run --out` streams trajectory.csv, `--sample-dt H` writes it on a uniform grid, and a
run past the documented limits is refused before it starts (docs/run.md).

usage: run_streaming.py COULOMB2D [--long]

Checks: a streamed run computes what a run without --out computes (the same stats and final state,
to the last bit); --sample-dt rows at exactly k H, one per grid time, the switches as extra rows
marked event = 1 (stops and breakaways: two rows each at one time), every row inside a stop at
rest; --sample-dt without --out, or not > 0, exit 2; the issue's over-limit runs exit 2 naming the
key, in well under a second, with nothing written. --long (label slow): a 10 000-period Fig. 6 run
with --out stays under 50 MiB resident (the children's peak RSS, getrusage), with a 2 GB CSV."""

from __future__ import annotations

import csv
import math
import os
import resource
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clitest  # noqa: E402
from clitest import Checks, fig6, one_json_object, run, write  # noqa: E402


def main() -> int:
    exe = sys.argv[1]
    long = "--long" in sys.argv[2:]
    c = Checks()
    tmp = clitest.temp_folder("coulomb2d-streaming-")
    T = 2 * math.pi / 0.2

    if long:
        scene = write(os.path.join(tmp, "long.toml"), fig6("exact", 10000))
        out = os.path.join(tmp, "long-out")
        t0 = time.time()
        rc, stdout, err = run(exe, ["run", scene, "--out", out, "--json"], timeout=1200)
        wall = time.time() - t0
        rss_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
        size = os.path.getsize(os.path.join(out, "trajectory.csv")) if rc == 0 else 0
        c.check(f"10 000 periods of Fig. 6 (exact) with --out: exit 0, peak resident {rss_mib:.1f} MiB "
                f"< 50 MiB, {size / 1e9:.2f} GB of CSV streamed, {wall:.0f} s",
                rc == 0 and rss_mib < 50 and size > 1e9, f"rc={rc} {err[-300:]}")
        shutil.rmtree(out, ignore_errors=True)
        shutil.rmtree(tmp, ignore_errors=True)
        return c.finish()

    # ---- streaming changes nothing
    scene = write(os.path.join(tmp, "fig6.toml"), fig6("exact", 6))
    rc0, o0, _ = run(exe, ["run", scene, "--json"])
    out = os.path.join(tmp, "out")
    rc1, o1, _ = run(exe, ["run", scene, "--json", "--out", out])
    a, b = one_json_object(o0) or {}, one_json_object(o1) or {}
    # (output_calls: the work of the samples written, counted apart from the solver's)
    sa = {k: v for k, v in a.get("stats", {}).items() if k != "output_calls"}
    sb = {k: v for k, v in b.get("stats", {}).items() if k != "output_calls"}
    c.check("run --out streams: the same steps, f calls, events, final state and statistics as "
            "without --out (last bit)",
            rc0 == rc1 == 0 and a.get("final_state") and a.get("final_state") == b.get("final_state")
            and sa and sa == sb and a.get("max_abs_x") == b.get("max_abs_x"), f"{sa} vs {sb}")
    with open(os.path.join(out, "trajectory.csv"), newline="") as f:
        rows = list(csv.reader(f))
    last = [float(v) for v in rows[-1][:5]]
    c.check("... its trajectory.csv ends at t_end with the final state",
            rows[0] == ["t", "x", "y", "vx", "vy", "F_mu_x", "F_mu_y", "theta", "mode"]
            and last == b["final_state"], f"{last} vs {b.get('final_state')}")

    # ---- --sample-dt
    H = 0.25
    grid = os.path.join(tmp, "grid")
    rc, o, err = run(exe, ["run", scene, "--json", "--out", grid, "--sample-dt", "0.25"])
    js = one_json_object(o) or {}
    with open(os.path.join(grid, "trajectory.csv"), newline="") as f:
        g = list(csv.reader(f))
    head, body = g[0], g[1:]
    c.check("--sample-dt: exit 0, the header has the event column, the same final state as without",
            rc == 0 and head[-1] == "event" and js.get("final_state") == a.get("final_state"), err[-300:])
    grid_rows = [r for r in body if r[-1] == "0"]
    event_rows = [r for r in body if r[-1] == "1"]
    D = 6 * T
    n = math.floor(D / H + 1e-9) + 1
    c.check(f"... {n} grid rows at exactly t = k H (k = 0 .. {n - 1})",
            len(grid_rows) == n and all(float(r[0]) == k * H for k, r in enumerate(grid_rows)),
            f"{len(grid_rows)} rows")
    times = [float(r[0]) for r in event_rows]
    pairs = sum(1 for i in range(len(times) - 1) if times[i] == times[i + 1])
    c.check(f"... the switches as {len(event_rows)} event rows, in pairs at one time ({pairs} pairs; "
            f"Fig. 6: 2 stops, 2 breakaways per period)",
            len(event_rows) >= 2 * 4 * 6 - 2 and pairs * 2 == len(event_rows), f"{len(event_rows)} rows")
    ts = [float(r[0]) for r in body]
    c.check("... rows in time order", all(ts[i] <= ts[i + 1] for i in range(len(ts) - 1)))
    # the event rows come in pairs (before, after); a pair whose 'after' row is stuck (mode 1) is a
    # stop, and the stop lasts to the next pair (its breakaway): every grid row between is at rest
    stuck_ok, inside = True, 0
    for p in range(0, len(event_rows) - 2, 2):
        if event_rows[p + 1][8] != "1":
            continue
        t_stop, t_brk = float(event_rows[p + 1][0]), float(event_rows[p + 2][0])
        for r in grid_rows:
            if t_stop < float(r[0]) < t_brk:
                inside += 1
                stuck_ok &= float(r[3]) == 0.0 and float(r[4]) == 0.0 and r[8] == "1"
    c.check(f"... every grid row inside a stop ({inside} of them) at rest, mode 1: no interpolation "
            "across a switch", stuck_ok and inside > 20)

    # ---- refusals
    rc, o, err = run(exe, ["run", scene, "--sample-dt", "0.1"])
    c.check("--sample-dt without --out: exit 2, says it needs --out", rc == 2 and "--out" in err, err)
    rc, o, err = run(exe, ["run", scene, "--out", os.path.join(tmp, "z"), "--sample-dt", "0"])
    c.check("--sample-dt 0: exit 2, echoes the value, nothing written",
            rc == 2 and "--sample-dt = 0" in err and not os.path.exists(os.path.join(tmp, "z")), err)
    unforced = write(os.path.join(tmp, "unforced.toml"),
                     'title = "u"\n[system]\nxi = 1.0\nmu_k = 10.0\n[start]\nx = 1.0\n'
                     '[run]\nmodel = "exact"\nduration = 1e9\n')
    big = os.path.join(tmp, "big")
    t0 = time.time()
    rc, o, err = run(exe, ["run", unforced, "--out", big], timeout=30)
    c.check("unforced, mu_k = 10, duration 1e9, --out (880 GB before): exit 2 in < 5 s, the rows, "
            "the bytes and the keys named, nothing written",
            rc == 2 and time.time() - t0 < 5 and "1.02e+10 trajectory rows" in err and "run.duration" in err
            and "2.3 TB" in err and not os.path.exists(big), err)
    rc, o, err = run(exe, ["run", unforced, "--out", big, "--sample-dt", "100"], timeout=30)
    c.check("... with --sample-dt 100 (1e7 rows, but 1.02e10 solver samples to resample): exit 2, "
            "nothing written", rc == 2 and "resamples the solver's samples" in err
            and not os.path.exists(big), f"rc={rc} {err[-300:]}")
    rk4 = write(os.path.join(tmp, "rk4.toml"), fig6("xia", 1, "method = \"rk4\"\ndt = 1e-12\n")
                .replace("alpha = 1000.0", "alpha = 1e12"))
    rc, o, err = run(exe, ["run", rk4], timeout=30)
    c.check("alpha 1e12, rk4 dt 1e-12 (2e7-step budget before): exit 2, the steps and run.dt named",
            rc == 2 and "needs 3.14e+13 steps" in err and "run.dt" in err, err)

    shutil.rmtree(tmp, ignore_errors=True)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())
