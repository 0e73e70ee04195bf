#!/usr/bin/env python3
"""Bad input at the command line: every scene of the invalid corpus, a missing scene file and an
unwritable --out are refused by `coulomb2d run` with exit code 2, a message naming the file and
the key, no JSON on stdout, and nothing written.

Usage: bad_input.py path/to/coulomb2d path/to/tests/scene/invalid
(the corpus folder holds MANIFEST.tsv: file <TAB> expected key <TAB> expected part of the message)."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

if len(sys.argv) != 3:
    sys.exit(__doc__)
exe, corpus = sys.argv[1], os.path.abspath(sys.argv[2])
if not os.access(exe, os.X_OK):
    sys.exit(f"bad_input.py: {exe} is not an executable")

passed = failed = skipped = 0


def check(label, cond, detail=""):
    global passed, failed
    passed, failed = passed + bool(cond), failed + (not cond)
    print(("ok    " if cond else "FAIL  ") + label + ("" if cond or not detail else f"  [{detail}]"))


def run(args, timeout=120):
    try:
        r = subprocess.run([exe, *args], capture_output=True, text=True, errors="replace",
                           timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return None, "", f"timed out after {timeout} s"
    return r.returncode, r.stdout, r.stderr


def has_json_object(stdout):
    """True when stdout, or any line of it, parses as a JSON object."""
    for text in [stdout, *stdout.splitlines()]:
        try:
            if isinstance(json.loads(text), dict):
                return True
        except ValueError:
            pass
    return False


def leftovers(base, out):
    """Anything the command left behind for --out: the folder itself or a staging folder."""
    name = os.path.basename(out)
    return [f for f in os.listdir(base) if f == name or f.startswith(name + ".")]


def refused(label, scene, out, *needles):
    """Runs `coulomb2d run SCENE --out OUT --json` and checks that it refuses cleanly."""
    rc, stdout, stderr = run(["run", scene, "--out", out, "--json"])
    msg = stdout + stderr
    missing = [n for n in needles if n not in msg]
    left = leftovers(os.path.dirname(out), out) if os.path.isdir(os.path.dirname(out)) else []
    problems = []
    if rc != 2:
        problems.append(f"exit code {rc}, expected 2")
    if missing:
        problems.append(f"message lacks {missing}")
    if os.path.exists(out) or left:
        problems.append(f"left output behind: {left or out}")
    if has_json_object(stdout):
        problems.append("printed a JSON object on stdout")
    check(label, not problems, "; ".join(problems) + f"; output: {msg.strip()[:300]!r}")


manifest = os.path.join(corpus, "MANIFEST.tsv")
entries = []
with open(manifest, encoding="utf-8") as f:
    for line in f:
        line = line.rstrip("\n")
        if not line or line.startswith("#"):
            continue
        name, key, substring = line.split("\t", 2)
        entries.append((name, key, substring))
check(f"the manifest lists at least 30 invalid scenes ({len(entries)})", len(entries) >= 30)

base = tempfile.mkdtemp(prefix="coulomb2d-bad-input-")
try:
    for i, (name, key, substring) in enumerate(entries):
        scene = os.path.join(corpus, name)
        out = os.path.join(base, f"out-{i}")
        refused(f"{name}: exit 2, names the file and {key}, writes nothing", scene, out,
                scene, key, substring)

    # A missing scene file.
    missing_scene = os.path.join(base, "no-such-scene.toml")
    refused("a missing scene file: exit 2, names the file, writes nothing", missing_scene,
            os.path.join(base, "out-missing"), missing_scene, "(file)")

    # A valid scene, short, for the --out cases: the output folder cannot be made.
    valid = os.path.join(base, "valid.toml")
    with open(valid, "w", encoding="utf-8") as f:
        f.write("[system]\nxi = 1.0\nmu_k = 0.4\n[forcing.x]\nbeta = 0.5\nOmega = 0.2\n"
                "[forcing.y]\nbeta = 0.5\nOmega = 0.2\nphi = 0.7853981633974483\n[run]\nperiods = 2\n")
    regular = os.path.join(base, "a-regular-file")
    with open(regular, "w", encoding="utf-8") as f:
        f.write("not a folder\n")

    def refused_out(label, out):
        rc, stdout, stderr = run(["run", valid, "--out", out, "--json"])
        msg = stdout + stderr
        problems = []
        if rc != 2:
            problems.append(f"exit code {rc}, expected 2")
        if out not in msg and "--out" not in msg:
            problems.append("message names neither --out nor the path")
        if has_json_object(stdout):
            problems.append("printed a JSON object on stdout")
        if out.startswith(base) and not os.path.isfile(out) and os.path.exists(out):
            problems.append("created the folder")
        check(label, not problems, "; ".join(problems) + f"; output: {msg.strip()[:300]!r}")

    refused_out("--out under /proc: exit 2, nothing written", "/proc/forbidden/x")
    refused_out("--out under a regular file: exit 2, nothing written", os.path.join(regular, "x"))
    refused_out("--out is an existing regular file: exit 2", regular)
    with open(regular, encoding="utf-8") as f:
        check("--out an existing regular file leaves it untouched", f.read() == "not a folder\n")
    # A folder nothing can be written into. Root ignores permission bits, so as root the folder is
    # made immutable (chattr +i) instead; where neither works the case is skipped, and counted.
    ro = os.path.join(base, "read-only")
    os.mkdir(ro)
    if os.geteuid() != 0:
        os.chmod(ro, 0o555)
        how, undo = "mode 555", lambda: os.chmod(ro, 0o755)
    elif shutil.which("chattr") and subprocess.run(["chattr", "+i", ro],
                                                   capture_output=True).returncode == 0:
        how, undo = "immutable, chattr +i (running as root)", lambda: subprocess.run(["chattr", "-i", ro])
    else:
        how, undo = None, lambda: None
    try:
        if how:
            refused_out(f"--out under a read-only folder ({how}): exit 2, nothing written",
                        os.path.join(ro, "x"))
            check("the read-only folder stays empty", os.listdir(ro) == [])
        else:
            skipped += 1
            print("skip  --out under a read-only folder (root, and chattr +i is not available "
                  "on this filesystem)")
    finally:
        undo()
finally:
    shutil.rmtree(base, ignore_errors=True)

print(f"{passed} passed, {failed} failed, {skipped} skipped")
sys.exit(1 if failed else 0)
