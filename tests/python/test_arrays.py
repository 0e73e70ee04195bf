"""The trajectory, events and stick intervals as numpy arrays: shapes, dtypes, and what the
numbers must satisfy (the dense output reproduces the steps; on a slide of the exact law the
friction is mu_k along -v)."""
import numpy as np
import pytest

import coulomb2d

FIG6 = "reproductions/scenes/fig6.toml"
KEYS = ["t", "x", "y", "vx", "vy", "friction", "mode"]


@pytest.fixture(scope="module")
def exact():
    return coulomb2d.solve(FIG6, model="exact")


@pytest.fixture(scope="module")
def xia():
    return coulomb2d.solve(FIG6, model="xia")


def check_shapes(tr, with_theta):
    assert list(tr) == KEYS[:6] + (["theta"] if with_theta else []) + ["mode"]
    n = tr["t"].shape[0]
    assert n > 100
    for k in ("t", "x", "y", "vx", "vy") + (("theta",) if with_theta else ()):
        assert tr[k].shape == (n,) and tr[k].dtype == np.float64, k
    assert tr["friction"].shape == (n, 2) and tr["friction"].dtype == np.float64
    assert tr["mode"].shape == (n,) and tr["mode"].dtype == np.int8
    assert set(np.unique(tr["mode"])) <= {0, 1}
    assert np.all(np.diff(tr["t"]) >= 0.0)


@pytest.mark.parametrize("which", ["exact", "xia"])
def test_steps_shapes(which, request):
    r = request.getfixturevalue(which)
    tr = r.trajectory()
    check_shapes(tr, with_theta=True)
    assert tr["t"][0] == r.t_begin == 0.0 and tr["t"][-1] == r.t_end
    assert r.ok and r.status == "finished"


@pytest.mark.parametrize("which", ["exact", "xia"])
def test_uniform_grid(which, request):
    r = request.getfixturevalue(which)
    dt = 0.05
    tr = r.trajectory(sample_dt=dt)
    check_shapes(tr, with_theta=False)
    n = int(np.floor(r.t_end / dt)) + 1
    assert tr["t"].shape == (n,)
    k = np.arange(n)
    assert np.array_equal(tr["t"], 0.0 + k * dt)  # t_k = begin + k dt, exactly
    tr = r.trajectory(sample_dt=0.25, begin=100.0, end=200.0)
    assert tr["t"][0] == 100.0 and tr["t"][-1] == 200.0 and tr["t"].shape == (401,)


def test_grid_reproduces_the_steps(exact):
    """At the solver's step times the dense output is the step (the Hermite interpolant meets
    its nodes; 1e-12 leaves room for the polynomial's round-off at s = 0 or 1)."""
    steps = exact.trajectory()
    t = steps["t"]
    inner = np.flatnonzero((np.diff(t) > 0.0)[:-1] & (np.diff(t) > 0.0)[1:]) + 1  # not a switch
    pick = inner[:: max(1, len(inner) // 50)]
    for i in pick:
        grid = exact.trajectory(sample_dt=1.0, begin=t[i], end=t[i])
        for k in ("x", "y", "vx", "vy"):
            assert abs(grid[k][0] - steps[k][i]) <= 1e-12 * (1 + abs(steps[k][i])), (k, t[i])


def test_grid_friction_is_the_law_on_slides(exact):
    """Exact law: while sliding F_mu = mu_k v/|v| (docs/physics.md), while stuck |F_mu| <= mu_s.
    The grid's friction is F_in - x'' of the interpolant, so it carries the dense output's
    error: output_step keeps it at ~1e-11 on the states (exact_model.hpp), measured here
    below 1e-7 on x''; 1e-6 bounds it (speeds above 1e-3, away from the ends of slides)."""
    mu_k = exact.scene.system["mu_k"]
    tr = exact.trajectory(sample_dt=0.01)
    v = np.stack([tr["vx"], tr["vy"]], axis=1)
    speed = np.hypot(v[:, 0], v[:, 1])
    f = tr["friction"]
    slide = (tr["mode"] == 0) & (speed > 1e-3)
    assert slide.sum() > 1000
    err = np.abs(f[slide] - mu_k * v[slide] / speed[slide, None]).max()
    assert err < 1e-6, err
    stick = tr["mode"] == 1
    assert stick.sum() > 100
    assert np.hypot(f[stick, 0], f[stick, 1]).max() <= exact.scene.system["mu_s"] * (1 + 1e-12)
    assert speed[stick].max() == 0.0


def test_events_and_stick_intervals(exact):
    e = exact.events()
    assert list(e) == ["t", "kind", "x", "y"]
    n = e["t"].shape[0]
    assert n > 10 and e["kind"].shape == (n,) and e["kind"].dtype.kind == "U"
    assert set(e["kind"]) <= {"stop", "breakaway", "reversal"}
    assert e["x"].dtype == np.float64 and e["y"].shape == (n,)
    s = exact.stick_intervals()
    assert list(s) == ["begin", "end", "x", "y"]
    m = s["begin"].shape[0]
    assert m > 5 and np.all(s["end"] > s["begin"])
    # every stick interval starts at a stop and ends at a breakaway of the event list
    stops = set(e["t"][e["kind"] == "stop"])
    breakaways = set(e["t"][e["kind"] == "breakaway"])
    assert all(b in stops for b in s["begin"])
    assert all(t in breakaways for t in s["end"] if t < exact.t_end)
    w = exact.stick_intervals(window=True)
    assert 0 < w["begin"].shape[0] <= m
    summary = exact.summary(detailed=True)
    assert len(summary["stick_intervals"]) == w["begin"].shape[0]


def test_state_and_summary(exact):
    q = exact.state(exact.t_end)
    final = exact.summary()["final_state"]
    assert list(q) == final[1:]
    assert exact.summary()["solver"] == exact.solver == "exact/event-2d"
    with pytest.raises(ValueError, match="outside the recorded range"):
        exact.state(exact.t_end + 1.0)


def test_record_from(exact):
    r = coulomb2d.solve(FIG6, model="exact", record_from=300.0)
    tr = r.trajectory()
    assert tr["t"][0] >= 300.0 and r.t_end == exact.t_end
    with pytest.raises(ValueError, match="recorded range"):
        r.trajectory(sample_dt=0.1, begin=10.0)
