"""coulomb2d.continue_branch is `coulomb2d continue --json` to the last bit (points, special
points, counts) on a 1-D Den Hartog scene; its non-stop points have Den Hartog's closed-form
amplitude; bad arguments raise SceneError with the command's message (the Python names for the
flags); the GIL is released while a branch is followed."""
import json
import math
import subprocess
import sys

import pytest

import coulomb2d
from coulomb2d import reference
from conftest import CLI, cli_error, cli_json, same_as_json
from test_threads import counts_during

# Den Hartog's 1-D oscillator under the exact law (docs/physics.md): xi, mu_s = mu_k, beta. Its
# non-stop boundary mu/beta = 0.4 lies at Omega = 0.68471640588 (tests/cli/continue); above it
# the steady state is Den Hartog's closed form.
XI, MU, BETA = 0.5, 0.4, 1.0
SCENE = f"""title = "Den Hartog, 1-D"
[system]
xi = {XI}
mu_s = {MU}
mu_k = {MU}
[forcing.x]
beta = {BETA}
Omega = 1.0
[run]
model = "exact"
"""
RTOL = 1e-10


@pytest.fixture
def scene_file(tmp_path):
    p = tmp_path / "den_hartog.toml"
    p.write_text(SCENE)
    return p


def without_seconds(b):
    b = dict(b)
    b["stats"] = {k: v for k, v in b["stats"].items() if k != "seconds"}  # wall time
    return b


def test_branch_is_the_command(scene_file):
    """Through the stop-count change at Omega = 0.6847: points and the special point."""
    flags = ["--param", "forcing.x.Omega", "--from", "0.6", "--to", "0.8", "--rtol", RTOL]
    expected = cli_json("continue", scene_file, *flags)
    got = coulomb2d.continue_branch(str(scene_file), param="forcing.x.Omega", from_=0.6, to=0.8,
                                    rtol=RTOL)
    same_as_json(without_seconds(got), without_seconds(expected))
    # not vacuous: a complete branch with points on both sides of the stop-count change
    assert got["complete"] and got["param"] == ["forcing.x.Omega"]
    assert len(got["points"]) >= 5
    kinds = [s["kind"] for s in got["special_points"]]
    assert "stop_count" in kinds, kinds


def test_scene_overrides_are_read_with_every_point(scene_file, tmp_path):
    """A Scene with overrides (with_overrides) continues as the file with those keys written in,
    and a list of keys is the command's KEY1,KEY2."""
    written = tmp_path / "written.toml"
    written.write_text(SCENE.replace("[run]\n", "[run]\nrtol = 1e-09\n"))
    expected = cli_json("continue", written, "--param", "forcing.x.Omega,forcing.x.beta",
                        "--from", "0.9", "--to", "1.0")
    s = coulomb2d.load(scene_file).with_overrides(rtol=1e-9)
    got = coulomb2d.continue_branch(s, param=["forcing.x.Omega", "forcing.x.beta"], from_=0.9,
                                    to=1.0)
    same_as_json(without_seconds(got), without_seconds(expected))
    assert got["complete"]
    # the override changed the computation (the period map's tolerance): not the scene's 1e-6
    default = coulomb2d.continue_branch(str(scene_file), param="forcing.x.Omega,forcing.x.beta",
                                        from_=0.9, to=1.0)
    assert default["points"][-1]["max_abs_x"] != got["points"][-1]["max_abs_x"]


def test_a_branch_that_ends_is_returned_incomplete(tmp_path):
    """Undamped, mu/beta = 0.1: at resonance (Omega = 1) the amplitude grows without bound, so the
    branch from 0.5 cannot reach 1.0 (tests/cli/continue). The command exits 1 with the same
    object that the module returns (complete False, the message says where)."""
    undamped = tmp_path / "undamped.toml"
    undamped.write_text(SCENE.replace(f"xi = {XI}", "xi = 0.0").replace(f"= {MU}", "= 0.1"))
    p = subprocess.run([CLI, "continue", undamped, "--param", "forcing.x.Omega", "--from", "0.5",
                        "--to", "1.0", "--json"], capture_output=True, text=True)
    assert p.returncode == 1, p.stderr
    got = coulomb2d.continue_branch(str(undamped), param="forcing.x.Omega", from_=0.5, to=1.0)
    same_as_json(without_seconds(got), without_seconds(json.loads(p.stdout)))
    assert not got["complete"] and got["status"] == "failed" and "at p = " in got["message"]
    assert got["points"] and got["points"][-1]["param"] < 1.0


def test_non_stop_points_have_den_hartogs_amplitude(scene_file):
    """Den Hartog's closed form (coulomb2d.reference) at every point of a non-stop branch.
    The orbit's state solves P(s) = s to Newton's tolerance rtol (1 + |s|), and the maximum of x
    is located on the dense output of one period integrated at rtol: both errors are of order
    rtol (1 + A), A the amplitude; the bound allows ten of them (measured: at most 0.2 rtol (1 + A)
    at rtol 1e-10; 0.57 at 1e-12)."""
    b = coulomb2d.continue_branch(str(scene_file), param="forcing.x.Omega", from_=0.8, to=1.2,
                                  rtol=RTOL)
    assert b["complete"] and len(b["points"]) >= 5
    worst = 0.0
    for p in b["points"]:
        dh = reference.den_hartog(beta=BETA, Omega=p["param"], xi=XI, mu_k=MU, mu_s=MU)
        assert dh["exists"], p["param"]
        assert p["stops_per_period"] == 0, p
        worst = max(worst, abs(p["max_abs_x"] - dh["amplitude"]) / (1 + dh["amplitude"]))
    assert worst <= 10 * RTOL, worst


