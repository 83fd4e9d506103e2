#!/usr/bin/env python3
"""Writes models/deleva_female.xml from models/deleva_male.xml with de Leva's female values.

Source: P. de Leva (1996), Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters,
J. Biomech. 29(9):1223-1230, Table 4 (female: stature 1.735 m, mass 61.99 kg; male: 1.741 m,
73.00 kg). Per segment: length [mm], mass [% body mass], COM [% of the length from the
origin], radii of gyration sagittal, transverse, longitudinal [% of the length].
What de Leva does not give is kept from the male file and said so in the file's comments:
the pelvis halves (not a de Leva segment), the clavicles (1.00% each, from the upper trunk as
in the male file), the neck/head split (the male file's 1.00 : 5.94 share of the head), the
foot's plantar/toe split (1.23 : 0.14), the contact-sphere layout and the muscles' Table 12
parameters. Lengths of the male file are multiplied per segment by de Leva's female/male
length ratio (the thesis' male lengths are de Leva's but for a few mm: arms and the foot), so
a segment the male file shortened stays shortened in proportion. Muscle points move with
their segment: their offset from the segment's proximal end is scaled by its length ratio;
every l_slack follows from the geometry (l_slack="geometry", the design rule of the male file:
l_MTU = l_opt + l_slack at the path's reference pose). F_max: the male values with
reference_mass 73 kg, so they scale by (61.99 / 73)^(2/3) = 0.897 (geometric similarity).
Run: python3 scripts/design/make_female.py   (from the repository root)
"""
import os
import re

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

# de Leva 1996 Table 4: (length mm, mass %, COM %, r_sag %, r_trans %, r_long %)
FEMALE = dict(head=(200.2, 6.68, 58.94, 33.0, 35.9, 31.8), trunk=(529.3, 42.57, 41.51, 35.7, 33.9, 17.1),
              upt=(142.5, 15.45, 20.77, 74.6, 50.2, 71.8), mpt=(205.3, 14.65, 45.12, 43.3, 35.4, 41.5),
              lpt=(181.5, 12.47, 49.20, 43.3, 40.2, 44.4), uparm=(275.1, 2.55, 57.54, 27.8, 26.0, 14.8),
              forearm=(264.3, 1.38, 45.59, 26.1, 25.7, 9.4), hand=(78.0, 0.56, 74.74, 53.1, 45.4, 33.5),
              thigh=(368.5, 14.78, 36.12, 36.9, 36.4, 16.2), shank=(432.3, 4.81, 44.16, 27.1, 26.7, 9.3),
              foot=(228.3, 1.29, 40.14, 29.9, 27.9, 13.9))
MALE_LEN = dict(head=203.3, upt=170.7, mpt=215.5, lpt=145.7, uparm=281.7, forearm=268.9,
                hand=86.2, thigh=422.2, shank=434.0, foot=258.1)
STATURE = 1.735 / 1.741
# The standing height of de Leva's female lengths as built here (vibwalk-run --describe with
# reference_height = 1.735): de Leva's segment lengths run between landmarks and do not add up
# to the stature (4.3% short for the female, 0.6% for the male file). reference_height = this
# built height makes the subject stand as tall as her stature 1.735 m (length factor 1.0449,
# de Leva's proportions kept), the DESIGN.md convention.
BUILT_HEIGHT = "1.66053"

F = {k: dict(L=v[0], m=v[1] / 100, com=v[2] / 100, sag=v[3] / 100, tra=v[4] / 100, lon=v[5] / 100)
     for k, v in FEMALE.items()}
hip_half = 0.0300 * F["lpt"]["m"] / 0.1117      # the male 3.00 : 11.17 share of the lower trunk
neck_m = 0.0100 * F["head"]["m"] / 0.0694
plantar_m = F["foot"]["m"] * 1.23 / 1.37
spine_m = F["mpt"]["m"] + F["upt"]["m"] - 2 * 0.0100


def up(k):  # upright segments: x = sagittal, y = longitudinal, z = transverse
    return (F[k]["sag"], F[k]["lon"], F[k]["tra"])


def foot_gyr():
    return (F["foot"]["lon"], F["foot"]["sag"], F["foot"]["tra"])


# name -> (length ratio, mass fraction, com [from proximal; distal for spine/head], gyration)
SEG = {
    "sacrum": (F["lpt"]["L"] / MALE_LEN["lpt"], F["lpt"]["m"] - 2 * hip_half, 0.5,
               (F["trunk"]["sag"], F["trunk"]["lon"], F["trunk"]["tra"])),
    "spine": ((F["mpt"]["L"] + F["upt"]["L"]) / (MALE_LEN["mpt"] + MALE_LEN["upt"]), spine_m,
              F["trunk"]["com"], (F["trunk"]["sag"], F["trunk"]["lon"], F["trunk"]["tra"])),
    "neck": (STATURE, neck_m, 0.5, up("head")),
    "head": (F["head"]["L"] / MALE_LEN["head"], F["head"]["m"] - neck_m, F["head"]["com"], up("head")),
    "thigh": (F["thigh"]["L"] / MALE_LEN["thigh"], F["thigh"]["m"], F["thigh"]["com"], up("thigh")),
    "shank": (F["shank"]["L"] / MALE_LEN["shank"], F["shank"]["m"], F["shank"]["com"], up("shank")),
    "foot": (F["foot"]["L"] / MALE_LEN["foot"], plantar_m, F["foot"]["com"], foot_gyr()),
    "toe": (F["foot"]["L"] / MALE_LEN["foot"], F["foot"]["m"] - plantar_m, 0.5, foot_gyr()),
    "hip": (1.0, hip_half, 0.5, None),  # pelvis half: not a de Leva segment, length kept
    "clavicle": (STATURE, 0.0100, 0.5, None),
    "upper_arm": (F["uparm"]["L"] / MALE_LEN["uparm"], F["uparm"]["m"], F["uparm"]["com"], up("uparm")),
    "forearm": (F["forearm"]["L"] / MALE_LEN["forearm"], F["forearm"]["m"], F["forearm"]["com"],
                up("forearm")),
    "hand": (F["hand"]["L"] / MALE_LEN["hand"], F["hand"]["m"], F["hand"]["com"], up("hand")),
}
AXIS = {"+x": (1, 0, 0), "-y": (0, -1, 0), "+y": (0, 1, 0), "-z": (0, 0, -1), "+z": (0, 0, 1)}


