"""scripts/walking/release_bounded.py: the release through a bounded hold, stage by stage.

Its bad inputs, and the stage file it writes: read by vibwalk.optimize, with the hold's bounds,
the pulling variant and the 30 parameters started at the scenario's values."""
import importlib.util
import shutil
import subprocess
import sys

from conftest import ROOT, SCENARIOS, VIBWALK_RUN
from vibwalk.optimize.spec import read_spec

SCRIPT = ROOT / "scripts" / "walking" / "release_bounded.py"
PLANAR = SCENARIOS / "walking_planar_converged.xml"


def run(*args):
    p = subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True,
                       text=True, env={"VIBWALK_RUN": str(VIBWALK_RUN), "PATH": "/usr/bin:/bin"})
    return p.returncode, p.stderr


def test_bad_inputs_exit_2_with_their_message(tmp_path):
    assert run(tmp_path / "nope.xml", tmp_path / "out") == (
        2, f"release_bounded.py: error: no scenario {tmp_path / 'nope.xml'}\n")
    assert run(PLANAR, tmp_path / "out", "--factor", "1.5") == (
        2, "release_bounded.py: error: --factor must lie in (0, 1), got 1.5\n")
    assert not (tmp_path / "out").exists()


def test_a_stage_file_is_read_by_the_optimizer(tmp_path):
    spec = importlib.util.spec_from_file_location("release_bounded", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.RUN = str(VIBWALK_RUN)
    (tmp_path / "scenarios").mkdir()
    (tmp_path / "optimizations").mkdir()
    scen = tmp_path / "scenarios" / PLANAR.name
    shutil.copy(PLANAR, scen)
    shutil.copy(SCENARIOS.parent / "deleva_male_walking.xml", tmp_path / "deleva_male_walking.xml")
    opt = tmp_path / "optimizations" / "stage.xml"
    mod.write_stage(str(opt), "stage", str(scen), (16, 8), (12.8, 6.4), 30, 16)
    s = read_spec(str(opt))
    assert len(s.parameters) == 30
    sets = {x[0]: x[1] for x in s.sets}
    assert sets["test.sagittal_plane"] == "true"
    assert sets["test.sagittal_plane.max_force"] == "16"
    assert sets["test.sagittal_plane.max_torque"] == "8"
    assert [v.name for v in s.variants] == ["nominal", "pull"]
    c0 = [p for p in s.parameters if p.keys == ["controller.walking.c0"]][0]
    assert c0.start == float(mod.value(str(PLANAR), "controller.walking.c0"))
