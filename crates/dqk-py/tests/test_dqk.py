"""The Python bindings against the Rust results, themselves, and ur_analytic_ik."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import dqk

REPO = pathlib.Path(__file__).resolve().parents[3]
Q = np.array([0.1, -1.2, 1.3, -0.4, 0.5, 0.6])


def random_joints(rng, n, dof=6):
    """Uniform joints in (-π, π): generic poses, almost never at a singularity."""
    return rng.uniform(-np.pi, np.pi, size=(n, dof))


def angle_gap(a, b):
    """The largest joint difference, each taken modulo 2π."""
    d = np.asarray(a) - np.asarray(b)
    return np.abs(np.arctan2(np.sin(d), np.cos(d))).max(axis=-1)


@pytest.fixture(scope="module")
def ur5():
    return dqk.Robot("ur5")


# ---- round trips and known values ---------------------------------------------------------


def test_fk_known_value(ur5):
    # The UR5's zero pose: the tool flange at x = -(0.425 + 0.39225) m.
    assert abs(ur5.fk(np.zeros(6))[0, 3] + 0.81725) < 1e-12


def test_ik_contains_the_generating_joints(ur5):
    rng = np.random.default_rng(7)
    for q in random_joints(rng, 200):
        sols = ur5.ik(ur5.fk(q))
        # Eight branches at most: the other shoulder's can be out of reach.
        assert 1 <= len(sols) <= 8
        assert angle_gap(sols.joints, q).min() < 1e-9
        assert sols.residual.max() < 1e-12
        assert sols.reason is None


def test_every_solution_reaches_the_pose(ur5):
    rng = np.random.default_rng(8)
    poses = ur5.fk(random_joints(rng, 100))
    sols = ur5.ik(poses)
    reached = ur5.fk(sols.joints)
    assert np.abs(reached - poses[sols.pose_index]).max() < 1e-9


def test_branches_are_the_eight_sign_triples(ur5):
    sols = ur5.ik(ur5.fk(Q))
    triples = {tuple(b) for b in sols.branch}
    assert len(triples) == 8 and all(abs(s) == 1 for t in triples for s in t)
    assert sols.singular.shape == (8, 3) and not sols.singular.any()


def test_ik_nearest_returns_the_seed_branch(ur5):
    rng = np.random.default_rng(9)
    for q in random_joints(rng, 50):
        best = ur5.ik_nearest(ur5.fk(q), q)
        assert len(best) == 1
        assert np.abs(best.joints[0] - q).max() < 1e-9


def test_pose_forms_agree(ur5):
    rng = np.random.default_rng(10)
    q = random_joints(rng, 30)
    m = ur5.fk(q)
    for form in ("ur", "quaternion"):
        other = ur5.fk(q, form=form)
        assert other.shape == (30, 6 if form == "ur" else 7)
        assert np.abs(other[:, :3] - m[:, :3, 3]).max() < 1e-15
        a, b = ur5.ik(m), ur5.ik(other)
        assert np.array_equal(a.count, b.count)
        assert np.abs(a.joints - b.joints).max() < 1e-9


def test_fk_equals_the_cli():
    """The dqk binary (the Rust CLI) and the bindings give the same pose."""
    cli = os.environ.get("DQK_CLI")
    if cli is None:
        cli = REPO / "target" / "debug" / "dqk"
        if not cli.exists():
            pytest.skip(f"no dqk binary at {cli} (set DQK_CLI)")
    # With DQK_CLI set (as CI does) a missing binary fails the test below.
    rng = np.random.default_rng(11)
    arm = dqk.Robot("ur10e")
    for q in random_joints(rng, 5):
        out = subprocess.run(
            [str(cli), "fk", "--robot", "ur10e", "--joints", ",".join(repr(float(x)) for x in q)],
            check=True,
            capture_output=True,
            text=True,
        )
        rust = json.loads(out.stdout)
        ours = arm.fk(q, form="quaternion")
        assert np.abs(ours[:3] - rust["translation"]).max() < 1e-15
        w = np.sign(np.dot(ours[3:], rust["rotation"]))
        assert np.abs(ours[3:] - w * np.array(rust["rotation"])).max() < 1e-15


# ---- batches equal single calls ------------------------------------------------------------


def test_batch_equals_per_pose(ur5):
    rng = np.random.default_rng(12)
    q = random_joints(rng, 64)
    poses = ur5.fk(q)
    for i in range(len(q)):
        assert np.array_equal(poses[i], ur5.fk(q[i]))
    batch = ur5.ik(poses)
    assert batch.batched and batch.count.shape == (64,)
    for i in range(len(q)):
        one = ur5.ik(poses[i])
        rows = batch.pose_index == i
        assert np.array_equal(batch.joints[rows], one.joints)
        assert np.array_equal(batch.branch[rows], one.branch)
        assert np.array_equal(batch.residual[rows], one.residual)
    nearest = ur5.ik_nearest(poses, q)
    assert np.array_equal(nearest.count, np.ones(64))
    for i in (0, 17, 63):
        assert np.array_equal(nearest.joints[i], ur5.ik_nearest(poses[i], q[i]).joints[0])


def test_lists_are_accepted(ur5):
    assert np.array_equal(ur5.fk(list(Q)), ur5.fk(Q))


# ---- errors ----------------------------------------------------------------------------


def test_unknown_robot_lists_the_built_ins():
    with pytest.raises(dqk.DqkError, match="ur5"):
        dqk.Robot("ur7")
    assert "ur5" in dqk.built_in_names()


def test_unknown_link():
    with pytest.raises(dqk.DqkError, match="tip link `nope` does not exist"):
        dqk.Robot("ur5", tip="nope")


def test_bad_urdf():
    with pytest.raises(dqk.DqkError, match="malformed URDF"):
        dqk.Robot.from_urdf_string("<robot name='x'><link name='a'/>")
    with pytest.raises(dqk.DqkError, match="cannot read"):
        dqk.Robot.from_urdf("/nonexistent/arm.urdf")


def test_non_unit_rotation(ur5):
    m = ur5.fk(Q)
    m[:3, :3] *= 1.01
    with pytest.raises(dqk.DqkError, match="pose"):
        ur5.ik(m)
    with pytest.raises(dqk.DqkError, match="pose"):
        ur5.ik([0, 0, 0.5, 2.0, 0, 0, 0])


def test_batch_error_names_the_row(ur5):
    poses = ur5.fk(np.zeros((3, 6)))
    poses[2, 0, 3] = np.nan
    with pytest.raises(dqk.DqkError, match=r"pose\[2\]"):
        ur5.ik(poses)


def test_wrong_shapes(ur5):
    with pytest.raises(dqk.DqkError, match="expected 6 values, got 5"):
        ur5.fk(Q[:5])
    with pytest.raises(dqk.DqkError, match="shape"):
        ur5.ik(np.zeros((3, 3)))
    with pytest.raises(dqk.DqkError, match="not finite"):
        ur5.fk([0, 0, np.inf, 0, 0, 0])
    with pytest.raises(dqk.DqkError, match="one seed per pose"):
        ur5.ik_nearest(ur5.fk(np.zeros((3, 6))), np.zeros((2, 6)))
    with pytest.raises(dqk.DqkError, match=r"q\[0\]: joints: expected 6 values, got 0"):
        ur5.fk(np.zeros((2, 0)))
    assert ur5.fk(np.zeros((0, 6))).shape == (0, 4, 4)
    with pytest.raises(dqk.DqkError, match="form"):
        ur5.fk(Q, form="euler")


def test_dqk_error_is_a_value_error():
    assert issubclass(dqk.DqkError, ValueError)


# ---- builder options, collision, info --------------------------------------------------


def test_locked_joint_fk_equals_the_full_arm(ur5):
    held = dqk.Robot("ur5", lock={"shoulder_pan_joint": Q[0]})
    assert held.dof == 5 and "shoulder_pan_joint" not in held.joint_names
    assert np.abs(held.fk(Q[1:]) - ur5.fk(Q)).max() < 1e-14
    assert held.info()["held"] == [("shoulder_pan_joint", Q[0])]


def test_tcp_and_mount_are_honoured(ur5):
    tcp = [0.0, 0.0, 0.1, 0.0, 0.0, 0.5]
    mount = [1.0, 2.0, 0.0, 0.0, 0.0, np.pi / 2]
    arm = dqk.Robot("ur5", tcp=tcp, mount=mount)
    expected = dqk_pose_matrix(mount) @ ur5.fk(Q) @ dqk_pose_matrix(tcp)
    assert np.abs(arm.fk(Q) - expected).max() < 1e-12
    assert arm.solver == ur5.solver
    assert angle_gap(arm.ik(arm.fk(Q)).joints, Q).min() < 1e-9


def dqk_pose_matrix(ur_pose):
    """A UR pose [x, y, z, rx, ry, rz] as a 4×4 matrix, by Rodrigues' formula."""
    r = np.asarray(ur_pose[3:], dtype=float)
    angle = np.linalg.norm(r)
    k = r / angle if angle > 0 else np.zeros(3)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx
    m[:3, 3] = ur_pose[:3]
    return m


