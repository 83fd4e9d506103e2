#!/usr/bin/env python3
"""Release a planar walker into 3D through a bounded hold, one CMA-ES stage at a time.

  release_bounded.py START.xml OUTDIR [--force 50] [--torque 25] [--factor 0.8] [--stages 8]
                     [--generations 12] [--population 16] [--seed 27] [--workers W]
                     [--name walking_release]

START.xml is a scenario in models/scenarios (the planar walker, e.g.
walking_planar_converged.xml). Each stage tunes stage 23's 30 parameters (the list and bounds
of models/optimizations/walking_3d_converged_targets.xml) from the current walker's values,
under a hold bounded at the stage's bounds (test.sagittal_plane.max_force [N],
.max_torque [N m], docs/walking.md "A bounded hold"), with a second variant at the next bounds
(the stage's times --factor) pulling on. The cost is stage 24's (a fall always worse; the
distance, the drift, the ankle stop; the speed, cadence and width targets). 20 s at 0.5 ms.

After a stage, its best is baked (bake_best.py) into models/scenarios/NAME_<k>.xml and run
20 s at each bound from the stage's down (each times --factor, then 0); the next stage starts
at the smallest bound it walks the 20 s at, times --factor (none: the same bounds again, from
the best's values). With bounds of 0 reached, the last stage tunes the free walker
(test.sagittal_plane=false). The log (OUTDIR/release.csv: stage, bounds, the bound walked,
the cost) says what each stage reached.
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("VIBWALK_BUILD_DIR", os.path.join(ROOT, "build"))
RUN = os.environ.get("VIBWALK_RUN", os.path.join(BUILD, "src", "cli", "vibwalk-run"))
PARAMS = os.path.join(ROOT, "models", "optimizations", "walking_3d_converged_targets.xml")
# The frontal law and the frontal start state start at the published initial set in the
# planar walker: their step sizes are x 4 of stage 23's, the rest x 1 (stage 27's choice).
FRONTAL = {"HAB_3_PG", "HAB_3_DG", "HAB_6_PG", "HAD_3_PG", "HAD_3_DG", "HAD_6_PG", "c0_f",
           "cv_f", "cd_f", "theta_tgt_f", "initial.root.vz", "initial.hip_l.abd",
           "initial.hip_r.abd"}
OBJECTIVE = """  <objective fall_cost="1e6">
    <term channel="com.x" stat="final" weight="-10"/>
    <term channel="com.z" stat="max_abs" weight="10"/>
    <term channel="joint.ankle_?.flex.torque.limit" stat="max_abs" weight="0.5"/>
    <term measure="walking.speed.mean" target="1.25" weight="2000"/>
    <term measure="walking.cadence.mean" target="105" weight="0.2"/>
    <term measure="walking.step_width.mean" target="0.10" weight="10000"/>
  </objective>"""


def fail(msg):
    sys.stderr.write(f"release_bounded.py: error: {msg}\n")
    sys.exit(2)


def value(scenario, key):
    out = subprocess.run([RUN, "--list-keys", scenario, key], capture_output=True, text=True)
    if out.returncode != 0 or "=" not in out.stdout:
        fail(f"cannot read {key} of {scenario}: {out.stderr.strip()}")
    return out.stdout.split("=", 1)[1].split("[")[0].strip()


def hold_sets(force, torque):
    if force <= 0 and torque <= 0:
        return {"test.sagittal_plane": "false"}
    return {"test.sagittal_plane": "true", "test.sagittal_plane.max_force": f"{force:g}",
            "test.sagittal_plane.max_torque": f"{torque:g}"}


def write_stage(path, name, scenario, bounds, pull, seed, generations, population=16):
    rows = re.findall(r'<parameter key="([^"]+)" start="[^"]+" sigma="([^"]+)" '
                      r'min="([^"]+)" max="([^"]+)"/>', open(PARAMS).read())
    params = []
    for key, sigma, lo, hi in rows:
        short = key.split(".")[-1] if key.startswith("controller.") else key
        x = 4.0 if short in FRONTAL else 1.0
        v = value(scenario, key)
        lo, hi = min(float(lo), float(v)), max(float(hi), float(v))
        params.append(f'  <parameter key="{key}" start="{v}" sigma="{float(sigma) * x:g}" '
                      f'min="{lo:g}" max="{hi:g}"/>')
    sets = dict(hold_sets(*bounds))
    sets.update({"substep": "0.0005", "platform.size.z": "4", "snapshots.times": "",
                 "record.rate": "100",
                 "record.channels": "com.* joint.ankle_?.flex.torque.limit"})
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- Written by scripts/walking/release_bounded.py: the hold bounded at "
             f"{bounds[0]:g} N and {bounds[1]:g} N m, pulled on by a variant at {pull[0]:g} "
             f"N and {pull[1]:g} N m; from {os.path.basename(scenario)}'s values. -->",
             f'<vibwalk_optimization name="{name}" version="1">',
             f'  <scenario file="../scenarios/{os.path.basename(scenario)}" duration="20"/>']
    lines += [f'  <set key="{k}" value="{v}"/>' for k, v in sets.items()]
    lines += params
    lines.append('  <variants combine="mean" nominal="true">')
    lines.append('    <variant name="pull">')
    pull_sets = hold_sets(*pull)
    if "test.sagittal_plane.max_force" not in pull_sets:  # free: the bounds go with the hold
        pull_sets = {"test.sagittal_plane": "false"}
    lines += [f'      <set key="{k}" value="{v}"/>' for k, v in pull_sets.items()]
    lines += ["    </variant>", "  </variants>", OBJECTIVE,
              f'  <cmaes population="{population}" generations="{generations}" seed="{seed}" '
              f'restarts="0"/>', "</vibwalk_optimization>", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def walks(scenario, bounds, out):
    """The time it walked of 20 s at 0.5 ms under the bounds (20.0: no fall)."""
    args = [RUN, scenario, "--out", out, "--set", "duration=20", "--set", "substep=0.0005",
            "--set", "snapshots.times=", "--set", "record.channels=com.*"]
    for k, v in hold_sets(*bounds).items():
        args += ["--set", f"{k}={v}"]
    subprocess.run(args, capture_output=True)
    s = json.load(open(os.path.join(out, "summary.json")))
    return 20.0 if s.get("fall_time") is None else float(s["fall_time"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("start")
    ap.add_argument("outdir")
    ap.add_argument("--force", type=float, default=50, help="the first stage's bound [N]")
    ap.add_argument("--torque", type=float, default=25, help="the first stage's bound [N m]")
    # 0.8: with 0.6, two stages from stage 28's best (20 N) at 12 N / 6 N m walked neither
    # bound 20 s; at 0.8 stages 29-31 went on to 10.24 N (docs/walking.md, "Stages 26-31")
    ap.add_argument("--factor", type=float, default=0.8)
    ap.add_argument("--stages", type=int, default=8)
    ap.add_argument("--generations", type=int, default=12)
    ap.add_argument("--population", type=int, default=16)
    ap.add_argument("--seed", type=int, default=27)
    ap.add_argument("--workers", type=int, default=0)
    ap.add_argument("--name", default="walking_release")
    a = ap.parse_args()
    if not os.path.isfile(RUN):
        fail(f"{RUN} is missing: build first (scripts/build.sh)")
    if not os.path.isfile(a.start):
        fail(f"no scenario {a.start}")
    if not 0 < a.factor < 1:
        fail(f"--factor must lie in (0, 1), got {a.factor:g}")
    os.makedirs(a.outdir, exist_ok=True)
    log = os.path.join(a.outdir, "release.csv")
    new = not os.path.exists(log)
    current = os.path.abspath(a.start)
    bounds = (a.force, a.torque)
    for k in range(a.stages):
        pull = (bounds[0] * a.factor, bounds[1] * a.factor)
        if bounds[0] < 1 and bounds[1] < 1:  # the last stage: free, pulled on by nothing else
            bounds, pull = (0, 0), (0, 0)
        name = f"{a.name}_{k}"
        # the optimization file refers to ../scenarios/<scenario>: it lives beside them
        opt_dir = os.path.join(ROOT, "models", "optimizations")
        opt = os.path.join(opt_dir, name + ".xml")
        write_stage(opt, name, current, bounds, pull, a.seed + k, a.generations, a.population)
        res = os.path.join(a.outdir, name)
        cmd = [sys.executable, "-m", "vibwalk.optimize", opt, "--out", res, "--quiet"]
        if a.workers:
            cmd += ["--workers", str(a.workers)]
        env = dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python"))
        if subprocess.run(cmd, env=env).returncode != 0:
            fail(f"stage {k}: the optimization failed")
        baked = os.path.join(ROOT, "models", "scenarios", name + ".xml")
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "walking", "bake_best.py"),
                        os.path.join(res, "best.xml"), current, baked], check=True)
        best = json.load(open(os.path.join(res, "best.json")))
        tried = [bounds]
        b = bounds
        while b[0] >= 1 or b[1] >= 1:
            b = (b[0] * a.factor, b[1] * a.factor)
            tried.append(b if (b[0] >= 1 or b[1] >= 1) else (0, 0))
        # The smallest bounds it walks at (walking is not monotonic in the bound: measured,
        # a stage's best walked 20 s at 12.8 N but fell at 16 N).
        reached = None
        for t in tried:
            if walks(baked, t, os.path.join(res, f"check_{t[0]:g}")) >= 20:
                reached = t
        with open(log, "a", newline="") as f:
            w = csv.writer(f)
            if new:
                w.writerow(["stage", "force_N", "torque_Nm", "walks_20s_down_to_force_N",
                            "walks_20s_down_to_torque_Nm", "best_cost", "scenario"])
                new = False
            w.writerow([k, f"{bounds[0]:g}", f"{bounds[1]:g}",
                        "" if reached is None else f"{reached[0]:g}",
                        "" if reached is None else f"{reached[1]:g}",
                        best["best"]["cost"], os.path.relpath(baked, ROOT)])
        print(f"stage {k}: bounds {bounds[0]:g} N, {bounds[1]:g} N m; walks 20 s down to "
              f"{'none' if reached is None else f'{reached[0]:g} N, {reached[1]:g} N m'}",
              flush=True)
        current = baked  # the next stage starts from this one's best, walked or not
        if reached is None:
            continue  # the same bounds again, from the best's values
        if reached == (0, 0):
            print("free: walks 20 s in 3D", flush=True)
            return
        bounds = (reached[0] * a.factor, reached[1] * a.factor)


if __name__ == "__main__":
    main()
