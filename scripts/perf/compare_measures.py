#!/usr/bin/env python3
"""Every measure of two runs' summary.json, side by side (docs/performance.md "Results").

compare_measures.py A_DIR B_DIR [--rel 0.01] [--deg 1]
A_DIR and B_DIR hold run folders with the same names (each with a summary.json), or are
run folders themselves. A measure passes when its values differ by less than --rel of the
larger magnitude, or by less than its absolute floor (values near zero): the floor of its
unit (FLOORS below), and for a mean also --rel of the largest magnitude of the same signal
(its std, min, max, peak, rms: a mean near zero of a swinging signal moves by a large
fraction of itself when the signal moves by a tiny fraction of its size). A phase (a key
ending in _deg, or unit deg) passes when it differs by less than --deg degrees. A fallen
case is compared by its fall time (within 0.05 s), not its measures. Prints the worst measures and every failure; exit 1 if
any measure fails, or if a run finished in one folder and not in the other.
"""
import json
import math
import os
import sys

# Absolute floors, by the unit suffix of the measure's key: about 1/1000 of the smallest value
# of that kind the study reports (docs/vibration-study.md: sway std 0.6 mm, accelerations
# 0.05 m/s^2, GRF ~ 10 N lateral, COP and MoS in mm, activations 0.05).
# Absolute floors by the signal's unit (summary.json "units"): 1 N is 0.14% of the default
# subject's weight (73 kg); 0.002 m/s^2 is 4% of the smallest peak platform acceleration of
# the study (0.05 m/s^2; on the still platform of standing_reflex.xml the segments' peak
# accelerations are 0.001-0.017 m/s^2, noise of the contact); 0.01 mm; 1e-4 otherwise.
FLOORS = {"N": 1.0, "m/s^2": 2e-3, "m": 1e-5, "mm": 1e-2, "m/s": 1e-4, "kg": 0.1}
DEFAULT_FLOOR = 1e-4


def unit_of(measures, key):
    node = measures
    for part in key.replace("[", ".[").split(".")[:-1]:
        if part.startswith("["):
            node = node[int(part[1:-1])]
        else:
            node = node.get(part, {})
        if not isinstance(node, (dict, list)):
            return ""
    return node.get("unit", "") if isinstance(node, dict) else ""


def floor_of(measures, key):
    return FLOORS.get(unit_of(measures, key), DEFAULT_FLOOR)


def leaves(node, prefix=""):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{prefix}[{i}]")
    elif isinstance(node, bool):
        yield prefix, float(node)
    elif isinstance(node, (int, float)):
        yield prefix, float(node)


def runs(folder):
    if os.path.exists(os.path.join(folder, "summary.json")):
        return {"": folder}
    return {d: os.path.join(folder, d) for d in sorted(os.listdir(folder))
            if os.path.exists(os.path.join(folder, d, "summary.json"))}


def main(argv):
    rel, deg = 0.01, 1.0
    args = []
    i = 0
    while i < len(argv):
        if argv[i] == "--rel":
            rel = float(argv[i + 1]); i += 2
        elif argv[i] == "--deg":
            deg = float(argv[i + 1]); i += 2
        else:
            args.append(argv[i]); i += 1
    a_runs, b_runs = runs(args[0]), runs(args[1])
    failures, worst_rel, worst_deg, n = [], (0.0, ""), (0.0, ""), 0
    for name, a_dir in a_runs.items():
        if name not in b_runs:
            failures.append(f"{name}: missing in {args[1]}")
            continue
        sa = json.load(open(os.path.join(a_dir, "summary.json")))
        sb = json.load(open(os.path.join(b_runs[name], "summary.json")))
        if sa["complete"] != sb["complete"]:
            failures.append(f"{name}: complete {sa['complete']} vs {sb['complete']}")
            continue
        fa, fb = sa.get("measures", {}).get("fell"), sb.get("measures", {}).get("fell")
        if fa or fb:  # a fallen body's measures are those of its fall: compare the fall
            ta = sa["measures"].get("fall_time", {}).get("value", -1) if fa else -1
            tb = sb["measures"].get("fall_time", {}).get("value", -1) if fb else -1
            print(f"{name}: fell at {ta} s and {tb} s (measures not compared)")
            if fa != fb or abs(ta - tb) > 0.05:
                failures.append(f"{name}: fell {fa} at {ta} s vs {fb} at {tb} s")
            continue
        mb = dict(leaves(sb.get("measures", {})))
        la = list(leaves(sa.get("measures", {})))
        scale = {}
        for key, x in la + list(mb.items()):
            parent = key.rsplit(".", 1)[0]
            if not key.endswith("_deg") and not math.isnan(x):
                scale[parent] = max(scale.get(parent, 0.0), abs(x))
        for key, x in la:
            if key not in mb:
                failures.append(f"{name}: {key} missing")
                continue
            y = mb[key]
            n += 1
            if math.isnan(x) or math.isnan(y):
                if not (math.isnan(x) and math.isnan(y)):
                    failures.append(f"{name}: {key} {x} vs {y}")
                continue
            d = abs(x - y)
            if key.endswith("_deg") or unit_of(sa["measures"], key) == "deg":
                d = min(d, 360 - d % 360) if d > 180 else d
                if d > worst_deg[0]:
                    worst_deg = (d, f"{name}: {key} {x:.6g} vs {y:.6g}")
                if d >= deg:
                    failures.append(f"{name}: {key} {x:.6g} vs {y:.6g} ({d:.3f} deg)")
                continue
            floor = floor_of(sa["measures"], key)
            if key.endswith(".mean"):  # a mean near zero of a swinging signal
                floor = max(floor, rel * scale.get(key.rsplit(".", 1)[0], 0.0))
            r = d / max(abs(x), abs(y)) if d > 0 else 0.0
            if d >= floor and r > worst_rel[0]:
                worst_rel = (r, f"{name}: {key} {x:.6g} vs {y:.6g}")
            if d >= floor and r >= rel:
                failures.append(f"{name}: {key} {x:.6g} vs {y:.6g} ({100 * r:.2f}%)")
    print(f"{n} measures in {len(a_runs)} runs; worst relative change "
          f"{100 * worst_rel[0]:.3f}% ({worst_rel[1]}); worst phase change "
          f"{worst_deg[0]:.3f} deg ({worst_deg[1]})")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
