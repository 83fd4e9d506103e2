#!/usr/bin/env python3
"""The study's headline measures (docs/vibration-study.md "Results") of runs in B_DIR against
the same runs in A_DIR: the largest relative difference of each over the runs both hold, and
the largest phase difference [deg]. headline_distance.py A_DIR B_DIR (docs/performance.md)."""
import json
import os
import sys


def headline(m):
    seg = {s["name"]: s for s in m["segments"]}
    out = {
        "sacrum sway std": seg["sacrum"]["z_relative"]["std"],
        "head sway std": seg["head"]["z_relative"]["std"],
        "sacrum TR": seg["sacrum"]["transmissibility"],
        "spine TR": seg["spine"]["transmissibility"],
        "head TR": seg["head"]["transmissibility"],
        "COM excursion": m["com_excursion"]["value"],
        "MoS min": m["margin_of_stability"]["min"],
        "apparent mass": m["apparent_mass"][0]["normalized"]["value"] if m["apparent_mass"] else 0,
    }
    phase = m["apparent_mass"][0]["phase"]["value"] if m["apparent_mass"] else 0
    return out, phase


a_dir, b_dir = sys.argv[1], sys.argv[2]
worst, worst_phase, n = {}, 0.0, 0
for name in sorted(os.listdir(a_dir)):
    pa, pb = os.path.join(a_dir, name, "summary.json"), os.path.join(b_dir, name, "summary.json")
    if not (os.path.exists(pa) and os.path.exists(pb)):
        continue
    sa, sb = json.load(open(pa)), json.load(open(pb))
    if not (sa["complete"] and sb["complete"]):
        continue
    ma, mb = sa["measures"], sb["measures"]
    if ma.get("fell") or mb.get("fell") or "segments" not in ma or not ma.get("apparent_mass"):
        continue
    n += 1
    (ha, fa), (hb, fb) = headline(ma), headline(mb)
    for k in ha:
        d = abs(ha[k] - hb[k]) / max(abs(ha[k]), abs(hb[k]), 1e-12)
        worst[k] = max(worst.get(k, 0.0), d)
    worst_phase = max(worst_phase, abs(fa - fb))
print(f"{n} cases; " + ", ".join(f"{k} {100 * v:.2f}%" for k, v in worst.items()) +
      f", apparent-mass phase {worst_phase:.2f} deg")
