#!/usr/bin/env python3
"""Check the URDFs of this folder with plain Python (standard library only).

Run from anywhere:  python3 robots/check.py
Exits non-zero when a check fails.  It checks, per model:
  1. the file is what generate.py writes (regeneration is byte-identical);
  2. the link/joint names, types, parents, axes and limits the README promises;
  3. FK base -> tool0 of the parsed URDF equals the standard DH product
     prod Rz(theta) Tz(d) Tx(a) Rx(alpha) to 1e-14 (random joint vectors);
  4. the known values from DESIGN.md section 4 (UR5 pose, UR3 home pose);
  5. at the zero pose and the home pose no two non-adjacent links overlap,
     reporting the smallest clearance (a rigorous lower bound and an upper
     bound on it, see `cylinder_distance`).
"""

import math
import os
import random
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import generate  # noqa: E402  (the DH table and the writer under test)

FK_TOLERANCE = 1e-14
HOME = (0.0, -math.pi / 2, 0.0, -math.pi / 2, 0.0, 0.0)
ZERO = (0.0,) * 6
ALPHA = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)

# ---------------------------------------------------------------- 4x4 algebra


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def inverse(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * t[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [p[0]], r[1] + [p[1]], r[2] + [p[2]], [0.0, 0.0, 0.0, 1.0]]


def translation(x, y, z):
    return [[1.0, 0.0, 0.0, x], [0.0, 1.0, 0.0, y], [0.0, 0.0, 1.0, z], [0.0, 0.0, 0.0, 1.0]]


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return [[1.0, 0.0, 0.0, 0.0], [0.0, c, -s, 0.0], [0.0, s, c, 0.0], [0.0, 0.0, 0.0, 1.0]]


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0.0, s, 0.0], [0.0, 1.0, 0.0, 0.0], [-s, 0.0, c, 0.0], [0.0, 0.0, 0.0, 1.0]]


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]


def origin_transform(xyz, rpy):
    """URDF <origin>: translate, then fixed-axis roll-pitch-yaw R = Rz(y) Ry(p) Rx(r)."""
    t = translation(*xyz)
    return matmul(t, matmul(rot_z(rpy[2]), matmul(rot_y(rpy[1]), rot_x(rpy[0]))))


def max_abs_difference(a, b):
    return max(abs(a[i][j] - b[i][j]) for i in range(4) for j in range(4))