def cli_message(stderr):
    """The command's message with the flags as the module names them."""
    m = stderr.strip().removeprefix("error: ")
    for flag, name in [("--max-points", "max_points"), ("--param", "param"),
                       ("--from", "from_"), ("--to", "to"), ("--step", "step"),
                       ("--rtol", "rtol")]:
        m = m.replace(flag, name)
    return m


TIMESERIES = "reproductions/scenes/beyond_timeseries.toml"

BAD = [
    # (scene, keywords, flags, key, text)
    ("s", dict(param="forcing.x.Omegaa"), [], "forcing.x.Omegaa",
     "param forcing.x.Omegaa: not a sweepable scene key; did you mean 'forcing.x.Omega'?"),
    ("s", dict(param="forcing.x.Omega", from_=1.0, to=1.0), [], "to",
     "from_ = to = 1: no interval"),
    ("s", dict(param="forcing.x.Omega", from_=math.nan), [], "from_",
     "from_ nan: must be finite"),
    ("s", dict(param="forcing.x.Omega", to=math.inf), [], "to", "to inf: must be finite"),
    ("s", dict(param="forcing.x.Omega", step=0.0), [], "step",
     "step 0: must be a finite number > 0 and <= |to - from| = 1"),
    ("s", dict(param="forcing.x.Omega", step=1.5), [], "step",
     "step 1.5: must be a finite number > 0 and <= |to - from| = 1"),
    ("s", dict(param="forcing.x.Omega", rtol=1e-3), [], "rtol",
     "rtol 0.001: must be a number in [1e-14, 1e-6]"),
    ("s", dict(param="forcing.x.Omega", max_points=1), [], "max_points",
     "max_points 1: must be an integer 2 ... 1000000"),
    ("s", dict(param="forcing.x.Omega", from_=-1.0), [], "forcing.x.Omega",
     "from_ -1 (forcing.x.Omega): forcing.x.Omega = -1: must be a finite number > 0"),
    (TIMESERIES, dict(param="system.xi", from_=0.4, to=0.5), [], "forcing",
     "forcing: continue needs harmonic forcing (a time series has no period map)"),
]


def flags_of(kw):
    out = []
    for k, v in kw.items():
        out += ["--" + k.rstrip("_").replace("_", "-"), v if isinstance(v, str) else repr(v)]
    return out


@pytest.mark.parametrize("where, keywords, extra, key, text", BAD,
                         ids=[c[4].split(":")[0] for c in BAD])
def test_bad_arguments_are_the_commands_messages(scene_file, where, keywords, extra, key, text):
    kw = dict(from_=1.0, to=2.0)
    kw.update(keywords)
    path = str(scene_file) if where == "s" else where
    code, stderr = cli_error("continue", path, *flags_of(kw), *extra, "--json")
    assert code == 2, stderr
    with pytest.raises(coulomb2d.SceneError) as e:
        coulomb2d.continue_branch(path, **kw)
    assert str(e.value) == cli_message(stderr)
    assert str(e.value).startswith(f"{path}: "), str(e.value)
    assert text in str(e.value), str(e.value)
    assert e.value.key == key


def test_an_override_of_the_parameter_is_refused(scene_file):
    s = coulomb2d.load(scene_file).with_overrides(alpha=100.0)
    with pytest.raises(coulomb2d.SceneError, match=r"param run.alpha: is also set by alpha; "
                                                   r"the parameter moves it"):
        coulomb2d.continue_branch(s, param="run.alpha", from_=10.0, to=20.0)


def test_types():
    with pytest.raises(TypeError, match="from_ = '1': must be a number"):
        coulomb2d.continue_branch({}, param="forcing.x.Omega", from_="1", to=2.0)
    with pytest.raises(TypeError, match="max_points = 2.5: must be an integer"):
        coulomb2d.continue_branch({}, param="forcing.x.Omega", from_=1.0, to=2.0,
                                  max_points=2.5)
    with pytest.raises(TypeError, match="param: a key is a str"):
        coulomb2d.continue_branch({}, param=["forcing.x.Omega", 3], from_=1.0, to=2.0)


def test_the_gil_is_released(scene_file):
    """A Python thread counts while the branch is followed (the bound of test_threads.py: ten
    switch intervals' worth of counting; with the GIL held it would get a few). ~1300 points with
    a stop-count change, ~0.5 s (step 0.001: long against the switch interval)."""
    b = {}
    during, rate, elapsed = counts_during(lambda: b.update(coulomb2d.continue_branch(
        str(scene_file), param="forcing.x.Omega", from_=0.5, to=1.0, step=0.001, rtol=1e-12)))
    assert b["complete"]
    assert during > 10 * sys.getswitchinterval() * rate, (during, rate, elapsed)
