#!/usr/bin/env python3
"""Writes models/model1.urdf, model2.urdf and the derived model1-ch5.xml and
model1-modified.xml from the numbers of the project's model spec
(model-spec.md §2-§6, docs/chosen-values.md), so that the column geometry is exact:
vertebral body centres are stacked from C7 upward with the body heights and a
4.0 mm disc, computed in exact decimal arithmetic (the spec's table is this,
rounded to 0.1 mm). Run from anywhere:  python3 models/tools/make_models.py

The moment curves (spec §4) are tabulated here too: points at 0.5 deg steps
from the flexion range to the extension range (plus both end points),
M = M_R (exp(beta |q| / q_R) - 1) / (exp(beta) - 1), beta = 2, sign of q.
"""
from fractions import Fraction as F
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.dirname(HERE)


def mm(x):
    return F(str(x)) / 1000


def num(f):
    """Exact decimal text of a Fraction with a finite decimal expansion."""
    f = F(f)
    if f == 0:
        return "0"
    s = "-" if f < 0 else ""
    f = abs(f)
    whole, rest = divmod(f.numerator, f.denominator)
    digits = ""
    while rest and len(digits) < 12:
        rest *= 10
        d, rest = divmod(rest, f.denominator)
        digits += str(d)
    assert rest == 0, "not a short decimal: %s" % f
    return s + str(whole) + ("." + digits if digits else "")


# ---- spec §2: bodies [seed T9]; inertia kg.cm2 -> kg.m2 ---------------------
SEG = ["C23", "C34", "C45", "C56", "C67"]
VERT = ["C2", "C3", "C4", "C5", "C6", "C7"]
HEIGHT = {"C2": mm(16.0), "C3": mm(14.3), "C4": mm(13.7), "C5": mm(13.3), "C6": mm(13.5), "C7": mm(14.8)}
SPINOUS_Y = {"C2": -46, "C3": -54, "C4": -54, "C5": -64, "C6": -77, "C7": -75}
DEPTH = {"C23": 15.0, "C34": 15.5, "C45": 15.8, "C56": 16.2, "C67": 16.5}
DISC = mm(4.0)
Y_COL = F("-0.185")

MASS = {"C0": "4.69", "C1": "0.22", "C2": "0.25", "C3": "0.24", "C4": "0.23", "C5": "0.23",
        "C6": "0.24", "C7": "0.22", "trunk": "31.72", "upper_limb": "1.98", "forearm": "1.63"}
INERTIA_CM2 = {"C0": (469.0, 361.2, 349.5), "C1": (0.7, 1.9, 2.4), "C2": (1.3, 1.3, 1.6),
               "C3": (1.0, 1.1, 1.7), "C4": (0.9, 1.0, 1.6), "C5": (1.0, 1.1, 1.8),
               "C6": (1.3, 1.2, 2.1), "C7": (1.4, 1.3, 2.4),
               "trunk": (12429.0, 14090.8, 4640.7), "upper_limb": (168.9, 182.4, 22.1),
               "forearm": (257.8, 24.8, 264.9)}


def column():
    """CoM (x, y, z) of every body in reference world coordinates."""
    com = {"C7": (F(0), Y_COL, F("1.1400"))}
    below = "C7"
    for v in reversed(VERT[:-1]):  # C6 .. C2
        z = com[below][2] + HEIGHT[below] / 2 + DISC + HEIGHT[v] / 2
        com[v] = (F(0), Y_COL, z)
        below = v
    com["C1"] = (F(0), Y_COL, F("1.2450"))
    com["C0"] = (F(0), F("-0.130"), F("1.300"))
    com["trunk"] = (F(0), F("-0.170"), F("0.950"))
    for side, sx in (("l", -1), ("r", 1)):
        com["upper_limb_" + side] = (sx * F("0.19"), F("-0.170"), F("0.920"))
        com["forearm_" + side] = (sx * F("0.22"), F("0.040"), F("0.740"))
    return com


COM = column()

