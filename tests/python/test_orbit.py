"""coulomb2d.orbit is `coulomb2d orbit --json` to the last bit on the paper scenes the command
accepts, with numpy arrays for the multipliers and the fixed point; its orbit is checked against
what does not come from the orbit solver (the marching solver's period map and its central
differences, the circle's closed-form multipliers); an orbit that is not found raises, and bad
input raises SceneError with the key and the command's message."""
import math
import re
import tomllib

import numpy as np
import pytest

import coulomb2d
from coulomb2d import reference
from conftest import SCENES, cli_error, cli_json, same_as_json

# The paper scenes with harmonic forcing (the orbit command refuses a time series).
ORBIT_SCENES = [s for s in SCENES if s.stem.startswith("fig")]


def same_multipliers(mu, expected, path):
    assert mu.dtype == np.complex128 and mu.shape == (len(expected),), (path, mu)
    for m, e in zip(mu, expected):
        assert m.real == e["re"] and m.imag == e["im"], (path, m, e)
        assert abs(m) == e["abs"], (path, abs(m), e["abs"])  # np.abs is C's hypot, as std::abs


def check_orbit(rel, *flags, **keywords):
    expected = cli_json("orbit", rel, *flags)
    got = coulomb2d.orbit(str(rel), **keywords)
    traj = got.pop("trajectory")
    same_multipliers(got.pop("multipliers"), expected.pop("multipliers"), "multipliers")
    if "line" in expected:
        same_multipliers(got["line"].pop("inline_multipliers"),
                         expected["line"].pop("inline_multipliers"), "line.inline_multipliers")
    same_as_json(got, expected)
    assert got["fixed_point"].shape == (4,) and got["section_state"].shape == (4,)
    assert "line" in got or got["monodromy"].shape == (4, 4)
    # not vacuous: a converged orbit of the scene's period, one period of samples
    assert got["converged"] and got["residual"] <= got["residual_tolerance"]
    assert traj["t"].dtype == np.float64 and traj["mode"].dtype == np.int8
    assert traj["t"][0] == got["window_start"]
    assert traj["t"][-1] == pytest.approx(got["window_start"] + got["period"], abs=1e-9)
    assert np.allclose([traj[k][0] for k in ("x", "y", "vx", "vy")], got["fixed_point"],
                       atol=1e-15, rtol=0)
    return got


@pytest.mark.parametrize("model", [None, "exact", "xia"], ids=lambda m: m or "own-model")
@pytest.mark.parametrize("scene", ORBIT_SCENES, ids=lambda p: p.stem)
def test_orbit_is_the_command(scene, model):
    rel = scene.relative_to(scene.parents[2])
    check_orbit(rel, *(["--model", model] if model else []), **({"model": model} if model else {}))


def test_flags_are_the_commands():
    fig7 = "reproductions/scenes/fig7_left.toml"
    one = check_orbit(fig7, "--model", "exact", "--rtol", "1e-10", model="exact", rtol=1e-10)
    two = check_orbit(fig7, "--model", "exact", "--multiple", "2", model="exact", multiple=2)
    assert two["period"] == pytest.approx(2 * one["period"], rel=1e-15)
    check_orbit(fig7, "--model", "xia", "--alpha", "3e4", model="xia", alpha=3e4)
    check_orbit(fig7, "--model", "exact", "--method", "moreau", model="exact", method="moreau")


def test_line_orbit_arrays():
    """Fig. 4 with the exact law is a line orbit: the in-line block (docs/orbits.md)."""
    o = check_orbit("reproductions/scenes/fig4.toml", "--model", "exact", model="exact")
    line = o["line"]
    assert line["direction"].shape == (2,) and line["inline_block"].shape == (2, 2)
    assert not o["differentiable"] and "monodromy" not in o
    assert all(p["block"].shape == (2, 2) for p in line["transverse"])


def test_no_transverse_is_the_in_line_orbit():
    """--no-transverse / transverse=False: the same Newton iterates (the probes run after it), so
    the same fixed point and in-line block to the bit, no probe, the reason says what the
    verdict means, and the cost is the in-line orbit's alone (the probes are eight 2-D flows)."""
    fig4 = "reproductions/scenes/fig4.toml"
    full = check_orbit(fig4, "--model", "exact", model="exact")
    lean = check_orbit(fig4, "--model", "exact", "--no-transverse", model="exact",
                       transverse=False)
    assert np.array_equal(lean["fixed_point"], full["fixed_point"])
    assert np.array_equal(lean["line"]["inline_block"], full["line"]["inline_block"])
    assert lean["spectral_radius"] == full["spectral_radius"]
    assert lean["line"]["transverse"] == [] and len(full["line"]["transverse"]) == 4
    assert "the in-line verdict alone" in lean["differentiable_reason"]
    assert lean["stats"]["rhs_calls"] < full["stats"]["rhs_calls"]
    with pytest.raises(TypeError, match="transverse = 1: must be True or False"):
        coulomb2d.orbit(fig4, transverse=1)


def period_map(doc, name):
    """P(s): the state after one period from s at t = 0 by the scene's marching solver (the
    exact event solver, coulomb2d.run): code the orbit solver's period map does not share."""
    def P(s):
        d = dict(doc, start=dict(zip(["x", "y", "vx", "vy"], map(float, s))))
        d["run"] = dict(doc["run"], model="exact", periods=1)
        return np.array(coulomb2d.run(coulomb2d.scene(d, name=name))["final_state"][1:])
    return P


