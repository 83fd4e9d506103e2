#!/usr/bin/env python3
"""Writes models/deleva_male.xml and models/deleva_male_thesis.xml.

The XML files are the source of truth a user edits; this script records how their numbers
were derived from the thesis (appendix, Tables 8-13 and 16) so that they can be re-derived.
Run: python3 scripts/design/make_models.py   (from the repository root)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import muscle_points as mp  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

# Thesis appendix <Lengths> [m]
L = dict(UpLeg=0.4222, LowLeg=0.4340, Plantar=0.183, Spine=0.3862, UpArm=0.28, LowArm=0.27,
         Hand=0.0862, Head=0.2033, Hip=0.15, Sacrum=0.1457, Toe=0.06, Foot=0.1, Neck=0.0396,
         Clav=0.225, RBones=0.07)
# Issue 18, the default subject's stance and hip range from anthropometry (the thesis file keeps
# the thesis' own): pelvis halves of 0.09 m put the hip joint centres 0.18 m apart (adults:
# about 0.17-0.20 m) and so the feet about 0.18 m apart (quiet stance heel spacing 0.17 m,
# McIlroy & Maki 1997, Clin. Biomech. 12:66); hip abduction 45 deg, adduction 30 deg (AAOS
# clinical range; the thesis' Table 10 limits abduction to 5 deg).
PELVIS_HALF = dict(default=0.09, thesis=0.15)
HIP_ABD = dict(default=(-30, 45), thesis=(-30, 5))
BODY = "default"  # which of the two the writer uses (set before each write)
# Appendix <Inertia> radii of gyration / length: Ixx = de Leva sagittal, Iyy = transverse,
# Izz = longitudinal (the smallest: the long axis).
SAG = dict(head=0.362, trunk=0.372, uparm=0.285, forearm=0.276, hand=0.628, thigh=0.329,
           shank=0.255, foot=0.257)
TRA = dict(head=0.376, trunk=0.347, uparm=0.269, forearm=0.265, hand=0.513, thigh=0.329,
           shank=0.249, foot=0.245)
LON = dict(head=0.312, trunk=0.191, uparm=0.158, forearm=0.121, hand=0.401, thigh=0.149,
           shank=0.103, foot=0.124)
COM = dict(head=0.5976, trunk=0.4486, uparm=0.5772, forearm=0.4574, hand=0.7900, thigh=0.4095,
           shank=0.4459, foot=0.4415)


def upright(k):   # long axis along Y: x <- sagittal, y <- longitudinal, z <- transverse
    return (SAG[k], LON[k], TRA[k])


SPHERE_R = 0.02    # contact sphere radius [m]
SPHERE_DROP = 0.02  # sphere centres below the foot's axis [m]
W_FOOT = 0.08      # pad1/pad2 lateral spread [m]
FOOT_COM = COM["foot"]
HEEL_X = -FOOT_COM * L["Plantar"]
PAD_X = (0.5 - FOOT_COM) * L["Plantar"] + L["Plantar"] / 4


def f(v):
    return ("%.6g" % v) if abs(v) > 1e-12 else "0"


def v3(x, y, z):
    return f"{f(x)} {f(y)} {f(z)}"


def segments():
    out = []
    def seg(name, length, mass, com, gyr, radius=None, axis="-y", com_from=None, comment=None):
        if comment:
            out.append(f"    <!-- {comment} -->")
        a = f'    <segment name="{name}" length="{f(length)}" mass_fraction="{f(mass)}" com="{f(com)}"'
        if com_from:
            a += f' com_from="{com_from}"'
        a += f' gyration="{v3(*gyr)}"'
        if radius is not None:
            a += f' radius="{f(radius)}"'
        a += f' axis="{axis}"/>'
        out.append(a)
    def sphere(name, comment=None):
        if comment:
            out.append(f"    <!-- {comment} -->")
        out.append(f'    <segment name="{name}" shape="sphere" mass_fraction="0" radius="{f(SPHERE_R)}"/>')
    rod = (0.289, 0.289, 0.1)
    seg("sacrum", L["Sacrum"], 0.0517, 0.5, upright("trunk"), axis="+y",
        comment="Trunk 43.46% (de Leva) = lower trunk 11.17% (sacrum 5.17 + hips 2 x 3.00) + "
                "middle 16.33% + upper 15.96% (spine 30.29 + clavicles 2 x 1.00). Trunk radii "
                "of gyration used for the sacrum and spine.")
    seg("spine", L["Spine"], 0.3029, COM["trunk"], upright("trunk"), radius=0.10, axis="+y",
        com_from="distal", comment="de Leva's trunk COM 44.86% from the cervicale (distal end)")
    seg("neck", L["Neck"], 0.0100, 0.5, upright("head"), radius=0.045, axis="+y",
        comment="Head 6.94% includes the neck: neck 1.00%, head 5.94%")
    seg("head", L["Head"], 0.0594, COM["head"], upright("head"), radius=0.09, axis="+y",
        com_from="distal", comment="de Leva's head COM 59.76% from the vertex (distal end)")
    for side, zs in (("l", "-z"), ("r", "+z")):
        seg(f"hip_{side}", PELVIS_HALF[BODY], 0.0300, 0.5, (rod[0], rod[1], rod[2]), radius=0.05, axis=zs,
            comment=f"pelvis half ({'left' if side == 'l' else 'right'}), sacrum to hip joint (uniform rod)")
        seg(f"thigh_{side}", L["UpLeg"], 0.1416, COM["thigh"], upright("thigh"))
        seg(f"shank_{side}", L["LowLeg"], 0.0433, COM["shank"], upright("shank"), radius=0.05)
        seg(f"foot_{side}", L["Plantar"], 0.0123, FOOT_COM, (LON["foot"], SAG["foot"], TRA["foot"]),
            radius=0.025, axis="+x",
            comment="Foot 1.37% = plantar 1.23% + toe 0.14%; long axis X (heel to toe)")
        seg(f"toe_{side}", L["Toe"], 0.0014, 0.5, (LON["foot"], SAG["foot"], TRA["foot"]),
            radius=0.02, axis="+x")
        sphere(f"heel_{side}", comment="contact spheres (massless, on locked joints; thesis Table 11)")
        sphere(f"pad1_{side}")
        sphere(f"pad2_{side}")
        seg(f"clavicle_{side}", L["Clav"], 0.0100, 0.5, rod, radius=0.03, axis=zs,
            comment="shoulder girdle 1.00% (uniform rod)")
        seg(f"upper_arm_{side}", L["UpArm"], 0.0271, COM["uparm"], upright("uparm"), radius=0.045)
        seg(f"forearm_{side}", L["LowArm"], 0.0162, COM["forearm"], upright("forearm"), radius=0.035)
        seg(f"hand_{side}", L["Hand"], 0.0061, COM["hand"], upright("hand"), radius=0.03)
    return out


def joints():
    out = []
    def j(name, typ, parent, child, axes=None, limits=None, locked=False, position=None,
          child_position=None, stiffness=0.0, damping=0.1, comment=None, kind=None):
        if comment:
            out.append(f"    <!-- {comment} -->")
        a = f'    <joint name="{name}"'
        if kind:
            a += f' kind="{kind}"'
        a += f' type="{typ}"'
        if locked:
            a += ' locked="true"'
        a += f' parent="{parent}" child="{child}"'
        if position:
            a += f' position="{v3(*position)}"'
        if child_position:
            a += f' child_position="{v3(*child_position)}"'
        if axes:
            a += f' axes="{axes}"'
        a += ">"
        out.append(a)
        if limits:
            out.append("      <limits " + " ".join(f'{k}="{f(lo)} {f(hi)}"' for k, (lo, hi) in limits.items()) + "/>")
        n = {"hinge": 1, "double_hinge": 2, "ball": 3, "fixed": 0}[typ]
        if n:
            out.append(f'      <passive stiffness="{f(stiffness)}" damping="{f(damping)}" rest="{" ".join(["0"] * n)}"/>')
        out.append("    </joint>")
    locked = dict(flex=(0, 0), abd=(0, 0))
    j("lumbar", "double_hinge", "sacrum", "spine", "-z +x", dict(flex=(-25, 80), abd=(-35, 35)),
      damping=0.5, comment="flexion = bending forward, abd = bending to the right; AAOS thoracolumbar ranges")
    j("neck", "double_hinge", "spine", "neck", "-z +x", dict(flex=(-30, 30), abd=(-30, 30)),
      comment="cervical AAOS ranges (45 deg each way) split between neck and head joints")
    j("head", "double_hinge", "neck", "head", "-z +x", dict(flex=(-15, 15), abd=(-15, 15)))
    for side, s in (("l", -1), ("r", 1)):
        ab = "+x" if side == "l" else "-x"
        rot = "+y" if side == "l" else "-y"
        j(f"sacrum_{side}", "double_hinge", "sacrum", f"hip_{side}", "+z +x", locked, locked=True,
          position=(0, -0.5 * L["Sacrum"], 0), comment="locked (the thesis' 1e6 N/m spring)")
        j(f"hip_{side}", "double_hinge", f"hip_{side}", f"thigh_{side}", f"+z {ab}",
          dict(flex=(-40, 120), abd=HIP_ABD[BODY]), damping=0.5,
          comment="Table 10: flexion -40..120, lateral -30..5 (read as abduction)" if BODY == "thesis"
          else "Table 10: flexion -40..120; abduction 45, adduction 30 (AAOS; issue 18)")
        j(f"knee_{side}", "hinge", f"thigh_{side}", f"shank_{side}", "-z", dict(flex=(0, 180)),
          damping=0.5, comment="Table 10: -180..0 in the thesis' sign = flexion 0..180")
        j(f"ankle_{side}", "ball", f"shank_{side}", f"foot_{side}", f"+z {ab} {rot}",
          dict(flex=(-50, 20), abd=(-35, 15), rot=(-20, 20)), damping=0.2,
          child_position=(mp.ANKLE_IN_FOOT[0], mp.ANKLE_IN_FOOT[1], 0),
          comment="flex = dorsiflexion, abd = eversion (AAOS); ankle 0.1 m (thesis Foot) above the sole")
        j(f"toe_{side}", "hinge", f"foot_{side}", f"toe_{side}", "+z", dict(flex=(-45, 70)),
          damping=0.01, comment="MTP: flex = toes up (extension 70, flexion 45; AAOS)")
        j(f"heel_{side}", "double_hinge", f"foot_{side}", f"heel_{side}", "+z +x", locked,
          locked=True, position=(HEEL_X, -SPHERE_DROP, 0), comment="contact spheres (Table 11), locked")
        j(f"pad1_{side}", "double_hinge", f"foot_{side}", f"pad1_{side}", "+z +x", locked,
          locked=True, position=(PAD_X, -SPHERE_DROP, s * W_FOOT / 2))
        j(f"pad2_{side}", "double_hinge", f"foot_{side}", f"pad2_{side}", "+z +x", locked,
          locked=True, position=(PAD_X, -SPHERE_DROP, -s * W_FOOT / 2))
        j(f"sternum_{side}", "double_hinge", "spine", f"clavicle_{side}", "+z +x", locked,
          locked=True, comment="locked (the thesis' 1e6 N/m spring)")
        j(f"shoulder_{side}", "ball", f"clavicle_{side}", f"upper_arm_{side}", f"+z {ab} {rot}",
          dict(flex=(-60, 180), abd=(-30, 85), rot=(-70, 90)), damping=0.2,
          comment="AAOS: flexion 180, extension 60, rotation 70/90; abduction 85 (AAOS 180): "
                  "a ball joint's middle angle stays within +-85 deg (docs/physics.md)")
        j(f"elbow_{side}", "hinge", f"upper_arm_{side}", f"forearm_{side}", "+z", dict(flex=(0, 180)),
          damping=0.2, comment="Table 10: 0..180")
        j(f"wrist_{side}", "ball", f"forearm_{side}", f"hand_{side}", f"+z {ab} {rot}",
          dict(flex=(-70, 80), abd=(-20, 30), rot=(-80, 80)), damping=0.05,
          comment="AAOS: flexion 80, extension 70, deviation 20/30; rot lumps pronation/supination")
    return out


TABLE12 = dict(SOL=(4000, 0.04, 6, 0.26), TA=(800, 0.06, 12, 0.24), GAS=(1500, 0.05, 12, 0.40),
               VAS=(6000, 0.08, 12, 0.23), HAM=(3000, 0.10, 12, 0.31), RF=(1000, 0.08, 12, 0.28),
               GLU=(1500, 0.11, 12, 0.13), HFL=(2000, 0.11, 12, 0.10))
SEGMAP = dict(hip="hip", thigh="thigh", shank="shank", foot="foot", sacrum="sacrum")
# Reference angles [deg] of the default points paths (Table 13's phi_ref in our coordinates).
REFERENCE = dict(SOL={"ankle": 10}, TA={"ankle": -20}, GAS={"knee": 15, "ankle": 10},
                 VAS={"knee": 55}, HAM={"hip": 25, "knee": 0}, RF={"hip": 10, "knee": 55},
                 GLU={"hip": 30}, HFL={"hip": 0})


def muscle_default(name, side, pts, geometry):
    F, lopt, vmax, lslack = TABLE12[name]
    s = -1 if side == "l" else 1
    ref = " ".join(f"{j}_{side}.flex={f(v)}" for j, v in REFERENCE[name].items())
    out = [f'    <muscle name="{name}_{side.upper()}" f_max="{f(F)}" l_opt="{f(lopt)}" v_max="{f(vmax)}" '
           f'l_slack="{"geometry" if geometry else f(lslack)}">',
           f'      <path kind="points" reference="{ref}">']
    for i, (seg, (x, y)) in enumerate(pts):
        tag = "origin" if i == 0 else ("insertion" if i == len(pts) - 1 else "via")
        z = s * 0.5 * PELVIS_HALF[BODY] if seg == "hip" else 0.0   # in line with the hip joint
        out.append(f'        <{tag} segment="{seg}_{side}" at="{v3(x, y, z)}"/>')
    out += ["      </path>"] + joint_angle_path(name, side) + ["    </muscle>"]
    return out


def default_muscles():
    out = []
    for name, (build, x0, q, arms, l_target) in mp.muscles.items():
        def res(points, qq, arms=arms, l_target=l_target):
            r = [mp.arm(points, qq, k) - a for k, a in arms.items()]
            if l_target is not None:
                r.append(mp.length(points, qq) - l_target)
            return r
        x = mp.solve(build, x0, res, q)
        pts = [(seg, (round(p[0], 4), round(p[1], 4))) for seg, p in build(x)]
        for side in ("l", "r"):
            out += muscle_default(name, side, pts, l_target is None)
    return out


# Thesis Table 16 / appendix, mapped from the thesis' rotated leg frames (X along the leg,
# Z front-back with + = behind, Y lateral) onto ours: x = -Z, y = X, z = Y. The foot was not
# rotated: its Y is vertical and Z runs along it (heel at +Z): x = -Z, y = Y.
THESIS = dict(
    SOL=(("shank", (-0.05, -0.09)), ("foot", (0.0, 0.01))),
    TA=(("shank", (0.05, -0.12)), ("foot", (0.08, 0.0))),      # Y2=-0.08 read as 8 cm forward
    GAS=(("thigh", (-0.07, 0.0)), ("foot", (0.0, 0.0))),
    VAS=(("thigh", (0.06, -0.15)), ("shank", (0.0, 0.0))),     # Z1=+0.06 read as in front
    HAM=(("hip", (-0.07, -0.07)), ("shank", (0.0, 0.0))),
    RF=(("hip", (0.07, -0.075)), ("shank", (0.0, 0.0))),       # HAM's points, moved in front
    GLU=(("hip", (-0.14, -0.075)), ("thigh", (0.0, 0.04))),
    HFL=(("hip", (0.12, -0.075)), ("thigh", (0.0, 0.04))),
)


def thesis_muscles():
    out = []
    for name, pts in THESIS.items():
        F, lopt, vmax, lslack = TABLE12[name]
        for side in ("l", "r"):
            # Table 12's l_slack cannot fit Table 16's geometry (GAS's fibre would start at
            # 7 l_opt, SOL's and TA's tendons slack whatever the fibre does): the fibres start
            # at l_opt in the thesis' initial (neutral) pose, its section 4.4.2's initial
            # condition; docs/experiments.md.
            out.append(f'    <!-- Table 12: l_slack {f(lslack)} m -->')
            out.append(f'    <muscle name="{name}_{side.upper()}" f_max="{f(F)}" l_opt="{f(lopt)}" '
                       f'v_max="{f(vmax)}" l_slack="geometry">')
            out.append('      <path kind="points">')
            for i, (seg, (x, y)) in enumerate(pts):
                tag = "origin" if i == 0 else "insertion"
                out.append(f'        <{tag} segment="{seg}_{side}" at="{v3(x, y, 0)}"/>')
            out += ["      </path>"] + joint_angle_path(name, side) + ["    </muscle>"]
    return out


# Joint-angle paths (thesis Table 13; RF from Song & Geyer 2015, see docs/muscle.md).
# phi = offset + direction * q: hip and knee 180 - flexion, ankle 90 - dorsiflexion.
# (muscle, joint, r, phi_max or None, phi_ref, rho, sign)
TABLE13 = [
    ("SOL", "ankle", 0.05, 110, 80, 0.5, -1), ("TA", "ankle", 0.04, 80, 110, 0.7, 1),
    ("GAS", "ankle", 0.05, 110, 80, 0.7, -1), ("GAS", "knee", 0.05, 140, 165, 0.7, 1),
    ("VAS", "knee", 0.06, 165, 125, 0.7, -1), ("HAM", "knee", 0.05, 180, 180, 0.7, 1),
    ("HAM", "hip", 0.08, None, 155, 0.7, -1), ("RF", "hip", 0.08, None, 170, 0.3, 1),
    ("RF", "knee", 0.06, 165, 125, 0.5, -1), ("GLU", "hip", 0.10, None, 150, 0.5, -1),
    ("HFL", "hip", 0.10, None, 180, 0.5, 1),
]
OFFSET = dict(hip=180, knee=180, ankle=90)


def joint_angle_path(name, side):
    out = ['      <path kind="joint_angle">']
    for mu, joint, r, pmax, pref, rho, sign in TABLE13:
        if mu != name:
            continue
        a = f'        <joint name="{joint}_{side}" coordinate="flex" r="{f(r)}"'
        if pmax is not None:
            a += f' phi_max="{f(pmax)}"'
        a += (f' phi_ref="{f(pref)}" rho="{f(rho)}" sign="{sign}" offset="{OFFSET[joint]}"'
              ' direction="-1"/>')
        out.append(a)
    return out + ["      </path>"]


def with_active_path(muscles, kind):
    """The same muscles with path="kind" on every <muscle>, and Table 12's l_slack (it
    belongs to the joint-angle model) where the points path derived it from the geometry."""
    out = []
    for l in muscles:
        if l.startswith("    <muscle "):
            name = l.split('name="')[1].split("_")[0]
            l = l.replace('l_slack="geometry"', f'l_slack="{f(TABLE12[name][3])}"')
            l = l.replace('">', f'" path="{kind}">', 1)
        out.append(l)
    return out


HEADER = """<?xml version="1.0" encoding="UTF-8"?>
<!-- {title}
     The thesis subject: de Leva (1996) male, 1.741 m, 73 kg (thesis Table 8 and appendix).
     Frames (docs/model-format.md): +Y up, +X forward, +Z to the subject's right; every segment
     frame parallel to the world in the neutral standing pose, origin at its centre of mass.
     Units: SI (m, kg, N, s), angles in degrees. Written by scripts/design/make_models.py;
     this file is the source a user edits (change <subject height/mass> to rescale).
     Thesis appendix values kept: <Scale length="1.0" mass="1.0"/>, <Lengths .../>, <Weight
     value="73.0"/>, <Masses .../>, <Inertia .../>, <COM .../>, <MaxMuscleForce .../>.
     Appendix <Angles hip="-30.0" clav="0.0"/>: the thesis tilted its pelvis halves 30 deg
     down; here they are horizontal so that the standing subject is 1.731 m tall (with the
     tilt it would be 1.656 m, 4.9% short of 1.741 m). clav="0" is kept (horizontal). -->
