"""pytest of the Python module. Run by ctest (python_tests) with the built package on PYTHONPATH
and COULOMB2D_CLI / COULOMB2D_SOURCE_DIR set; by hand:
    PYTHONPATH=build/python COULOMB2D_CLI=build/bin/coulomb2d /usr/bin/python3 -m pytest tests/python
"""
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("COULOMB2D_SOURCE_DIR",
                                     pathlib.Path(__file__).parents[2])).resolve()
CLI = os.path.abspath(os.environ.get("COULOMB2D_CLI", SOURCE / "build" / "bin" / "coulomb2d"))
SCENES = sorted((SOURCE / "reproductions" / "scenes").glob("*.toml"))


def cli_json(*args, cwd=SOURCE):
    """The one JSON object that `coulomb2d ARGS --json` prints (exit 0 required)."""
    p = subprocess.run([CLI, *map(str, args), "--json"], cwd=cwd, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def cli_error(*args, cwd=SOURCE):
    """(exit code, stderr) of a command that must fail."""
    p = subprocess.run([CLI, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stderr


@pytest.fixture(autouse=True)
def _in_source(monkeypatch):
    monkeypatch.chdir(SOURCE)  # relative scene paths, as the command is given them


def same_as_json(got, expected, path="result"):
    """`got` (a module function's dict) holds exactly the command's JSON values: the same keys,
    the same doubles (==, not approx), numpy arrays where the JSON has lists (NaN for null)."""
    if isinstance(expected, dict):
        assert isinstance(got, dict) and got.keys() == expected.keys(), (
            f"{path}: keys {sorted(set(got) ^ set(expected))}")
        for k in expected:
            same_as_json(got[k], expected[k], f"{path}.{k}")
    elif isinstance(got, np.ndarray):
        assert got.dtype == np.float64, f"{path}: {got.dtype}"
        flat = np.ravel(np.array(expected, dtype=object))
        assert got.size == flat.size, f"{path}: shape {got.shape} for {expected}"
        for a, b in zip(got.ravel(), flat):
            assert (math.isnan(a) and b is None) or a == b, f"{path}: {a!r} vs {b!r}"
    elif isinstance(expected, list):
        assert isinstance(got, list) and len(got) == len(expected), f"{path}: {got!r}"
        for i, (a, b) in enumerate(zip(got, expected)):
            same_as_json(a, b, f"{path}[{i}]")
    else:
        assert type(got) is type(expected) or (
            isinstance(got, float) and isinstance(expected, (int, float))), f"{path}: {got!r}"
        assert got == expected, f"{path}: {got!r} vs {expected!r}"
