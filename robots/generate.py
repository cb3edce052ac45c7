#!/usr/bin/env python3
"""Write the nine UR URDFs of this folder from the published DH parameters.

Run from anywhere:  python3 robots/generate.py
Every number in the URDFs comes from a table in this file; running the script
again rewrites the files byte for byte.  `robots/check.py` verifies the result.
Standard library only.
"""

import math
import os

HALF_PI = math.pi / 2  # 1.5707963267948966
PI = math.pi  # 3.141592653589793
TWO_PI = 2 * math.pi  # 6.283185307179586
DEG = math.pi / 180

# --- Kinematics -----------------------------------------------------------
# UR's published DH tables (also `config/<model>/default_kinematics.yaml` of
# the official ROS 2 description), metres.  alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
#          d1        a2        a3        d4        d5       d6
DH = {
    "ur3": ("0.1519", "-0.24365", "-0.21325", "0.11235", "0.08535", "0.0819"),
    "ur5": ("0.089159", "-0.425", "-0.39225", "0.10915", "0.09465", "0.0823"),
    "ur10": ("0.1273", "-0.612", "-0.5723", "0.163941", "0.1157", "0.0922"),
    "ur3e": ("0.15185", "-0.24355", "-0.2132", "0.13105", "0.08535", "0.0921"),
    "ur5e": ("0.1625", "-0.425", "-0.3922", "0.1333", "0.0997", "0.0996"),
    "ur10e": ("0.1807", "-0.6127", "-0.57155", "0.17415", "0.11985", "0.11655"),
    "ur16e": ("0.1807", "-0.4784", "-0.36", "0.17415", "0.11985", "0.11655"),
    "ur20": ("0.2363", "-0.862", "-0.7287", "0.201", "0.1593", "0.1543"),
    "ur30": ("0.2363", "-0.637", "-0.5037", "0.201", "0.1593", "0.1543"),
}
# The DH values are kept as the decimal strings of the table and written to the
# URDF verbatim, so the files carry exactly the published numbers.

# --- Joint limits (datasheets / user manuals, as collected in the official
# description's config/<model>/joint_limits.yaml) ---------------------------
# effort in N m and velocity in deg/s, per joint: pan, lift, elbow, w1, w2, w3
EFFORT = {
    "ur3": (56, 56, 28, 12, 12, 12),
    "ur5": (150, 150, 150, 28, 28, 28),
    "ur10": (330, 330, 150, 56, 56, 56),
    "ur3e": (56, 56, 28, 12, 12, 12),
    "ur5e": (150, 150, 150, 28, 28, 28),
    "ur10e": (330, 330, 150, 56, 56, 56),
    "ur16e": (330, 330, 150, 54, 54, 54),
    "ur20": (738, 738, 433, 107, 107, 107),
    "ur30": (730, 730, 430, 100, 100, 100),
}
VELOCITY_DEG = {
    "ur3": (180, 180, 180, 360, 360, 360),
    "ur5": (180, 180, 180, 180, 180, 180),
    "ur10": (120, 120, 180, 180, 180, 180),
    "ur3e": (180, 180, 180, 360, 360, 360),
    "ur5e": (180, 180, 180, 180, 180, 180),
    "ur10e": (120, 120, 180, 180, 180, 180),
    "ur16e": (120, 120, 180, 180, 180, 180),
    "ur20": (120, 120, 150, 210, 210, 210),
    "ur30": (120, 120, 150, 210, 210, 210),
}
CONTINUOUS_WRIST_3 = {"ur3", "ur3e"}

# --- Masses, kg ------------------------------------------------------------
# Link masses: UR's "parameters for calculations of kinematics and dynamics"
# (as in the official description's physical_parameters.yaml), order
# shoulder, upper arm, forearm, wrist 1, wrist 2, wrist 3.  The base gets the
# datasheet total weight minus the links.
LINK_MASS = {
    "ur3": (2.0, 3.42, 1.26, 0.8, 0.8, 0.35),
    "ur5": (3.7, 8.393, 2.33, 1.219, 1.219, 0.1879),
    "ur10": (7.1, 12.7, 4.27, 2.0, 2.0, 0.365),
    "ur3e": (1.98, 3.4445, 1.437, 0.871, 0.805, 0.261),
    "ur5e": (3.761, 8.058, 2.846, 1.37, 1.3, 0.365),
    "ur10e": (7.369, 13.051, 3.989, 2.1, 1.98, 0.615),
    "ur16e": (7.369, 10.45, 4.321, 2.18, 2.033, 0.907),
    "ur20": (16.343, 29.632, 7.879, 3.054, 3.126, 0.926),
    "ur30": (16.343, 29.632, 7.879, 3.054, 3.126, 0.846),
}
TOTAL_MASS = {  # datasheet weight of the arm
    "ur3": 11.0,
    "ur5": 18.4,
    "ur10": 28.9,
    "ur3e": 11.2,
    "ur5e": 20.6,
    "ur10e": 33.5,
    "ur16e": 33.1,
    "ur20": 64.0,
    "ur30": 63.5,
}

