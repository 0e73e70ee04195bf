"""pytest of the Python module. Run by ctest (python_tests) with the built package on PYTHONPATH
and COULOMB2D_CLI / COULOMB2D_SOURCE_DIR set; by hand:
    PYTHONPATH=build/python COULOMB2D_CLI=build/bin/coulomb2d /usr/bin/python3 -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess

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
