"""vibwalk.describe: the content of vibwalk-run --describe."""

import json

import pytest

import vibwalk
from conftest import ROOT, cli

MODELS = sorted((ROOT / "models").glob("*.xml"))


@pytest.mark.parametrize("model", MODELS, ids=[m.name for m in MODELS])
def test_same_as_the_cli(model):
    code, out, err = cli("--describe", model)
    assert code == 0, err
    assert vibwalk.describe(model) == json.loads(out)


def test_overrides_rescale_the_subject():
    base = vibwalk.describe("models/deleva_male.xml")
    small = vibwalk.describe("models/deleva_male.xml", {"subject.height": 1.6, "subject.mass": 55})
    assert small["subject"]["height"] == 1.6 and small["subject"]["mass"] == 55
    assert small["total_mass"] == pytest.approx(55)
    assert base["total_mass"] == pytest.approx(73)


def test_bad_input(tmp_path):
    code, _, err = cli("--describe", tmp_path / "none.xml")
    assert code == 2
    with pytest.raises(vibwalk.InputError) as e:
        vibwalk.describe(tmp_path / "none.xml")
    assert str(e.value).endswith("none.xml: error: cannot open the model file: No such file or directory")