def test_fixed_point_and_monodromy_against_the_marching_solver():
    """Fig. 7 left (six stops, P differentiable, Newton's section at t0): P(s*) = s* by the
    marching solver, and its central differences meet the monodromy with the h^2 error of a
    central difference (the solver's rtol 1e-12 / h is below it at these h)."""
    name = "reproductions/scenes/fig7_left.toml"
    with open(name, "rb") as f:
        doc = tomllib.load(f)
    o = coulomb2d.orbit(name, model="exact")
    assert o["section_time"] == 0.0 and o["differentiable"]
    s, M = o["fixed_point"], o["monodromy"]
    P = period_map(doc, name)
    # measured 5.8e-14; the residual tolerance rtol (1 + |s|) is 1.1e-12
    assert np.abs(P(s) - s).max() < o["residual_tolerance"]
    err = {}
    for h in (1e-3, 1e-4):
        J = np.column_stack([(P(s + h * e) - P(s - h * e)) / (2 * h) for e in np.eye(4)])
        err[h] = np.abs(J - M).max()
    # measured 1.23e-7 and 1.23e-9 (|M| 5.5e-3): the h^2 law, ratio 100
    assert err[1e-4] < 1e-8, err
    assert 50 < err[1e-3] / err[1e-4] < 200, err
    # the multipliers are M's eigenvalues (two of them 0 to round-off: a full stop)
    ev = np.linalg.eigvals(M)
    assert np.allclose(np.sort(np.abs(ev))[::-1], np.abs(o["multipliers"]), rtol=1e-9, atol=1e-15)


def test_circle_multipliers_are_the_closed_form():
    """Fig. 5 left with the exact law: the circle under a rotating force, whose multipliers are
    exp(l_i T) of the rotating frame's quartic (reference.circle_floquet)."""
    o = coulomb2d.orbit("reproductions/scenes/fig5_left.toml", model="exact")
    f = reference.circle_floquet(beta=0.5, Omega=0.2, xi=1.0, mu_k=0.4)
    assert f["exists"] and f["multipliers"].dtype == np.complex128
    # measured 2.4e-15 (rtol 1e-12): the 4th multiplier is 1e-20 against 1e-129, round-off of
    # an eigenvalue beside one of 1.4e-2
    assert np.abs(o["multipliers"] - f["multipliers"]).max() < 2e-13
    assert o["stops_per_period"] == 0 and o["stable"]


def test_not_converged_raises():
    """Newton limited to one iteration from far away: OrbitNotConverged with the numbers in
    .result (never an orbit); check=False returns them with converged False."""
    fig5 = "reproductions/scenes/fig5_left.toml"
    far = [1.0, -1.0, 0.3, 0.2]
    with pytest.raises(coulomb2d.OrbitNotConverged) as info:
        coulomb2d.orbit(fig5, model="exact", max_iterations=1, initial_guess=far)
    e = info.value
    assert isinstance(e, RuntimeError) and e.status == "not_converged"
    assert e.result["converged"] is False
    assert e.result["residual"] > e.result["residual_tolerance"]
    assert "not_converged" in str(e) and "1 Newton iterations" in str(e)
    r = coulomb2d.orbit(fig5, model="exact", max_iterations=1, initial_guess=far, check=False)
    assert r["converged"] is False and r["status"] == "not_converged"
    # the same scene from its marching run converges: the limit, not the scene, failed it
    assert coulomb2d.orbit(fig5, model="exact")["converged"]


@pytest.mark.parametrize("flag,value", [("rtol", "0.01"), ("rtol", "-1"), ("multiple", "0"),
                                        ("model", "moreau"), ("model", "bogus"),
                                        ("alpha", "-1"), ("method", "rk5")])
def test_bad_arguments_are_the_commands(flag, value):
    """The same rules and message as `coulomb2d orbit --FLAG VALUE` but for the name."""
    fig6 = "reproductions/scenes/fig6.toml"
    v = value if flag in ("model", "method") else (int(value) if flag == "multiple"
                                                  else float(value))
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.orbit(fig6, **{flag: v})
    code, err = cli_error("orbit", fig6, f"--{flag}", value)
    assert code == 2
    line = err.splitlines()[0]
    assert line.startswith("error: ") and f"--{flag}" in line
    as_keywords = re.sub(r"--(model|method|alpha|rtol|multiple)\b", r"\1", line[len("error: "):])
    assert str(info.value) == as_keywords
    assert info.value.key in ("multiple", f"run.{flag}")


def test_bad_scenes_are_the_commands():
    series = "reproductions/scenes/beyond_timeseries.toml"
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.orbit(series)
    assert info.value.key == "forcing.x.series"
    code, err = cli_error("orbit", series)
    assert code == 2 and err.splitlines()[0] == "error: " + str(info.value)
    # no common period: Omega 1 and sqrt(2)
    s = coulomb2d.scene(system={"xi": 0.1, "mu_k": 0.1},
                        forcing={"x": {"beta": 1.0, "Omega": 1.0},
                                 "y": {"beta": 1.0, "Omega": math.sqrt(2)}},
                        run={"model": "exact", "duration": 50})
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.orbit(s)
    assert info.value.key == "run.period" and "no common period" in str(info.value)
    with pytest.raises(ValueError, match="initial_guess"):
        coulomb2d.orbit("reproductions/scenes/fig6.toml", initial_guess=[0.0, 0.0])
    with pytest.raises(TypeError, match="multiple"):
        coulomb2d.orbit("reproductions/scenes/fig6.toml", multiple=1.5)
