"""examples/python/fig6_orbits.py runs and writes a PNG (the picture itself is looked at by a
person; here: the file is a PNG of the expected size with more than a few colours drawn)."""
import os
import struct
import subprocess
import sys
import zlib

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
