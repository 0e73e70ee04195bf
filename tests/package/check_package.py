#!/usr/bin/env python3
"""The installed package (issue 17, "Done when"), checked as a new user would use it:

1. `cmake --install BUILD --prefix P` installs the headers, the libraries, the command, the CMake
   package files (and the Python module when it is built), and the package files name no folder
   of the source or build tree (a relocatable package);
2. P is moved elsewhere; examples/cpp is configured against the moved prefix with
   find_package(coulomb2d), built and run; its analysis of Fig. 6 (exact law) is the same
   numbers, to the last bit, as `coulomb2d run reproductions/scenes/fig6.toml --model exact
   --json` of the installed command (the same scene built in code: the defaults agree);
3. `python3 -c "import coulomb2d; print(coulomb2d.run('reproductions/scenes/fig6.toml',
   model='exact')['max_abs_y'])"` with only the installed package on PYTHONPATH prints the same
   max_abs_y, from the installed module (not the build tree's).
4. examples/cpp configured with the source tree as a subdirectory (add_subdirectory) searches
   none of the packages of the tests, benchmarks, reproductions, command or Python module
   (GoogleTest, Google Benchmark, gnuplot, CLI11, pybind11, Python) and builds no target of them.
Standard library only. Prints one line per check and `N passed, M failed`; exit 1 on a failure.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

failures = []
passed = 0


def check(ok, what, detail=""):
    global passed
    if ok:
        passed += 1
        print(f"ok    {what}")
    else:
        failures.append(what)
        print(f"FAIL  {what}" + (f": {detail}" if detail else ""))
    return ok


def run(cmd, cwd=None, env=None):
    p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        print(f"$ {' '.join(cmd)}\n{p.stdout[-4000:]}\n{p.stderr[-4000:]}")
    return p


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cmake", required=True)
    ap.add_argument("--build", required=True, help="the build folder to install from")
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True, help="a scratch folder (emptied first)")
    ap.add_argument("--version", required=True, help="the project version")
    ap.add_argument("--python", help="the Python the module is built for (omit: no module)")
    ap.add_argument("--python-dir", help="the module's folder relative to the prefix")
    a = ap.parse_args()

    work = os.path.abspath(a.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    prefix = os.path.join(work, "prefix")
    moved = os.path.join(work, "moved-prefix")

    p = run([a.cmake, "--install", a.build, "--prefix", prefix])
    if not check(p.returncode == 0, "cmake --install into a temporary prefix", p.stderr[-500:]):
        return
    expected = ["include/coulomb2d/solve.hpp", "include/coulomb2d/version.hpp",
                "include/coulomb2d/reference/den_hartog.hpp", "lib/libcoulomb2d_solver.a",
                "lib/libcoulomb2d_reference.a", "bin/coulomb2d",
                "lib/cmake/coulomb2d/coulomb2dConfig.cmake",
                "lib/cmake/coulomb2d/coulomb2dConfigVersion.cmake",
                "lib/cmake/coulomb2d/coulomb2dTargets.cmake"]
    if a.python:
        expected += [os.path.join(a.python_dir, "coulomb2d", "__init__.py")]
    missing = [f for f in expected if not os.path.exists(os.path.join(prefix, f))]
    check(not missing, f"the prefix holds {len(expected)} expected files", f"missing {missing}")
    private = [f for f in ("include/coulomb2d/radau5.hpp", "include/coulomb2d/xia_recorder.hpp")
               if os.path.exists(os.path.join(prefix, f))]
    check(not private, "no private header of solver/src is installed", str(private))

    # Relocatable: the package files name no folder of this checkout.
    named = []
    cmake_dir = os.path.join(prefix, "lib", "cmake", "coulomb2d")
    for f in sorted(os.listdir(cmake_dir)):
        text = open(os.path.join(cmake_dir, f)).read()
        for tree in (os.path.realpath(a.source), os.path.realpath(a.build), prefix):
            if tree in text:
                named.append(f"{f} names {tree}")
    check(not named, "the CMake package files name no source, build or prefix folder", str(named))

    os.rename(prefix, moved)
    cli = os.path.join(moved, "bin", "coulomb2d")
    p = run([cli, "--version"])
    check(p.returncode == 0 and p.stdout.strip() == f"coulomb2d {a.version}",
          f"coulomb2d --version prints 'coulomb2d {a.version}'", repr(p.stdout))

    scene = os.path.join("reproductions", "scenes", "fig6.toml")
    p = run([cli, "run", scene, "--model", "exact", "--json"], cwd=a.source)
    if not check(p.returncode == 0, "the installed command runs Fig. 6 (exact)"):
        return
    summary = json.loads(p.stdout)

    ex_build = os.path.join(work, "example-build")
    p = run([a.cmake, "-S", os.path.join(a.source, "examples", "cpp"), "-B", ex_build,
             f"-DCMAKE_PREFIX_PATH={moved}", "-DCMAKE_BUILD_TYPE=Release"])
    if not check(p.returncode == 0, "examples/cpp configures with find_package(coulomb2d)"):
        return
    p = run([a.cmake, "--build", ex_build, "-j2"])
    if not check(p.returncode == 0, "examples/cpp builds against the moved prefix"):
        return
    p = run([os.path.join(ex_build, "fig6_uniform")])
    if not check(p.returncode == 0, "examples/cpp runs", p.stderr):
        return
    lines = p.stdout.splitlines()
    rows = [l for l in lines if l and l[0].isdigit()]
    check(len(rows) == 65 and lines[1] == "t,x,y,vx,vy",
          "the example prints a header and 65 grid rows over one period", f"{len(rows)} rows")
    ts = [float(r.split(",")[0]) for r in rows]
    T = summary["period"]
    steps = [b - a_ for a_, b in zip(ts, ts[1:])]
    check(all(abs(h - T / 64) <= 1e-9 * T for h in steps), "the grid is uniform (T/64)")
    values = dict(l[2:].split(" ", 1) for l in lines if l.startswith("# ") and " " in l[2:])
    for key in ("max_abs_x", "max_abs_y", "stops_per_period"):
        got = float(values.get(key, "nan"))
        check(got == summary[key], f"example {key} == `coulomb2d run --json` to the last bit",
              f"{got!r} vs {summary[key]!r}")
    check(values.get("orbit") == summary["orbit"], "example orbit == `coulomb2d run --json`",
          f"{values.get('orbit')} vs {summary['orbit']}")

    sub_build = os.path.join(work, "subdirectory-build")
    p = run([a.cmake, "-S", os.path.join(a.source, "examples", "cpp"), "-B", sub_build,
             f"-DCOULOMB2D_SOURCE={a.source}"])
    if check(p.returncode == 0, "examples/cpp configures with add_subdirectory(coulomb2d)"):
        cache = open(os.path.join(sub_build, "CMakeCache.txt")).read()
        searched = [v for v in ("GTest_DIR", "benchmark_DIR", "GNUPLOT_EXECUTABLE", "CLI11_DIR",
                                "pybind11_DIR", "Python3_EXECUTABLE", "Python_EXECUTABLE")
                    if f"{v}:" in cache]
        check(not searched, "add_subdirectory searches no test, bench, app or Python package",
              str(searched))
        p = run([a.cmake, "--build", sub_build, "--target", "help"])
        targets = {l.split()[-1] for l in p.stdout.splitlines() if l.startswith("... ")}
        extra = sorted(targets & {"coulomb2d", "solver_tests", "work_precision", "fig6",
                                  "coulomb2d_python", "coulomb2d_repro"})
        check("coulomb2d_solver" in targets and not extra,
              "add_subdirectory has the libraries and no command, test or figure target",
              f"extra {extra}")

    if a.python:
        env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
        env["PYTHONPATH"] = os.path.join(moved, a.python_dir)
        code = ("import coulomb2d; print(coulomb2d.__file__); "
                "print(repr(coulomb2d.run('reproductions/scenes/fig6.toml', model='exact')"
                "['max_abs_y']))")
        p = run([a.python, "-c", code], cwd=a.source, env=env)
        if check(p.returncode == 0, "import coulomb2d from the installed prefix", p.stderr[-500:]):
            where, value = p.stdout.split()
            check(where.startswith(moved), "the module imported is the installed one", where)
            check(float(value) == summary["max_abs_y"],
                  "coulomb2d.run(fig6, model='exact')['max_abs_y'] == the command's",
                  f"{value} vs {summary['max_abs_y']!r}")


if __name__ == "__main__":
    main()
    print(f"{passed} passed, {len(failures)} failed")
    sys.exit(1 if failures else 0)