def test_check_reports_distance(ur5):
    report = ur5.check(Q)
    assert not report.collides and report.min_distance > 0
    batch = ur5.check(np.stack([Q, Q]))
    assert [r.min_distance for r in batch] == [report.min_distance] * 2


def test_info(ur5):
    info = ur5.info()
    assert info["dof"] == 6 and info["solver"] == ur5.solver
    assert [j for j, _ in info["joints"]] == ur5.joint_names
    assert "tool0" in info["links"] and info["solver_reason"]


# ---- against ur_analytic_ik ------------------------------------------------------------

UR_ANALYTIC_MODELS = [
    "ur3", "ur3e", "ur5", "ur5e", "ur7e", "ur8long", "ur10", "ur10e",
    "ur12e", "ur15", "ur16e", "ur18", "ur20", "ur30",
]


UR_JOINTS = [
    # (name, parent, child, xyz of the origin as a function of the DH lengths, rpy)
    ("shoulder_pan_joint", "base_link", "shoulder_link", lambda p: (0, 0, p[0]), "0 0 0"),
    ("shoulder_lift_joint", "shoulder_link", "upper_arm_link", lambda p: (0, 0, 0), "1.5707963267948966 0 0"),
    ("elbow_joint", "upper_arm_link", "forearm_link", lambda p: (p[1], 0, 0), "0 0 0"),
    ("wrist_1_joint", "forearm_link", "wrist_1_link", lambda p: (p[2], 0, p[3]), "0 0 0"),
    ("wrist_2_joint", "wrist_1_link", "wrist_2_link", lambda p: (0, -p[4], 0), "1.5707963267948966 0 0"),
    ("wrist_3_joint", "wrist_2_link", "wrist_3_link", lambda p: (0, p[5], 0),
     "1.5707963267948966 3.141592653589793 3.141592653589793"),
]


