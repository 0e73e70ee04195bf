#!/usr/bin/env python3
"""The cost of a Python call of a scene against the same solve in C++ (issue 17: at most 5 %).

For each scene, in one process and interleaved round by round (the order alternating, so that
the machine's drift lands on both sides):
  C++     coulomb2d._core._time_run_cpp(scene, 1): solve + analyse + summary_json timed inside
          C++ (no Python on the way in or out);
  Python  coulomb2d.run(scene): the same work, called from Python with a Scene, plus the
          argument conversion, the GIL release and the summary converted into a dict;
  path    coulomb2d.run("reproductions/scenes/NAME.toml", model=...): also reads and validates
          the file (what `coulomb2d run` does too).
Prints the medians and the ratios Python/C++ and path/C++, and the ratio of the minima (the
least disturbed rounds: the overhead is additive, so the minima compare it best on a busy
machine). Times are the thread's CPU time
(time.thread_time(), CLOCK_THREAD_CPUTIME_ID in C++): the machines this runs on are shared, and
the wall clock also counts the time slices of other processes (a median of wall times moved by
8 % between runs at a load of 10 on 2 cores; --wall measures that instead).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--rounds 40]
"""
import argparse
import json
import pathlib
import statistics
import sys
import time

import coulomb2d
from coulomb2d import _core

ROOT = pathlib.Path(__file__).resolve().parents[1]
CASES = [("fig6", "xia"), ("fig6", "exact"), ("fig7_left", "exact"), ("fig8", "exact"),
         ("fig4", "exact")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=60)
    ap.add_argument("--json", help="also write the results here")
    ap.add_argument("--wall", action="store_true", help="wall-clock times (C++: steady clock)")
    a = ap.parse_args()
    clock = time.perf_counter if a.wall else time.thread_time
    rows = []
    print(f"{'scene':<18}{'C++ ms':>10}{'Python ms':>11}{'path ms':>10}{'Python/C++':>12}"
          f"{'path/C++':>10}{'min ratio':>11}")
    for name, model in CASES:
        path = str(ROOT / "reproductions" / "scenes" / f"{name}.toml")
        scene = coulomb2d.load(path).with_overrides(model=model)
        assert coulomb2d.run(scene) == coulomb2d.run(path, model=model)  # the same work
        cpp, py, by_path = [], [], []
        for r in range(a.rounds + 2):
            def time_py():
                t0 = clock()
                coulomb2d.run(scene)
                return clock() - t0

            def time_path():
                t0 = clock()
                coulomb2d.run(path, model=model)
                return clock() - t0

            def time_cpp():
                if not a.wall:
                    return _core._time_run_cpp(scene, 1)[0]
                t0 = clock()  # the call's wall time, C++ conversions included (an upper bound)
                _core._time_run_cpp(scene, 1)
                return clock() - t0

            order = [("cpp", time_cpp), ("py", time_py),
                     ("path", time_path)]
            if r % 2:
                order.reverse()
            got = {k: f() for k, f in order}
            if r >= 2:  # two warm-up rounds
                cpp.append(got["cpp"])
                py.append(got["py"])
                by_path.append(got["path"])
        c, p, q = (statistics.median(v) for v in (cpp, py, by_path))
        m = min(py) / min(cpp)
        rows.append(dict(scene=name, model=model, rounds=a.rounds, cpp_s=c, python_s=p,
                         path_s=q, python_over_cpp=p / c, path_over_cpp=q / c,
                         min_python_over_cpp=m))
        print(f"{name + ' ' + model:<18}{c * 1e3:>10.3f}{p * 1e3:>11.3f}{q * 1e3:>10.3f}"
              f"{p / c:>12.4f}{q / c:>10.4f}{m:>11.4f}")
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(rows, indent=1) + "\n")
    worst = max(r["python_over_cpp"] for r in rows)
    print(f"worst Python/C++ ratio of the medians {worst:.4f}, of the minima "
          f"{max(r['min_python_over_cpp'] for r in rows):.4f} (issue 17: <= 1.05)")
    return 0 if worst <= 1.05 else 1


if __name__ == "__main__":
    sys.exit(main())
