"""scripts/study/walking_retune_compare.py (docs/walking-study.md, "Re-tuned on a moving
walkway"): two hand-made study CSVs side by side, the counts and medians worked by hand, the
changed scenario values, and each bad input's exact message."""
import csv
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(ROOT, "scripts", "study", "walking_retune_compare.py")
COLS = ["case", "fell", "fall_time_s", "walked_s", "ss_steps", "ss_speed_mean",
        "ss_step_width_mean", "ss_cadence_mean", "all_steps", "all_speed_mean",
        "all_step_width_mean", "all_cadence_mean"]


def write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(COLS)
        w.writerows(rows)
    return str(path)


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *map(str, args)], capture_output=True,
                          text=True)


def test_two_studies_side_by_side(tmp_path):
    # base: still walks 60 s, a falls at 5 s, b at 3 s; re-tuned: still falls at 20 s, a walks
    # 60 s, b falls at 4 s (9 steps: too few for the gait means).
    base = write_csv(tmp_path / "b.csv", [
        ["still", 0, "nan", 60, 90, 0.82, 0.27, 90.2, 92, 0.5, 0.5, 500],
        ["a", 1, 5.0, 5.0, 12, 0.8, 0.25, 91.0, 14, 0.5, 0.5, 500],
        ["b", 1, 3.0, 3.0, 4, 0.7, 0.2, 80.0, 10, 0.5, 0.5, 500]])
    tuned = write_csv(tmp_path / "t.csv", [
        ["still", 1, 20.0, 20.0, 30, 0.81, 0.262, 89.0, 32, 0.5, 0.5, 500],
        ["a", 0, "nan", 60, 90, 0.83, 0.255, 90.0, 92, 0.5, 0.5, 500],
        ["b", 1, 4.0, 4.0, 9, 0.7, 0.2, 80.0, 11, 0.5, 0.5, 500]])
    a = tmp_path / "a.xml"
    a.write_text('<s><initial_pose><angle coordinate="hip_l.abd" deg="3"/></initial_pose>'
                 '<set key="controller.walking.c0" value="70.44387"/>'
                 '<set key="controller.walking.cv" value="11"/></s>')
    b = tmp_path / "b.xml"
    b.write_text('<s><initial_pose><angle coordinate="hip_l.abd" deg="3"/></initial_pose>'
                 '<set key="controller.walking.c0" value="72.24763"/>'
                 '<set key="controller.walking.cv" value="11"/>'
                 '<set key="initial.root.vz" value="-0.3"/></s>')
    r = run(base, tuned, "--scenarios", a, b)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert "| still | 60 no fall | 20.00 | 0.82 / 27.0 / 90.2 | 0.81 / 26.2 / 89.0 |" in lines
    assert "| a | 5.00 | 60 no fall | 0.80 / 25.0 / 91.0 | 0.83 / 25.5 / 90.0 |" in lines
    assert "| b | 3.00 | 4.00 | - | - |" in lines
    # medians of (60, 5, 3) and (20, 60, 4); longer in a and b
    assert ("3 cases: no fall in 1 (base) and 1 (re-tuned); median time walked 5.00 s and "
            "20.00 s; the re-tuned walks longer in 2 of 3.") in lines
    assert "| `controller.walking.c0` | 70.44 | 72.25 |" in lines
    assert "| `initial.root.vz` | - | -0.3 |" in lines
    assert not any("hip_l.abd" in x or "walking.cv`" in x for x in lines)  # unchanged
    # The whole run's columns instead: b has 10 and 11 steps there.
    r = run(base, tuned, "--prefix", "all")
    assert r.returncode == 0, r.stderr
    assert "| b | 3.00 | 4.00 | 0.50 / 50.0 / 500.0 | 0.50 / 50.0 / 500.0 |" in r.stdout.splitlines()


def test_bad_inputs(tmp_path):
    good = write_csv(tmp_path / "g.csv", [["still", 0, "nan", 60] + [1] * 8])
    other = write_csv(tmp_path / "o.csv", [["other", 0, "nan", 60] + [1] * 8])
    empty = write_csv(tmp_path / "e.csv", [])
    wrong = tmp_path / "w.csv"
    wrong.write_text("case,fell\nstill,0\n")
    no_ss = tmp_path / "n.csv"
    no_ss.write_text("case,fell,fall_time_s,walked_s\nstill,0,nan,60\n")
    missing = tmp_path / "missing.csv"
    usage = ("walking_retune_compare.py: error: usage: walking_retune_compare.py BASE.csv "
             "RETUNED.csv [--prefix ss|all] [--scenarios BASE.xml RETUNED.xml]\n")
    for args, msg in [
            ((good,), usage),
            ((good, good, "--seed"), usage),
            ((good, good, "--prefix", "mid"),
             "walking_retune_compare.py: error: --prefix takes ss or all\n"),
            ((good, good, "--prefix"), "walking_retune_compare.py: error: --prefix takes ss or all\n"),
            ((good, good, "--scenarios", "x.xml"),
             "walking_retune_compare.py: error: --scenarios needs two files: BASE.xml "
             "RETUNED.xml\n"),
            ((good, missing), f"walking_retune_compare.py: error: {missing}: No such file or "
             "directory\n"),
            ((good, empty), f"walking_retune_compare.py: error: {empty}: no rows\n"),
            ((good, wrong), f"walking_retune_compare.py: error: {wrong}: not a walking_sweep.py "
             "collect CSV (no column fall_time_s)\n"),
            ((good, no_ss), f"walking_retune_compare.py: error: {no_ss}: not a walking_sweep.py "
             "collect CSV (no column ss_steps)\n"),
            ((good, other), "walking_retune_compare.py: error: the two CSVs hold different cases "
             "(e.g. 'other' is in one only)\n"),
            ((good, good, "--scenarios", missing, missing),
             f"walking_retune_compare.py: error: {missing}: No such file or directory\n")]:
        r = run(*args)
        assert (r.returncode, r.stdout, r.stderr) == (2, "", msg), args