def quaternion_wxyz(t):
    """Rotation matrix -> unit quaternion [w, x, y, z] with w >= 0."""
    m = t
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = 2 * math.sqrt(tr + 1)
        q = [s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = [(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s]
    elif m[1][1] > m[2][2]:
        s = 2 * math.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        q = [(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s]
    else:
        s = 2 * math.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
        q = [(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4]
    return q if q[0] >= 0 else [-v for v in q]


# ---------------------------------------------------------------- URDF model


def floats(text, default="0 0 0"):
    return tuple(float(v) for v in (text if text is not None else default).split())


class Urdf:
    """The parts of a URDF this check needs, read with xml.etree."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.links = {}
        for link in root.findall("link"):
            cylinders = []
            for col in link.findall("collision"):
                origin = col.find("origin")
                cyl = col.find("geometry/cylinder")
                if cyl is None:
                    raise ValueError(f"{path}: link {link.get('name')}: only cylinders are expected")
                xyz = floats(origin.get("xyz") if origin is not None else None)
                rpy = floats(origin.get("rpy") if origin is not None else None)
                cylinders.append((origin_transform(xyz, rpy), float(cyl.get("radius")), float(cyl.get("length"))))
            self.links[link.get("name")] = cylinders
        self.joints = {}
        for joint in root.findall("joint"):
            origin = joint.find("origin")
            axis = joint.find("axis")
            limit = joint.find("limit")
            self.joints[joint.get("name")] = {
                "type": joint.get("type"),
                "parent": joint.find("parent").get("link"),
                "child": joint.find("child").get("link"),
                "xyz_text": origin.get("xyz"),
                "rpy_text": origin.get("rpy"),
                "origin": origin_transform(floats(origin.get("xyz")), floats(origin.get("rpy"))),
                "axis": floats(axis.get("xyz") if axis is not None else None, "1 0 0"),
                "limit": dict(limit.attrib) if limit is not None else None,
            }

    def link_poses(self, q):
        """Pose of every link in the root link's frame; q maps moving joint -> angle."""
        children = {}
        for name, j in self.joints.items():
            children.setdefault(j["parent"], []).append(name)
        child_links = {j["child"] for j in self.joints.values()}
        roots = [link for link in self.links if link not in child_links]
        if len(roots) != 1:
            raise ValueError(f"expected one root link, found {roots}")
        poses = {roots[0]: translation(0.0, 0.0, 0.0)}
        stack = [roots[0]]
        while stack:
            parent = stack.pop()
            for name in children.get(parent, []):
                j = self.joints[name]
                t = matmul(poses[parent], j["origin"])
                if j["type"] != "fixed":
                    if j["axis"] != (0.0, 0.0, 1.0):
                        raise ValueError(f"{name}: axis {j['axis']} (expected 0 0 1)")
                    t = matmul(t, rot_z(q[name]))
                poses[j["child"]] = t
                stack.append(j["child"])
        return poses

    def base_to_tool0(self, joint_values):
        poses = self.link_poses(dict(zip(generate.JOINTS, joint_values)))
        return matmul(inverse(poses["base"]), poses["tool0"])


def dh_fk(model, q):
    d1, a2, a3, d4, d5, d6 = (float(v) for v in generate.DH[model])
    rows = ((d1, 0.0), (0.0, a2), (0.0, a3), (d4, 0.0), (d5, 0.0), (d6, 0.0))
    t = translation(0.0, 0.0, 0.0)
    for theta, (d, a), alpha in zip(q, rows, ALPHA):
        t = matmul(t, matmul(rot_z(theta), matmul(translation(a, 0.0, d), rot_x(alpha))))
    return t


# ------------------------------------------------------------ cylinder distance


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def world_cylinder(link_pose, local):
    """(centre, axis u, v, w, radius, half length) of a URDF cylinder in the world."""
    t, radius, length = local
    m = matmul(link_pose, t)
    col = [tuple(m[i][k] for i in range(3)) for k in range(4)]
    return (col[3], col[2], col[0], col[1], radius, length / 2)


def project_to_cylinder(p, cyl):
    """Closest point of the solid cylinder to p (an interval times a disc)."""
    c, u, _, _, radius, half = cyl
    d = sub(p, c)
    z = dot(d, u)
    radial = tuple(d[k] - z * u[k] for k in range(3))
    r = math.sqrt(dot(radial, radial))
    scale = radius / r if r > radius else 1.0
    z = min(max(z, -half), half)
    return tuple(c[k] + z * u[k] + scale * radial[k] for k in range(3))


def support(cyl, n):
    """max over the solid cylinder of n . x, for a unit vector n."""
    c, u, _, _, radius, half = cyl
    nu = dot(n, u)
    return dot(n, c) + half * abs(nu) + radius * math.sqrt(max(1.0 - nu * nu, 0.0))


def cylinder_distance(a, b, iterations=400):
    """(lower, upper) bounds on the distance between solid cylinders a and b.

    Alternating projections between the two convex sets approach a closest
    pair (pa, pb); |pb - pa| is an upper bound.  For the unit direction n from
    pa to pb, every point of a has n.x <= support(a, n) and every point of b
    has n.x >= -support(b, -n), so their difference is a rigorous lower bound
    (separating-axis duality; it equals the distance at the optimum).  A
    lower bound <= 0 means the cylinders may touch or overlap."""
    pa = a[0]
    pb = project_to_cylinder(pa, b)
    for _ in range(iterations):
        pa = project_to_cylinder(pb, a)
        pb = project_to_cylinder(pa, b)
    gap = sub(pb, pa)
    upper = math.sqrt(dot(gap, gap))
    if upper < 1e-12:
        return (0.0, 0.0)
    n = tuple(g / upper for g in gap)
    lower = -support(b, tuple(-x for x in n)) - support(a, n)
    return (lower, upper)


# ------------------------------------------------------------------- checks


def bodies(urdf):
    """Links merged across fixed joints -> body id per link, and the adjacent
    (moving-joint) body pairs."""
    body = {link: link for link in urdf.links}

    def find(x):
        while body[x] != x:
            x = body[x]
        return x

    for j in urdf.joints.values():
        if j["type"] == "fixed":
            body[find(j["child"])] = find(j["parent"])
    of = {link: find(link) for link in urdf.links}
    adjacent = {frozenset((of[j["parent"]], of[j["child"]])) for j in urdf.joints.values() if j["type"] != "fixed"}
    return of, adjacent


def min_clearance(urdf, q):
    """((lower, upper) distance bounds, body pair) of the closest pair of
    non-adjacent bodies at q (smallest lower bound)."""
    of, adjacent = bodies(urdf)
    poses = urdf.link_poses(dict(zip(generate.JOINTS, q)))
    shapes = {}
    for link, cylinders in urdf.links.items():
        for local in cylinders:
            shapes.setdefault(of[link], []).append(world_cylinder(poses[link], local))
    names = sorted(shapes)
    result = ((math.inf, math.inf), None)
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            if frozenset((a, b)) in adjacent:
                continue
            best = (math.inf, math.inf)
            for ca in shapes[a]:
                for cb in shapes[b]:
                    best = min(best, cylinder_distance(ca, cb))
            if best[0] < result[0][0]:
                result = (best, (a, b))
    return result


def check_structure(model, urdf, failures):
    expected_links = {
        "base_link", "base_link_inertia", "base", "shoulder_link", "upper_arm_link", "forearm_link",
        "wrist_1_link", "wrist_2_link", "wrist_3_link", "flange", "tool0", "ft_frame",
    }  # fmt: skip
    if set(urdf.links) != expected_links:
        failures.append(f"{model}: links {sorted(urdf.links)}")
    h, p = "1.5707963267948966", "3.141592653589793"
    expected = {  # name: (type, parent, child, xyz, rpy)
        "base_link-base_link_inertia": ("fixed", "base_link", "base_link_inertia", "0 0 0", f"0 0 {p}"),
        "base_link-base_fixed_joint": ("fixed", "base_link", "base", "0 0 0", f"0 0 {p}"),
        "wrist_3-flange": ("fixed", "wrist_3_link", "flange", "0 0 0", f"0 -{h} -{h}"),
        "flange-tool0": ("fixed", "flange", "tool0", "0 0 0", f"{h} 0 {h}"),
        "wrist_3_link-ft_frame": ("fixed", "wrist_3_link", "ft_frame", "0 0 0", f"{p} 0 0"),
    }
    d1, a2, a3, d4, d5, d6 = generate.DH[model]
    w3 = "continuous" if model in ("ur3", "ur3e") else "revolute"
    expected.update({
        "shoulder_pan_joint": ("revolute", "base_link_inertia", "shoulder_link", f"0 0 {d1}", "0 0 0"),
        "shoulder_lift_joint": ("revolute", "shoulder_link", "upper_arm_link", "0 0 0", f"{h} 0 0"),
        "elbow_joint": ("revolute", "upper_arm_link", "forearm_link", f"{a2} 0 0", "0 0 0"),
        "wrist_1_joint": ("revolute", "forearm_link", "wrist_1_link", f"{a3} 0 {d4}", "0 0 0"),
        "wrist_2_joint": ("revolute", "wrist_1_link", "wrist_2_link", f"0 -{d5} 0", f"{h} 0 0"),
        "wrist_3_joint": (w3, "wrist_2_link", "wrist_3_link", f"0 {d6} 0", f"{h} {p} {p}"),
    })  # fmt: skip
    if set(urdf.joints) != set(expected):
        failures.append(f"{model}: joints {sorted(urdf.joints)}")
        return
    for name, (kind, parent, child, xyz, rpy) in expected.items():
        j = urdf.joints[name]
        got = (j["type"], j["parent"], j["child"], j["xyz_text"], j["rpy_text"])
        if got != (kind, parent, child, xyz, rpy):
            failures.append(f"{model}: {name} is {got}, expected {(kind, parent, child, xyz, rpy)}")
        if kind == "fixed":
            continue
        if j["axis"] != (0.0, 0.0, 1.0):
            failures.append(f"{model}: {name} axis {j['axis']}")
        limit = j["limit"] or {}
        if float(limit.get("effort", 0)) <= 0 or float(limit.get("velocity", 0)) <= 0:
            failures.append(f"{model}: {name} lacks effort/velocity")
        if kind == "continuous":
            if "lower" in limit or "upper" in limit:
                failures.append(f"{model}: continuous {name} has position limits")
            continue
        bound = "3.141592653589793" if name == "elbow_joint" else "6.283185307179586"
        if (limit.get("lower"), limit.get("upper")) != ("-" + bound, bound):
            failures.append(f"{model}: {name} limits {limit}")


def check_distance_function(failures):
    """cylinder_distance against hand-computed distances."""

    def cyl(centre, axis, radius, length):
        others = {(0, 0, 1): ((1, 0, 0), (0, 1, 0)), (1, 0, 0): ((0, 1, 0), (0, 0, 1)), (0, 1, 0): ((0, 0, 1), (1, 0, 0))}
        v, w = others[axis]
        return (centre, axis, v, w, radius, length / 2)

    cases = (  # (a, b, true distance)
        (cyl((0, 0, 0), (0, 0, 1), 0.1, 0.2), cyl((0.35, 0, 0), (0, 0, 1), 0.05, 0.4), 0.2),  # side by side
        (cyl((0, 0, 0), (0, 0, 1), 0.1, 0.2), cyl((0, 0, 0.5), (0, 0, 1), 0.3, 0.2), 0.3),  # coaxial
        (cyl((0, 0, 0), (0, 0, 1), 0.1, 0.2), cyl((0.5, 0, 0.5), (1, 0, 0), 0.1, 0.2), math.hypot(0.3, 0.3)),  # rim to rim
        (cyl((0, 0, 0), (0, 0, 1), 0.1, 0.2), cyl((0, 0.15, 0), (1, 0, 0), 0.1, 1.0), 0.0),  # crossing
    )
    for a, b, truth in cases:
        lower, upper = cylinder_distance(a, b)
        if not (lower <= truth + 1e-12 and upper >= truth - 1e-12 and upper - lower < 1e-6):
            failures.append(f"cylinder_distance gives [{lower}, {upper}] for a true distance {truth}")
        if truth == 0.0 and lower > 0:
            failures.append("cylinder_distance misses an overlap")


def main():
    rng = random.Random(20240601)
    failures = []
    report = []
    check_distance_function(failures)
    worst_fk = 0.0
    for model in generate.MODELS:
        path = os.path.join(HERE, f"{model}.urdf")
        with open(path, encoding="utf-8") as f:
            if f.read() != generate.urdf(model):
                failures.append(f"{model}: {path} differs from what generate.py writes")
        urdf = Urdf(path)
        check_structure(model, urdf, failures)

        samples = [ZERO, HOME] + [tuple(rng.uniform(-math.pi, math.pi) for _ in range(6)) for _ in range(200)]
        fk_error = max(max_abs_difference(urdf.base_to_tool0(q), dh_fk(model, q)) for q in samples)
        worst_fk = max(worst_fk, fk_error)
        if fk_error > FK_TOLERANCE:
            failures.append(f"{model}: FK differs from DH by {fk_error:.3e}")

        clearances = []
        for pose_name, q in (("zero", ZERO), ("home", HOME)):
            (distance, upper), pair = min_clearance(urdf, q)
            clearances.append(f"{pose_name} {distance * 1000:6.2f} mm (<= {upper * 1000:6.2f}; {pair[0]} / {pair[1]})")
            if distance <= 0:
                failures.append(f"{model}: {pair[0]} and {pair[1]} overlap at the {pose_name} pose")
        report.append(f"{model:6} FK-vs-DH {fk_error:.1e}  clearance: " + "; ".join(clearances))

    ur5 = Urdf(os.path.join(HERE, "ur5.urdf")).base_to_tool0((0.1, -1.2, 1.3, -0.4, 0.5, 0.6))
    t = [ur5[i][3] for i in range(3)]
    t_known = (-0.588803324, -0.241363103, 0.367353614)
    q_known = (0.755338858, 0.613576534, -0.229529671, -0.017411952)
    t_err = max(abs(a - b) for a, b in zip(t, t_known))
    q_err = max(abs(a - b) for a, b in zip(quaternion_wxyz(ur5), q_known))
    if t_err > 1e-9 or q_err > 1e-9:  # the known value has 9 decimals
        failures.append(f"ur5 known value: translation error {t_err:.2e}, rotation error {q_err:.2e}")

    ur3 = Urdf(os.path.join(HERE, "ur3.urdf")).base_to_tool0(HOME)
    ur3_t_err = max(abs(ur3[i][3] - v) for i, v in enumerate((0.0, -0.19425, 0.69415)))
    ur3_q_err = max(abs(a - b) for a, b in zip(quaternion_wxyz(ur3), (0.0, 0.0, math.sqrt(0.5), -math.sqrt(0.5))))
    if ur3_t_err > 1e-15 or ur3_q_err > 1e-15:
        failures.append(f"ur3 thesis value: translation error {ur3_t_err:.2e}, rotation error {ur3_q_err:.2e}")

    print("\n".join(report))
    print(f"max |FK(URDF base->tool0) - FK(DH)| over all models: {worst_fk:.2e} (tolerance {FK_TOLERANCE:.0e})")
    print(f"UR5 known value: translation error {t_err:.2e} m, quaternion error {q_err:.2e}")
    print(f"UR3 thesis value (home pose): translation error {ur3_t_err:.2e} m, quaternion error {ur3_q_err:.2e}")
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