# ---- spec §4: ranges of motion [seed T3 = T10] ------------------------------
FLEX = {"C01": 12.5, "C12": 10, "C23": 5.5, "C34": 8.3, "C45": 11.1, "C56": 11.1, "C67": 9.4}
EXT = {"C01": 12.5, "C12": 10, "C23": 4.5, "C34": 6.7, "C45": 8.9, "C56": 8.9, "C67": 7.6}
TENSION_K = {"C23": 63.5, "C34": 69.8, "C45": 66.8, "C56": 68, "C67": 69}
COMPRESSION_K = {"C23": 637.5, "C34": 765.3, "C45": 784.6, "C56": 800.2, "C67": 829.7}
LIGAMENT_K = {"C23": 91.74, "C34": 91.74, "C45": 91.74, "C56": 84.86, "C67": 84.86}


def upper_lower(seg):
    return "C" + seg[1], "C" + seg[2]


def anchors(model):
    """Joint anchor (centre of rotation) per joint, reference world (x, y, z)."""
    a = {"hip": (F(0), F("-0.090"), F("0.700")),
         "C7T1": COM["C7"],
         "C12": (F(0), Y_COL, F("1.2400")),
         "C01": (F(0), Y_COL, F("1.2600"))}
    for side, sx in (("l", -1), ("r", 1)):
        a["shoulder_" + side] = (sx * F("0.19"), F("-0.170"), F("1.080"))
        a["elbow_" + side] = (sx * F("0.22"), F("-0.170"), F("0.760"))
    for seg in SEG:
        up, lo = upper_lower(seg)
        if model == 1:  # seed §3.2.4: COR at the upper vertebra's centre of mass
            a[seg] = COM[up]
        else:  # seed §5.2.3: centre of the disc, midpoint of the endplate centres
            z = COM[lo][2] + HEIGHT[lo] / 2 + DISC / 2
            a[seg] = (F(0), Y_COL, z)
    return a


# ---- the URDF part ----------------------------------------------------------
def vec(v):
    return " ".join(num(c) for c in v)


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def link_xml(name, anchor):
    if name == "lower_body":
        return ('  <!-- The lower body is fixed to the chair: the base [seed T9 note]. -->\n'
                '  <link name="lower_body"/>\n')
    kind = name.rsplit("_", 1)[0] if name.startswith(("upper_limb", "forearm")) else name
    ixx, iyy, izz = (F(str(v)) / 10000 for v in INERTIA_CM2[kind])
    return ('  <link name="%s">\n    <inertial>\n      <origin xyz="%s" rpy="0 0 0"/>\n'
            '      <mass value="%s"/>\n'
            '      <inertia ixx="%s" iyy="%s" izz="%s" ixy="0" ixz="0" iyz="0"/>\n'
            '    </inertial>\n  </link>\n') % (name, vec(sub(COM[name], anchor)), MASS[kind],
                                             num(ixx), num(iyy), num(izz))


def joint_xml(name, jtype, parent, child, origin, limit_deg=None):
    s = '  <joint name="%s" type="%s">\n    <parent link="%s"/>\n    <child link="%s"/>\n' % (
        name, jtype, parent, child)
    s += '    <origin xyz="%s" rpy="0 0 0"/>\n' % vec(origin)
    if jtype != "fixed":
        s += '    <axis xyz="1 0 0"/>\n'
    if limit_deg:
        lo, hi = limit_deg
        s += '    <limit lower="%.6f" upper="%.6f" effort="1000" velocity="10"/>\n' % (
            math.radians(lo), math.radians(hi))
    return s + "  </joint>\n"


def tree(model):
    """(joint, type, parent, child, urdf limit in deg) from the base outward."""
    j = [("hip", "revolute", "lower_body", "trunk", (-20, 10))]
    for s in "lr":
        j.append(("shoulder_" + s, "revolute", "trunk", "upper_limb_" + s, (-90, 90)))
        j.append(("elbow_" + s, "revolute", "upper_limb_" + s, "forearm_" + s, (-90, 90)))
    j.append(("C7T1", "fixed", "trunk", "C7", None))
    for seg in reversed(SEG):
        up, lo = upper_lower(seg)
        j.append((seg, "planar", lo, up, None))
    upper_type = "fixed" if model == 1 else "revolute"
    j.append(("C12", upper_type, "C2", "C1", None if model == 1 else (-FLEX["C12"], EXT["C12"])))
    j.append(("C01", upper_type, "C1", "C0", None if model == 1 else (-FLEX["C01"], EXT["C01"])))
    return j


