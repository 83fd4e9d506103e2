#!/usr/bin/env python3
"""Writes models/deleva_male_hab_had.xml: the default model (make_models.py) plus hip
abductors and adductors, HAB_L/R and HAD_L/R (Song & Geyer 2015 parameters, docs/muscle.md),
as points paths on hip_l/r and thigh_l/r, so that the frontal plane can be muscle-driven.

  HAB (gluteus medius/minimus): lateral ilium above the hip joint -> greater trochanter.
      F_max 3000 N, l_opt 0.09 m, l_slack 0.07 m, v_max 12 l_opt/s, arm 0.06 m (abduction).
  HAD (adductor group): pubis (medial, in front of and below the hip joint) -> medial femur.
      F_max 4500 N, l_opt 0.10 m, l_slack 0.18 m, v_max 12 l_opt/s, arm 0.03 m (adduction).

Geometry in the frontal plane of one leg, about the hip joint centre: y up, u lateral
(u = +z on the right, -z on the left). Positive `abd` turns the thigh so that its distal end
moves laterally (u' = u cos q - y sin q, y' = y cos q + u sin q). The signed moment arm is
-dl/dq (positive: tension abducts). Two coordinates per muscle are solved (Newton) so that
at the neutral pose (abd = 0) the arm equals Song's value and l_MTU = l_opt + l_slack; the
others are anatomical guesses (below). Run from the repository root:
  python3 scripts/design/make_hab_had.py
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import make_models as mm  # noqa: E402
import muscle_points as mp  # noqa: E402

HIP_HALF = 0.5 * mm.PELVIS_HALF["default"]  # hip joint from the pelvis half's COM along its axis [m]
THIGH_COM = mp.THIGH_COM                # thigh COM below the hip joint [m]

# name: F_max, l_opt, v_max, l_slack, target arm (+ abducts)
SONG = dict(HAB=(3000, 0.09, 12, 0.07, +0.06), HAD=(4500, 0.10, 12, 0.18, -0.03))


def world(seg, p, q):
    """(x, y, u) about the hip joint centre of a point p = (x, y, u) of `seg` ("hip": pelvis,
    relative to the hip centre; "thigh": relative to the hip centre in the thigh's own
    turned frame) at abduction q [rad]."""
    x, y, u = p
    if seg == "hip":
        return (x, y, u)
    return (x, y * math.cos(q) + u * math.sin(q), u * math.cos(q) - y * math.sin(q))


def length(points, q):
    w = [world(s, p, q) for s, p in points]
    return sum(math.dist(w[i], w[i + 1]) for i in range(len(w) - 1))


def arm(points, q=0.0):
    h = 1e-6
    return -(length(points, q + h) - length(points, q - h)) / (2 * h)


# Free parameters x -> points (x, y, u) relative to the hip joint centre.
BUILD = dict(
    # HAB: origin on the lateral ilium (x = 0, above the joint: y, lateral: u solved), insertion
    # on the greater trochanter, 6.5 cm lateral of the joint centre and 3 cm below it.
    HAB=lambda x: [("hip", (0.0, x[0], x[1])), ("thigh", (0.0, -0.03, 0.065))],
    # HAD: origin on the pubis (3 cm in front, 4 cm below, medial: u solved), insertion on the
    # medial femur (linea aspera, 1 cm behind the shaft axis, 1.5 cm medial; height solved).
    HAD=lambda x: [("hip", (0.03, -0.04, x[0])), ("thigh", (-0.01, x[1], -0.015))],
)
X0 = dict(HAB=[0.12, 0.06], HAD=[-0.06, -0.25])


def solve(name):
    F, lopt, vmax, lslack, r = SONG[name]
    build = BUILD[name]
    target_l = lopt + lslack

    def res(x):
        pts = build(x)
        return [arm(pts) - r, length(pts, 0.0) - target_l]

    x = list(X0[name])
    for _ in range(50):
        f0 = res(x)
        if max(abs(v) for v in f0) < 1e-12:
            break
        J = [[0.0, 0.0], [0.0, 0.0]]
        for j in range(2):
            xp = list(x)
            xp[j] += 1e-7
            fp = res(xp)
            for i in range(2):
                J[i][j] = (fp[i] - f0[i]) / 1e-7
        det = J[0][0] * J[1][1] - J[0][1] * J[1][0]
        dx0 = (-f0[0] * J[1][1] + f0[1] * J[0][1]) / det
        dx1 = (-J[0][0] * f0[1] + J[1][0] * f0[0]) / det
        x = [x[0] + dx0, x[1] + dx1]
    return build(x)


def to_segment(side, seg, p):
    """Point relative to the hip centre -> the segment frame (from its COM), side l or r."""
    x, y, u = p
    s = 1 if side == "r" else -1
    if seg == "hip":   # pelvis half: frame origin level with the hip joint, joint at +-HIP_HALF z
        return (x, y, s * (HIP_HALF + u))
    return (x, y + THIGH_COM, s * u)


def hab_had_muscles():
    out = []
    for name in ("HAB", "HAD"):
        F, lopt, vmax, lslack, r = SONG[name]
        pts = [(seg, tuple(round(c, 4) for c in p)) for seg, p in solve(name)]
        achieved = arm(pts)
        l0 = length(pts, 0.0)
        fits = abs(l0 - (lopt + lslack)) < 1e-3
        for side in ("l", "r"):
            out.append(f'    <!-- {name}: Song & Geyer 2015 (docs/muscle.md); points by '
                       f'scripts/design/make_hab_had.py: arm {achieved:+.4f} m about '
                       f'hip_{side}.abd at neutral (target {r:+.3f}), l_MTU {l0:.4f} m -->')
            out.append(f'    <muscle name="{name}_{side.upper()}" f_max="{mm.f(F)}" l_opt="{mm.f(lopt)}" '
                       f'v_max="{mm.f(vmax)}" l_slack="{mm.f(lslack) if fits else "geometry"}">')
            out.append(f'      <path kind="points" reference="hip_{side}.abd=0">')
            for i, (seg, p) in enumerate(pts):
                tag = "origin" if i == 0 else "insertion"
                out.append(f'        <{tag} segment="{seg}_{side}" at="{mm.v3(*to_segment(side, seg, p))}"/>')
            out += ["      </path>", "    </muscle>"]
    return out


if __name__ == "__main__":
    for name in ("HAB", "HAD"):
        pts = solve(name)
        print(f"{name}: arm {arm(pts):+.5f} m, l_MTU {length(pts, 0.0):.5f} m, points {pts}")
    mm.write(os.path.join(mm.ROOT, "models", "deleva_male_hab_had.xml"),
             "The default subject plus hip abductors/adductors HAB, HAD (Song & Geyer 2015), "
             "written by scripts/design/make_hab_had.py.",
             "deleva_male_hab_had", mm.default_muscles() + hab_had_muscles(),
             '  <!-- Geyer & Herr 2010 constants; force-length exponent 3 (the thesis used 4) -->\n'
             '  <muscle_constants w="0.56" c="-2.99573227355399" N="1.5" K="5" eps_ref="0.04" tau_act="0.01" '
             'fl_exponent="3" a_min="0.01" neural_delay="0" activation_integrator="exact" '
             'solver_tolerance="0.001" solver_max_iterations="50"/>')
    print("wrote models/deleva_male_hab_had.xml")