# --- Collision dimensions, metres --------------------------------------------
# base_r: datasheet footprint diameter / 2 (UR3/3e 128, UR5/5e 149,
#         UR10/10e/16e 190, UR20/30 245 mm).
# s, e:   lateral offset (along the joint-2 / elbow axis, from the DH plane) of
#         the upper-arm tube and of the forearm tube, "measured from model" in
#         the official description (physical_parameters.yaml: shoulder_offset,
#         elbow_offset).
# base_h: height of the fixed base part (estimate).
# r_sh:   base and shoulder joint housings; r_el: elbow housing;
# r_wr:   wrist housings; r_ua / r_fa: upper-arm / forearm tube radii.
#         UR5: the radii of the ROS-Industrial UR5 cylinder model
#         (shoulder 0.06, upper arm 0.054, elbow 0.06, forearm 0.04,
#         wrist 0.045); the others are estimates scaled by joint size
#         (rated torque) from it.  See README.md.
GEOMETRY = {
    #        base_r  base_h  s         e         r_sh   r_el   r_wr   r_ua   r_fa
    "ur3": (0.064, 0.04, 0.1198, 0.0275, 0.045, 0.04, 0.032, 0.038, 0.032),
    "ur5": (0.0745, 0.03, 0.13585, 0.0165, 0.06, 0.06, 0.045, 0.054, 0.04),
    "ur10": (0.095, 0.04, 0.220941, 0.049042, 0.075, 0.06, 0.05, 0.06, 0.045),
    "ur3e": (0.064, 0.045, 0.12, 0.027, 0.045, 0.04, 0.032, 0.038, 0.032),
    "ur5e": (0.0745, 0.05, 0.138, 0.007, 0.06, 0.06, 0.045, 0.054, 0.04),
    "ur10e": (0.095, 0.06, 0.1762, 0.0393, 0.075, 0.06, 0.05, 0.06, 0.045),
    "ur16e": (0.095, 0.06, 0.176, 0.040, 0.075, 0.06, 0.05, 0.06, 0.045),
    "ur20": (0.1225, 0.08, 0.260, 0.043, 0.1, 0.085, 0.06, 0.08, 0.06),
    "ur30": (0.1225, 0.08, 0.260, 0.043, 0.1, 0.085, 0.06, 0.08, 0.06),
}

MODELS = ("ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e", "ur20", "ur30")
JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
ARM_LINKS = (
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
)


def num(x):
    """Shortest decimal that parses back to the same f64 ("0" for zero)."""
    if isinstance(x, str):
        return x
    x = float(x)
    return "0" if x == 0 else repr(x)


def geo(x):
    """A collision/inertia length rounded to the micrometre."""
    return round(x, 6)


def neg(s):
    """Negate a decimal string exactly (no float round trip)."""
    return s[1:] if s.startswith("-") else "-" + s


def triple(a, b, c):
    return f"{num(a)} {num(b)} {num(c)}"


# Axis of a cylinder -> rpy that turns URDF's cylinder z axis onto it.
AXIS_RPY = {"x": (0, HALF_PI, 0), "y": (HALF_PI, 0, 0), "z": (0, 0, 0)}


def cylinder(axis, center, radius, lo, hi):
    """Solid cylinder along link axis `axis` ("x", "y" or "z"), radius `radius`,
    spanning [lo, hi] on that axis; `center` gives the two other coordinates
    as a dict.  Returns (xyz, rpy, radius, length)."""
    xyz = dict(center)
    xyz[axis] = (lo + hi) / 2
    point = tuple(geo(xyz.get(k, 0.0)) for k in "xyz")
    return (point, AXIS_RPY[axis], geo(radius), geo(hi - lo))


