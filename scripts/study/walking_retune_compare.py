#!/usr/bin/env python3
"""Issue 17's "re-tune or not": the walking study of two controllers side by side, as markdown.

  walking_retune_compare.py BASE.csv RETUNED.csv [--prefix ss|all] [--scenarios BASE.xml RETUNED.xml]

BASE.csv and RETUNED.csv are `walking_sweep.py collect` CSVs of the same cases (e.g.
docs/study/walking/summary.csv of walking.xml, tuned on a still walkway, and the same sweep of
a controller the optimizer tuned on a moving walkway). Printed: per case, the time walked [s]
(the fall time, or the run's end) and, where a run took at least MIN_STEPS steps, its mean
speed, step width and cadence over the CSV's steady window (`ss_*`, default: collect's window,
which ends a second before a fall) or over the whole run (`--prefix all`: measures.walking,
which also counts the stumbling steps of a fall); then the counts of runs that did not fall,
the median time walked, and with --scenarios every `<set>` value that differs between the two
scenario files (the parameters the re-tune changed). Bad input: `walking_retune_compare.py:
error: ...`, exit 2, nothing printed.
"""
import csv
import re
import statistics
import sys

MIN_STEPS = 10  # fewer steps than this: the means are a start transient, not a gait
SET = re.compile(r'<set key="([^"]+)" value="([^"]*)"\s*/>')
ANGLE = re.compile(r'<angle coordinate="([^"]+)" deg="([^"]*)"\s*/>')
GAIT = ("steps", "speed_mean", "step_width_mean", "cadence_mean")
NEED = ("case", "fell", "fall_time_s", "walked_s")


def fail(msg):
    print(f"walking_retune_compare.py: error: {msg}", file=sys.stderr)
    sys.exit(2)


def read_rows(path, prefix):
    try:
        with open(path, newline="") as fh:
            rows = list(csv.DictReader(fh))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows:
        fail(f"{path}: no rows")
    missing = [k for k in NEED + tuple(f"{prefix}_{g}" for g in GAIT) if k not in rows[0]]
    if missing:
        fail(f"{path}: not a walking_sweep.py collect CSV (no column {missing[0]})")
    return {r["case"]: r for r in rows}


def read_values(path):
    """The scenario's <set> values and <initial_pose> angles (as initial.J.C), last one wins."""
    try:
        with open(path) as fh:
            text = fh.read()
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    values = {f"initial.{k}": v for k, v in ANGLE.findall(text)}
    values.update(dict(SET.findall(text)))
    return values


def short(v):
    try:
        return f"{float(v):.4g}"
    except ValueError:
        return v


def walked(r):
    t = float(r["fall_time_s"]) if r["fell"] == "1" else float(r["walked_s"])
    return t, f"{t:.2f}" if r["fell"] == "1" else f"{t:.0f} no fall"


def gait(r, p):
    if int(r[f"{p}_steps"]) < MIN_STEPS:
        return "-"
    return (f"{float(r[p + '_speed_mean']):.2f} / {100 * float(r[p + '_step_width_mean']):.1f} / "
            f"{float(r[p + '_cadence_mean']):.1f}")


def main(argv):
    args = argv[1:]
    scenarios = None
    prefix = "ss"
    if "--prefix" in args:
        i = args.index("--prefix")
        if len(args) < i + 2 or args[i + 1] not in ("ss", "all"):
            fail("--prefix takes ss or all")
        prefix = args[i + 1]
        del args[i:i + 2]
    if "--scenarios" in args:
        i = args.index("--scenarios")
        if len(args) < i + 3:
            fail("--scenarios needs two files: BASE.xml RETUNED.xml")
        scenarios = args[i + 1:i + 3]
        del args[i:i + 3]
    if len(args) != 2 or any(a.startswith("--") for a in args):
        fail("usage: walking_retune_compare.py BASE.csv RETUNED.csv [--prefix ss|all] "
             "[--scenarios BASE.xml RETUNED.xml]")
    base, tuned = read_rows(args[0], prefix), read_rows(args[1], prefix)
    if set(base) != set(tuned):
        only = sorted(set(base) ^ set(tuned))[0]
        fail(f"the two CSVs hold different cases (e.g. '{only}' is in one only)")
    changed = []
    if scenarios:
        a, b = read_values(scenarios[0]), read_values(scenarios[1])
        changed = [(k, a.get(k, "-"), b.get(k, "-")) for k in sorted(set(a) | set(b))
                   if a.get(k) != b.get(k)]
    window = "steady window" if prefix == "ss" else "whole run"
    out = ["| case | time walked [s], base | re-tuned | speed [m/s] / width [cm] / cadence "
           f"[/min], {window} (>= {MIN_STEPS} steps), base | re-tuned |", "|---|---|---|---|---|"]
    tb, tt = [], []
    for case in base:
        (xb, sb), (xt, st) = walked(base[case]), walked(tuned[case])
        tb.append(xb)
        tt.append(xt)
        out.append(f"| {case} | {sb} | {st} | {gait(base[case], prefix)} | {gait(tuned[case], prefix)} |")
    n = len(base)
    up_b = sum(r["fell"] == "0" for r in base.values())
    up_t = sum(r["fell"] == "0" for r in tuned.values())
    longer = sum(t > b for b, t in zip(tb, tt))
    out += ["", f"{n} cases: no fall in {up_b} (base) and {up_t} (re-tuned); median time walked "
            f"{statistics.median(tb):.2f} s and {statistics.median(tt):.2f} s; the re-tuned "
            f"walks longer in {longer} of {n}."]
    if scenarios:
        out += ["", "| value | base | re-tuned |", "|---|---|---|"]
        out += [f"| `{k}` | {short(x)} | {short(y)} |" for k, x, y in changed]
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv)
