#!/usr/bin/env python3
"""Write the fixture build folder of the report tests: fake results.json files, tiny PNG and SVG
images (drawn here with a minimal PNG encoder), a fake benchmark.json, choose.md, stress.json.

    python3 report/tests/make_fixture.py [DIR]     (default: report/tests/fixture)

Deterministic: running it again rewrites the same bytes. The values deliberately include numbers
whose shortest round-trip form is long (0.1 + 0.2), tiny and huge ones, negative zero, integers,
strings, booleans, null and a NaN, so that the report's exact tracing is exercised.
"""

import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pngtools  # noqa: E402


def plot_png(path: Path, kind: int, w=240, h=150):
    """A small plot-like picture: axes, a grid and one curve, colour per kind."""
    colours = [(31, 119, 180), (214, 39, 40), (44, 160, 44), (148, 103, 189)]
    col = colours[kind % len(colours)]
    ys = {}
    for x in range(20, w - 10):
        t = (x - 20) / (w - 30)
        if kind == 0:
            v = math.sin(2 * math.pi * t)
        elif kind == 1:
            v = math.exp(-4 * t) * 2 - 1
        elif kind == 2:
            v = 1 - 2 * t * t
        else:
            v = math.cos(6 * t) * (1 - t)
        ys[x] = int(h / 2 - v * (h / 2 - 15))

    def pixel(x, y):
        if x in ys and abs(y - ys[x]) <= 1:
            return col
        if x == 20 or y == h - 10:
            return (40, 40, 40)
        if (x - 20) % 40 == 0 or (h - 10 - y) % 35 == 0:
            return (225, 228, 232)
        return (255, 255, 255)

    path.write_bytes(pngtools.encode_rgb(w, h, pixel))


def plot_svg(path: Path, kind: int, title: str):
    pts = " ".join(f"{20 + 2 * i},{75 - 55 * math.sin(2 * math.pi * i / 105 * (kind + 1)):.1f}" for i in range(106))
    path.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<svg xmlns="http://www.w3.org/2000/svg" width="240" height="150" viewBox="0 0 240 150">\n'
        f'  <title>{title}</title>\n'
        '  <rect width="240" height="150" fill="white"/>\n'
        '  <path d="M20 140 H230 M20 140 V10" stroke="#333" fill="none"/>\n'
        f'  <polyline points="{pts}" stroke="#1f77b4" fill="none" stroke-width="1.5"/>\n'
        '</svg>\n', encoding="utf-8")


def write_json(path: Path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=2, allow_nan=True) + "\n", encoding="utf-8")


