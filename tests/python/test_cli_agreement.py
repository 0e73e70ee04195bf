"""coulomb2d.run is `coulomb2d run --json` to the last bit, on every paper scene
(reproductions/scenes/*.toml), with the scene's own model and the exact law; the other models
(Xia isotropic, Moreau-Jean) on Fig. 6 and Fig. 7 left."""
import math
import tomllib

import pytest

import coulomb2d
from conftest import SCENES, cli_json

MODELS = [None, "exact"]
OTHER_MODELS = ["xia", "xia-isotropic", "moreau"]


def same(a, b, path="summary"):
    """Exact equality of two JSON-like values (floats compared as doubles: == and no tolerance)."""
    assert type(a) is type(b) or (isinstance(a, (int, float)) and isinstance(b, (int, float))
                                  and not isinstance(a, bool)), f"{path}: {a!r} vs {b!r}"
    if isinstance(a, dict):
        assert a.keys() == b.keys(), f"{path}: keys {sorted(a.keys() ^ b.keys())}"
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), f"{path}: length {len(a)} vs {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


def test_scenes_exist():
    assert len(SCENES) >= 8, [s.name for s in SCENES]


def check_run(rel, model):
    flags = ["--model", model] if model else []
    expected = cli_json("run", rel, *flags)
    got = coulomb2d.run(str(rel), **({"model": model} if model else {}))
    same(got, expected)
    # not vacuous: the summary carries the motion
    assert got["status"] == "finished" and got["stats"]["rhs_calls"] > 0
    assert math.isfinite(got["final_state"][1])


@pytest.mark.parametrize("model", MODELS, ids=lambda m: m or "own-model")
@pytest.mark.parametrize("scene", SCENES, ids=lambda p: p.stem)
def test_run_is_the_command(scene, model):
    check_run(scene.relative_to(scene.parents[2]), model)  # reproductions/scenes/NAME.toml


@pytest.mark.parametrize("model", OTHER_MODELS)
@pytest.mark.parametrize("name", ["fig6", "fig7_left"])
def test_other_models_are_the_command(name, model):
    check_run(f"reproductions/scenes/{name}.toml", model)


@pytest.mark.parametrize("scene", SCENES, ids=lambda p: p.stem)
def test_dict_scene_is_the_file_scene(scene):
    """The same scene as a dict (tomllib), rendered to TOML and read again: the same numbers."""
    with open(scene, "rb") as f:
        doc = tomllib.load(f)
    # a series path is relative to the scene file: name the dict after the file
    from_dict = coulomb2d.run(coulomb2d.scene(doc, name=str(scene)))
    from_file = coulomb2d.run(str(scene))
    same(from_dict, from_file)


def test_overrides_as_flags():
    rel = "reproductions/scenes/fig7_left.toml"
    expected = cli_json("run", rel, "--model", "xia", "--alpha", "3e4", "--rtol", "1e-9",
                        "--periods", "4")
    same(coulomb2d.run(rel, model="xia", alpha=3e4, rtol=1e-9, periods=4), expected)
    expected = cli_json("run", rel, "--model", "exact", "--method", "moreau", "--dt", "2e-3")
    same(coulomb2d.run(rel, model="exact", method="moreau", dt=2e-3), expected)
