#!/usr/bin/env python3
"""Outputs under hostile or careless use: `coulomb2d run --out` and `coulomb2d reproduce --out`
(docs/outputs.md). No user string reaches a shell; paths with quotes or bytes that are not UTF-8
work; an interrupted, killed, concurrent or refused write leaves the earlier output intact and no
staging folder behind; a folder of someone else's files, a read-only or immutable folder and a
mount point are refused before the run.

Usage: hostile_outputs.py path/to/coulomb2d
(the figure executables are looked up beside it; cases that need root or a tool that is missing
are reported as skipped and counted in the closing line)."""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import clitest
from clitest import Checks, fig6, one_json_object, run, write

exe = clitest.exe_arg(__doc__)
bindir = os.path.dirname(os.path.abspath(exe))
c = Checks()
base = clitest.temp_folder("coulomb2d-hostile-")
root = os.geteuid() == 0
LATIN1 = os.fsdecode(b"caf\xe9")  # a Latin-1 name: the byte 0xE9 alone is not UTF-8


def listing(folder):
    """{relative path: bytes} of every file under folder (the whole content, to compare)."""
    out = {}
    for dirpath, _, files in os.walk(folder):
        for f in files:
            p = os.path.join(dirpath, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, folder)] = fh.read()
    return out


def debris(parent, name):
    """Staging (.partial-PID) or aside (.old-PID) folders of `name` left in parent."""
    return sorted(f for f in os.listdir(parent) if f.startswith(name + ".partial-")
                  or f.startswith(name + ".old-"))


def figures_drawn(folder):
    """The figures results.json lists, when every one has a non-empty PNG and SVG (else [])."""
    res = os.path.join(folder, "results.json")
    try:
        figs = json.load(open(res, encoding="utf-8")).get("figures", [])
        ok = all(os.path.getsize(os.path.join(folder, f[k])) > 0 for f in figs for k in ("png", "svg"))
    except (OSError, ValueError, KeyError):
        return []
    return figs if ok else []


def wait_for_staging(parent, name, proc, timeout=30.0):
    t0 = time.time()
    while time.time() - t0 < timeout and proc.poll() is None:
        if any(f.startswith(name + ".partial-") for f in os.listdir(parent)):
            return True
        time.sleep(0.005)
    return False


def chattr(flag, path):
    if not shutil.which("chattr"):
        return False
    return subprocess.run(["chattr", flag, path], capture_output=True).returncode == 0


