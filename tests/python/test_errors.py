"""Bad input raises Python exceptions carrying the key and the message of the C++ SceneError:
the same rules and words as a scene file read by `coulomb2d run`."""
import os

import pytest

import coulomb2d
from conftest import SOURCE, cli_error

INVALID = "tests/scene/invalid"


def manifest():
    rows = []
    with open(SOURCE / INVALID / "MANIFEST.tsv") as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            name, key, part = line.rstrip("\n").split("\t")
            rows.append((name, key, part))
    return rows


@pytest.mark.parametrize("name,key,part", manifest(), ids=lambda v: str(v)[:40])
def test_invalid_corpus(name, key, part):
    """Every file of the invalid-scene corpus: SceneError with the manifest's key, the message
    of the command (its stderr line is 'error: ' + str(e))."""
    path = os.path.join(INVALID, name)
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.load(path)
    e = info.value
    assert isinstance(e, ValueError)
    assert e.key == key and part in str(e)
    assert e.file == path
    code, err = cli_error("run", path)
    assert code == 2 and err.splitlines()[0] == "error: " + str(e)


def test_dict_errors_have_the_file_rules():
    good = {"system": {"xi": 1.0, "mu_k": 0.4}, "run": {"model": "exact"}}
    coulomb2d.scene(good)  # valid
    cases = [
        ({"run": {"model": "exact", "alpha": -5}}, "run.alpha", "must be a finite number > 0"),
        ({"run": {"model": "exact", "periods": 1e12}}, "run.periods", "at most 1e9 time units"),
        ({"system": {"xi": 1.0, "mu_k": 0.4, "mu_kk": 1}}, "system.mu_kk", "did you mean"),
        ({"run": {"model": "xai"}}, "run.model", "did you mean 'xia'?"),
        ({"system": {"xi": 1.0, "mu_k": "0.4"}}, "system.mu_k", ""),
        ({"system": {"xi": 1.0, "mu_s": 0.3, "mu_k": 0.4}}, "system.mu_s", ""),
    ]
    for change, key, part in cases:
        doc = {k: dict(v) for k, v in good.items()}
        for table, values in change.items():
            doc[table] = {**doc.get(table, {}), **values}
        with pytest.raises(coulomb2d.SceneError) as info:
            coulomb2d.scene(doc)
        assert info.value.key == key and part in str(info.value), (change, str(info.value))
        assert info.value.file == "<dict>"
        # the same message as the same TOML in a file, but for the name
        text = coulomb2d.to_toml(doc)
        with pytest.raises(coulomb2d.SceneError) as from_text:
            coulomb2d.Scene._parse(text, b"scene.toml")
        assert str(from_text.value) == str(info.value).replace("<dict>", "scene.toml", 1)


def test_keyword_scene_and_missing_table():
    s = coulomb2d.scene(system={"xi": 1.0, "mu_k": 0.4}, run={"model": "exact", "periods": 2})
    assert s.system == {"xi_x": 1.0, "xi_y": 1.0, "mu_s": 0.4, "mu_k": 0.4}
    assert s.model == "exact"
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.scene(title="no system")
    assert info.value.key == "system" and "missing required table [system]" in str(info.value)


def test_not_toml_values():
    with pytest.raises(TypeError, match=r"system\.mu_k: a object is not a TOML value"):
        coulomb2d.scene(system={"mu_k": object()})
    with pytest.raises(TypeError, match="a key must be a str"):
        coulomb2d.scene(system={1: 0.4})
    with pytest.raises(TypeError, match="a scene is"):
        coulomb2d.run(42)


def test_override_errors():
    fig6 = "reproductions/scenes/fig6.toml"
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.run(fig6, model="exakt")
    assert info.value.key == "run.model" and "did you mean 'exact'?" in str(info.value)
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.run(fig6, method="rk5")
    assert info.value.key == "run.method"
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.run(fig6, alpha=-3.0)
    assert info.value.key == "run.alpha"
    # the overrides go through the scene reader as the command's flags do: its message but for
    # the name of the keyword
    code, err = cli_error("run", fig6, "--alpha", "-3")
    assert code == 2 and err.splitlines()[0] == "error: " + str(info.value).replace(
        "alpha = ", "--alpha = ", 1)
    assert str(info.value).startswith(fig6 + ": alpha = -3 (run.alpha): must be")
    # (the command echoes a number as typed, the module as the reader prints it: the same text
    # for these)
    for flag, value, typed in [("model", "exakt", "exakt"), ("method", "rk5", "rk5"),
                               ("periods", 1e12, "1e+12"), ("duration", -1.0, "-1"),
                               ("rtol", 2.0, "2")]:
        with pytest.raises(coulomb2d.SceneError) as info:
            coulomb2d.run(fig6, **{flag: value})
        code, err = cli_error("run", fig6, f"--{flag}", typed)
        assert code == 2 and err.splitlines()[0] == "error: " + str(info.value).replace(
            f"{flag} = ", f"--{flag} = ", 1), (flag, str(info.value), err)
    # a later override replaces an earlier one; a model change keeps an overridden method
    s = coulomb2d.load(fig6).with_overrides(alpha=-3.0 + 5.0, method="rk4")
    s = s.with_overrides(alpha=3e4, model="xia-isotropic")
    assert s.alpha == 3e4 and s.model == "xia-isotropic" and s.method == "rk4"
    assert s.overrides == {"run.alpha": 3e4, "run.method": "rk4", "run.model": "xia-isotropic"}
    assert coulomb2d.load(fig6).with_overrides(model="exact").method == "event"  # reset
    with pytest.raises(TypeError):
        coulomb2d.run(fig6, alhpa=3.0)  # not an override
    with pytest.raises(ValueError, match="record_from"):
        coulomb2d.solve(fig6, record_from=-1.0)


def test_file_errors(tmp_path):
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.load(tmp_path / "absent.toml")
    assert info.value.key == "(file)" and "cannot read the scene file" in str(info.value)
    latin1 = os.fsdecode(b"caf\xe9.toml")  # not UTF-8: a surrogate escape in Python
    with pytest.raises(coulomb2d.SceneError) as info:
        coulomb2d.load(os.path.join(str(tmp_path), latin1))
    assert info.value.file.endswith(latin1)  # the name as os.fsdecode spells it
    assert "caf\\xe9.toml" in str(info.value)  # the message: the reader's \xe9 escape


def test_runs_past_the_limits_are_refused_as_by_the_command():
    """docs/run.md: a run that would certainly exceed a limit is refused before it starts."""
    fig6 = "reproductions/scenes/fig6.toml"
    flags = dict(model="xia", method="rk4", dt=1e-12)  # 3.1e13 steps for one period
    with pytest.raises(ValueError) as info:
        coulomb2d.run(fig6, **flags)
    assert "run.max_steps" in str(info.value) or "run.dt" in str(info.value)
    code, err = cli_error("run", fig6, "--model", "xia", "--method", "rk4", "--dt", "1e-12")
    assert code == 2 and err.splitlines()[0] == "error: " + str(info.value)
    with pytest.raises(ValueError):
        coulomb2d.solve(fig6, **flags)