def urdf_part(model):
    a = anchors(model)
    frame = {"lower_body": (F(0), F(0), F(0))}  # link frame = its joint's anchor
    for name, _, _, child, _ in tree(model):
        frame[child] = a[name]
    out = "".join(link_xml(b, frame[b]) for b in
                  ["lower_body", "trunk", "upper_limb_l", "upper_limb_r", "forearm_l",
                   "forearm_r", "C7", "C6", "C5", "C4", "C3", "C2", "C1", "C0"])
    for name, jtype, parent, child, lim in tree(model):
        out += joint_xml(name, jtype, parent, child, sub(frame[child], frame[parent]), lim)
    return out


# ---- the traction part ------------------------------------------------------
def curve_points(m_r, flex, ext, beta=2.0):
    pts = {-flex, ext}
    k = 0
    while k * 0.5 < max(flex, ext):
        for q in (k * 0.5, -k * 0.5):
            if -flex <= q <= ext:
                pts.add(q)
        k += 1
    out = []
    for q in sorted(pts):
        q_r = ext if q > 0 else flex
        m = m_r * (math.exp(beta * abs(q) / q_r) - 1) / (math.exp(beta) - 1) if q else 0.0
        out.append((q, math.copysign(m, q) if q else 0.0))
    return out


def curve_xml(seg, m_r):
    s = ('    <!-- %s: M_R %g Nm at the range, beta 2 [spec §4, lit/chosen] -->\n'
         '    <curve name="%s_theta">\n') % (seg, m_r, seg)
    for q, m in curve_points(m_r, FLEX[seg], EXT[seg]):
        s += '      <point angle="%g deg" moment="%.6f Nm"/>\n' % (q, m)
    return s + "    </curve>\n"


def body_joints_xml():
    s = ('    <!-- Body joints [spec §5]: hip stiffness seed §5.4.1, the rest [chosen].\n'
         '         Hip damping 50 Nm.s/rad [chosen, changed from the spec\'s 5]: with 5 the leaning\n'
         '         upper body (about 5.7 kg.m2 about the hip) rings for seconds (decay time 2I/c = 2.3 s)\n'
         '         and sitting trials ended moving at 3-8 mm/s; with 50 they end below 0.03 mm/s and\n'
         '         the separations change by less than 1 um (docs/chosen-values.md). -->\n'
         '    <joint name="hip" group="hip">\n'
         '      <dof name="theta" mode="spring" law="linear" k="10 Nm/rad" damping="50 Nm.s/rad">\n'
         '        <rom min="-20 deg" max="10 deg"/>\n      </dof>\n    </joint>\n')
    for j in ("shoulder", "elbow"):
        for side in "lr":
            s += ('    <joint name="%s_%s" group="%s">\n'
                  '      <dof name="theta" mode="spring" law="linear" k="1 Nm/rad" damping="0.5 Nm.s/rad">\n'
                  '        <rom min="-90 deg" max="90 deg"/>\n      </dof>\n    </joint>\n') % (j, side, j)
    return s


def rom(lo, hi, unit):
    return '        <rom min="-%g %s" max="%g %s"/>\n' % (lo, unit, hi, unit)


def spine_joint_xml(model, seg, rot_k=None):
    s = '    <joint name="%s" group="spine">\n' % seg
    if model == 1:
        s += '      <dof name="shear" mode="locked"/>\n'
        s += ('      <dof name="axial" mode="spring" law="linear" k="%g N/mm" damping="1.0 N.s/mm">\n'
              % TENSION_K[seg]) + rom(0.7, 1.1, "mm") + "      </dof>\n"
        s += ('      <dof name="theta" mode="spring" law="linear" k="%g Nm/deg" damping="0.026 Nm.s/deg">\n'
              % rot_k) + rom(FLEX[seg], EXT[seg], "deg") + "      </dof>\n"
    else:
        s += ('      <dof name="shear" mode="spring" law="bilinear" k_pos="62 N/mm" k_neg="50 N/mm" damping="1.0 N.s/mm">\n'
              + rom(1.5, 1.5, "mm") + "      </dof>\n")
        s += ('      <dof name="axial" mode="spring" law="bilinear" k_pos="%g N/mm" k_neg="%g N/mm" damping="1.0 N.s/mm">\n'
              % (TENSION_K[seg], COMPRESSION_K[seg])) + rom(0.7, 1.1, "mm") + "      </dof>\n"
        s += theta_curve_dof(seg)
    return s + "    </joint>\n"


