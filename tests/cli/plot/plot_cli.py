"""`coulomb2d run SCENE --plot DIR [--model M,M2,...]` (docs/run.md, "Plots"), standard library
only. Usage: plot_cli.py COULOMB2D SCENES_DIR. Checks:

* Fig. 6 with --model exact,xia: panels.png (a PNG, not empty), panels.svg (parses as XML, root
  <svg>), panels.gp, panels.dat with one block per model in the order given (14 columns) whose
  rows are exactly the run's samples in the analysed window: the same times, row for row, as the
  rows of `run --out`'s trajectory.csv (the streamed samples) inside summary.json's window; the
  limit circle; summary_<model>.json per model.
* --json with --plot: exactly one JSON object on stdout, the first model's summary.
* a scene without a period (a time series with run.duration): the window is the whole run.
* refusals, exit 2 and nothing written: an unknown, an empty or a repeated model in the list
  (the message names --model and the allowed values); a DIR whose parent is missing; a DIR that
  holds a user's file (kept as it was).
* no shell: a DIR with quotes and $(...) works; a scene title with quotes, a line break and a
  gnuplot system() call is drawn as text (no file appears).
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from clitest import Checks, run  # noqa: E402

ALLOWED = "xia | xia-isotropic | exact | moreau"


def dat_blocks(path):
    """[(header lines, rows)] of a gnuplot .dat file of blank-line separated blocks."""
    blocks, cur = [], None
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line:
                cur = None
                continue
            if cur is None:
                cur = ([], [])
                blocks.append(cur)
            if line.startswith("#"):
                cur[0].append(line)
            else:
                cur[1].append([float(v) for v in line.split()])
    return blocks


def window_times(out_dir):
    """The times of trajectory.csv's rows inside summary.json's window."""
    with open(os.path.join(out_dir, "summary.json")) as f:
        w0, w1 = json.load(f)["window"]
    with open(os.path.join(out_dir, "trajectory.csv")) as f:
        return [float(r["t"]) for r in csv.DictReader(f) if w0 <= float(r["t"]) <= w1]


def main() -> int:
    exe, scenes = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    c = Checks()
    fig6 = os.path.join(scenes, "fig6.toml")
    with tempfile.TemporaryDirectory() as tmp:
        d = os.path.join(tmp, "plot")
        rc, out, err = run(exe, ["run", fig6, "--plot", d, "--model", "exact,xia"])
        c.check("fig6 --plot --model exact,xia: exit 0", rc == 0, err)
        png = os.path.join(d, "panels.png")
        c.check("panels.png is a PNG and not empty", os.path.isfile(png)
                and os.path.getsize(png) > 1000
                and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n")
        try:
            root = ET.parse(os.path.join(d, "panels.svg")).getroot()
            c.check("panels.svg is valid XML with an <svg> root", root.tag.endswith("svg"),
                    root.tag)
        except (ET.ParseError, OSError) as e:
            c.check("panels.svg is valid XML with an <svg> root", False, str(e))
        c.check("panels.gp is there", os.path.isfile(os.path.join(d, "panels.gp")))
        for m in ("exact", "xia"):
            p = os.path.join(d, f"summary_{m}.json")
            ok = os.path.isfile(p) and json.load(open(p)).get("model") == m
            c.check(f"summary_{m}.json is the {m} run's summary", ok)
        blocks = dat_blocks(os.path.join(d, "panels.dat"))
        c.check("panels.dat: a block per model and the limit circle", len(blocks) == 3,
                str(len(blocks)))
        for i, m in enumerate(("exact", "xia")):
            if i >= len(blocks):
                break
            head, rows = blocks[i]
            cols = head[1].lstrip("# ").split() if len(head) > 1 else []
            c.check(f"block {i} is {m}, 14 columns t x y vx vy F_mu_x ...",
                    head and head[0].startswith("# " + m) and len(cols) == 14
                    and cols[:3] == ["t", "x", "y"] and all(len(r) == 14 for r in rows),
                    f"{head} {set(len(r) for r in rows)}")
            o = os.path.join(tmp, "out_" + m)
            rc2, _, err2 = run(exe, ["run", fig6, "--model", m, "--out", o])
            ref = window_times(o) if rc2 == 0 else []
            c.check(f"{m}: the rows are the run's {len(ref)} samples in the window",
                    rc2 == 0 and len(ref) > 50 and len(rows) == len(ref)
                    # .dat numbers have 12 significant digits: half a unit of the last one
                    and all(abs(r[0] - t) <= 5e-12 * abs(t) for r, t in zip(rows, ref)),
                    f"{len(rows)} rows, {len(ref)} samples; {err2}")
        if len(blocks) == 3:
            circle = blocks[2][1]
            mu_s = 0.4  # fig6.toml
            c.check("the limit circle has radius mu_s",
                    len(circle) == 361
                    and all(abs((x * x + y * y) ** 0.5 - mu_s) < 1e-12 for x, y in circle))

        # --json with --plot: one object, the first model's summary.
        d2 = os.path.join(tmp, "plot_json")
        rc, out, err = run(exe, ["run", fig6, "--plot", d2, "--model", "xia,exact", "--json"])
        try:
            obj = json.loads(out)
            one = isinstance(obj, dict) and obj.get("model") == "xia" and out.count("\n") == 1
        except json.JSONDecodeError:
            one = False
        c.check("--json --plot: exactly one JSON object, of the first model", rc == 0 and one,
                out[:200] + err)

        # A time series without a period: the whole run.duration window.
        ts = os.path.join(tmp, "ts")
        os.mkdir(ts)
        for f in ("beyond_timeseries_x.csv", "beyond_timeseries_y.csv"):
            shutil.copy(os.path.join(scenes, f), ts)
        text = open(os.path.join(scenes, "beyond_timeseries.toml")).read()
        text = "\n".join(l for l in text.splitlines() if not l.startswith("period"))
        text = text.replace("duration = 400.0", "duration = 60.0")
        open(os.path.join(ts, "series.toml"), "w").write(text)
        d3 = os.path.join(tmp, "plot_ts")
        rc, out, err = run(exe, ["run", os.path.join(ts, "series.toml"), "--model", "exact",
                                 "--plot", d3, "--json"])
        blocks = dat_blocks(os.path.join(d3, "panels.dat")) if rc == 0 else []
        rows = blocks[0][1] if blocks else []
        c.check("time series: exit 0, the window is the whole run [0, 60]",
                rc == 0 and json.loads(out)["window_kind"] == "whole_run" and rows
                and rows[0][0] == 0.0 and rows[-1][0] == 60.0, err)

        # Refusals: exit 2, the flag and the allowed values named, nothing written.
        for bad, why in (("exact,foo", "'foo' is not a model"), ("exact,,xia", "empty"),
                         ("xia,xia", "listed twice"), ("exact,", "empty")):
            d4 = os.path.join(tmp, "refused")
            rc, out, err = run(exe, ["run", fig6, "--plot", d4, "--model", bad])
            c.check(f"--model {bad}: exit 2 naming --model and {ALLOWED}, nothing written",
                    rc == 2 and "--model" in err and ALLOWED in err and why in err
                    and not os.path.exists(d4) and out == "", err)
        rc, out, err = run(exe, ["run", fig6, "--plot", os.path.join(tmp, "no", "such"),
                                 "--model", "exact"])
        c.check("--plot in a missing parent: exit 2, nothing written",
                rc == 2 and "--plot" in err and not os.path.exists(os.path.join(tmp, "no")), err)
        mine = os.path.join(tmp, "mine")
        os.mkdir(mine)
        open(os.path.join(mine, "notes.txt"), "w").write("mine")
        rc, out, err = run(exe, ["run", fig6, "--plot", mine, "--model", "exact"])
        c.check("--plot DIR holding a user's file: exit 2, the folder as it was",
                rc == 2 and os.listdir(mine) == ["notes.txt"]
                and not [n for n in os.listdir(tmp) if n.startswith("mine.")], err)

        # No shell: quotes and $(...) in DIR; a hostile title is text.
        hostile = os.path.join(tmp, "O'Brien \"x\" $(touch pwned) `touch pwned2`")
        rc, out, err = run(exe, ["run", fig6, "--plot", hostile, "--model", "exact"], cwd=tmp)
        c.check("a DIR with quotes and $(...): exit 0, the panels drawn, no command run",
                rc == 0 and os.path.isfile(os.path.join(hostile, "panels.png"))
                and not os.path.exists(os.path.join(tmp, "pwned"))
                and not os.path.exists(os.path.join(hostile, "pwned")), err)
        evil = os.path.join(tmp, "evil.toml")
        marker = os.path.join(tmp, "gnuplot_ran_it")
        title = f"it's \"{{/Symbol a}}\" '; system(\"touch {marker}\"); print '\\n"
        body = open(fig6).read().split("\n")
        body = [l for l in body if not l.startswith("title")]
        open(evil, "w").write(f"title = {json.dumps(title)}\n" + "\n".join(body))
        d5 = os.path.join(tmp, "evil_plot")
        rc, out, err = run(exe, ["run", evil, "--plot", d5, "--model", "exact"], cwd=tmp)
        c.check("a title with quotes and system(): drawn, nothing run",
                rc == 0 and os.path.isfile(os.path.join(d5, "panels.png"))
                and not os.path.exists(marker), err)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())
