"""coulomb2d.sweep gives the rows of `coulomb2d sweep` (the same CSV and JSON lines byte for byte,
in grid order, for any thread count), each the summary of coulomb2d.run for the point's scene;
columns() makes numpy columns; coulomb2d.regime_map gives the grid and the boundary of
`coulomb2d map`, whose non-stop boundary meets Den Hartog's closed form; bad sweeps raise
SceneError with the key and the command's message."""
import json
import math
import subprocess

import numpy as np
import pytest

import coulomb2d
from coulomb2d import reference
from conftest import CLI, SOURCE, cli_error

# Fig. 6's oscillator (exact law, 8 periods) over mu (mu_s = mu_k; -1 is refused by the scene
# reader: a row with status "invalid") and both axes' Omega: 6 points, ~0.1 s.
SCENE = {"title": "Fig. 6's oscillator",
         "system": {"xi": 1.0, "mu_k": 0.4, "mu_s": 0.4},
         "forcing": {"x": {"beta": 0.5, "Omega": 0.2, "phi": 0.0},
                     "y": {"beta": 0.5, "Omega": 0.2, "phi": math.pi / 4}},
         "run": {"model": "exact", "periods": 8}}
SWEEP = {"title": "a small sweep", "what": "run", "scene": SCENE,
         "axis": [{"keys": ["system.mu_k", "system.mu_s"], "values": [0.2, -1.0, 0.4]},
                  {"keys": ["forcing.x.Omega", "forcing.y.Omega"], "from": 0.2, "to": 0.6,
                   "count": 2}]}


def command_files(tmp_path, sweep_dict, *flags):
    f = tmp_path / "small.toml"
    f.write_text(coulomb2d.to_toml(sweep_dict))
    p = subprocess.run([CLI, "sweep", str(f), "--out", str(tmp_path / "out"), "--quiet", *flags],
                       cwd=SOURCE, capture_output=True, text=True)
    assert p.returncode == 1, p.stderr  # 1: a point did not finish (the invalid one)
    return f, (tmp_path / "out.csv").read_text(), (tmp_path / "out.jsonl").read_text()


def test_rows_are_the_commands_byte_for_byte(tmp_path):
    f, csv, jsonl = command_files(tmp_path, SWEEP, "--threads", "2")
    assert len(jsonl.splitlines()) == 6
    for threads in (1, 2):
        assert coulomb2d.sweep_lines(str(f), threads=threads) == (csv, jsonl)
    # from the dict: the same text read by the same reader (its name only in messages)
    assert coulomb2d.sweep_lines(SWEEP, threads=2) == (csv, jsonl)
    rows = coulomb2d.sweep(SWEEP, threads=2)
    assert rows == [json.loads(line) for line in jsonl.splitlines()]
    assert [r["index"] for r in rows] == list(range(6))
    assert [(r["i0"], r["i1"]) for r in rows] == [(i, j) for i in range(3) for j in range(2)]


def flatten(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flatten(v, prefix + k + "."))
        else:
            out[prefix + k] = v
    return out


def test_rows_are_the_runs_of_their_scenes():
    """Each finished row holds the summary of coulomb2d.run for the scene with the point's
    values (the scene built here from the dict, not by the sweep's key application)."""
    rows = coulomb2d.sweep(SWEEP)
    finished = [r for r in rows if r["status"] == "finished"]
    assert len(finished) == 4
    for r in finished:
        scene = {k: dict(v) if isinstance(v, dict) else v for k, v in SCENE.items()}
        scene["system"] = dict(SCENE["system"], mu_k=r["system.mu_k"], mu_s=r["system.mu_s"])
        scene["forcing"] = {a: dict(SCENE["forcing"][a], Omega=r[f"forcing.{a}.Omega"])
                            for a in "xy"}
        summary = flatten(coulomb2d.run(scene))
        fields = [k for k in r if k in summary]
        assert len(fields) > 25, fields
        for k in fields:
            assert r[k] == summary[k], (r["index"], k, r[k], summary[k])
        assert r["max_abs_x"] > 0.01  # the motion, not an empty row


def test_failed_points_and_columns():
    rows = coulomb2d.sweep(SWEEP)
    bad = [r for r in rows if r["status"] != "finished"]
    assert [r["index"] for r in bad] == [2, 3]
    assert all(r["status"] == "invalid" and "system.mu_k" in r["message"] for r in bad)
    assert all(r["max_abs_x"] is None for r in bad)
    c = coulomb2d.columns(rows)
    assert list(c) == list(rows[0])
    assert c["index"].dtype == np.int64 and c["i1"].tolist() == [0, 1] * 3
    assert c["max_abs_x"].dtype == np.float64 and c["max_abs_x"].shape == (6,)
    assert np.isnan(c["max_abs_x"][[2, 3]]).all() and np.isfinite(c["max_abs_x"][[0, 1, 4, 5]]).all()
    assert c["status"].tolist() == ["finished"] * 2 + ["invalid"] * 2 + ["finished"] * 2
    assert c["stats.rhs_calls"].dtype == np.float64  # NaN for the failed points
    assert c["forcing.x.Omega"].tolist() == [0.2, 0.6] * 3


