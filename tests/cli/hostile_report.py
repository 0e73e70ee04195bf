#!/usr/bin/env python3
"""report/make_report.py under hostile or careless use (docs/outputs.md): bad --build and --out
give a message and exit 1, never a traceback, and write nothing; the earlier report is kept until
the new one is complete (a mount point, a read-only or immutable folder, a user's file in it, an
interrupt); missing or partial reproductions fail --strict; paths that are not UTF-8 work.

Usage: hostile_report.py path/to/make_report.py path/to/report/tests/fixture
(cases that need root are reported as skipped and counted in the closing line)."""
import os
import shutil
import signal
import subprocess
import sys
import time

from clitest import Checks

if len(sys.argv) != 3:
    sys.exit(__doc__)
make, fixture = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
c = Checks()
base = os.path.realpath(__import__("tempfile").mkdtemp(prefix="coulomb2d-hostile-report-"))
root = os.geteuid() == 0


def report(build, out, *extra, timeout=120):
    r = subprocess.run([sys.executable, make, "--build", build, "--out", out, *extra],
                       capture_output=True, timeout=timeout)
    return r.returncode, r.stdout.decode("utf-8", "replace"), r.stderr.decode("utf-8", "replace")


def listing(folder):
    out = {}
    for dirpath, _, files in os.walk(folder):
        for f in files:
            p = os.path.join(dirpath, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, folder)] = fh.read()
    return out


def debris(parent, name):
    return sorted(f for f in os.listdir(parent) if f.startswith(name + ".partial-")
                  or f.startswith(name + ".old-"))


def clean(rc, err):
    """A refusal: non-zero, a make_report message, no Python traceback."""
    return rc != 0 and "make_report: error:" in err and "Traceback" not in err


def chattr(flag, path):
    return shutil.which("chattr") and subprocess.run(["chattr", flag, path],
                                                     capture_output=True).returncode == 0


