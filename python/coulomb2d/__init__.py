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

    orb = coulomb2d.orbit("reproductions/scenes/fig6.toml", model="exact")
    orb["multipliers"]                   # complex numpy array, as `coulomb2d orbit --json`
    b = coulomb2d.continue_branch(scene, param="forcing.x.Omega", from_=0.5, to=1.0)
    b["points"][0]["max_abs_x"]          # the dict of `coulomb2d continue ... --json`
    rows = coulomb2d.sweep("examples/sweeps/frequency_sweep.toml", threads=2)   # list of dicts
    cols = coulomb2d.columns(rows)       # the same as numpy columns
"""

import json
import math
import numbers
import os
from collections.abc import Mapping

import numpy as np

from . import _core
from . import reference
from ._core import Scene, SceneError, Sweep

__version__ = _core.__version__
__all__ = ["Scene", "SceneError", "Solution", "load", "scene", "to_toml", "run", "solve",
           "orbit", "OrbitNotConverged", "continue_branch", "Sweep", "load_sweep", "sweep_from",
           "sweep", "sweep_lines", "columns", "regime_map", "reference", "__version__"]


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
    relative series paths are resolved from its folder. Scene.toml_text is the text read.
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
    "xia-isotropic", "exact", "moreau"), method, alpha, dt, rtol, atol, periods, duration; put
    into the scene's TOML and read again by the scene reader, as the command does (a message
    names the keyword: "fig6.toml: alpha = -3 (run.alpha): must be ...").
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


class OrbitNotConverged(RuntimeError):
    """orbit() found no periodic orbit: Newton stopped above the residual tolerance (status
    "not_converged") or the flow failed ("failed"). str(e) says which and why; e.result is the
    whole result (the fields of `coulomb2d orbit --json`, with converged False) for diagnosis,
    never an orbit."""

    def __init__(self, result):
        self.result = result
        self.status = result["status"]
        super().__init__(f"no periodic orbit ({self.status}): {result['message']} "
                         f"(residual {result['residual']!r}, tolerance "
                         f"{result['residual_tolerance']!r}, "
                         f"{result['newton_iterations']} Newton iterations)")


def _real_array(v, shape):
    return np.array([math.nan if x is None else x for x in np.ravel(np.array(v, dtype=object))],
                    dtype=np.float64).reshape(shape)


def _complex_array(ms):
    nan = math.nan
    return np.array([complex(nan if m["re"] is None else m["re"], nan if m["im"] is None else m["im"])
                     for m in ms], dtype=np.complex128)


def orbit(scene, *, model=None, method=None, alpha=None, rtol=None, multiple=1, check=True,
          max_iterations=None, initial_guess=None, transverse=True):
    """The periodic orbit of the scene and its stability: the fields of
    `coulomb2d orbit SCENE --json` (docs/orbits.md) as a dict, the same numbers to the last bit,
    with numpy arrays for
        multipliers        complex128 (n,): the Floquet multipliers by decreasing modulus
                           (the JSON's [{re, im, abs}]; abs is np.abs(multipliers))
        fixed_point        float64 (4,): x, y, x', y' at t0 = window_start
        section_state      float64 (4,)
        monodromy          float64 (4, 4) (not for a line orbit)
        line               a line orbit's direction (2,), inline_block (2, 2),
                           inline_multipliers (complex), transverse[i]["block"] (2, 2)
    and one key more than the JSON: trajectory, the orbit over one period from t0 (the scene's
    own solver) as arrays t, x, y, vx, vy, mode.

    The arguments are the command's flags (model: "xia", "xia-isotropic", "exact"; method: the
    marching run that starts Newton; alpha; rtol <= 1e-3; multiple k: the period is k T;
    transverse=False for --no-transverse: a line orbit without its sideways probes), read
    by the same function as the command's, so the rules and messages are the same but for the
    name (`rtol` for `--rtol`): bad input raises SceneError with the key. Beyond the command:
    max_iterations (Newton's, default 40) and initial_guess (x, y, x', y' at t = 0: Newton starts
    there instead of after a 3-period marching run).

    An orbit that is not found (the command's exit code 1) raises OrbitNotConverged, whose
    .result holds the numbers; with check=False the result is returned and its "converged" is
    False. The GIL is released while it runs."""
    s = _as_scene(scene)
    if initial_guess is not None:
        initial_guess = [float(v) for v in initial_guess]
        if len(initial_guess) != 4:
            raise ValueError(f"initial_guess: must be 4 numbers (x, y, x', y'), "
                             f"not {len(initial_guess)}")
    j = _core._orbit(s, model=model, method=method, alpha=alpha, rtol=rtol,
                     multiple=_integer(multiple, "multiple"),
                     max_iterations=(None if max_iterations is None
                                     else _integer(max_iterations, "max_iterations")),
                     initial_guess=initial_guess, transverse=_boolean(transverse, "transverse"))
    j["multipliers"] = _complex_array(j["multipliers"])
    for k in ("fixed_point", "section_state"):
        j[k] = _real_array(j[k], (4,))
    if "monodromy" in j:
        j["monodromy"] = _real_array(j["monodromy"], (4, 4))
    if "line" in j:
        line = j["line"]
        line["direction"] = _real_array(line["direction"], (2,))
        line["inline_block"] = _real_array(line["inline_block"], (2, 2))
        line["inline_multipliers"] = _complex_array(line["inline_multipliers"])
        for p in line["transverse"]:
            p["block"] = _real_array(p["block"], (2, 2))
    if check and not j["converged"]:
        raise OrbitNotConverged(j)
    return j


def _integer(v, name):
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise TypeError(f"{name} = {v!r}: must be an integer")
    return int(v)


def _boolean(v, name):
    if not isinstance(v, bool):
        raise TypeError(f"{name} = {v!r}: must be True or False")
    return v


def _number(v, name):
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError(f"{name} = {v!r}: must be a number")
    return float(v)


def continue_branch(scene, *, param, from_, to, step=None, rtol=None, max_points=5000):
    """The branch of periodic orbits of the scene followed in one parameter from `from_` to
    `to` by pseudo-arclength continuation, with its special points (docs/continuation.md): the
    object of `coulomb2d continue SCENE --param ... --from ... --to ... --json` as a dict, the
    same numbers to the last bit (None where the JSON has null):

        b = coulomb2d.continue_branch("scene.toml", param="forcing.x.Omega", from_=0.5, to=1.0)
        [p["max_abs_x"] for p in b["points"]]           # the frequency response
        [(s["kind"], s["param"]) for s in b["special_points"]]

    `scene`: a Scene (with its overrides), a path or a dict. `param`: a scene key, or a list of
    keys moved together (or "KEY1,KEY2" as the command takes it); the sweepable keys of
    docs/sweeps.md. `step`: the largest step along the branch (default |to - from| / 50);
    `rtol`: the period map's tolerance in [1e-14, 1e-6] (default: the scene's); `max_points`:
    stop after this many points (2 ... 1000000). The arguments are checked by the command's
    function, so the rules and messages are the command's but for the names (`from_` for
    `--from`, `rtol` for `--rtol`): bad input raises SceneError (a ValueError) with the key.
    A branch that cannot be continued (the command's exit code 1) is returned with
    complete False and its message saying where and why. The GIL is released while it runs."""
    if isinstance(param, str):
        keys = param.split(",")
    else:
        keys = list(param)
        for k in keys:
            if not isinstance(k, str):
                raise TypeError(f"param: a key is a str, not {type(k).__name__} ({k!r})")
    numbers_ = dict(from_=_number(from_, "from_"), to=_number(to, "to"),
                    step=None if step is None else _number(step, "step"),
                    rtol=None if rtol is None else _number(rtol, "rtol"),
                    max_points=_integer(max_points, "max_points"))
    return _core._continue(_as_scene(scene), keys=keys, **numbers_)


# --- sweeps (docs/sweeps.md) ---------------------------------------------------------------------

def load_sweep(path):
    """A sweep file read by the reader of `coulomb2d sweep` (scene = "..." relative to it)."""
    return Sweep._read(os.fsencode(path))


def sweep_from(mapping, /, *, name="<dict>"):
    """A sweep from a dict with the keys of a sweep file (docs/sweeps.md), rendered as TOML
    (to_toml; axes as a list of dicts) and read by the same reader:

        coulomb2d.sweep_from({"scene": "reproductions/scenes/fig6.toml",
                              "axis": [{"keys": ["forcing.x.Omega", "forcing.y.Omega"],
                                        "from": 0.1, "to": 0.5, "count": 5}]})

    A relative `scene` path is resolved from the folder of `name` (the current folder for the
    default); an inline scene is a dict under "scene"."""
    if not isinstance(mapping, Mapping):
        raise TypeError(f"a sweep dict is a mapping, not {type(mapping).__name__}")
    return Sweep._parse(to_toml(mapping), os.fsencode(name))


def _as_sweep(s):
    if isinstance(s, Sweep):
        return s
    if isinstance(s, (str, bytes, os.PathLike)):
        return load_sweep(s)
    if isinstance(s, Mapping):
        return sweep_from(s)
    raise TypeError(f"a sweep is a coulomb2d.Sweep, a path of a sweep file or a dict, "
                    f"not {type(s).__name__}")


def _threads(threads):
    return None if threads is None else _integer(threads, "threads")


def sweep(sweep, threads=None):
    """Every point of the sweep (a Sweep, a sweep file's path or a dict): a list of dicts in
    grid order (index 0, 1, ...), each the JSON line that `coulomb2d sweep` writes for the point
    (json.loads of the same text: the same numbers to the last bit): index, i0 ..., the axis
    keys, status, message and the summary fields (None where a point has none). Points that
    fail are rows with their status and message. Computed on `threads` threads (None: all cores)
    without the GIL; the rows do not depend on the thread count. columns(rows) gives numpy
    columns."""
    s = _as_sweep(sweep)
    return [json.loads(j) for _, j in _core._sweep_rows(s, _threads(threads))]


def sweep_lines(sweep, threads=None):
    """(csv, jsonl): the texts of the two files `coulomb2d sweep` writes (STEM.csv with its
    header, STEM.jsonl), byte for byte."""
    s = _as_sweep(sweep)
    lines = _core._sweep_rows(s, _threads(threads))
    return (s.csv_header + "\n" + "".join(c + "\n" for c, _ in lines),
            "".join(j + "\n" for _, j in lines))


def columns(rows):
    """The rows of sweep() (or of regime_map()["rows"]) as a dict of numpy columns in the order
    of the rows' keys: int64 for index and the positions i0, i1, ...; str for status and message
    (and any other text); bool for a column of booleans (float64 1/0 with NaN when some row has
    None); float64 for every other column, NaN where a row has None (a failed point). The row
    dicts hold what json.loads reads (a number written without a fraction, such as 0, is an
    int); in the columns every number is a float64, which holds them exactly."""
    if not rows:
        return {}
    out = {}
    for k in rows[0]:
        values = [r[k] for r in rows]
        present = [v for v in values if v is not None]
        if k == "index" or (k[:1] == "i" and k[1:].isdigit()):
            out[k] = np.array(values, dtype=np.int64)
        elif present and all(isinstance(v, str) for v in present):
            out[k] = np.array(["" if v is None else v for v in values], dtype=str)
        elif present and all(isinstance(v, bool) for v in present) and len(present) == len(values):
            out[k] = np.array(values, dtype=bool)
        else:
            out[k] = np.array([math.nan if v is None else float(v) for v in values],
                              dtype=np.float64)
    return out


def regime_map(sweep, threads=None):
    """The regime map of `coulomb2d map` (docs/sweeps.md, "Regime maps") over the two axes of
    the sweep, with its [map] settings (refine, fields), computed without the GIL:
        axes            the sweep's axes (keys, values, scale)
        rows            the grid's rows in grid order, as sweep() gives them (grid.jsonl)
        regimes         int array (len(axis 0), len(axis 1)): -3 not steady, -2 failed, -1 rest,
                        n >= 0 stops per period
        regime_names    {regime: name} of the regimes that occur
        boundary        the refined boundary points (the fields of boundary.csv)
        refinement_runs, refine, fields
    A sweep without exactly two axes raises ValueError."""
    s = _as_sweep(sweep)
    m = _core._regime_map(s, _threads(threads))
    axes = s.axes
    regimes = np.array(m["regimes"], dtype=np.int64)
    if len(axes) == 2:
        regimes = regimes.reshape(len(axes[0]["values"]), len(axes[1]["values"]))
    return {
        "axes": axes,
        "rows": [json.loads(j) for _, j in m["rows"]],
        "regimes": regimes,
        "regime_names": {int(r): _core._regime_name(int(r)) for r in sorted(set(m["regimes"]))},
        "boundary": m["boundary"],
        "refinement_runs": m["refinement_runs"],
        "refine": m["refine"],
        "fields": m["fields"],
    }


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