def test_sweep_object_and_errors(tmp_path):
    s = coulomb2d.sweep_from(SWEEP)
    assert s.size == 6 and s.what == "run" and s.title == "a small sweep"
    assert [a["keys"] for a in s.axes] == [["system.mu_k", "system.mu_s"],
                                          ["forcing.x.Omega", "forcing.y.Omega"]]
    assert s.axes[1]["values"].tolist() == [0.2, 0.6]
    assert s.columns[:8] == ["index", "i0", "i1", "system.mu_k", "system.mu_s",
                             "forcing.x.Omega", "forcing.y.Omega", "status"]
    cases = [
        ({"axis": [{"keys": ["system.mu_kk"], "values": [0.1]}]}, "axis[0].keys[0]"),
        ({"axis": [{"keys": ["system.mu_k"], "from": 0.1, "to": 0.2, "count": 0}]},
         "axis[0].count"),
        ({"scene": "no/such/scene.toml"}, "scene"),
        ({"scene": dict(SCENE, run={"model": "exakt"})}, "scene.run.model"),
        ({"what": "orbits"}, "what"),
    ]
    for change, key in cases:
        d = dict(SWEEP, **change)
        with pytest.raises(coulomb2d.SceneError) as info:
            coulomb2d.sweep(d)
        assert info.value.key == key, (change, info.value.key, str(info.value))
        assert info.value.file == "<dict>" or key == "scene"
        # the same message as the command for the same text in a file named as the dict
        f = tmp_path / "bad.toml"
        f.write_text(coulomb2d.to_toml(d))
        with pytest.raises(coulomb2d.SceneError) as named:
            coulomb2d.sweep_from(d, name=str(f))
        code, err = cli_error("sweep", f, "--out", tmp_path / "never")
        assert code == 2, err
        assert err.splitlines()[0] == "error: " + str(named.value)
        assert not (tmp_path / "never.csv").exists()
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.sweep(tmp_path / "absent.toml")
    assert "absent.toml" in str(info.value)
    with pytest.raises(ValueError, match="threads"):
        coulomb2d.sweep(SWEEP, threads=0)
    with pytest.raises(TypeError, match="a sweep is"):
        coulomb2d.sweep(3)


# Den Hartog's 1-D oscillator (xi 0.5, beta 1, mu_s = mu_k) over Omega and mu/beta.
MAP = {"title": "a small Den Hartog map",
       "scene": {"system": {"xi": 0.5, "mu_k": 0.3, "mu_s": 0.3},
                 "forcing": {"x": {"beta": 1.0, "Omega": 1.0}},
                 "run": {"model": "exact", "periods": 40}},
       "axis": [{"key": "forcing.x.Omega", "values": [0.7, 1.0]},
                {"keys": ["system.mu_k", "system.mu_s"], "from": 0.2, "to": 0.8, "count": 3}],
       "map": {"refine": 1e-7}}


def test_regime_map_is_the_commands_and_den_hartogs(tmp_path):
    m = coulomb2d.regime_map(MAP, threads=2)
    assert m["regimes"].shape == (2, 3)
    assert m["regimes"].tolist() == [[0, 2, 2], [0, 0, 2]]
    assert m["regime_names"] == {0: "non-stop", 2: "2 stops"}
    assert len(m["boundary"]) == 3 and m["refinement_runs"] > 60
    # the command's files
    f = tmp_path / "map.toml"
    f.write_text(coulomb2d.to_toml(MAP))
    p = subprocess.run([CLI, "map", str(f), "--out", str(tmp_path / "m"), "--quiet"],
                       cwd=SOURCE, capture_output=True, text=True)
    assert p.returncode in (0, 1), p.stderr  # 1 also when gnuplot cannot draw (files written)
    grid = (tmp_path / "m" / "grid.jsonl").read_text().splitlines()
    assert m["rows"] == [json.loads(line) for line in grid]
    lines = (tmp_path / "m" / "boundary.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert len(lines) == 1 + len(m["boundary"])
    for line, b in zip(lines[1:], m["boundary"]):
        row = dict(zip(header, line.split(",")))
        for k in ("lo", "hi"):
            assert float(row[k]) == b[k]
        assert (int(row["axis"]), int(row["a"]), int(row["b"])) == (b["axis"], b["a"], b["b"])
        assert row["regime_lo_name"] == b["regime_lo_name"]
    # the non-stop boundary against the closed form (reference.den_hartog_boundary): every
    # refined bracket (width 6e-8 of mu, 1.8e-8 of Omega) holds it
    B = lambda Omega: reference.den_hartog_boundary(Omega=Omega, xi=0.5)["mu_over_beta"]
    for b in m["boundary"]:
        assert not b["unresolved"] and {b["regime_lo"], b["regime_hi"]} == {0, 2}
        if b["axis"] == 1:  # along mu at fixed Omega: lo < B(Omega) < hi
            assert b["lo"] < B(b["x"]) < b["hi"], b
            assert b["hi"] - b["lo"] < 1e-7 * 0.6
        else:  # along Omega at mu = 0.5: B - 0.5 changes sign inside the bracket
            assert (B(b["lo"]) - b["y"]) * (B(b["hi"]) - b["y"]) < 0, b
    with pytest.raises(ValueError, match="two"):
        coulomb2d.regime_map(dict(MAP, axis=MAP["axis"][:1]))