def collision_geometry(model):
    """Cylinders per link, in that link's frame (see README.md, "Collision")."""
    d1, a2, a3, d4, d5, d6 = (float(v) for v in DH[model])
    base_r, base_h, s, e, r_sh, r_el, r_wr, r_ua, r_fa = GEOMETRY[model]
    return {
        # base_link_inertia: z up, same origin as base_link.
        "base_link_inertia": [cylinder("z", {}, base_r, 0.0, base_h)],
        # shoulder_link: origin on the joint-2 axis at height d1; the joint-2
        # axis is -y here, the arm side is -y.
        "shoulder_link": [
            cylinder("z", {}, r_sh, base_h - d1, r_sh),  # joint-1 housing
            cylinder("y", {}, r_sh, -(s - r_ua), 0.0),  # joint-2 housing
        ],
        # upper_arm_link: x runs along the arm to the elbow at x = a2 (< 0),
        # z is the joint-2 axis; the tube lies in the plane z = s.
        "upper_arm_link": [
            cylinder("z", {}, r_sh, s - r_ua, s + r_ua),  # shoulder end
            cylinder("x", {"z": s}, r_ua, a2, 0.0),  # tube
            cylinder("z", {"x": a2}, r_el, s - r_ua, s + r_ua),  # elbow end
        ],
        # forearm_link: x runs to wrist 1 at x = a3 (< 0); the tube lies in
        # the plane z = e, the elbow housing bridges to the upper-arm plane.
        "forearm_link": [
            cylinder("z", {}, r_el, e - r_fa, s - r_ua),  # elbow housing
            cylinder("x", {"z": e}, r_fa, a3 + r_wr, 0.0),  # tube
        ],
        # wrist_1_link: origin where the wrist-1 axis (z) meets the wrist-2
        # axis (-y); the housing reaches back to the forearm tube.
        "wrist_1_link": [cylinder("z", {}, r_wr, e - d4 - r_fa, 0.0)],
        # wrist_2_link: origin where the wrist-2 axis (z) meets the wrist-3
        # axis (+y); the wrist-1 axis is at z = -d5.
        "wrist_2_link": [cylinder("z", {}, r_wr, -d5 - r_wr, r_wr)],
        # wrist_3_link: origin on the flange face, z out of the flange; the
        # wrist-2 axis is at z = -d6.
        "wrist_3_link": [cylinder("z", {}, r_wr, -(d6 - r_wr), 0.0)],
    }


def inertial(mass, cylinders):
    """Mass spread over the link's cylinders in proportion to their volume
    (uniform density, overlaps counted twice); returns (com, inertia 3x3)
    with the inertia about the centre of mass in link axes."""
    vols = [math.pi * r * r * h for (_, _, r, h) in cylinders]
    total = sum(vols)
    com = [0.0, 0.0, 0.0]
    for (c, _, _, _), v in zip(cylinders, vols):
        for k in range(3):
            com[k] += c[k] * v / total
    inertia = [[0.0] * 3 for _ in range(3)]
    for (c, rpy, r, h), v in zip(cylinders, vols):
        m = mass * v / total
        axial = m * r * r / 2
        transverse = m * (3 * r * r + h * h) / 12
        axis = {(0, HALF_PI, 0): 0, (HALF_PI, 0, 0): 1, (0, 0, 0): 2}[rpy]
        diag = [transverse] * 3
        diag[axis] = axial
        off = [c[k] - com[k] for k in range(3)]
        off2 = sum(o * o for o in off)
        for i in range(3):
            for j in range(3):
                inertia[i][j] += (diag[i] if i == j else 0.0) + m * (
                    (off2 if i == j else 0.0) - off[i] * off[j]
                )
    return [geo(x) for x in com], inertia


def inertia_attrs(inertia):
    names = (("ixx", 0, 0), ("ixy", 0, 1), ("ixz", 0, 2), ("iyy", 1, 1), ("iyz", 1, 2), ("izz", 2, 2))
    return " ".join(f'{n}="{num(round(inertia[i][j], 9))}"' for n, i, j in names)


def link_xml(name, mass=None, cylinders=()):
    if mass is None and not cylinders:
        return f'  <link name="{name}"/>\n'
    out = [f'  <link name="{name}">\n']
    if mass is not None:
        com, inertia = inertial(mass, cylinders)
        out.append("    <inertial>\n")
        out.append(f'      <origin xyz="{triple(*com)}" rpy="0 0 0"/>\n')
        out.append(f'      <mass value="{num(mass)}"/>\n')
        out.append(f"      <inertia {inertia_attrs(inertia)}/>\n")
        out.append("    </inertial>\n")
    for tag in ("visual", "collision"):
        for xyz, rpy, r, h in cylinders:
            out.append(f"    <{tag}>\n")
            out.append(f'      <origin xyz="{triple(*xyz)}" rpy="{triple(*rpy)}"/>\n')
            out.append(f'      <geometry><cylinder radius="{num(r)}" length="{num(h)}"/></geometry>\n')
            if tag == "visual":
                out.append('      <material name="LightGrey"/>\n')
            out.append(f"    </{tag}>\n")
    out.append("  </link>\n")
    return "".join(out)