def theta_curve_dof(seg):
    return ('      <dof name="theta" mode="spring" law="curve" curve="%s_theta" scale="10" damping="0.026 Nm.s/deg">\n'
            % seg) + rom(FLEX[seg], EXT[seg], "deg") + "      </dof>\n"


def sensors_xml():
    s = '    <!-- Disc-height sensors on the endplate corners [seed §3.2.5, spec §3]. -->\n'
    for seg in SEG:
        up, lo = upper_lower(seg)
        s += ('    <sensor name="%s" upper="%s" lower="%s" depth="%g mm" upper_height="%s mm" lower_height="%s mm"/>\n'
              % (seg, up, lo, DEPTH[seg], num(HEIGHT[up] * 1000), num(HEIGHT[lo] * 1000)))
    return s


def ligaments_xml():
    s = ('    <!-- Posterior ligament lines between spinous process tips [seed §5.2.1, T12];\n'
         '         stiffness = combined total x ligament scale 0.75 [seed §5.2.3]; damping [chosen]. -->\n')
    for seg in SEG:
        up, lo = upper_lower(seg)
        s += ('    <ligament name="%s" body_a="%s" body_b="%s" offset_a="%d 0 mm" offset_b="%d 0 mm" '
              'stiffness="%g N/mm" scale="0.75" damping="1.0 N.s/mm"/>\n'
              % (seg, up, lo, SPINOUS_Y[up], SPINOUS_Y[lo], LIGAMENT_K[seg]))
    return s


def device_side_xml():
    return ('    <!-- Contact points against the device planes [spec §6, chosen]. -->\n'
            '    <contact name="back_upper" body="trunk" at="-0.260 1.050 m" plane="backrest"/>\n'
            '    <contact name="back_lower" body="trunk" at="-0.260 0.800 m" plane="backrest"/>\n'
            '    <contact name="forearm_l" body="forearm_l" at="0.040 0.720 m" plane="armrest"/>\n'
            '    <contact name="forearm_r" body="forearm_r" at="0.040 0.720 m" plane="armrest"/>\n'
            '    <!-- Halter on the head [seed §3.2.2; positions chosen]. chin_fraction 0.2 [chosen,\n'
            '         changed from the spec\'s 0.5]: with 0.2 the resultant of the two parts lies on the\n'
            '         spine line (y -0.186 m vs -0.185 m), so a pull along the neck puts no moment on it and\n'
            '         the traction angle decides the flexion; with 0.5 it lay 5 cm in front of the spine\n'
            '         (7.4 Nm of extension at 148 N): Model 2 extended (C2 +8 deg relative to C7, sitting\n'
            '         10 deg, ODE), the anterior discs opened more than the posterior (C2-C7 +7.2 vs\n'
            '         +4.9 mm, the data show anterior compression) and the sitting back left the backrest\n'
            '         at 10 deg (docs/chosen-values.md). -->\n'
            '    <halter body="C0" mode="split" chin_fraction="0.2" chin="-0.050 1.200 m" '
            'occiput="-0.220 1.280 m" apex="-0.140 1.550 m"/>\n')


HEADER = """<?xml version="1.0"?>
<!-- %s
     Generated by models/tools/make_models.py from the project's model spec
     (format: docs/model-file-reference.md); edit the script, not this file.
     URDF part: SI units (m, kg, kg.m2, rad) as URDF requires; each link frame sits
     at its joint's centre of rotation, axes as the world (x lateral, y anterior,
     z up), reference pose = seated upright. The <traction> part states every unit. -->
<robot name="%s">
"""


