"""vibwalk.optimize: better than the start, deterministic (1 or 2 workers), resumable, and
its best.xml reproduces the best cost with vibwalk-run."""

import json
import os
import subprocess
import sys

import pytest

import vibwalk
from conftest import ROOT, VIBWALK_RUN

QUICK = ROOT / "models" / "optimizations" / "pd_sway_quick.xml"


def optimize(*args):
    env = dict(os.environ)
    p = subprocess.run([sys.executable, "-m", "vibwalk.optimize", *map(str, args)],
                       capture_output=True, text=True, env=env, cwd=ROOT)
    return p.returncode, p.stderr


@pytest.fixture(scope="module")
def two_workers(tmp_path_factory):
    out = tmp_path_factory.mktemp("opt") / "two"
    code, err = optimize(QUICK, "--out", out, "--workers", 2)
    assert code == 0, err
    return out, err


def test_better_than_the_start(two_workers):
    out, err = two_workers
    best = json.loads((out / "best.json").read_text())
    assert best["best"]["end"] == "finished"
    assert best["best"]["cost"] < best["start"]["cost"]
    assert best["evaluations"] == 1 + 3 * 4
    assert [p["keys"] for p in best["parameters"]] == [
        ["controller.balance.kd_z"],
        ["controller.coordinate.hip_l.abd.kp", "controller.coordinate.hip_r.abd.kp"]]
    assert best["best"]["terms"][0]["unit"] == "m"
    for f in ("history.csv", "best.xml", "convergence.png", "checkpoint.pkl"):
        assert (out / f).is_file(), f
    assert "generation 3/3" in err and "evaluations/s" in err


def test_history_is_the_same_with_one_worker(two_workers, tmp_path):
    out, _ = two_workers
    code, err = optimize(QUICK, "--out", tmp_path / "one", "--workers", 1)
    assert code == 0, err
    assert (tmp_path / "one" / "history.csv").read_text() == (out / "history.csv").read_text()


def test_resume_gives_the_uninterrupted_result(two_workers, tmp_path):
    out, _ = two_workers
    part = tmp_path / "part"
    code, err = optimize(QUICK, "--out", part, "--stop-after", 1)
    assert code == 130, err
    assert "--resume continues" in err
    assert not (part / "best.json").exists()
    assert len((part / "history.csv").read_text().splitlines()) == 2
    code, err = optimize(QUICK, "--out", part)  # not without --resume
    assert code == 2 and "--resume continues it" in err
    code, err = optimize(QUICK, "--out", part, "--resume")
    assert code == 0, err
    assert (part / "history.csv").read_text() == (out / "history.csv").read_text()
    assert json.loads((part / "best.json").read_text())["best"] == \
        json.loads((out / "best.json").read_text())["best"]


def test_best_xml_runs_from_its_folder_and_scores_the_best(two_workers, tmp_path):
    out, _ = two_workers
    best = json.loads((out / "best.json").read_text())
    code = subprocess.run([str(VIBWALK_RUN), "best.xml", "--out", str(tmp_path / "run")],
                          cwd=out, capture_output=True, text=True)
    assert code.returncode == 0, code.stderr
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert 1000 * summary["measures"]["com_z_relative"]["std"] == best["best"]["cost"]
    r = vibwalk.run(out / "best.xml")
    assert r.summary["provenance"]["parameters"]["controller.balance.kd_z"] == \
        repr(best["parameters"][0]["value"])
