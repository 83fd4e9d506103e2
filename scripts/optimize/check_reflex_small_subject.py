"""The reflex standing controller re-tuned for a 1.45 m, 37.8 kg subject
(models/optimizations/reflex_small_subject.xml): before and after, beyond the tuning.

    PYTHONPATH=build/python /usr/bin/python3 scripts/optimize/check_reflex_small_subject.py \
        results/opt_reflex_small docs/optimization

Runs the start gains (scaled to the subject by the reflex rule of docs/posture-control.md)
and the tuned gains (DIR/best.xml) for 30 s (three times the
evaluation's 10 s) on a still platform, on the study's base vibration (10 mm, 1 Hz, phase 90)
and on the default scenario's (5 mm, 2 Hz, 1 s ramp), and the tuned gains on the default
subject, and the default gains without any scaling; writes OUT/checks.csv and OUT/before_after.png (gnuplot) and copies the
optimization's history.csv, best.json, best.xml and convergence.png into OUT.
"""

import os
import shutil
import subprocess
import sys
import warnings
from concurrent.futures import ThreadPoolExecutor

import vibwalk

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(ROOT, "models", "scenarios", "standing_reflex.xml")
SMALL = {"subject.height": 1.45, "subject.mass": 37.8, "snapshots.times": ""}
PLATFORMS = {
    "still": {},
    "10 mm 1 Hz": {"platform.motion": "sine", "platform.amplitude": 0.01,
                   "platform.frequency": 1, "platform.phase": 90},
    "5 mm 2 Hz": {"platform.motion": "sine", "platform.amplitude": 0.005,
                  "platform.frequency": 2, "platform.ramp": 1},
}


def main():
    opt, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    best = os.path.join(opt, "best.xml")
    cases = []
    for name, platform in PLATFORMS.items():
        cases.append(("start gains", "1.45 m 37.8 kg", name, SCENARIO, {**SMALL, **platform}))
        cases.append(("tuned gains", "1.45 m 37.8 kg", name, best, dict(platform)))
    # The default gains without any subject scaling (the PD parts unscaled too).
    cases.append(("start gains (gain_scaling=none)", "1.45 m 37.8 kg", "still", SCENARIO,
                  {**SMALL, "controller.gain_scaling": "none"}))
    # The tuned gains on the default subject (best.xml with the subject set back).
    cases.append(("tuned gains", "1.741 m 73 kg", "still", best,
                  {"subject.height": 1.741, "subject.mass": 73}))
    cases.append(("start gains", "1.741 m 73 kg", "still", SCENARIO, {"snapshots.times": ""}))

    def run(case):
        gains, subject, platform, path, sets = case
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return vibwalk.run(path, overrides={**sets, "duration": 30})

    with ThreadPoolExecutor() as pool:
        results = list(pool.map(run, cases))
    lines = ["gains,subject,platform,end,fall_time_s,max_abs_com_vx_m_per_s,"
             "com_z_relative_std_mm,activation_rms_SOL_L"]
    for (gains, subject, platform, _, _), r in zip(cases, results):
        vx = max(abs(v) for v in r.channels["com.vx"]) if "com.vx" in r.channels else float("nan")
        m = r.measures
        std = m.get("com_z_relative", {}).get("std")
        act = m.get("activation_rms", {}).get("SOL_L")
        ft = r.summary["fall_time"]
        lines.append(f"{gains},{subject},{platform},{r.end},{'' if ft is None else ft},"
                     f"{vx:.4f},{'' if std is None else f'{1000 * std:.3f}'},"
                     f"{'' if act is None else f'{act:.4f}'}")
        print(lines[-1], flush=True)
    with open(os.path.join(out, "checks.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    # COM height over 30 s, still platform, small subject: before and after.
    for label, r in (("start", results[0]), ("tuned", results[1])):
        with open(os.path.join(out, f"com_{label}.dat"), "w") as f:
            for t, y, vx in zip(r.channels["time"], r.channels["com.y"], r.channels["com.vx"]):
                f.write(f"{t} {y} {vx}\n")
    script = f"""
set terminal pngcairo size 900,600 font 'DejaVu Sans,11' noenhanced
set output '{out}/before_after.png'
set multiplot layout 2,1 title 'standing_reflex.xml, 1.45 m 37.8 kg, still platform, 30 s'
set grid
set ylabel 'COM height [m]'
set key bottom left
plot '{out}/com_start.dat' using 1:2 with lines lw 2 title 'start gains (the subject rule)', \\
     '{out}/com_tuned.dat' using 1:2 with lines lw 2 title 'tuned gains (CMA-ES, 10 s evaluations)'
set ylabel 'COM speed along x (AP) [m/s]'
set xlabel 'time [s]'
set key top left
plot '{out}/com_start.dat' using 1:3 with lines lw 1 title 'start gains', \\
     '{out}/com_tuned.dat' using 1:3 with lines lw 2 title 'tuned gains'
unset multiplot
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    for label in ("start", "tuned"):
        os.remove(os.path.join(out, f"com_{label}.dat"))
    for f in ("history.csv", "best.json", "best.xml", "convergence.png"):
        shutil.copy(os.path.join(opt, f), os.path.join(out, f))


if __name__ == "__main__":
    main()
