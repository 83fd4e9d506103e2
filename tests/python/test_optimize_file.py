"""A bad optimization file: `path:line: error: ...` and exit 2, nothing run."""

import subprocess
import sys

import pytest

from conftest import ROOT

GOOD = """<vibwalk_optimization name="t" version="1">
  <scenario file="{root}/models/scenarios/default.xml" duration="1"/>
  <parameter key="controller.balance.kd_z" start="200" sigma="150" min="0" max="2000"/>
  <objective>
    <term measure="com_z_relative.std" weight="1000"/>
  </objective>
  <cmaes population="4" generations="1"/>
</vibwalk_optimization>
"""


def run_file(tmp_path, text):
    path = tmp_path / "opt.xml"
    path.write_text(text.format(root=ROOT))
    p = subprocess.run([sys.executable, "-m", "vibwalk.optimize", str(path), "--out",
                        str(tmp_path / "out")], capture_output=True, text=True, cwd=ROOT)
    return p.returncode, p.stderr.strip(), str(path)


CASES = [
    ('start="200"', 'start="5000"',
     "3: error: <parameter> controller.balance.kd_z: start 5000 is outside [0, 2000]"),
    ('sigma="150"', 'sigma="0"', "3: error: <parameter> sigma: must be > 0, got 0"),
    ('min="0" max="2000"', 'min="10" max="1"',
     "3: error: <parameter> controller.balance.kd_z: min must be < max, got 10 and 1"),
    ('key="controller.balance.kd_z"', 'key="controller.balance.kd_q"',
     "3: error: <parameter> controller.balance.kd_q at its start 200.0: unknown key "
     "'controller.balance.kd_q' (did you mean 'controller.balance.kd_x'?)"),
    ('min="0"', 'min="-10"',
     "3: error: <parameter> controller.balance.kd_z at its min -10.0: key "
     "'controller.balance.kd_z': must be >= 0, got -10"),
    ('measure="com_z_relative.std"', 'measure="com_z_relative.sd"',
     "5: error: <term> com_z_relative.sd: no 'sd' in 'com_z_relative' (known: max, mean, min, "
     "peak, rms, std, unit)"),
    ('duration="1"', 'duration="-1"', "2: error: <scenario> duration: must be > 0, got -1"),
    ('<cmaes population="4"', '<cmaes populaton="4"',
     "7: error: <cmaes>: unknown attribute 'populaton' (known: generations, population, "
     "restarts, seed, tol_fun, tol_sigma)"),
    ("</objective>", "</objectiv>", "6: error: not well-formed XML: mismatched tag"),
    ('<term measure="com_z_relative.std" weight="1000"/>', "",
     "1: error: <objective> needs at least one <term>"),
    ("vibwalk_optimization name", "vibwalk_optimisation name",
     "1: error: root element is <vibwalk_optimisation>, expected <vibwalk_optimization>"),
]


@pytest.mark.parametrize("old,new,expected", CASES, ids=[c[2].split(": ", 2)[-1][:40] for c in CASES])
def test_bad_file(tmp_path, old, new, expected):
    text = GOOD.replace(old, new)
    if "vibwalk_optimisation" in new:
        text = text.replace("</vibwalk_optimization>", "</vibwalk_optimisation>")
    assert text != GOOD
    code, err, path = run_file(tmp_path, text)
    assert code == 2, err
    assert err == f"{path}:{expected}"
    assert not (tmp_path / "out" / "history.csv").exists()


def test_missing_file(tmp_path):
    p = subprocess.run([sys.executable, "-m", "vibwalk.optimize", str(tmp_path / "no.xml"),
                        "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.strip() == f"{tmp_path}/no.xml: error: cannot open the optimization file: No such file or directory"


def test_the_good_file_runs_with_one_parameter(tmp_path):
    # cmaes needs 2 dimensions: one parameter gets an unused second coordinate.
    code, err, _ = run_file(tmp_path, GOOD)
    assert code == 0, err
    assert "generation 1/1" in err