def joint_xml(name, kind, parent, child, xyz=("0", "0", "0"), rpy=(0, 0, 0), limit=None):
    out = [f'  <joint name="{name}" type="{kind}">\n']
    out.append(f'    <parent link="{parent}"/>\n')
    out.append(f'    <child link="{child}"/>\n')
    out.append(f'    <origin xyz="{triple(*xyz)}" rpy="{triple(*rpy)}"/>\n')
    if kind != "fixed":
        out.append('    <axis xyz="0 0 1"/>\n')
    if limit is not None:
        out.append(f"    <limit {limit}/>\n")
    out.append("  </joint>\n")
    return "".join(out)


def urdf(model):
    d1, a2, a3, d4, d5, d6 = DH[model]
    geometry = collision_geometry(model)
    masses = LINK_MASS[model]
    base_mass = round(TOTAL_MASS[model] - sum(masses), 6)
    parts = [
        '<?xml version="1.0"?>\n',
        f"<!-- {model.upper()}: generated by robots/generate.py from UR's published DH\n"
        "     parameters; collision geometry is cylinders (see robots/README.md).\n"
        "     Do not edit by hand: edit generate.py and run it. -->\n",
        f'<robot name="{model}">\n',
        '  <material name="LightGrey"><color rgba="0.7 0.7 0.7 1.0"/></material>\n',
        link_xml("base_link"),
        link_xml("base_link_inertia", base_mass, geometry["base_link_inertia"]),
    ]
    for link, mass in zip(ARM_LINKS, masses):
        parts.append(link_xml(link, mass, geometry[link]))
    for frame in ("base", "flange", "tool0", "ft_frame"):
        parts.append(link_xml(frame))

    parts.append(joint_xml("base_link-base_link_inertia", "fixed", "base_link", "base_link_inertia", rpy=(0, 0, PI)))
    origins = (
        (("0", "0", d1), (0, 0, 0)),
        (("0", "0", "0"), (HALF_PI, 0, 0)),
        ((a2, "0", "0"), (0, 0, 0)),
        ((a3, "0", d4), (0, 0, 0)),
        (("0", neg(d5), "0"), (HALF_PI, 0, 0)),
        (("0", d6, "0"), (HALF_PI, PI, PI)),
    )
    parents = ("base_link_inertia",) + ARM_LINKS[:-1]
    for i, (joint, parent, child, (xyz, rpy)) in enumerate(zip(JOINTS, parents, ARM_LINKS, origins)):
        effort = num(float(EFFORT[model][i]))
        velocity = num(VELOCITY_DEG[model][i] * DEG)
        if joint == "wrist_3_joint" and model in CONTINUOUS_WRIST_3:
            kind, limit = "continuous", f'effort="{effort}" velocity="{velocity}"'
        else:
            bound = PI if joint == "elbow_joint" else TWO_PI
            kind = "revolute"
            limit = f'lower="{num(-bound)}" upper="{num(bound)}" effort="{effort}" velocity="{velocity}"'
        parts.append(joint_xml(joint, kind, parent, child, xyz, rpy, limit))
    parts.append(joint_xml("base_link-base_fixed_joint", "fixed", "base_link", "base", rpy=(0, 0, PI)))
    parts.append(joint_xml("wrist_3-flange", "fixed", "wrist_3_link", "flange", rpy=(0, -HALF_PI, -HALF_PI)))
    parts.append(joint_xml("flange-tool0", "fixed", "flange", "tool0", rpy=(HALF_PI, 0, HALF_PI)))
    parts.append(joint_xml("wrist_3_link-ft_frame", "fixed", "wrist_3_link", "ft_frame", rpy=(PI, 0, 0)))
    parts.append("</robot>\n")
    return "".join(parts)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for model in MODELS:
        path = os.path.join(here, f"{model}.urdf")
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(urdf(model))
        print(f"wrote {os.path.relpath(path)}")


if __name__ == "__main__":
    main()