def model_file(model):
    name = "model%d" % model
    desc = {1: "Model 1 [seed ch. 3, T4]: C0-C1-C2 welded, C2-C3..C6-C7 axial + theta linear springs, "
               "COR at the upper vertebra's centre of mass, no ligaments.",
            2: "Model 2 [seed ch. 5, T10-T12]: C0-C1, C1-C2 theta curves; C2-C3..C6-C7 shear, axial "
               "(bilinear) and theta (curve x 10), COR at the disc centre, posterior ligaments x 0.75."}[model]
    s = HEADER % (desc, name) + urdf_part(model)
    s += '  <traction version="1">\n    <description>%s</description>\n' % desc
    s += body_joints_xml()
    if model == 1:
        s += '    <!-- Spine joints [seed T3, T4]; damping read as N.s/mm and Nm.s/deg [spec §4]. -->\n'
        for seg in SEG:
            s += spine_joint_xml(1, seg, rot_k=1.5)
    else:
        s += ('    <!-- Upper cervical joints: theta only [seed §5.2.3, T10]; the x10 rotational\n'
              '         scale applies to every spine curve (C0-C7) [chosen reading]. -->\n')
        for seg in ("C01", "C12"):
            s += '    <joint name="%s" group="spine">\n' % seg + theta_curve_dof(seg) + "    </joint>\n"
        s += '    <!-- C2-C3..C6-C7 [seed T10, T11]; shear ROM +-1.5 mm [chosen]. -->\n'
        for seg in SEG:
            s += spine_joint_xml(2, seg)
        for seg in ("C01", "C12"):
            s += curve_xml(seg, 2.0)
        for seg in SEG:
            s += curve_xml(seg, 6.0)
        s += ligaments_xml()
    s += sensors_xml() + device_side_xml()
    if model == 2:
        s += ('    <parameter name="rotational_scale" value="10" doc="seed §5.2.3: in-vivo scale of the '
              'theta curves (applied above)"/>\n'
              '    <parameter name="ligament_scale" value="0.75" doc="seed §5.2.3: scale of the '
              'posterior ligaments (applied above)"/>\n')
    return s + "  </traction>\n</robot>\n"


# ---- derived models ---------------------------------------------------------
DERIVED_HEADER = """<?xml version="1.0"?>
<!-- %s
     Generated by models/tools/make_models.py; edit the script, not this file. -->
<traction version="1" name="%s">
  <description>%s</description>
  <extends model="model1"/>
"""


def model1_ch5():
    desc = ("Model 1 with the Chapter 5 parameters [seed T13]: as model1 (T4) but rotational "
            "stiffness 14 Nm/deg.")
    s = DERIVED_HEADER % (desc, "model1-ch5", desc)
    for seg in SEG:
        s += ('  <joint name="%s">\n'
              '    <dof name="theta" mode="spring" law="linear" k="14 Nm/deg" damping="0.026 Nm.s/deg">\n'
              % seg) + rom(FLEX[seg], EXT[seg], "deg").replace("        ", "      ") + "    </dof>\n  </joint>\n"
    return s + "</traction>\n"


# seed T15: the seed's hand-tuned Model 1
T15 = {"C23": (4.5, 2, 5, 80, 25), "C34": (4.1, 1, 1, 75, 11.3), "C45": (4.2, 1, 2, 67, 6.3),
       "C56": (8.7, 2.5, 2, 35, 3.8), "C67": (8.5, 3.5, 5.5, 26, 3.8)}
COR_FORWARD_MM = 5.0  # [chosen]: the seed says only that the COR "was moved forward"


def model1_modified():
    desc = ("Model 1 with the seed's modified parameters [seed T15, §5.3.5.2]: flexion ROM "
            "reduced, extension ROM 0, larger tension/compression ROM, per-level stiffness, and "
            "the centre of rotation moved forward by %g mm [chosen]." % COR_FORWARD_MM)
    s = DERIVED_HEADER % (desc, "model1-modified", desc)
    for seg in SEG:
        flex, ten, comp, k_ax, k_rot = T15[seg]
        s += ('  <joint name="%s" anchor_shift="%g 0 mm">\n'
              '    <dof name="axial" mode="spring" law="linear" k="%g N/mm" damping="1.0 N.s/mm">\n'
              '      <rom min="-%g mm" max="%g mm"/>\n    </dof>\n'
              '    <dof name="theta" mode="spring" law="linear" k="%g Nm/deg" damping="0.026 Nm.s/deg">\n'
              '      <rom min="-%g deg" max="0 deg"/>\n    </dof>\n  </joint>\n'
              % (seg, COR_FORWARD_MM, k_ax, comp, ten, k_rot, flex))
    return s + "</traction>\n"


if __name__ == "__main__":
    outputs = {"model1.urdf": model_file(1), "model2.urdf": model_file(2),
               "model1-ch5.xml": model1_ch5(), "model1-modified.xml": model1_modified()}
    for name, text in outputs.items():
        path = os.path.join(MODELS, name)
        with open(path, "w") as f:
            f.write(text)
        print("wrote", path)
