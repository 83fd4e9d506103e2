#!/usr/bin/env python3
"""The sensitivity table of docs/vibration-study.md: sensitivity.py SENSITIVITY.csv prints,
for each variant and case, the relative change [%] of the main measures from the base
variant of the same case (markdown on stdout)."""
import csv
import sys

MEASURES = [("sacrum_transmissibility", "sacrum TR"), ("head_transmissibility", "head TR"),
            ("sacrum_z_rel_std_m", "sacrum sway"), ("com_excursion_m", "COM excursion"),
            ("mos_min_m", "MoS min"), ("apparent_mass_normalized", "apparent mass")]

with open(sys.argv[1], newline="") as fh:
    rows = list(csv.DictReader(fh))
base = {(r["amplitude_m"], r["frequency_Hz"]): r for r in rows if r["variant"] == "base"}
print("| variant | case | " + " | ".join(label for _, label in MEASURES) + " |")
print("|---|---|" + "---|" * len(MEASURES))
for r in rows:
    if r["variant"] == "base":
        continue
    key = (r["amplitude_m"], r["frequency_Hz"])
    case = f"{float(key[0]) * 1000:g} mm, {float(key[1]):g} Hz"
    if r.get("slipped") == "1":  # a foot slid > 5 mm while loaded (measures.slipped)
        case += ", slipped"
    b = base.get(key)
    if r["complete"] != "1" or r["fell"] == "1" or not b:
        what = "fell" if r["fell"] == "1" else "stopped by the guard"
        print(f"| {r['variant']} | {case} | " + " | ".join(what for _ in MEASURES) + " |")
        continue
    cells = []
    for col, _ in MEASURES:
        x, y = float(b[col]), float(r[col])
        cells.append(f"{100 * (y - x) / abs(x):+.1f}%" if abs(x) > 1e-12 else "-")
    print(f"| {r['variant']} | {case} | " + " | ".join(cells) + " |")
