#!/usr/bin/env python3
"""MPI ranks' speed-up (issue 16, "Speed"): the 400-point sweep examples/sweeps/elliptic_400.toml
with `coulomb2d-mpi` on 1 and 2 ranks, interleaved (1, 2, 1, 2, ...), --reps times each; each
output compared byte for byte with a threaded run's. Prints the wall time of each run (mpirun's
start included) and the compute time rank 0 reports, their medians and the ratios.

    python3 sweep/bench/mpi_speedup.py --build build --reps 3
Standard library only.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--sweep", default=os.path.join(os.path.dirname(__file__), "..", "..",
                                                    "examples", "sweeps", "elliptic_400.toml"))
    a = ap.parse_args()
    exe = os.path.join(a.build, "bin", "coulomb2d")
    mpi = os.path.join(a.build, "bin", "coulomb2d-mpi")
    d = tempfile.mkdtemp(prefix="coulomb2d_mpi_speedup_")
    subprocess.run([exe, "sweep", a.sweep, "--threads", "1", "--quiet", "--out", f"{d}/threads"],
                   check=True, capture_output=True)
    want = [open(f"{d}/threads.{e}", "rb").read() for e in ("csv", "jsonl")]
    wall = {1: [], 2: []}
    compute = {1: [], 2: []}
    for rep in range(a.reps):
        for n in (1, 2):
            t0 = time.perf_counter()
            r = subprocess.run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(n), mpi,
                                "sweep", a.sweep, "--quiet", "--overwrite", "--out", f"{d}/mpi{n}"],
                               check=True, capture_output=True, text=True)
            wall[n].append(time.perf_counter() - t0)
            m = re.search(r"computed in ([0-9.eE+-]+) s", r.stdout)
            compute[n].append(float(m.group(1)) if m else float("nan"))
            got = [open(f"{d}/mpi{n}.{e}", "rb").read() for e in ("csv", "jsonl")]
            same = got == want
            print(f"rep {rep + 1}, {n} rank(s): wall {wall[n][-1]:.3f} s, compute {compute[n][-1]:.3f} s, "
                  f"rows {'identical to' if same else 'DIFFERENT from'} the threaded run")
            if not same:
                return 1
    for label, t in (("wall (mpirun start included)", wall), ("compute (rank 0)", compute)):
        m1, m2 = statistics.median(t[1]), statistics.median(t[2])
        print(f"{label}: 1 rank median {m1:.3f} s [{min(t[1]):.3f}, {max(t[1]):.3f}], 2 ranks median "
              f"{m2:.3f} s [{min(t[2]):.3f}, {max(t[2]):.3f}], speed-up {m1 / m2:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
