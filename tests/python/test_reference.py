"""coulomb2d.reference is `coulomb2d reference ... --json` to the last bit (the CLI writes null
where the module gives NaN or inf), and the states of the closed forms are arrays."""
import math

import numpy as np
import pytest

import coulomb2d
from coulomb2d import reference as ref
from conftest import cli_json

P = dict(beta=1.0, Omega=0.5, xi=0.1, mu_k=0.3)
CASES = [
    ("den_hartog", ["denhartog"], P),
    ("den_hartog", ["denhartog"], dict(beta=1.0, Omega=2.5, xi=0.2, mu_k=0.1, mu_s=0.12)),
    ("circle", ["circle"], P),
    ("circle", ["circle"], dict(beta=0.2, Omega=0.5, xi=0.1, mu_k=0.3)),  # no circle: NaN
    ("two_stop", ["two-stop"], dict(beta=1.0, Omega=0.5, xi=0.1, mu_k=0.7)),
    ("den_hartog_boundary", ["boundary"], dict(Omega=0.5, xi=0.1)),
    ("free_decay", ["free-decay"], dict(x0=3.0, xi=0.1, mu_k=0.3)),
]


def flags(params):
    out = []
    for k, v in params.items():
        out += ["--" + k.replace("_", "-"), repr(v)]
    return out


def same_number(py, cli):
    if cli is None:
        return isinstance(py, float) and not math.isfinite(py)
    return py == cli


@pytest.mark.parametrize("fn,cmd,params", CASES, ids=lambda v: v if isinstance(v, str) else "")
def test_same_as_the_command(fn, cmd, params):
    expected = cli_json("reference", *cmd, *flags(params))
    got = getattr(ref, fn)(**params)
    for k, v in expected.items():
        if isinstance(v, list):
            assert np.array_equal(got[k], np.array(v)), k
        elif isinstance(v, float) or v is None and isinstance(got[k], float):
            assert same_number(got[k], v), (k, got[k], v)
        else:
            assert got[k] == v, (k, got[k], v)


def test_chart_is_the_command():
    expected = cli_json("reference", "chart")
    got = ref.den_hartog_chart()
    assert got == expected


def test_states_are_arrays():
    t = np.linspace(0.0, 4 * math.pi / 0.5, 50)
    p = dict(beta=1.0, Omega=0.5, xi=0.1, mu_k=0.7)
    x, v = ref.two_stop_state(t, **p)
    assert x.shape == v.shape == t.shape and x.dtype == np.float64
    o = ref.two_stop(**p)
    assert o["exists"]
    # x(t + T/2) = -x(t) (the orbit's symmetry) and it rests at +-Z
    T = 2 * math.pi / p["Omega"]
    x2, _ = ref.two_stop_state(t + T / 2, **p)
    assert np.abs(x2 + x).max() < 1e-12
    assert np.abs(x).max() <= o["stick_position"] * (1 + 1e-12)
    p = dict(beta=1.0, Omega=2.5, xi=0.2, mu_k=0.1)
    x, v = ref.den_hartog_state(t, **p)
    assert ref.den_hartog(**p)["exists"]
    assert abs(np.abs(x).max() - ref.den_hartog(**p)["amplitude"]) < 1e-3  # sampled maximum
    xs, vs = ref.den_hartog_state(2.0, **p)
    assert xs.shape == ()


def test_bad_parameters():
    with pytest.raises(ValueError, match="mu_s"):
        ref.circle(beta=1.0, Omega=0.5, xi=0.1, mu_k=0.3, mu_s=0.2)
    with pytest.raises(ValueError, match="Omega"):
        ref.den_hartog(beta=1.0, Omega=0.0, xi=0.1, mu_k=0.3)
    with pytest.raises(ValueError, match="x0"):
        ref.free_decay(x0=math.nan, xi=0.1, mu_k=0.3)
    with pytest.raises(TypeError):
        ref.circle(1.0, 0.5, 0.1, 0.3)  # keyword-only