try:
    scene = write(os.path.join(base, "fig6.toml"), fig6("exact", 2))
    long_scene = write(os.path.join(base, "long.toml"), fig6("xia", 5000))

    # ---- 1. no shell: a path made to break out of a quoted shell string
    evil = os.path.join(base, "x'; touch PWNED; echo '")
    rc, out, err = run(exe, ["reproduce", "denhartog", "--out", evil], cwd=base)
    pwned = [p for p in (os.path.join(base, "PWNED"), os.path.join(evil, "PWNED"), "PWNED")
             if os.path.exists(p)]
    c.check("reproduce --out \"x'; touch PWNED; echo '\": runs no command, draws its figures",
            rc == 0 and not pwned and figures_drawn(evil),
            f"rc={rc} pwned={pwned} {err.strip()[-200:]!r}")
    rc, out, err = run(os.path.join(bindir, "denhartog"), ["--out", evil + "2"], cwd=base)
    c.check("the figure executable too (denhartog --out ...)",
            rc == 0 and not os.path.exists(os.path.join(base, "PWNED")), f"rc={rc}")

    # ---- 2. a quote in a path
    obrien = os.path.join(base, "O'Brien")
    os.mkdir(obrien)
    rc, out, err = run(exe, ["reproduce", "denhartog", "--out", os.path.join(obrien, "dh")])
    figs = figures_drawn(os.path.join(obrien, "dh"))
    c.check("reproduce --out O'Brien/dh: exit 0, every figure listed drawn as PNG and SVG",
            rc == 0 and figs, f"rc={rc} {err.strip()[-200:]!r}")
    env = dict(os.environ, PATH="/nonexistent")
    r = subprocess.run([exe, "reproduce", "denhartog", "--out", os.path.join(base, "no-gnuplot")],
                       capture_output=True, text=True, env=env)
    c.check("without gnuplot: exit 1, an error line and a failed check (not a silent pass)",
            r.returncode == 1 and "could not draw" in r.stderr and "_figure_drawn" in r.stdout,
            f"rc={r.returncode} {r.stderr[-200:]!r}")

    # ---- 3. paths that are not UTF-8
    lat = os.path.join(base, LATIN1)
    os.mkdir(lat)
    lat_scene = write(os.path.join(lat, "fig6.toml"), fig6("exact", 2))
    rc, out, err = run(exe, ["run", lat_scene, "--json"])
    js = one_json_object(out) or {}
    c.check("run SCENE --json with a Latin-1 path: exit 0, one JSON object, the byte as U+FFFD, "
            "replaced_invalid_utf8 names scene", rc == 0 and "caf\ufffd" in js.get("scene", "")
            and js.get("replaced_invalid_utf8") == ["scene"], f"rc={rc} {err.strip()[-200:]!r}")
    lat_out = os.path.join(lat, "out")
    rc, out, err = run(exe, ["run", lat_scene, "--out", lat_out])
    c.check("run --out into a Latin-1 folder: exit 0, summary.json valid UTF-8, no staging folder",
            rc == 0 and json.load(open(os.path.join(lat_out, "summary.json"), encoding="utf-8"))
            and not debris(lat, "out"), f"rc={rc} {err.strip()[-200:]!r}")
    rc, out, err = run(exe, ["reproduce", "denhartog", "--out", os.path.join(lat, "dh")])
    res = os.path.join(lat, "dh", "results.json")
    rj = json.load(open(res, encoding="utf-8")) if os.path.isfile(res) else {}
    c.check("reproduce --out a Latin-1 folder: exit 0, results.json valid UTF-8 naming the "
            "replacement", rc == 0 and rj.get("replaced_invalid_utf8") == ["command"]
            and not debris(lat, "dh"), f"rc={rc} {err.strip()[-200:]!r}")

    # ---- 4. refused before the run, nothing touched
    user = os.path.join(base, "users-folder")
    os.mkdir(user)
    write(os.path.join(user, "thesis.tex"), "precious")
    t0 = time.time()
    rc, out, err = run(exe, ["run", long_scene, "--out", user, "--json"])
    c.check("run --out a folder of someone else's files: exit 2 before the run, the file intact",
            rc == 2 and time.time() - t0 < 5 and listing(user) == {"thesis.tex": b"precious"}
            and not debris(base, "users-folder") and not out.strip(), f"rc={rc} {err.strip()!r}")
    rc, out, err = run(exe, ["reproduce", "denhartog", "--out", user])
    c.check("reproduce --out the same: exit 2, the file intact",
            rc == 2 and listing(user) == {"thesis.tex": b"precious"}, f"rc={rc} {err.strip()!r}")

    earlier = os.path.join(base, "earlier")
    rc, _, _ = run(exe, ["run", scene, "--out", earlier])
    before = listing(earlier)
    c.check("an earlier output to protect", rc == 0 and "summary.json" in before)
    write(os.path.join(earlier, "notes.txt"), "mine")
    rc, out, err = run(exe, ["run", scene, "--out", earlier])
    c.check("a file added to an earlier output: refused (exit 2), nothing deleted",
            rc == 2 and "notes.txt" in err and listing(earlier) == {**before, "notes.txt": b"mine"},
            f"rc={rc} {err.strip()!r}")
    if os.path.exists(os.path.join(earlier, "notes.txt")):
        os.unlink(os.path.join(earlier, "notes.txt"))

    if not root:
        os.chmod(earlier, 0o555)
        how, undo = "mode 555", lambda: os.chmod(earlier, 0o755)
    elif chattr("+i", earlier):
        how, undo = "chattr +i", lambda: chattr("-i", earlier)
    else:
        how, undo = None, lambda: None
    if how:
        try:
            t0 = time.time()
            rc, out, err = run(exe, ["run", long_scene, "--out", earlier])
            c.check(f"run --out an earlier output that is read-only ({how}): exit 2 before the run, "
                    f"the output intact", rc == 2 and time.time() - t0 < 5 and listing(earlier) == before
                    and not debris(base, "earlier"), f"rc={rc} {err.strip()!r}")
        finally:
            undo()
    else:
        c.skip("run --out a read-only earlier output", "root without chattr +i")

    mnt = os.path.join(base, "mnt")
    os.mkdir(mnt)
    mounted = root and subprocess.run(["mount", "-t", "tmpfs", "-o", "size=8m", "tmpfs", mnt],
                                      capture_output=True).returncode == 0
    if mounted:
        try:
            rc, out, err = run(exe, ["run", scene, "--out", mnt])
            c.check("run --out a mount point: exit 2 naming it, nothing written",
                    rc == 2 and "mount point" in err and os.listdir(mnt) == [], f"rc={rc} {err.strip()!r}")
            rc, out, err = run(exe, ["run", scene, "--out", os.path.join(mnt, "out")])
            c.check("... a folder inside it works (exit 0, no staging left)",
                    rc == 0 and os.path.isfile(os.path.join(mnt, "out", "summary.json"))
                    and not debris(mnt, "out"), f"rc={rc} {err.strip()!r}")
        finally:
            subprocess.run(["umount", mnt], capture_output=True)
    else:
        c.skip("run --out a mount point", "needs root and mount -t tmpfs")

    # ---- 5. interrupted runs: SIGTERM, SIGINT keep the earlier output, remove the staging folder
    for sig in (signal.SIGTERM, signal.SIGINT):
        p = subprocess.Popen([exe, "run", long_scene, "--out", earlier], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE)
        staged = wait_for_staging(base, "earlier", p)
        if staged:
            time.sleep(0.2)
            p.send_signal(sig)
        try:
            p.wait(timeout=60)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
        c.check(f"kill -{sig.name[3:]} during a long run --out: ended by the signal, the earlier "
                f"output intact, no staging folder", staged and p.returncode == -sig
                and listing(earlier) == before and not debris(base, "earlier"),
                f"staged={staged} rc={p.returncode} debris={debris(base, 'earlier')}")

    # SIGKILL cannot be caught: the staging folder stays until the next run proves its process dead.
    p = subprocess.Popen([exe, "run", long_scene, "--out", earlier], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    staged = wait_for_staging(base, "earlier", p)
    p.kill()
    p.wait()
    left = debris(base, "earlier")
    rc, out, err = run(exe, ["run", scene, "--out", earlier])
    c.check("kill -KILL: the earlier output intact; the next run removes the dead run's staging "
            "folder", staged and len(left) == 1 and rc == 0 and not debris(base, "earlier"),
            f"left after kill {left}, after the next run {debris(base, 'earlier')}, rc={rc}")
    before = listing(earlier)

    # reproduce, interrupted
    dh = os.path.join(base, "dh")
    rc, _, _ = run(exe, ["reproduce", "fig3", "--out", dh])
    dh_before = listing(dh)
    p = subprocess.Popen([exe, "reproduce", "fig3", "--out", dh], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    staged = wait_for_staging(base, "dh", p)
    if staged:
        time.sleep(0.1)
        p.send_signal(signal.SIGTERM)
    p.wait()
    if staged and p.returncode == -signal.SIGTERM:
        c.check("kill -TERM during reproduce --out: the earlier figures and results.json intact, "
                "no staging folder", rc == 0 and listing(dh) == dh_before and not debris(base, "dh"),
                f"debris={debris(base, 'dh')}")
    else:
        c.skip("kill -TERM during reproduce --out", f"it finished before the signal (rc={p.returncode})")

    # ---- 6. concurrent runs into the same new folder
    together = os.path.join(base, "together")
    procs = [subprocess.Popen([exe, "run", scene, "--out", together, "--json"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE) for _ in range(3)]
    codes = [p.wait() for p in procs]
    files = sorted(os.listdir(together)) if os.path.isdir(together) else []
    c.check("three concurrent runs into one new folder: all exit 0, one whole output, no debris",
            codes == [0, 0, 0] and files == [".coulomb2d-output", "summary.json", "trajectory.csv"]
            and not debris(base, "together"), f"codes={codes} files={files} debris={debris(base, 'together')}")
finally:
    if root:
        chattr("-i", os.path.join(base, "earlier"))
    subprocess.run(["umount", os.path.join(base, "mnt")], capture_output=True)
    shutil.rmtree(base, ignore_errors=True)

sys.exit(c.finish())
