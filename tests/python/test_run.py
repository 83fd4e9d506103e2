"""vibwalk.run against vibwalk-run: the same channels, files and summary."""

import csv
import json

import numpy as np
import pytest

import vibwalk
from conftest import DEFAULT, SCENARIOS, cli_run

WALL = {"wall_seconds", "real_time_factor"}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    cols = list(zip(*[[float(v) for v in r] for r in rows[1:]]))
    return {n: np.array(c) for n, c in zip(names, cols)}


def without_wall(summary):
    return {k: v for k, v in summary.items() if k not in WALL}


@pytest.mark.parametrize(
    "scenario,sets",
    [
        ("default.xml", {"duration": 0.6}),
        ("standing_reflex.xml", {"duration": 0.3}),
        ("thesis_4_4_1_sol.xml", {"duration": 0.2}),
    ],
)
def test_files_are_those_of_vibwalk_run(tmp_path, scenario, sets):
    cli_out, py_out = tmp_path / "cli", tmp_path / "py"
    code, _, err = cli_run(SCENARIOS / scenario, cli_out, [f"{k}={v}" for k, v in sets.items()])
    assert code == 0, err
    r = vibwalk.run(SCENARIOS / scenario, out=py_out, overrides=sets)
    assert r.exit_code == 0
    for f in ("channels.csv", "channels.sto"):
        assert (cli_out / f).read_bytes() == (py_out / f).read_bytes(), f
    cli_summary = json.loads((cli_out / "summary.json").read_text())
    py_summary = json.loads((py_out / "summary.json").read_text())
    assert without_wall(cli_summary) == without_wall(py_summary)
    assert without_wall(r.summary) == without_wall(py_summary)
    assert sorted(p.name for p in cli_out.iterdir()) == sorted(p.name for p in py_out.iterdir())


def test_channels_without_a_folder_are_the_csv_columns(tmp_path):
    code, _, err = cli_run(DEFAULT, tmp_path / "cli", ["duration=0.5"])
    assert code == 0, err
    expected = read_csv(tmp_path / "cli" / "channels.csv")
    r = vibwalk.run(DEFAULT, duration=0.5)
    assert list(r.channels) == list(expected)  # the CSV's column order
    for name, column in expected.items():
        assert np.array_equal(r.channels[name], column), name
    assert r.units["time"] == "s"
    assert r.units["joint.knee_l.flex.angle"] == "deg"
    assert r.units["SOL_L.force"] == "N"
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert r.summary["outputs"] == {"csv": None, "sto": None, "snapshots": []}
    for key in cli_summary:
        if key not in WALL | {"outputs"}:
            assert r.summary[key] == cli_summary[key], key


def test_no_folder_writes_nothing(tmp_path, monkeypatch):
    # The scenario, its model and a copy of the project's layout under an empty folder.
    monkeypatch.chdir(tmp_path)
    before = sorted(p for p in tmp_path.rglob("*"))
    r = vibwalk.run(DEFAULT, duration=0.1)
    assert r.out is None and r.exit_code == 0
    assert sorted(p for p in tmp_path.rglob("*")) == before


def test_overrides_in_order_then_keywords_floats_exact():
    r = vibwalk.run(
        DEFAULT,
        overrides={"duration": 5, "platform.amplitude": 0.1 + 0.2, "fall.stop": False},
        duration=0.05,
    )
    sets = r.summary["provenance"]["set"]
    assert sets == [
        "duration=5",
        "platform.amplitude=0.30000000000000004",
        "fall.stop=false",
        "duration=0.05",
    ]
    assert r.summary["duration"] == 0.05
    assert r.summary["provenance"]["parameters"]["platform.amplitude"] == "0.30000000000000004"


def test_a_fall_returns_its_result_with_the_cli_exit_code(tmp_path):
    sets = {"controller": "none", "duration": 3}
    code, _, _ = cli_run(DEFAULT, tmp_path / "cli", [f"{k}={v}" for k, v in sets.items()])
    r = vibwalk.run(DEFAULT, overrides=sets)
    assert r.exit_code == code == vibwalk.EXIT_FELL
    assert r.end == "fell" and r.summary["end"] == "fell"
    assert r.summary["fall_time"] is not None
    assert r.channels["time"][-1] == pytest.approx(r.summary["simulated_seconds"], abs=0.01)


def test_a_divergence_returns_its_result(tmp_path):
    sets = ["guard.max_angular_speed=0.5", "duration=1"]
    code, _, _ = cli_run(DEFAULT, tmp_path / "cli", sets)
    r = vibwalk.run(DEFAULT, overrides=dict(s.split("=") for s in sets))
    assert r.exit_code == code == vibwalk.EXIT_DIVERGED
    assert r.end == "diverged"
    assert "divergence guard" in r.summary["message"]


def test_a_model_file_runs_alone():
    r = vibwalk.run("models/deleva_male.xml", duration=0.05)
    assert r.exit_code == 0 and r.summary["root"] == "held"
