"""Bad input: vibwalk.InputError (a ValueError) with vibwalk-run's text, nothing written."""

import pytest

import vibwalk
from conftest import DEFAULT, ROOT, cli_run


def cli_error(tmp_path, scenario, sets=()):
    out = tmp_path / "cli"
    code, _, err = cli_run(scenario, out, sets)
    assert code == vibwalk.EXIT_BAD_INPUT
    assert not out.exists()
    return err.rstrip("\n")


def check(tmp_path, scenario, overrides, sets):
    expected = cli_error(tmp_path, scenario, sets)
    out = tmp_path / "py"
    with pytest.raises(vibwalk.InputError) as e:
        vibwalk.run(scenario, out=out, overrides=overrides)
    assert str(e.value) == expected
    assert not out.exists()
    with pytest.raises(vibwalk.InputError) as e:
        vibwalk.Simulation(scenario, overrides=overrides)
    assert str(e.value) == expected
    return expected


def test_input_error_is_a_value_error():
    assert issubclass(vibwalk.InputError, ValueError)


def test_missing_file(tmp_path):
    text = check(tmp_path, tmp_path / "nowhere.xml", None, [])
    assert text.endswith("nowhere.xml: error: cannot open the scenario file: No such file or directory")


def test_bad_model_line(tmp_path):
    model = (ROOT / "models" / "deleva_male.xml").read_text()
    bad = model.replace('mass="73.0"', 'mass="-73"', 1)
    assert bad != model
    path = tmp_path / "bad_model.xml"
    path.write_text(bad)
    text = check(tmp_path, path, None, [])
    assert f"{path}:" in text and ": error: " in text


def test_unknown_key(tmp_path):
    text = check(tmp_path, DEFAULT, {"platform.amplitud": 0.01}, ["platform.amplitud=0.01"])
    assert text.startswith("--set: error: unknown key 'platform.amplitud'")


def test_bad_value(tmp_path):
    text = check(tmp_path, DEFAULT, {"duration": -1}, ["duration=-1"])
    assert text == "--set: error: key 'duration': must be > 0, got -1"


def test_wrong_type_names_the_key(tmp_path):
    out = tmp_path / "py"
    with pytest.raises(TypeError, match=r"^key 'platform.amplitude': expected str, int, float or bool, got list$"):
        vibwalk.run(DEFAULT, out=out, overrides={"platform.amplitude": [0.01]})
    with pytest.raises(TypeError, match=r"^key 'duration': expected str, int, float or bool, got NoneType$"):
        vibwalk.run(DEFAULT, out=out, duration=None)
    with pytest.raises(TypeError, match="^overrides: expected a dict"):
        vibwalk.run(DEFAULT, out=out, overrides=["duration=1"])
    assert not out.exists()


def test_empty_out_is_refused(tmp_path):
    with pytest.raises(vibwalk.InputError, match="out is an empty path"):
        vibwalk.run(DEFAULT, out="")
