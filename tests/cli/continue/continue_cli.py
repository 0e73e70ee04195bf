#!/usr/bin/env python3
"""coulomb2d continue: the JSON's keys, the branch against Den Hartog's boundary, --out written
whole, bad input (exit 2, names the file, flag or key, nothing written), a branch that cannot be
continued (exit 1, complete false, says where and why)."""
import json
import os
import subprocess
import sys
import tempfile

EXE = sys.argv[1]
failures = []

SCENE = """title = "1-D"
[system]
xi = 0.5
mu_s = 0.4
mu_k = 0.4
[forcing.x]
beta = 1.0
Omega = 1.0
[run]
model = "exact"
"""


def run(args, cwd):
    return subprocess.run([EXE, "continue"] + args, cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what)


with tempfile.TemporaryDirectory() as d:
    open(os.path.join(d, "s.toml"), "w").write(SCENE)
    r = run(["s.toml", "--param", "forcing.x.Omega", "--from", "0.5", "--to", "1.0", "--json"], d)
    check(r.returncode == 0, "exit 0: " + r.stderr)
    j = json.loads(r.stdout)
    check(j["complete"] and j["status"] == "complete", "complete")
    keys = ["param", "max_abs_x", "max_abs_y", "max_radius", "stops_per_period", "stick_fraction",
            "dissipation_per_period", "multipliers", "stable", "phase"]
    check(all(k in p for p in j["points"] for k in keys), "point keys")
    check(j["points"][0]["param"] == 0.5 and j["points"][-1]["param"] == 1.0, "ends")
    check(j["line"] and j["points"][0]["line"], "line orbits said so")
    sp = [s for s in j["special_points"] if s["kind"] == "stop_count"]
    # Den Hartog's boundary equals mu/beta = 0.4 at Omega 0.6847164058... (reference boundary)
    check(len(sp) == 1 and abs(sp[0]["param"] - 0.68471640588) < 1e-8, "stop change: %s" % sp)

    # --out: the file written whole, the same object
    r = run(["s.toml", "--param", "forcing.x.Omega", "--from", "0.8", "--to", "1.0", "--out",
             "b.json"], d)
    check(r.returncode == 0, "--out exit 0")
    check(json.load(open(os.path.join(d, "b.json")))["complete"], "--out complete")
    check(not [f for f in os.listdir(d) if ".tmp-" in f], "no temporary left")
    r = run(["s.toml", "--param", "forcing.x.Omega", "--from", "0.8", "--to", "1.0", "--out",
             "b.json"], d)
    check(r.returncode == 2 and "--overwrite" in r.stderr, "existing --out refused")

    # bad input: exit 2, the message names what, nothing written
    bad = [
        (["nope.toml", "--param", "forcing.x.Omega", "--from", "1", "--to", "2"], "nope.toml"),
        (["s.toml", "--param", "forcing.x.Omegaa", "--from", "1", "--to", "2"],
         "did you mean 'forcing.x.Omega'"),
        (["s.toml", "--param", "forcing.x.Omega,forcing.x.Omega", "--from", "1", "--to", "2"],
         "given twice"),
        (["s.toml", "--param", "system.xi_x", "--from", "1", "--to", "2"], "system.xi"),
        (["s.toml", "--param", "forcing.x.Omega", "--from", "-1", "--to", "2"], "--from"),
        (["s.toml", "--param", "forcing.x.Omega", "--from", "1", "--to", "1"], "no interval"),
        (["s.toml", "--param", "forcing.x.Omega", "--from", "1", "--to", "2", "--step", "0"],
         "--step"),
        (["s.toml", "--param", "system.mu_k", "--from", "0.1", "--to", "0.5"], "mu_s"),
        (["s.toml", "--param", "forcing.x.Omega", "--from", "1", "--to", "2", "--out",
          "nodir/x.json"], "does not exist"),
    ]
    for args, needle in bad:
        before = sorted(os.listdir(d))
        r = run(args + ["--json"], d)
        check(r.returncode == 2, "exit 2 for %s (got %d)" % (args, r.returncode))
        check(needle in r.stderr, "message names %r: %s" % (needle, r.stderr.strip()))
        check(r.stdout == "", "nothing on stdout for %s" % args)
        check(sorted(os.listdir(d)) == before, "nothing written for %s" % args)

    # a branch that cannot be continued: undamped, at resonance below pi/4 the amplitude grows
    # without bound; continuing towards Omega = 1 fails where and why, exit 1
    open(os.path.join(d, "u.toml"), "w").write(
        SCENE.replace("xi = 0.5", "xi = 0.0").replace("0.4", "0.1"))
    r = run(["u.toml", "--param", "forcing.x.Omega", "--from", "0.5", "--to", "1.0", "--json"], d)
    check(r.returncode == 1, "exit 1 for a branch that ends (got %d: %s)" % (r.returncode, r.stderr))
    if r.stdout:
        j = json.loads(r.stdout)
        check(not j["complete"] and j["status"] == "failed" and "at p = " in j["message"],
              "incomplete branch says where: " + j["message"])
    check("incomplete" in r.stderr, "stderr says incomplete")

print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
