#!/usr/bin/env python3
"""The frontal mode fitted across the study's drive frequencies (docs/posture-control.md
"Measures", frontal_mode): frontal_mode.py SUMMARY.csv prints, per platform amplitude, the
natural frequency and damping ratio of the single-degree-of-freedom model
M(w)/m = (p + i q w) / (p - w^2 + i q w), p = w_n^2, q = 2 zeta w_n, fitted by least squares
to the normalized complex apparent mass T = M/m of every case of that amplitude that stood
(complete, not fallen), with the RMS relative misfit |T_model - T| / |T| over those cases
(markdown on stdout). Each case gives (T - 1)(p + i q w) = T w^2, linear in p and q; one
case alone is fitted exactly (summary.json's frontal_mode)."""
import cmath
import csv
import math
import sys


def fit(points):
    """points: [(f [Hz], T complex)] -> (f_n [Hz], zeta, rms misfit) or None."""
    a11 = a12 = a22 = b1 = b2 = 0.0
    for f, t in points:
        w = 2 * math.pi * f
        d = t - 1
        for r0, r1, rhs in ((d.real, -w * d.imag, (t * w * w).real),
                            (d.imag, w * d.real, (t * w * w).imag)):
            a11 += r0 * r0
            a12 += r0 * r1
            a22 += r1 * r1
            b1 += r0 * rhs
            b2 += r1 * rhs
    det = a11 * a22 - a12 * a12
    if not points or abs(det) <= 1e-12 * a11 * a22:
        return None
    p = (b1 * a22 - a12 * b2) / det
    q = (a11 * b2 - a12 * b1) / det
    if p <= 0:
        return None
    misfit = 0.0
    for f, t in points:
        w = 2 * math.pi * f
        model = complex(p, q * w) / complex(p - w * w, q * w)
        misfit += abs(model - t) ** 2 / abs(t) ** 2
    return math.sqrt(p) / (2 * math.pi), q / (2 * math.sqrt(p)), math.sqrt(misfit / len(points))


def main(path):
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    by_amplitude = {}
    for r in rows:
        if r["complete"] != "1" or r["fell"] != "0":
            continue
        t = cmath.rect(float(r["apparent_mass_normalized"]),
                       math.radians(float(r["apparent_mass_phase_deg"])))
        by_amplitude.setdefault(float(r["amplitude_m"]), []).append((float(r["frequency_Hz"]), t))
    print("| amplitude | cases (Hz) | f_n [Hz] | zeta | RMS misfit |")
    print("|---|---|---|---|---|")
    for a in sorted(by_amplitude):
        pts = sorted(by_amplitude[a])
        freqs = ", ".join(f"{f:g}" for f, _ in pts)
        r = fit(pts)
        cells = (f"{r[0]:.3f} | {r[1]:.3f} | {100 * r[2]:.1f}%" if r else "no mode | - | -")
        print(f"| {1000 * a:g} mm | {freqs} | {cells} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