try:
    build = os.path.join(base, "build")
    shutil.copytree(fixture, build)
    rep = os.path.join(base, "rep")
    rc, out, err = report(build, rep, "--strict")
    c.check("the fixture's report is written (exit 0)", rc == 0, err[-300:])
    before = listing(rep)

    # ---- bad --build
    for extra in ([], ["--strict"]):
        rc, out, err = report("/nonexistent", os.path.join(base, "r-none"), *extra)
        c.check(f"--build /nonexistent {' '.join(extra)}: exit 1 with a message, nothing written",
                clean(rc, err) and "--build" in err and not os.path.exists(os.path.join(base, "r-none")),
                f"rc={rc} {err.strip()[-200:]!r}")
    empty = os.path.join(base, "empty-build")
    os.mkdir(empty)
    rc, out, err = report(empty, os.path.join(base, "r-empty"), "--strict")
    c.check("--build of an empty folder: exit 1, not a build folder", clean(rc, err), f"rc={rc} {err!r}")

    # ---- bad --out
    afile = os.path.join(base, "afile")
    open(afile, "w").write("x")
    rc, out, err = report(build, os.path.join(afile, "x"))
    c.check("--out afile/x: exit 1 with a message, no traceback", clean(rc, err), f"rc={rc} {err!r}")
    write_user = dict(before)
    with open(os.path.join(rep, "my-notes.txt"), "w") as f:
        f.write("mine")
    rc, out, err = report(build, rep)
    c.check("--out an earlier report holding a user's file: exit 1, nothing deleted",
            clean(rc, err) and "my-notes.txt" in err and listing(rep) == {**before, "my-notes.txt": b"mine"},
            f"rc={rc} {err.strip()!r}")
    if os.path.exists(os.path.join(rep, "my-notes.txt")):
        os.unlink(os.path.join(rep, "my-notes.txt"))
    if not root:
        os.chmod(rep, 0o555)
        how, undo = "mode 555", lambda: os.chmod(rep, 0o755)
    elif chattr("+i", rep):
        how, undo = "chattr +i", lambda: chattr("-i", rep)
    else:
        how, undo = None, lambda: None
    if how:
        try:
            rc, out, err = report(build, rep)
            c.check(f"--out a read-only earlier report ({how}): exit 1 with a message, the report "
                    f"intact", clean(rc, err) and listing(rep) == before and not debris(base, "rep"),
                    f"rc={rc} {err.strip()!r}")
            rc, out, err = report(build, os.path.join(rep, "inner"))
            c.check(f"--out inside a read-only folder ({how}): exit 1 with a message",
                    clean(rc, err), f"rc={rc} {err.strip()!r}")
        finally:
            undo()
    else:
        c.skip("--out a read-only earlier report", "root without chattr +i")

    mnt = os.path.join(base, "mnt")
    os.mkdir(mnt)
    mounted = root and subprocess.run(["mount", "-t", "tmpfs", "-o", "size=32m", "tmpfs", mnt],
                                      capture_output=True).returncode == 0
    if mounted:
        try:
            shutil.copytree(rep, mnt, dirs_exist_ok=True)  # an earlier report on the mount point
            rc, out, err = report(build, mnt)
            c.check("--out a mount point holding an earlier report: exit 1 naming the mount point, "
                    "the earlier report intact", clean(rc, err) and "mount point" in err
                    and listing(mnt) == before, f"rc={rc} {err.strip()!r}")
        finally:
            subprocess.run(["umount", mnt], capture_output=True)
    else:
        c.skip("--out a mount point", "needs root and mount -t tmpfs")

    # ---- missing and partial reproductions fail --strict
    b2 = os.path.join(base, "build-partial")
    shutil.copytree(fixture, b2)
    os.makedirs(os.path.join(b2, "reproductions", "fig7"))
    open(os.path.join(b2, "reproductions", "fig7", "fig7.png"), "wb").write(b"\x89PNG")
    rc, out, err = report(b2, os.path.join(base, "r-partial"), "--strict")
    c.check("a figure folder without results.json: --strict exits 1 naming it",
            rc == 1 and "fig7" in err and "without results.json" in err, f"rc={rc} {err.strip()[-300:]!r}")
    rc, out, err = report(b2, os.path.join(base, "r-partial2"))
    page = open(os.path.join(base, "r-partial2", "index.html"), encoding="utf-8").read() if rc == 0 else ""
    c.check("... without --strict: written, the problem at the top of the page",
            rc == 0 and "Problems found" in page and "fig7" in page, f"rc={rc}")
    shutil.rmtree(os.path.join(b2, "reproductions", "fig7"))
    os.makedirs(os.path.join(b2, "reproductions", "fig6.partial-12345"))
    rc, out, err = report(b2, os.path.join(base, "r-staging"), "--strict")
    c.check("a staging folder in reproductions/: --strict exits 1", rc == 1 and "staging" in err,
            f"rc={rc} {err.strip()[-200:]!r}")
    shutil.rmtree(os.path.join(b2, "reproductions", "fig6.partial-12345"))
    os.makedirs(os.path.join(b2, "bin"))
    open(os.path.join(b2, "bin", "fig8"), "w").write("")
    rc, out, err = report(b2, os.path.join(base, "r-missing"), "--strict")
    c.check("a figure that is built but has not run: --strict exits 1 naming it",
            rc == 1 and "fig8" in err and "has not run" in err, f"rc={rc} {err.strip()[-200:]!r}")
    b3 = os.path.join(base, "build-none")
    os.makedirs(os.path.join(b3, "reproductions"))
    open(os.path.join(b3, "CMakeCache.txt"), "w").write("")
    rc, out, err = report(b3, os.path.join(base, "r-none2"), "--strict")
    c.check("a build without any results: --strict exits 1", rc == 1 and "no reproduction results" in err,
            f"rc={rc} {err.strip()[-200:]!r}")

    # ---- a path that is not UTF-8
    lat = os.path.join(base, os.fsdecode(b"caf\xe9"))
    rc, out, err = report(build, lat)
    ok = False
    if rc == 0:
        page = open(os.path.join(lat, "index.html"), "rb").read()
        try:
            ok = "not UTF-8" in page.decode("utf-8")
        except UnicodeDecodeError:
            ok = False
    c.check("--out a Latin-1 folder: written, valid UTF-8, the replacement named", ok,
            f"rc={rc} {err.strip()[-200:]!r}")

    # ---- interrupted: the earlier report stays, no staging folder
    p = subprocess.Popen([sys.executable, make, "--build", build, "--out", rep],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    staged = False
    t0 = time.time()
    while time.time() - t0 < 30 and p.poll() is None and not staged:
        staged = bool(debris(base, "rep"))
        time.sleep(0.001)
    if staged:
        p.send_signal(signal.SIGTERM)
    p.wait()
    if staged and p.returncode == -signal.SIGTERM:
        c.check("kill -TERM while the report is written: the earlier report intact, no staging folder",
                listing(rep) == before and not debris(base, "rep"), f"debris={debris(base, 'rep')}")
    else:
        c.skip("kill -TERM while the report is written", f"it finished first (rc={p.returncode})")

    # ---- concurrent writers
    together = os.path.join(base, "together")
    procs = [subprocess.Popen([sys.executable, make, "--build", build, "--out", together],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE) for _ in range(3)]
    codes = [p.wait() for p in procs]
    c.check("three concurrent reports into one new folder: all exit 0, one whole report, no debris",
            codes == [0, 0, 0] and os.path.isfile(os.path.join(together, "index.html"))
            and not debris(base, "together"), f"codes={codes} debris={debris(base, 'together')}")
finally:
    if root:
        chattr("-i", os.path.join(base, "rep"))
    subprocess.run(["umount", os.path.join(base, "mnt")], capture_output=True)
    shutil.rmtree(base, ignore_errors=True)

sys.exit(c.finish())