def g(v):
    return ("%.6g" % v) if abs(v) > 1e-12 else "0"


def attr(line, name):
    m = re.search(r'\b%s="([^"]*)"' % name, line)
    return m.group(1) if m else None


def set_attr(line, name, value):
    return re.sub(r'\b(%s)="[^"]*"' % name, lambda m: f'{m.group(1)}="{value}"', line, count=1)


def base(name):
    return re.sub(r"_[lr]$", "", name)


def main():
    src = open(os.path.join(ROOT, "models", "deleva_male.xml")).read().split("\n")
    geo = {}  # segment -> (male length, male com from proximal, female length, female com, axis)
    for line in src:
        if "<segment " in line and 'shape="sphere"' not in line:
            n = attr(line, "name")
            L = float(attr(line, "length"))
            c = float(attr(line, "com"))
            distal = attr(line, "com_from") == "distal"
            geo[n] = (L, 1 - c if distal else c, distal, AXIS[attr(line, "axis")])
    fem = {}
    for n, (L, c, distal, ax) in geo.items():
        b = base(n)
        if b in SEG:
            r, _, cf, _ = SEG[b]
            fem[n] = (L * r, 1 - cf if distal else cf)
        else:
            fem[n] = (L, c)

    def move(seg, p):  # a point in the segment's COM frame, male -> female
        L, c, _, ax = geo[seg]
        Lf, cf = fem[seg]
        r = Lf / L
        return [(p[k] + c * L * ax[k]) * r - cf * Lf * ax[k] for k in range(3)]

    out = []
    for line in src:
        if "<segment " in line and 'shape="sphere"' not in line:
            n = attr(line, "name")
            b = base(n)
            if b in SEG:
                r, m, cf, gyr = SEG[b]
                line = set_attr(line, "length", g(fem[n][0]))
                line = set_attr(line, "mass_fraction", g(m))
                if b not in ("sacrum", "neck", "toe", "clavicle", "hip"):
                    line = set_attr(line, "com", g(cf))
                if gyr:
                    line = set_attr(line, "gyration", " ".join(g(x) for x in gyr))
        elif ("<origin " in line or "<via " in line or "<insertion " in line) and attr(line, "at"):
            seg = attr(line, "segment")
            p = [float(x) for x in attr(line, "at").split()]
            line = set_attr(line, "at", " ".join(g(x) for x in move(seg, p)))
        elif "<joint " in line and attr(line, "parent"):
            for key, owner in (("position", attr(line, "parent")), ("child_position", attr(line, "child"))):
                v = attr(line, key)
                if v and owner in geo:
                    line = set_attr(line, key, " ".join(g(x) for x in move(owner, [float(x) for x in v.split()])))
        elif "<muscle " in line and attr(line, "l_slack"):
            line = set_attr(line, "l_slack", "geometry")
        elif "<vibwalk_model " in line:
            line = set_attr(line, "name", "deleva_female")
        elif "<subject " in line:
            line = ('  <subject height="1.735" mass="61.99" reference_height="%s" reference_mass="73.0"/>'
                    % BUILT_HEIGHT)
        if line.strip().startswith("<!--") and ("%" in line or "de Leva" in line):
            continue  # the male file's mass and COM notes (the header gives the female ones)
        out.append(line)
    text = "\n".join(out)
    head = text.index("<vibwalk_model")
    note = ("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- vibwalk female subject: de Leva (1996) "
            "female, 1.735 m, 61.99 kg (J. Biomech. 29:1223, Table 4).\n     Written by "
            "scripts/design/make_female.py from models/deleva_male.xml (its docstring says what\n"
            "     is de Leva's and what is kept from the male file). Segment masses: sacrum "
            f"{100 * SEG['sacrum'][1]:.2f}% + pelvis halves\n     2 x {100 * hip_half:.2f}% = lower trunk "
            f"12.47%; spine {100 * spine_m:.2f}% + clavicles 2 x 1.00% = middle 14.65% + upper 15.45%;\n"
            f"     neck {100 * neck_m:.2f}% + head {100 * (F['head']['m'] - neck_m):.2f}% = head 6.68%; "
            f"plantar {100 * plantar_m:.2f}% + toe {100 * (F['foot']['m'] - plantar_m):.2f}% = foot 1.29%.\n"
            "     de Leva's female fractions sum to 99.99%. Muscles: the male file's points moved "
            "with their segments,\n     l_slack from the geometry, F_max for 73 kg "
            "(reference_mass), so scaled by (61.99/73)^(2/3). de Leva's lengths\n     stand "
            "1.6605 m tall (4.3% short of her stature: his landmarks do not add up to it);\n"
            "     reference_height 1.66053 scales them by 1.0449 so that she stands 1.735 m tall. -->\n")
    open(os.path.join(ROOT, "models", "deleva_female.xml"), "w").write(note + text[head:])
    print("wrote models/deleva_female.xml")


if __name__ == "__main__":
    main()
