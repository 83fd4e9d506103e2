"""`walking_sweep.py collect OUT`: one CSV row per run folder below OUT (every summary.json,
whatever the folder names): the drive (from the run's resolved parameters and, for a sum of
sines, its components' .json beside the CSV), the run's end, the whole run's
measures.walking (all_*), the steady window's measures (ss_*, walking_steps.py), the feet's slip and slide
and the entrainment (walking_entrainment.py) over the steady window.
"""
import json
import math
import os
import sys

import walking_drives
import walking_entrainment
import walking_steps

STAT = ("mean", "std", "cv")
HEAD = (["case", "kind", "amplitude_m", "frequency_Hz", "phase_deg", "peak_acc_m_s2",
         "substep_s", "noise_excitation", "noise_seed", "friction", "contact_stiffness_N_m",
         "duration_s", "complete", "end", "fell", "fall_time_s", "walked_m", "walked_s",
         "window_start_s", "window_end_s", "all_steps"]
        + [f"all_{m}_{s}" for m in walking_steps.MEASURES for s in STAT]
        + ["ss_steps"] + [f"ss_{m}_{s}" for m in walking_steps.MEASURES for s in STAT]
        + ["slipped", "slip_L_max_m", "slip_R_max_m", "slid", "slide_L_max_m", "slide_R_max_m",
           "step_freq_ratio"]
        + [f"{g}_{k}" for g in ("step", "stride_L", "stride_R") for k in ("plv", "phase_deg", "p", "n")]
        + [f"control_{g}_{k}" for g in ("step", "stride_L", "stride_R") for k in ("plv", "n")]
        + ["matched_ss_steps"] + [f"matched_ss_{m}_{s}" for m in walking_steps.MEASURES
                                  for s in ("mean", "std")])
GROUPS = ("step", "stride_L", "stride_R")
NO_LOCKING = {g: {"plv": math.nan, "phase_deg": math.nan, "p": math.nan, "n": 0} for g in GROUPS}


def drive(params):
    """(kind, amplitude, frequency, phase, peak acceleration) of a run; a sum of sines gives its
    largest component's amplitude, frequency and phase (the one entrainment is read against)."""
    kind = params.get("platform.motion", "still")
    if kind == "sine":
        a, f, p = (float(params[k]) for k in
                   ("platform.amplitude", "platform.frequency", "platform.phase"))
        return "sine", a, f, p, walking_drives.peak_acc([(a, f, p)])
    if kind == "csv":
        side = os.path.splitext(params.get("platform.file", ""))[0] + ".json"
        try:
            with open(side) as fh:
                comps = [(c["amplitude"], c["frequency"], c["phase_deg"])
                         for c in json.load(fh)["components"]]
        except (OSError, ValueError, KeyError):
            return "csv", math.nan, math.nan, math.nan, math.nan
        a, f, p = max(comps)
        return "sines", a, f, p, walking_drives.peak_acc(comps)
    return kind, 0.0, math.nan, math.nan, 0.0


def row(folder, name, transient, before_fall, min_events, control=None):
    with open(os.path.join(folder, "summary.json")) as fh:
        s = json.load(fh)
    p = s["provenance"]["parameters"]
    m = s["measures"]
    w = m.get("walking") or {}
    events = w.get("events", [])
    ch = walking_steps.read_channels(os.path.join(folder, "channels.csv"))
    kind, a, f, ph, acc = drive(p)
    fell = bool(m.get("fell"))
    t_end = float(ch["time"][-1])
    fall_t = s["fall_time"] if fell and s.get("fall_time") is not None else math.nan
    end = (fall_t - before_fall) if fell else t_end
    mass = s["provenance"]["resolved_model"]["total_mass"]
    ss = walking_steps.step_measures(ch, events, mass, transient, end) if end > transient else \
        {k: walking_steps.stat([]) for k in walking_steps.MEASURES}
    out = [name, kind, a, f, ph, acc, float(p["substep"]), float(p["noise.excitation"]),
           int(float(p["noise.seed"])), float(p["platform.friction"]),
           float(p["platform.contact_stiffness"]), float(p["duration"]),
           int(s["complete"]), s.get("end", ""), int(fell), fall_t,
           float(ch["com.x"][-1] - ch["com.x"][0]), t_end, transient, end, w.get("steps", 0)]
    for k in walking_steps.MEASURES:
        out += [w.get(k, {}).get(st, math.nan) for st in STAT]
    out.append(ss["step_time"]["n"])
    for k in walking_steps.MEASURES:
        out += [ss[k][st] for st in STAT]
    feet = m.get("feet", {})
    out += [int(m.get("slipped", False))] + \
        [(feet.get(x, {}).get("slip_max") or {}).get("value", math.nan) for x in ("L", "R")]
    # slide_max: the contact's own sliding (a foot rolling over its heel or toes moves its
    # segment, counted in slip_max, but not its contact).
    out += [int(m.get("slid", False))] + \
        [(feet.get(x, {}).get("slide_max") or {}).get("value", math.nan) for x in ("L", "R")]
    cad = ss["cadence"]["mean"]
    out.append(cad / 60.0 / f if math.isfinite(f) and f > 0 else math.nan)
    driven = math.isfinite(f) and f > 0 and end > transient
    ent = walking_entrainment.entrainment(events, f, ph, transient, end, min_events) \
        if driven else NO_LOCKING
    for g in GROUPS:
        out += [ent[g][k] for k in ("plv", "phase_deg", "p", "n")]
    # The control: the still run's heel strikes in the same window against the same drive,
    # the locking a gait shows at that frequency ratio with no drive at all.
    ctl = walking_entrainment.entrainment(control["events"], f, ph, transient, end, min_events) \
        if driven and control is not None else NO_LOCKING
    for g in GROUPS:
        out += [ctl[g][k] for k in ("plv", "n")]
    # The time-matched control: the still run's steps in this run's window (the same part of
    # the walk, so a short perturbed walk is not set against the still run's longer one).
    matched = walking_steps.step_measures(control["channels"], control["events"], mass,
                                          transient, end) \
        if control is not None and end > transient else \
        {k: walking_steps.stat([]) for k in walking_steps.MEASURES}
    out.append(matched["step_time"]["n"])
    for k in walking_steps.MEASURES:
        out += [matched[k][st] for st in ("mean", "std")]
    return out


def still_run(out):
    """OUT's still run (the folder named still): {events, channels}, or None."""
    try:
        with open(os.path.join(out, "still", "summary.json")) as fh:
            events = (json.load(fh)["measures"].get("walking") or {}).get("events", [])
        return {"events": events,
                "channels": walking_steps.read_channels(os.path.join(out, "still", "channels.csv"))}
    except (OSError, ValueError, KeyError):
        return None


def fmt(v):
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def collect(out, transient=10.0, before_fall=1.0, min_events=10):
    print(",".join(HEAD))
    control = still_run(out)
    for folder, _, files in sorted(os.walk(out)):
        if "summary.json" not in files or "channels.csv" not in files:
            continue
        name = os.path.relpath(folder, out)
        try:
            print(",".join(fmt(v) for v in row(folder, name, transient, before_fall, min_events,
                                                    control)))
        except (KeyError, ValueError, TypeError, IndexError) as e:
            print(f"walking_sweep.py: {folder}: skipped ({type(e).__name__}: {e})", file=sys.stderr)
