"""coulomb2d: the two-dimensional Coulomb friction oscillator (F. Xia's regularised model and the
exact set-valued law) from Python: the C++ library of the `coulomb2d` command, bound with pybind11.

    import coulomb2d
    summary = coulomb2d.run("reproductions/scenes/fig6.toml", model="exact")
    print(summary["max_abs_y"])          # the same number as `coulomb2d run ... --json`

    r = coulomb2d.solve("reproductions/scenes/fig6.toml", model="exact")
    tr = r.trajectory(sample_dt=0.05)    # numpy arrays t, x, y, vx, vy, friction (N, 2), mode

Scenes come from a TOML file (load), or from a dict or keyword arguments (scene), which are
rendered as TOML text and read by the same C++ reader, so the rules and the messages are those
of a scene file (docs/scene-files.md). Bad input raises SceneError (a ValueError) with .key,
.file and .allowed. See docs/library.md, "Use it from Python".
"""

import math
import numbers
import os
from collections.abc import Mapping

import numpy as np

from . import _core
from . import reference
from ._core import Scene, SceneError

__version__ = _core.__version__
__all__ = ["Scene", "SceneError", "Solution", "load", "scene", "to_toml", "run", "solve",
           "reference", "__version__"]


def load(path):
    """The scene of a TOML file, read and validated by the reader of `coulomb2d run`."""
    return Scene._read(os.fsencode(path))


def scene(mapping=None, /, *, name="<dict>", **keys):
    """A scene from a dict and/or keyword arguments with the keys of a scene file:

        coulomb2d.scene(system={"xi": 1.0, "mu_k": 0.4},
                        forcing={"x": {"beta": 0.5, "Omega": 0.2}},
                        run={"model": "exact", "periods": 12})

    The keys (top-level ones as keyword arguments override those of the dict) are rendered as
    TOML (to_toml) and read by the C++ reader; `name` stands for the file in messages and
    relative series paths are resolved from its folder.
    """
    doc = dict(mapping or {})
    doc.update(keys)
    return Scene._parse(to_toml(doc), os.fsencode(name))


def _as_scene(s):
    if isinstance(s, Scene):
        return s
    if isinstance(s, (str, bytes, os.PathLike)):
        return load(s)
    if isinstance(s, Mapping):
        return scene(s)
    raise TypeError(f"a scene is a coulomb2d.Scene, a path of a TOML file or a dict, "
                    f"not {type(s).__name__}")


def run(scene, **overrides):
    """The summary of `coulomb2d run SCENE --json` as a dict, to the last bit: the same
    recorded range (the last two statistics periods), the same numbers, None where the JSON has
    null. `scene`: a Scene, a path or a dict. Overrides as the command's flags: model ("xia",
    "xia-isotropic", "exact", "moreau"), method, alpha, dt, rtol, atol, periods, duration.
    The GIL is released while it runs."""
    s = _as_scene(scene)
    if overrides:
        s = s.with_overrides(**overrides)
    return _core._run(s)


def solve(scene, *, record_from=0.0, **overrides):
    """Solves the scene (overrides as for run) and returns a Solution with the trajectory from
    `record_from` on (default: the whole run), its events and the stick intervals that end from
    there on (those before are counted in the summary's stats, not stored). Recording never
    changes the computation: any record_from gives the same steps to the same final state;
    run() records what `coulomb2d run` records."""
    s = _as_scene(scene)
    if overrides:
        s = s.with_overrides(**overrides)
    record_from = float(record_from)
    if not (math.isfinite(record_from) and record_from >= 0.0):
        raise ValueError(f"record_from = {record_from!r}: must be a finite number >= 0")
    return Solution(_core._solve(s, record_from))


