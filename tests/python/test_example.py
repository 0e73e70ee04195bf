"""examples/python/fig6_orbits.py runs and writes a PNG (the picture itself is looked at by a
person; here: the file is a PNG of the expected size with more than a few colours drawn);
examples/python/orbit_sweep.py runs without matplotlib and prints the orbit's numbers."""
import os
import struct
import subprocess
import sys
import zlib

import pytest

import coulomb2d
from conftest import SOURCE


def test_fig6_example(tmp_path):
    out = tmp_path / "fig6.png"
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(coulomb2d.__file__)))
    p = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "fig6_orbits.py"),
                        "--out", str(out)], capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stderr
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    assert (width, height) == (1320, 624)  # 11 x 5.2 inches at 120 dpi
    # decode the image data (8-bit RGBA, no interlace, as matplotlib writes it) and count colours
    chunks, i = [], 8
    while i < len(data):
        n, kind = struct.unpack(">I4s", data[i:i + 8])
        if kind == b"IDAT":
            chunks.append(data[i + 8:i + 8 + n])
        i += 12 + n
    raw = zlib.decompress(b"".join(chunks))
    stride = 1 + 4 * width
    assert len(raw) == stride * height
    colours = {raw[r * stride + 1 + 4 * c:r * stride + 5 + 4 * c]
               for r in range(0, height, 4) for c in range(0, width, 4)}
    assert len(colours) > 20  # lines of four colours, antialiased: not a blank canvas


def run_orbit_sweep(tmp_path, *args, block_matplotlib=False):
    """examples/python/orbit_sweep.py in a fresh interpreter (matplotlib made unimportable
    with block_matplotlib: the example must run without it)."""
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(coulomb2d.__file__)))
    script = str(SOURCE / "examples" / "python" / "orbit_sweep.py")
    code = ("import runpy, sys\n"
            + ("sys.modules['matplotlib'] = None\n" if block_matplotlib else "")
            + f"sys.argv = [{script!r}] + {list(args)!r}\n"
            + f"runpy.run_path({script!r}, run_name='__main__')\n")
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          cwd=tmp_path)


def test_orbit_sweep_example_without_matplotlib(tmp_path):
    p = run_orbit_sweep(tmp_path, "--count", "4", "--threads", "2", block_matplotlib=True)
    assert p.returncode == 0, p.stderr
    orbit = coulomb2d.orbit(SOURCE / "reproductions" / "scenes" / "fig6.toml", model="exact")
    assert f"spectral radius {orbit['spectral_radius']:.6e}: stable" in p.stdout
    rows = [line.split() for line in p.stdout.splitlines()
            if line.strip() and line.split()[0].replace(".", "", 1).isdigit()]
    assert len(rows) == 4 and [float(r[0]) for r in rows][::3] == [0.1, 2.0]
    # with --out but no matplotlib: the import fails, said on stderr
    p = run_orbit_sweep(tmp_path, "--count", "2", "--out", "x.png", block_matplotlib=True)
    assert p.returncode != 0 and "matplotlib" in p.stderr
    assert not (tmp_path / "x.png").exists()


def test_orbit_sweep_example_figure(tmp_path):
    pytest.importorskip("matplotlib")
    p = run_orbit_sweep(tmp_path, "--count", "3", "--out", "orbit_sweep.png")
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "orbit_sweep.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
