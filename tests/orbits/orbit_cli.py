#!/usr/bin/env python3
"""`coulomb2d orbit`: the JSON fields of issue 15 for a converged orbit (exit 0), and bad input
refused with exit code 2, a message naming the file or option, and nothing on stdout.
Usage: orbit_cli.py COULOMB2D SOURCE_DIR"""
import json
import math
import os
import subprocess
import sys
import tempfile

exe, src = sys.argv[1], sys.argv[2]
scenes = os.path.join(src, "reproductions", "scenes")
failures = []


def run(*args):
    return subprocess.run([exe, "orbit", *args], capture_output=True, text=True, timeout=300)


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


# a converged orbit: the fields of issue 15
r = run(os.path.join(scenes, "fig6.toml"), "--model", "exact", "--json")
expect(r.returncode == 0, f"fig6 exit {r.returncode}: {r.stderr}")
j = json.loads(r.stdout)
for key in ["model", "period", "fixed_point", "residual", "newton_iterations", "converged",
            "multipliers", "spectral_radius", "stable", "differentiable", "stops_per_period",
            "max_abs_x", "max_abs_y", "stats"]:
    expect(key in j, f"key {key}")
expect(j["model"] == "exact" and j["converged"] is True, "model exact, converged")
expect(len(j["fixed_point"]) == 4, "fixed_point has 4 entries")
expect(abs(j["period"] - 2 * math.pi / 0.2) < 1e-12, "period 2 pi/0.2")
expect(len(j["multipliers"]) == 4 and all(set(m) == {"re", "im", "abs"} for m in j["multipliers"]),
       "multipliers [{re, im, abs}] x 4")
expect(j["stops_per_period"] == 2, "two stops per period")
expect(j["residual"] <= j["residual_tolerance"], "residual within its tolerance")
expect({"rhs_calls", "periods_integrated"} <= set(j["stats"]), "stats")
expect(isinstance(j["differentiable"], bool) and j["differentiable_reason"], "differentiable")

# --multiple 2: the period doubles, the multipliers square
r2 = run(os.path.join(scenes, "fig6.toml"), "--model", "exact", "--multiple", "2", "--json")
expect(r2.returncode == 0, "fig6 --multiple 2")
j2 = json.loads(r2.stdout)
expect(abs(j2["period"] - 2 * j["period"]) < 1e-12, "multiple 2: period 2 T")
expect(abs(j2["multipliers"][0]["abs"] - j["multipliers"][0]["abs"] ** 2) < 1e-12,
       "multiple 2: mu^2")

# bad input: exit 2, a message, nothing on stdout
with tempfile.TemporaryDirectory() as d:
    series = os.path.join(d, "series.toml")
    with open(os.path.join(d, "f.csv"), "w") as f:
        f.write("t,F\n0,0\n1000,1\n")
    with open(series, "w") as f:
        f.write('title = "series"\n[system]\nxi = 1.0\nmu_k = 0.3\n[forcing.x]\n'
                'series = "f.csv"\n[run]\nmodel = "exact"\nduration = 100\n')
    bad = [
        ([os.path.join(d, "missing.toml")], "missing.toml"),
        ([os.path.join(src, "tests", "scene", "invalid", "alpha_negative.toml")], "run.alpha"),
        ([os.path.join(scenes, "fig6.toml"), "--multiple", "0"], "--multiple"),
        ([os.path.join(scenes, "fig6.toml"), "--rtol", "-1"], "--rtol"),
        ([os.path.join(scenes, "fig6.toml"), "--model", "bogus"], "--model"),
        ([os.path.join(scenes, "fig6.toml"), "--model", "moreau"], "--model"),
        ([series], "forcing.x.series"),
    ]
    for args, word in bad:
        r = run(*args)
        expect(r.returncode == 2, f"{args}: exit {r.returncode}, want 2")
        expect(r.stdout == "", f"{args}: stdout must be empty")
        expect(word in r.stderr, f"{args}: the message names {word!r}: {r.stderr.strip()}")
    expect(sorted(os.listdir(d)) == ["f.csv", "series.toml"], "nothing written")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