class Solution:
    """A solved scene. Two rows with the same t in trajectory() mark a switch (an event)."""

    def __init__(self, run):
        self._run = run

    scene = property(lambda self: self._run.scene)
    solver = property(lambda self: self._run.solver, doc='e.g. "exact/event-2d", "xia/dopri5"')
    status = property(lambda self: self._run.status, doc='"finished" or why the run stopped')
    message = property(lambda self: self._run.message)
    ok = property(lambda self: self._run.ok)
    t_begin = property(lambda self: self._run.t_begin, doc="the first recorded time")
    t_end = property(lambda self: self._run.t_end, doc="the time reached")

    def summary(self, detailed=False):
        """The summary (the keys of `coulomb2d run --json`) of this solution; with detailed,
        also the stick intervals and events (summary.json of `run --out`)."""
        return self._run.summary(detailed)

    def trajectory(self, sample_dt=None, *, begin=None, end=None):
        """The trajectory as numpy arrays (a dict): t, x, y, vx, vy (float64, shape (N,)),
        friction (float64, (N, 2): the acting friction F_mu of Eqs. 10-11), mode (int8: 0 slip,
        1 stick). Without sample_dt: at the solver's steps (plus theta, the friction angle of
        Eq. 14). With sample_dt: on the grid begin + k sample_dt (default begin = t_begin, up to
        end = t_end) from the dense output, which never interpolates across a switch; friction
        there is F_in - x'' of the interpolant."""
        if sample_dt is None:
            if begin is not None or end is not None:
                raise ValueError("begin/end need sample_dt")
            return self._run.steps()
        return self._run.resampled(float(sample_dt), begin, end)

    def events(self):
        """The switching events: t, x, y (float64) and kind ("stop", "breakaway", "reversal")."""
        e = self._run.events()
        e["kind"] = np.array(e["kind"], dtype="U9")
        return e

    def stick_intervals(self, window=False):
        """The stick intervals (exact solvers: v == 0) as arrays begin, end, x, y; with window,
        those of the statistics window as the analysis thresholds them (all models)."""
        return self._run.window_stick_intervals() if window else self._run.stick_intervals()

    def state(self, t):
        """(x, y, x', y') at time t from the dense output (the recorded range only)."""
        return self._run.state(float(t))

    def __repr__(self):
        return f"<coulomb2d.Solution {self.solver}: {self.status}, t {self.t_begin}..{self.t_end}>"


# --- TOML rendering of a dict (scene files are TOML 1.0; docs/scene-files.md) -----------------

def _toml_key(k, where):
    if not isinstance(k, str):
        raise TypeError(f"{where}: a key must be a str, not {type(k).__name__} ({k!r})")
    if k and all(c.isascii() and (c.isalnum() or c in "_-") for c in k):
        return k
    return _toml_string(k)


def _toml_string(s):
    out = ['"']
    for c in s:
        if c in '"\\':
            out.append("\\" + c)
        elif ord(c) < 0x20 or ord(c) == 0x7F:
            out.append(f"\\u{ord(c):04x}")
        else:
            out.append(c)
    out.append('"')
    return "".join(out)


def _toml_value(v, where):
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        f = float(v)
        if math.isnan(f):
            return "nan"
        if math.isinf(f):
            return "inf" if f > 0 else "-inf"
        return repr(f)  # the shortest text that reads back as the same double
    if isinstance(v, str):
        return _toml_string(v)
    if isinstance(v, os.PathLike):
        return _toml_string(os.fspath(v))
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{_toml_key(k, where)} = {_toml_value(x, f'{where}.{k}')}"
                               for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(x, f"{where}[{i}]") for i, x in enumerate(v)) + "]"
    raise TypeError(f"{where}: a {type(v).__name__} is not a TOML value (numbers, strings, "
                    f"booleans, lists and dicts are)")


def to_toml(mapping):
    """The TOML text that scene() reads for this dict (tables for nested dicts)."""
    lines = []

    def table(d, path):
        where = ".".join(path) or "(top level)"
        scalars = [(k, v) for k, v in d.items() if not isinstance(v, Mapping)]
        tables = [(k, v) for k, v in d.items() if isinstance(v, Mapping)]
        if path and (scalars or not tables):
            lines.append("[" + ".".join(_toml_key(p, where) for p in path) + "]")
        for k, v in scalars:
            lines.append(f"{_toml_key(k, where)} = {_toml_value(v, '.'.join(path + [str(k)]))}")
        for k, v in tables:
            table(v, path + [_check_key(k, where)])

    def _check_key(k, where):
        _toml_key(k, where)
        return k

    if not isinstance(mapping, Mapping):
        raise TypeError(f"a scene dict is a mapping, not {type(mapping).__name__}")
    table(mapping, [])
    return "\n".join(lines) + "\n"