def main(root: Path):
    rep = root / "reproductions"
    # ---- fig6: the full schema
    d = rep / "fig6"
    (d / "convergence").mkdir(parents=True, exist_ok=True)
    plot_png(d / "fig6.png", 0)
    plot_svg(d / "fig6.svg", 0, "fig6 orbit")
    plot_png(d / "convergence" / "alpha.png", 1)
    plot_svg(d / "convergence" / "alpha.svg", 1, "error against alpha")
    (d / "convergence" / "alpha.dat").write_text("# alpha amplitude_error\n10 0.0123\n100 0.0012\n1000 0.00011\n")
    (d / "fig6.toml").write_text(
        "# Fig. 6 of the paper (fixture copy)\n[system]\nxi = 1.0\nmu_s = 0.4\nmu_k = 0.4\n\n"
        "[forcing.x]\nbeta = 0.5\nOmega = 0.2\n\n[forcing.y]\nbeta = 0.5\nOmega = 0.2\nphi = 0.7853981633974483\n\n"
        "[run]\nperiods = 20\n", encoding="utf-8")
    write_json(d / "results.json", {
        "figure": "fig6",
        "title": "Elliptic orbit with two stops per cycle",
        "caption": "Fig. 6. Responses of the stick-slip state in which the orbit is elliptic: mu_s = mu_k = 0.4, "
                   "beta_x = beta_y = 0.5, Omega_x = Omega_y = 0.2, zeta_x = zeta_y = 1, phi_x = 0, phi_y = pi/4.",
        "summary_of_claim": "FIXTURE: a phase-shifted force gives a closed orbit with two stick intervals per cycle & a "
                            "friction locus in two arcs <with markup-looking text> | and a pipe.",
        "command": "coulomb2d reproduce fig6 --out DIR",
        "scenes": [{"name": "fig6", "file": "fig6.toml", "model": "exact", "solver": "exact/event"},
                   {"name": "fig6-xia", "file": "fig6.toml", "model": "xia", "solver": "dopri5", "alpha": 10000.0,
                    "summary": {"status": "finished", "orbit": "curve", "max_abs_x": 0.6012345678901234,
                                "orbit_shape": {"extent": 1.2, "axis_ratio": None},
                                "stick_intervals": [{"begin": 1.5, "end": 2.25, "x": 0.1, "y": -0.2}]}}],
        "full_study": False,
        "assumptions": [{"name": "alpha", "value": 10000.0, "why": "the paper gives none",
                         "sensitivity": "stop count unchanged for alpha in [1e3, 1e6]"},
                        {"name": "stick_speed", "value": 0.001, "why": "default threshold", "sensitivity": None}],
        "checks": [
            {"name": "orbit_class", "value": "curve", "expected": "ellipse", "tolerance": None,
             "verdict": "documented-discrepancy", "kind": "claim", "note": "conic residual 3e-2"},
            {"name": "stops_per_period", "value": 2, "expected": 2, "tolerance": 0, "verdict": "pass", "kind": "claim",
             "note": ""},
            {"name": "friction_on_limit", "value": 0.30000000000000004, "expected": 0.3, "tolerance": 1e-12,
             "verdict": "pass", "kind": "quantitative", "note": "max |F| while sliding"},
            {"name": "xia_vs_exact_amplitude", "value": 1.2345678901234567e-05, "expected": 0.0,
             "tolerance": 0.0, "relation": "<=0.0001", "verdict": "pass", "kind": "quantitative", "note": None},
            {"name": "tiny", "value": 1e-300, "expected": -0.0, "tolerance": 12345678.9, "verdict": "pass",
             "kind": "quantitative", "note": "extreme magnitudes"},
            {"name": "big_integer", "value": 123456789012345678, "expected": True, "tolerance": "exact",
             "verdict": "fail", "kind": "quantitative", "note": "a failing check, to show the colour"},
        ],
        "claims": [
            {"claim": "the orbit is an ellipse", "paper": "ellipse", "ours": "curve (conic residual 0.03)",
             "verdict": "documented discrepancy", "explanation": "the exact orbit has flat stick segments",
             "paper_statement_holds": False, "checks": [{"name": "friction_on_limit", "verdict": "pass"}],
             "failed_checks": []},
            {"claim": "two stops per cycle", "paper": 2, "ours": 2, "verdict": "reproduced",
             "explanation": "two stick intervals in the last period", "paper_statement_holds": True,
             "checks": [{"name": "stops_per_period", "verdict": "pass"}, {"name": "tiny", "verdict": "pass"}],
             "failed_checks": []},
            {"claim": "friction locus in two arcs", "paper": "two arcs", "ours": "one arc",
             "verdict": "fail", "explanation": "FIXTURE only", "paper_statement_holds": True,
             "checks": [{"name": "big_integer", "verdict": "fail"}], "failed_checks": ["big_integer"]},
        ],
        "regression_pins": [
            {"name": "ellipse_residual", "value": 0.033, "pinned": 0.0330, "tolerance": 0.003,
             "status": "held", "note": "the program's own earlier output"},
            {"name": "stops_pinned", "value": 3, "pinned": 2, "tolerance": 0, "status": "moved",
             "note": "a moved pin, to show it"},
        ],
        "figures": [{"png": "fig6.png", "svg": "fig6.svg", "caption": "orbit, friction locus and angle"}],
        "convergence": {
            "alpha": [{"alpha": 10.0, "amplitude_error": 0.012345678901234568, "stops": 0},
                      {"alpha": 100.0, "amplitude_error": 0.0012, "stops": 2},
                      {"alpha": 1000.0, "amplitude_error": 0.00011, "stops": 2}],
            "dt": [{"method": "rk4", "dt": 0.01, "error": 2.5e-07}, {"method": "moreau", "dt": 0.01, "error": None}],
            "rtol": [],
            "orders": {"rk4": 3.9871, "moreau": 1.02, "alpha": -0.99},
            "sweep_periods": 4,
            "reference_solvers": {"xia": "dopri5 rtol 1e-12", "exact": "exact/event"},
            "figures": [{"png": "convergence/alpha.png", "svg": "convergence/alpha.svg", "dat": "convergence/alpha.dat",
                         "caption": "error of Xia against exact over alpha"}],
        },
        "readings": {"max_abs_x": 0.6012345678901234, "stops_per_x_cycle": 2.0, "orbit": "curve",
                     "nested": {"stick_fraction": 0.25}},
        "an_extra_key": [1, 2.5, "three", None, False],
        "timing_seconds": 1.25,
        "passed": 5,
        "failed": 1,
    })
    # ---- fig3: only the required keys
    write_json(rep / "fig3" / "results.json", {
        "figure": "fig3",
        "checks": [{"name": "distance_to_set_valued_law", "value": 0.0031415926535897933, "verdict": "pass"}],
    })
    # ---- the full study of fig3 (BUILD/reproductions/<figure>-full)
    write_json(rep / "fig3-full" / "results.json", {
        "figure": "fig3", "title": "Friction curves", "full_study": True,
        "checks": [{"name": "distance_to_set_valued_law", "value": 0.00031415926535897936, "verdict": "pass"}],
    })
    # ---- denhartog: chart and agreement
    d = rep / "denhartog"
    d.mkdir(parents=True, exist_ok=True)
    plot_png(d / "chart.png", 2)
    plot_svg(d / "chart.svg", 2, "Den Hartog chart")
    write_json(d / "results.json", {
        "figure": "denhartog",
        "title": "Steady amplitude against Omega: exact solver and Den Hartog's closed form",
        "command": "coulomb2d reproduce denhartog --out DIR",
        "checks": [{"name": "amplitude_Omega_0.7", "value": 0.4142135623730951, "expected": 0.41421356237309515,
                    "tolerance": 1e-09, "verdict": "pass", "kind": "quantitative", "note": "boundary mu/beta"}],
        "claims": [],
        "figures": [{"png": "chart.png", "svg": "chart.svg", "caption": "X0/beta against Omega"}],
        "agreement": [{"Omega": 0.5, "mu_over_beta": 0.2, "den_hartog": 1.0833333333333333, "exact": 1.0833333333333335,
                       "rel_error": 2.0496e-16, "verdict": "pass"},
                      {"Omega": 0.7, "mu_over_beta": 0.5, "den_hartog": None, "exact": 0.731,
                       "rel_error": None, "verdict": "stops (no closed form)"}],
    })
    # ---- a figure beyond the paper, with unusual shapes
    write_json(rep / "beyond_timeseries" / "results.json", {
        "figure": "beyond_timeseries",
        "title": "Beyond the paper: long time series",
        "checks": [{"name": "interval", "value": [0.1, 0.2], "expected": {"lo": 0, "hi": 1}, "verdict": "pass"},
                   {"name": "boolean", "value": False, "expected": False, "tolerance": None, "verdict": "pass"}],
        "extra_matrix": [[1, 2], [3.5, 4e-20]],
    })
    # ---- benchmarks
    b = root / "bench"
    b.mkdir(parents=True, exist_ok=True)
    plot_png(b / "work_precision_circle.png", 3)
    plot_svg(b / "work_precision_circle.svg", 3, "work-precision, circle")
    plot_svg(b / "steps_vs_alpha.svg", 1, "steps per period against alpha")
    (b / "choose.md").write_text(
        "Fixture table (not a measurement).\n\n"
        "| accuracy | choose | cost per period |\n|---|---|---|\n"
        "| 1e-4 | `exact/event` | 0.1 ms |\n| 1e-10 | **exact/event** tol 1e-12 | 0.3 ms |\n", encoding="utf-8")
    bench = {
        "context": {"date": "2024-01-01T00:00:00+00:00", "host_name": "fixture", "num_cpus": 2,
                    "mhz_per_cpu": 2400, "library_build_type": "release",
                    "caches": [{"type": "Data", "level": 1, "size": 32768}]},
        "benchmarks": [
            {"name": "xia/dopri5/alpha:1e4/rtol:1e-8/scene:circle", "run_type": "iteration", "iterations": 10,
             "real_time": 1.5, "cpu_time": 1.4999999999999998, "time_unit": "ms", "error": 3.3e-09, "steps": 1200.0},
            {"name": "exact/event/tol:1e-10/scene:circle", "run_type": "iteration", "iterations": 100,
             "real_time": 0.2, "cpu_time": 0.19, "time_unit": "ms", "error": 1e-13, "steps": 4.0, "events": 2.0},
            {"name": "xia/rk4/alpha:1e8/dt:1e-2/scene:fig6", "run_type": "iteration", "iterations": 1,
             "real_time": 10.0, "cpu_time": 9.0, "time_unit": "ms", "error": float("nan"), "label": "non_finite"},
        ],
    }
    text = json.dumps(bench, indent=2, allow_nan=True)
    # Google Benchmark writes the sign of a negative NaN: make sure the report reads that too.
    text = text.replace('"steps": 4.0', '"steps": 4.0, "neg_nan": -NaN')
    (b / "benchmark.json").write_text(text + "\n", encoding="utf-8")
    # ---- stress
    write_json(root / "stress" / "stress.json", {
        "rows": [{"scene": "fig6", "alpha": 100000000.0, "status": "finished", "seconds": 0.5},
                 {"scene": "fig7", "alpha": 100000000.0, "status": "step_budget", "seconds": 2.0}]})
    # ---- CMakeCache.txt
    (root / "CMakeCache.txt").write_text(
        "# fixture\nCMAKE_BUILD_TYPE:STRING=Release\nCMAKE_CXX_COMPILER:FILEPATH=/usr/bin/c++\n"
        "CMAKE_CXX_FLAGS:STRING=-fno-omit-frame-pointer\nCMAKE_CXX_FLAGS_RELEASE:STRING=-O3 -DNDEBUG\n",
        encoding="utf-8")


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent / "fixture"
    main(target)
    print(f"wrote {target}")