def ur_urdf(lengths):
    """A kinematic-only URDF of a UR arm with DH lengths (d1, a2, a3, d4, d5, d6), base_link
    to tool0, with the frames of robots/ur*.urdf (the elbow limited to ±π as there)."""
    links = ["base_link"] + [child for _, _, child, _, _ in UR_JOINTS] + ["flange", "tool0"]
    out = ["<robot name='ur_fit'>"] + [f"<link name='{n}'/>" for n in links]
    for name, parent, child, xyz, rpy in UR_JOINTS:
        bound = np.pi if name == "elbow_joint" else 2 * np.pi
        out.append(
            f"<joint name='{name}' type='revolute'><parent link='{parent}'/>"
            f"<child link='{child}'/><origin xyz='{' '.join(map(repr, map(float, xyz(lengths))))}' rpy='{rpy}'/>"
            f"<axis xyz='0 0 1'/><limit lower='{-bound!r}' upper='{bound!r}' effort='1' velocity='1'/></joint>"
        )
    out.append("<joint name='f' type='fixed'><parent link='wrist_3_link'/><child link='flange'/>"
               "<origin xyz='0 0 0' rpy='0 -1.5707963267948966 -1.5707963267948966'/></joint>")
    out.append("<joint name='t' type='fixed'><parent link='flange'/><child link='tool0'/>"
               "<origin xyz='0 0 0' rpy='1.5707963267948966 0 1.5707963267948966'/></joint>")
    return "".join(out) + "</robot>"