<vibwalk_model name="{name}" version="1">
  <subject height="1.741" mass="73.0" reference_height="1.741" reference_mass="73.0"/>
  <scale length="1.0" mass="1.0"/>
  <segments default_radius="{rb}">
"""


def write(path, title, name, muscles, constants):
    lines = [HEADER.format(title=title, name=name, rb=f(L["RBones"])).rstrip("\n")]
    lines += segments()
    lines += ["  </segments>", "  <joints>"]
    lines += joints()
    lines += ["  </joints>", constants, "  <muscles>"]
    lines += muscles
    lines += ["  </muscles>",
              '  <platform size="1.2 0.05 1.0" friction="1.0" restitution="0" contact_stiffness="1e+06" contact_damping="5000"/>',
              '  <simulation substep="0.001" solver="newton_raphson" leg_self_collision="false" gravity="9.81"/>',
              "</vibwalk_model>", ""]
    with open(path, "w") as fh:
        fh.write("\n".join(lines))


if __name__ == "__main__":
    write(os.path.join(ROOT, "models", "deleva_male.xml"),
          "vibwalk default subject: anatomically placed muscle points (scripts/design/muscle_points.py).",
          "deleva_male", default_muscles(),
          '  <!-- Geyer & Herr 2010 constants; force-length exponent 3 (the thesis used 4) -->\n'
          '  <muscle_constants w="0.56" c="-2.99573227355399" N="1.5" K="5" eps_ref="0.04" tau_act="0.01" '
          'fl_exponent="3" a_min="0.01" neural_delay="0" activation_integrator="exact" '
          'solver_tolerance="0.001" solver_max_iterations="50"/>')
    BODY = "thesis"
    write(os.path.join(ROOT, "models", "deleva_male_thesis.xml"),
          "The thesis' own muscle points (Table 16; the appendix wins where they disagree), for chapter 4.",
          "deleva_male_thesis", thesis_muscles(),
          '  <!-- the thesis: force-length exponent 4 (eq. 18), Newton tolerance 1e-3 -->\n'
          '  <muscle_constants w="0.56" c="-2.99573227355399" N="1.5" K="5" eps_ref="0.04" tau_act="0.01" '
          'fl_exponent="4" a_min="0.01" neural_delay="0" activation_integrator="exact" '
          'solver_tolerance="0.001" solver_max_iterations="50"/>')
    BODY = "default"
    write(os.path.join(ROOT, "models", "deleva_male_joint_angle.xml"),
          "The default subject with joint-angle muscle paths (Geyer & Herr; thesis Table 13).",
          "deleva_male_joint_angle", with_active_path(default_muscles(), "joint_angle"),
          '  <!-- Geyer & Herr 2010 constants; force-length exponent 3 -->\n'
          '  <muscle_constants w="0.56" c="-2.99573227355399" N="1.5" K="5" eps_ref="0.04" tau_act="0.01" '
          'fl_exponent="3" a_min="0.01" neural_delay="0" activation_integrator="exact" '
          'solver_tolerance="0.001" solver_max_iterations="50"/>')
    print("wrote models/deleva_male.xml, deleva_male_thesis.xml, deleva_male_joint_angle.xml")
