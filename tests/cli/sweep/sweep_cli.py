#!/usr/bin/env python3
"""Command-line tests of `coulomb2d sweep` and `coulomb2d-mpi sweep` (ctest cli_sweep, cli_sweep_mpi).

- bad input: exit code 2, a message naming the file and the key, no output written;
- a point's row equals `coulomb2d run --json` of the same scene written as a file;
- the same bytes for 1 and 2 threads and for shards concatenated;
- a sweep killed with SIGKILL mid-run and continued with --resume gives the uninterrupted bytes;
- points that fail are rows (exit code 1), never missing;
- MPI (with --mpi): 1 and 2 ranks give the threaded bytes, and --resume works across ranks.
Standard library only.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

FAILURES = []
MERGE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "examples",
                     "sweeps", "merge_shards.sh")


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail))
    if not ok:
        FAILURES.append(name)


BASE_1D = """title = "1-D"
[system]
xi = 0.5
mu_k = 0.3
mu_s = 0.3
[forcing.x]
beta = 1.0
Omega = 0.7
[run]
model = "exact"
periods = 8
"""

BASE_2D = """title = "2-D elliptic"
[system]
xi = 0.5
mu_k = 0.3
mu_s = 0.3
[forcing.x]
beta = 1.0
Omega = 0.7
[forcing.y]
beta = 1.0
Omega = 0.7
[run]
model = "exact"
periods = PERIODS
"""

SWEEP_2D = """scene = "base2d.toml"
[[axis]]
key = "forcing.phase_difference"
from = 0.1
to = 1.5707963267948966
count = COUNT
[[axis]]
keys = ["system.mu_k", "system.mu_s"]
values = [0.2, 0.45, 0.7, 1.2]
"""


def write(d, name, text):
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def read(path):
    with open(path, "rb") as f:
        return f.read()


def run(cmd, cwd):
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)


def bad_input(exe, d):
    write(d, "base1d.toml", BASE_1D)
    cases = [
        ("unknown key", "scene = \"base1d.toml\"\n[[axis]]\nkey = \"system.mu_kk\"\nvalues = [1]\n",
         [], "axis[0].key", "did you mean 'system.mu_k'?"),
        ("what misspelt", "scene = \"base1d.toml\"\nwhat = \"orbits\"\n[[axis]]\nkey = \"system.mu_k\"\n"
         "values = [1]\n", [], "what", "must be \"run\" or \"orbit\""),
        ("syntax", "scene = \"base1d.toml\"\n[[axis]\n", [], "(syntax)", "not valid TOML"),
        ("missing base scene", "scene = \"nope.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n",
         [], "scene", "cannot read the scene file"),
        ("bad shard", "scene = \"base1d.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n",
         ["--shard", "3/3"], "--shard", "0 <= i < N"),
        ("zero threads", "scene = \"base1d.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n",
         ["--threads", "0"], "--threads", ">= 1"),
        ("out folder missing", "scene = \"base1d.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [1]\n",
         ["--out", os.path.join(d, "no", "such", "x")], "--out", "does not exist"),
    ]
    for name, text, extra, key, part in cases:
        sweep = write(d, "bad.toml", text)
        before = set(os.listdir(d))
        r = run([exe, "sweep", sweep] + extra, d)
        msg = r.stderr.strip()
        check("bad input, " + name + ": exit code 2", r.returncode == 2, f"{r.returncode}: {msg}")
        check("bad input, " + name + ": the message names the key and what is wrong",
              key in msg and part in msg, msg)
        if not extra:  # a sweep file error (the others name their flag)
            check("bad input, " + name + ": the message starts with the file",
                  msg.startswith("error: " + sweep), msg)
        check("bad input, " + name + ": nothing written", set(os.listdir(d)) == before,
              str(set(os.listdir(d)) - before))
    # An existing output is never overwritten without --overwrite.
    sweep = write(d, "good.toml", "scene = \"base1d.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [0.1]\n")
    r = run([exe, "sweep", sweep, "--out", "kept"], d)
    check("a one-point sweep finishes", r.returncode == 0, r.stdout + r.stderr)
    before = read(os.path.join(d, "kept.csv"))
    r = run([exe, "sweep", sweep, "--out", "kept"], d)
    check("an existing output without --resume: exit code 2", r.returncode == 2, r.stderr)
    check("... and it names the file and the way out", "kept.csv: exists; pass --resume" in r.stderr,
          r.stderr)
    check("... and leaves the file alone", read(os.path.join(d, "kept.csv")) == before)


def rows_equal_run_json(exe, d):
    write(d, "base1d.toml", BASE_1D)
    sweep = write(d, "mu.toml", "scene = \"base1d.toml\"\n[[axis]]\nkeys = [\"system.mu_k\", \"system.mu_s\"]\n"
                  "values = [0.25, 0.8]\n[[axis]]\nkey = \"forcing.x.Omega\"\nvalues = [1.3]\n")
    r = run([exe, "sweep", sweep, "--out", "mu"], d)
    check("sweep of two points: exit code 0", r.returncode == 0, r.stdout + r.stderr)
    rows = [json.loads(l) for l in open(os.path.join(d, "mu.jsonl"))]
    for row, mu in zip(rows, [0.25, 0.8]):
        scene = BASE_1D.replace("mu_k = 0.3", f"mu_k = {mu}").replace("mu_s = 0.3", f"mu_s = {mu}") \
            .replace("Omega = 0.7", "Omega = 1.3")
        path = write(d, f"same_{mu}.toml", scene)
        s = json.loads(run([exe, "run", path, "--json"], d).stdout)
        flat = dict(s)
        for group in ("orbit_shape", "stats"):
            for k, v in s[group].items():
                flat[group + "." + k] = v
        fields = [k for k in row if k not in ("index", "i0", "i1", "status", "message")
                  and not k.startswith(("system.", "forcing."))]
        diff = [k for k in fields if row[k] != flat.get(k)]
        check(f"the row of mu = {mu} equals `run --json` of the same scene file ({len(fields)} fields)",
              not diff and row["status"] == s["status"], str([(k, row[k], flat.get(k)) for k in diff]))
    # CSV and JSON lines: the same rows.
    csv_lines = open(os.path.join(d, "mu.csv")).read().splitlines()
    check("CSV: a header and one line per point", len(csv_lines) == 3, str(len(csv_lines)))


def threads_shards_kill_resume(exe, d, mpi=None, mpirun=None):
    write(d, "base2d.toml", BASE_2D.replace("PERIODS", "6"))
    sweep = write(d, "ell.toml", SWEEP_2D.replace("COUNT", "6"))
    r = run([exe, "sweep", sweep, "--threads", "1", "--out", "one"], d)
    check("24 2-D points, 1 thread: exit code 0", r.returncode == 0, r.stdout + r.stderr)
    want = (read(os.path.join(d, "one.csv")), read(os.path.join(d, "one.jsonl")))
    r = run([exe, "sweep", sweep, "--threads", "2", "--out", "two"], d)
    check("2 threads: the same bytes as 1 thread",
          (read(os.path.join(d, "two.csv")), read(os.path.join(d, "two.jsonl"))) == want)
    csv, jsonl = b"", b""
    for i in range(5):
        r = run([exe, "sweep", sweep, "--shard", f"{i}/5", "--threads", "1"], d)
        part_csv = read(os.path.join(d, f"ell.shard-{i}-of-5.csv"))
        csv += part_csv if i == 0 else part_csv.split(b"\n", 1)[1]
        jsonl += read(os.path.join(d, f"ell.shard-{i}-of-5.jsonl"))
    check("5 shards (default names ell.shard-i-of-5) concatenated: the same bytes", (csv, jsonl) == want)
    if not mpi:  # the documented merge script gives the same bytes, and refuses a missing shard
        r = run(["sh", MERGE, "ell", "5", "merged"], d)
        got = (read(os.path.join(d, "merged.csv")), read(os.path.join(d, "merged.jsonl")))
        check("examples/sweeps/merge_shards.sh: the same bytes", r.returncode == 0 and got == want,
              r.stdout + r.stderr)
        os.remove(os.path.join(d, "ell.shard-3-of-5.jsonl"))
        r = run(["sh", MERGE, "ell", "5", "merged2"], d)
        check("merge_shards.sh refuses a missing shard (exit 2, names it)",
              r.returncode == 2 and "ell.shard-3-of-5.jsonl: missing" in r.stderr, r.stderr)
    if mpi:
        for n in (1, 2):
            r = run([mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(n), mpi, "sweep",
                     sweep, "--out", f"mpi{n}"], d)
            check(f"MPI {n} rank(s): exit code 0", r.returncode == 0, r.stdout + r.stderr)
            got = (read(os.path.join(d, f"mpi{n}.csv")), read(os.path.join(d, f"mpi{n}.jsonl")))
            check(f"MPI {n} rank(s): the same bytes as the threaded run", got == want)

    # Killed mid-run, then --resume: slower points (40 periods), 48 of them.
    write(d, "base2d.toml", BASE_2D.replace("PERIODS", "40"))
    sweep = write(d, "ell.toml", SWEEP_2D.replace("COUNT", "12"))
    r = run([exe, "sweep", sweep, "--out", "ref"], d)
    want = (read(os.path.join(d, "ref.csv")), read(os.path.join(d, "ref.jsonl")))
    rows = want[1].count(b"\n")
    launchers = [] if mpi else [("threads", [exe, "sweep", sweep, "--threads", "2"])]
    if mpi:
        launchers.append(("MPI 2 ranks", [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2",
                                          mpi, "sweep", sweep]))
    for name, cmd in launchers:
        stem = "killed_" + name.split()[0]
        p = subprocess.Popen(cmd + ["--out", stem], cwd=d, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
        path = os.path.join(d, stem + ".jsonl")
        deadline = time.time() + 120
        while time.time() < deadline and p.poll() is None:
            if os.path.exists(path) and read(path).count(b"\n") >= 3:
                break
            time.sleep(0.01)
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        done = read(path).count(b"\n")
        check(f"{name}: killed part-way ({done} of {rows} rows written)", 0 < done < rows)
        cont = [c for c in cmd] + ["--out", stem, "--resume"]
        r = run(cont, d)
        check(f"{name}: --resume after SIGKILL: exit code 0", r.returncode == 0, r.stdout + r.stderr)
        got = (read(os.path.join(d, stem + ".csv")), read(os.path.join(d, stem + ".jsonl")))
        check(f"{name}: --resume after SIGKILL gives the uninterrupted bytes", got == want)
        check(f"{name}: no pending file left", not os.path.exists(os.path.join(d, stem + ".pending")))


def failing_points(exe, d):
    write(d, "base1d.toml", BASE_1D)
    sweep = write(d, "fail.toml", "scene = \"base1d.toml\"\n[[axis]]\nkey = \"system.mu_k\"\n"
                  "values = [0.1, 0.5, 0.2]\n[[axis]]\nkey = \"run.max_steps\"\nvalues = [1]\n")
    r = run([exe, "sweep", sweep, "--out", "fail"], d)
    check("run.max_steps is not sweepable (an integer key): exit code 2", r.returncode == 2, r.stderr)
    sweep = write(d, "fail.toml", "scene = \"base1d.toml\"\n[[axis]]\nkey = \"system.mu_k\"\n"
                  "values = [0.1, 0.5, 0.2]\n")
    r = run([exe, "sweep", sweep, "--out", "fail"], d)
    check("an invalid point (mu_k > mu_s): exit code 1", r.returncode == 1, r.stdout + r.stderr)
    check("... and the summary counts it", "invalid: 1 (first: system.mu_s = 0.3: must be" in r.stdout,
          r.stdout)
    rows = [json.loads(l) for l in open(os.path.join(d, "fail.jsonl"))]
    check("... and its row is there with its status and message",
          [x["status"] for x in rows] == ["finished", "invalid", "finished"]
          and rows[1]["message"].startswith("system.mu_s") and rows[1]["max_abs_x"] is None, str(rows))


MAP_1D = """title = "a small 1-D map"
scene = "base1d.toml"
[[axis]]
key = "forcing.x.Omega"
values = [0.7, 1.0]
[[axis]]
keys = ["system.mu_k", "system.mu_s"]
values = [0.3, 0.6, 0.9, 1.1]
[map]
refine = 1e-9
fields = ["stick_fraction"]
"""


def map_command(exe, d):
    write(d, "base1d.toml", BASE_1D.replace("periods = 8", "periods = 40"))
    for name, text, key, part in [
        ("three axes", MAP_1D + "[[axis]]\nkey = \"run.alpha\"\nvalues = [1]\n", "axis",
         "exactly two [[axis]] tables"),
        ("unknown field", MAP_1D.replace("\"stick_fraction\"", "\"stick_fractoin\""), "map.fields[0]",
         "did you mean 'stick_fraction'?"),
    ]:
        before = set(os.listdir(d))
        r = run([exe, "map", write(d, "badmap.toml", text), "--out", "badmap"], d)
        check(f"map, {name}: exit code 2 naming the key", r.returncode == 2 and key in r.stderr
              and part in r.stderr, f"{r.returncode}: {r.stderr}")
        check(f"map, {name}: nothing written", set(os.listdir(d)) - before <= {"badmap.toml"},
              str(set(os.listdir(d)) - before))
    sweep = write(d, "map1d.toml", MAP_1D)
    r = run([exe, "map", sweep, "--out", "m", "--threads", "2"], d)
    check("map: exit code 0", r.returncode == 0, r.stdout + r.stderr)
    files = sorted(os.listdir(os.path.join(d, "m")))
    check("map: its files (and the manifest of an output folder)",
          files == sorted(["map.png", "map.svg", "map.gp", "map.dat", "grid.csv", "grid.jsonl",
                           "boundary.csv", "map.json", ".coulomb2d-output"]), str(files))
    rows = open(os.path.join(d, "m", "boundary.csv")).read().splitlines()
    header = rows[0].split(",")
    pts = [dict(zip(header, l.split(","))) for l in rows[1:]]
    for Om in ("0.7", "1"):
        ref = json.loads(run([exe, "reference", "boundary", "--Omega", Om, "--xi", "0.5", "--json"], d).stdout)
        want = ref.get("mu_over_beta")
        got = [float(p["system.mu_k"]) for p in pts if p["axis"] == "1" and p["forcing.x.Omega"] == Om
               and p["regime_lo_name"] == "non-stop"]
        check(f"map: the refined non-stop boundary at Omega {Om} is `reference boundary`'s to 1e-8",
              len(got) == 1 and want is not None and abs(got[0] - want) <= 1e-8, f"{got} vs {want}")
        got = [float(p["system.mu_k"]) for p in pts if p["axis"] == "1" and p["forcing.x.Omega"] == Om
               and p["regime_hi_name"] == "rest"]
        check(f"map: the refined rest boundary at Omega {Om} is mu/beta = 1 to 1e-8",
              len(got) == 1 and abs(got[0] - 1) <= 1e-8, str(got))
    r = run([exe, "map", sweep, "--out", "m"], d)
    check("map: an existing folder without --overwrite: exit code 2", r.returncode == 2
          and "exists; pass --overwrite" in r.stderr, r.stderr)
    r = run([exe, "map", sweep, "--out", "m", "--overwrite", "--refine", "0"], d)
    check("map --overwrite --refine 0: no boundary points", r.returncode == 0 and
          len(open(os.path.join(d, "m", "boundary.csv")).read().splitlines()) == 1, r.stdout + r.stderr)
    check("map: no staging folder left", not [f for f in os.listdir(d) if ".partial-" in f])
    os.makedirs(os.path.join(d, "mine"))
    write(os.path.join(d, "mine"), "notes.txt", "a user's file")
    r = run([exe, "map", sweep, "--out", "mine", "--overwrite"], d)
    check("map --overwrite never replaces a folder that is not a coulomb2d output (exit 2)",
          r.returncode == 2 and os.listdir(os.path.join(d, "mine")) == ["notes.txt"], r.stderr)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("coulomb2d")
    ap.add_argument("--mpi", help="coulomb2d-mpi (with --mpirun: the MPI checks only)")
    ap.add_argument("--mpirun")
    a = ap.parse_args()
    d = tempfile.mkdtemp(prefix="coulomb2d_sweep_cli_")
    try:
        if a.mpi:
            threads_shards_kill_resume(a.coulomb2d, d, a.mpi, a.mpirun)
        else:
            bad_input(a.coulomb2d, d)
            rows_equal_run_json(a.coulomb2d, d)
            failing_points(a.coulomb2d, d)
            map_command(a.coulomb2d, d)
            threads_shards_kill_resume(a.coulomb2d, d)
    finally:
        shutil.rmtree(d, ignore_errors=True)
    print(f"{len(FAILURES)} failed" if FAILURES else "all passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