def fitted_ur(theirs_model, rng):
    """A dqk robot with the DH lengths of an ur_analytic_ik model. The tool position is
    linear in the six lengths for fixed joints, so the lengths are the least-squares fit of
    its FK at random joints, the columns taken from dqk's FK of one-length URDFs."""
    unit = [dqk.Robot.from_urdf_string(ur_urdf(np.eye(6)[i]), tip="tool0") for i in range(6)]
    q = random_joints(rng, 12)
    columns = np.stack([u.fk(q)[:, :3, 3].ravel() for u in unit], axis=1)
    target = np.concatenate([theirs_model.forward_kinematics(*row)[:3, 3] for row in q])
    lengths = np.linalg.lstsq(columns, target, rcond=None)[0]
    return dqk.Robot.from_urdf_string(ur_urdf(lengths), tip="tool0")


def test_ur_urdf_reproduces_the_built_in(ur5):
    fit = dqk.Robot.from_urdf_string(
        ur_urdf([0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823]), tip="tool0"
    )
    q = random_joints(np.random.default_rng(15), 20)
    assert np.abs(fit.fk(q) - ur5.fk(q)).max() < 1e-14
    assert fit.solver == ur5.solver


@pytest.mark.parametrize("model", UR_ANALYTIC_MODELS)
def test_solution_sets_equal_ur_analytic_ik(model):
    ur_analytic_ik = pytest.importorskip("ur_analytic_ik")
    theirs_model = getattr(ur_analytic_ik, model)
    rng = np.random.default_rng(13)
    # The built-in where dqk has one; otherwise the arm fitted to ur_analytic_ik's FK.
    built_in = model in dqk.built_in_names()
    arm = dqk.Robot(model) if built_in else fitted_ur(theirs_model, rng)
    assert arm.solver == "closed-form"
    for q in random_joints(rng, 100):
        pose = arm.fk(q)
        assert np.abs(pose - theirs_model.forward_kinematics(*q)).max() < 1e-12
        ours = arm.ik(pose).joints
        theirs = np.asarray(theirs_model.inverse_kinematics(pose))
        assert 1 <= len(ours) == len(theirs) <= 8
        # Same set: every solution of one is within 1e-7 rad of one of the other's,
        # modulo 2π.
        gaps = angle_gap(ours[:, None, :], theirs[None, :, :])
        assert gaps.min(axis=1).max() < 1e-7
        assert gaps.min(axis=0).max() < 1e-7


def test_readme_example_runs(capsys):
    """The README's example, run as written."""
    text = (REPO / "crates" / "dqk-py" / "README.md").read_text()
    example = text.split("```python\n", 1)[1].split("```", 1)[0]
    exec(compile(example, "README.md", "exec"), {})
    assert capsys.readouterr().out.startswith("8 ")


def test_unknown_keyword_is_refused():
    with pytest.raises(dqk.DqkError, match="unknown keyword `tool`"):
        dqk.Robot("ur5", tool=[0, 0, 0.1, 0, 0, 0])
    with pytest.raises(dqk.DqkError, match="tcp: expected one pose"):
        dqk.Robot("ur5", tcp=np.zeros((2, 6)))


def test_from_urdf_file_equals_the_built_in(ur5):
    path = REPO / "robots" / "ur5.urdf"
    from_file = dqk.Robot.from_urdf(path)
    from_text = dqk.Robot.from_urdf_string(path.read_text())
    rng = np.random.default_rng(14)
    q = random_joints(rng, 20)
    assert np.abs(from_file.fk(q) - ur5.fk(q)).max() < 1e-14
    assert np.array_equal(from_text.fk(q), from_file.fk(q))
    short = dqk.Robot.from_urdf(path, tip="wrist_3_link")
    assert short.info()["tip"] == "wrist_3_link"


def test_numeric_solver_answers_without_branches(ur5):
    held = dqk.Robot("ur5", lock={"shoulder_pan_joint": Q[0]})
    assert held.solver != ur5.solver
    sols = held.ik_nearest(held.fk(Q[1:]), Q[1:] + 0.05)
    assert len(sols) == 1
    assert not sols.branch.any()
    assert np.abs(held.fk(sols.joints[0]) - held.fk(Q[1:])).max() < 1e-9
