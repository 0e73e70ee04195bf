#!/usr/bin/env python3
"""The command-line overrides of `coulomb2d run` go into the scene before it is validated: each
flag sets its key (its refusal names the flag and the key), the scene is validated once with them
(--duration fixes an incommensurate scene whose file alone is refused), a changed --model drops
the file's method, and a scene without run.model runs the exact model.

Usage: cli_overrides.py path/to/coulomb2d"""
import json
import os
import subprocess
import sys
import tempfile

if len(sys.argv) != 2:
    sys.exit(__doc__)
exe = sys.argv[1]
passed = failed = 0


def check(label, cond, detail=""):
    global passed, failed
    passed, failed = passed + bool(cond), failed + (not cond)
    print(("ok    " if cond else "FAIL  ") + label + ("" if cond or not detail else f"  [{detail}]"))


def run(*args):
    r = subprocess.run([exe, "run", *args], capture_output=True, text=True, timeout=120,
                       stdin=subprocess.DEVNULL)
    return r.returncode, r.stdout, r.stderr


with tempfile.TemporaryDirectory(prefix="coulomb2d-overrides-") as d:
    def scene(name, text):
        p = os.path.join(d, name)
        with open(p, "w", encoding="utf-8") as f:
            f.write(text)
        return p

    inc = scene("incommensurate.toml",
                "[system]\nxi = 0.5\nmu_k = 0.1\n[forcing.x]\nbeta = 1\nOmega = 1\n"
                "[forcing.y]\nbeta = 1\nOmega = 1.4142135623730951\n")
    rc, out, err = run(inc)
    check("incommensurate scene alone: exit 2, run.period", rc == 2 and "run.period" in err, err)
    rc, out, err = run(inc, "--duration", "50", "--json")
    check("... with --duration 50: runs (exit 0)", rc == 0 and json.loads(out)["model"] == "exact",
          err + out[:200])
    rc, out, err = run(inc, "--duration", "5e9")
    check("--duration 5e9: exit 2, names the flag and the key",
          rc == 2 and "--duration = 5e9 (run.duration): must be" in err, err)

    plain = scene("plain.toml", "[system]\nxi = 1.0\nmu_k = 0.4\n[forcing.x]\nbeta = 0.5\n"
                                "Omega = 0.2\n[run]\nperiods = 1\n")
    for flag, value, key in [("--alpha", "-1e-300", "run.alpha"), ("--dt", "0", "run.dt"),
                             ("--rtol", "2", "run.rtol"), ("--atol", "-1", "run.atol"),
                             ("--periods", "0", "run.periods"),
                             ("--duration", "-3", "run.duration"),
                             ("--model", "xai", "run.model"), ("--method", "rk5", "run.method")]:
        rc, out, err = run(plain, flag, value)
        check(f"{flag} {value}: exit 2, '{flag} = {value} ({key})', the value as typed",
              rc == 2 and f"{flag} = {value} ({key})" in err, err)
    rc, out, err = run(plain, "--model", "xai")
    check("--model xai: did you mean 'xia'?", "did you mean 'xia'?" in err, err)
    rc, out, err = run(plain, "--json")
    check("a scene without run.model runs the exact model",
          rc == 0 and json.loads(out)["model"] == "exact", err + out[:200])
    rc, out, err = run(plain, "--model", "xia", "--alpha", "100", "--json")
    check("--model xia --alpha 100 runs Xia's model",
          rc == 0 and json.loads(out)["model"] == "xia", err + out[:200])

    rk4 = scene("rk4.toml", "[system]\nxi = 1.0\nmu_k = 0.4\n[forcing.x]\nbeta = 0.5\nOmega = 0.2\n"
                            "[run]\nmodel = \"xia\"\nmethod = \"rk4\"\nperiods = 1\n")
    rc, out, err = run(rk4, "--model", "exact", "--json")
    check("--model exact drops the file's method rk4 (the exact model's own method runs)",
          rc == 0 and json.loads(out)["model"] == "exact", err + out[:200])
    rc, out, err = run(rk4, "--method", "event")
    check("--method event on a xia scene: exit 2, does not fit model \"xia\"",
          rc == 2 and "--method = event (run.method): does not fit model \"xia\"" in err,
          err)

print(f"{passed} passed, {failed} failed, 0 skipped")
sys.exit(1 if failed else 0)
