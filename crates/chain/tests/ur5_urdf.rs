//! The UR5 from an ideal URDF with the official structure against UR's DH table, the
//! matrix reference and known values.

mod common;

use chain::{Chain, ChainError};
use common::*;
use dq_core::{Quaternion, UnitDualQuaternion};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

fn ur5() -> Chain {
    Chain::from_urdf_str(&ur_urdf(UR5), None, None).unwrap()
}

fn joints() -> impl Strategy<Value = [f64; 6]> {
    prop::array::uniform6(-2.0 * PI..2.0 * PI)
}

#[test]
fn default_frames_are_base_to_tool0() {
    let arm = ur5();
    assert_eq!(
        (arm.base_link(), arm.tip_link(), arm.dof()),
        ("base", "tool0", 6)
    );
    let names: Vec<_> = arm.joints().iter().map(|j| j.name()).collect();
    assert_eq!(
        names,
        [
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
    assert!(
        arm.joints()
            .iter()
            .all(|j| !j.is_reversed() && j.axis() == [0.0, 0.0, 1.0])
    );
    let limits = arm.joints()[0].limits().unwrap();
    assert_eq!((limits.lower, limits.upper), (-2.0 * PI, 2.0 * PI));
    for link in [
        "base",
        "base_link",
        "base_link_inertia",
        "shoulder_link",
        "wrist_3_link",
        "flange",
        "tool0",
        "ft_frame",
    ] {
        assert!(arm.link_index(link).is_some(), "{link} missing");
    }
}

#[test]
fn known_value_ur5() {
    let pose = ur5().fk(&[0.1, -1.2, 1.3, -0.4, 0.5, 0.6]).unwrap();
    let t = pose.translation();
    let expected_t = [-0.588803324, -0.241363103, 0.367353614];
    for i in 0..3 {
        assert!((t[i] - expected_t[i]).abs() < 1e-9, "t[{i}] = {}", t[i]);
    }
    let r = pose.real().canonical().to_array();
    let expected_r = [0.755338858, 0.613576534, -0.229529671, -0.017411952];
    let sign = if r[0] * expected_r[0] < 0.0 {
        -1.0
    } else {
        1.0
    };
    for i in 0..4 {
        assert!(
            (sign * r[i] - expected_r[i]).abs() < 1e-9,
            "r[{i}] = {}",
            r[i]
        );
    }
}

#[test]
fn known_value_thesis_ur3_home() {
    let arm = Chain::from_urdf_str(&ur_urdf(UR3), None, None).unwrap();
    let q = [0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0];
    let t = arm.fk(&q).unwrap().translation();
    let expected = [0.0, -0.19425, 0.69415];
    for i in 0..3 {
        assert!((t[i] - expected[i]).abs() < 1e-9, "t = {t:?}");
    }
    // The thesis's TCP point (0, -0.2, 0) in the zero-pose base convention.
    let tcp = arm
        .with_tool(UnitDualQuaternion::from_rotation_translation(
            Quaternion::IDENTITY,
            [0.0, 0.0, 0.2],
        ))
        .fk(&q)
        .unwrap()
        .translation();
    let expected = [0.0, -0.39425, 0.69415];
    for i in 0..3 {
        assert!((tcp[i] - expected[i]).abs() < 1e-9, "tcp = {tcp:?}");
    }
}

#[test]
fn wrong_lengths_are_errors() {
    let arm = ur5();
    assert_eq!(
        arm.fk(&[0.0; 5]),
        Err(ChainError::JointCount {
            expected: 6,
            found: 5
        })
    );
    assert!(matches!(
        arm.fk_matrix(&[0.0; 7]),
        Err(ChainError::JointCount {
            expected: 6,
            found: 7
        })
    ));
    let mut short = vec![UnitDualQuaternion::IDENTITY; 3];
    assert!(matches!(
        arm.fk_all(&[0.0; 6], &mut short),
        Err(ChainError::BufferLength { found: 3, .. })
    ));
    assert!(matches!(
        arm.link_pose(&[0.0; 6], "gripper"),
        Err(ChainError::UnknownLink { ref link, role: "queried" }) if link == "gripper"
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn urdf_equals_dh_and_matrix(q in joints()) {
        let (urdf, dh) = (ur5(), ur_dh(UR5));
        let pose = urdf.fk(&q).unwrap();
        prop_assert!(dq_gap(pose, dh.fk(&q).unwrap()) < 1e-12);
        prop_assert!(dq_matrix_gap(pose, &urdf.fk_matrix(&q).unwrap()) < 1e-12);
        prop_assert!(dq_matrix_gap(pose, &dh.fk_matrix(&q).unwrap()) < 1e-12);
    }

    #[test]
    fn base_link_is_base_turned_by_pi(q in joints()) {
        let in_base = ur5().fk(&q).unwrap();
        let in_base_link = Chain::from_urdf_str(&ur_urdf(UR5), Some("base_link"), Some("tool0")).unwrap().fk(&q).unwrap();
        let (a, b) = (in_base.translation(), in_base_link.translation());
        prop_assert!((b[0] + a[0]).abs() < 1e-12 && (b[1] + a[1]).abs() < 1e-12 && (b[2] - a[2]).abs() < 1e-12);
        let turned = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(PI), [0.0; 3]) * in_base;
        prop_assert!(dq_gap(turned, in_base_link) < 1e-12);
    }

    #[test]
    fn every_link_frame_agrees(q in joints()) {
        let arm = ur5();
        let mut poses = vec![UnitDualQuaternion::IDENTITY; arm.links().len()];
        let mut matrices = vec![nalgebra::Matrix4::identity(); arm.links().len()];
        arm.fk_all(&q, &mut poses).unwrap();
        arm.fk_all_matrix(&q, &mut matrices).unwrap();
        for (i, link) in arm.links().iter().enumerate() {
            let by_name = arm.link_pose(&q, link.name()).unwrap();
            prop_assert!(dq_gap(by_name, poses[i]) < 1e-15, "{}", link.name());
            prop_assert!(dq_matrix_gap(poses[i], &matrices[i]) < 1e-12, "{}", link.name());
            prop_assert!(dq_matrix_gap(by_name, &arm.link_pose_matrix(&q, link.name()).unwrap()) < 1e-12);
        }
        let tool0 = arm.link_pose(&q, "tool0").unwrap();
        prop_assert!(dq_gap(tool0, arm.fk(&q).unwrap()) < 1e-15);
        // The official description's frames: ft_frame = tool0 · Rx(π); flange → tool0 =
        // rpy(π/2, 0, π/2).
        let rx_pi = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(PI), [0.0; 3]);
        prop_assert!(dq_gap(tool0 * rx_pi, arm.link_pose(&q, "ft_frame").unwrap()) < 1e-12);
        let flange_tool0 = UnitDualQuaternion::from_rotation_translation(
            Quaternion::rot_z(FRAC_PI_2) * Quaternion::rot_x(FRAC_PI_2), [0.0; 3]);
        prop_assert!(dq_gap(arm.link_pose(&q, "flange").unwrap() * flange_tool0, tool0) < 1e-12);
        // DH frame i is the URDF's link frame only up to constant rotations, but the DH
        // frames' origins lie on the joint axes: shoulder_link sits at d1 above base.
        let shoulder = arm.link_pose(&q, "shoulder_link").unwrap().translation();
        prop_assert!(shoulder[0].abs() < 1e-15 && shoulder[1].abs() < 1e-15 && (shoulder[2] - UR5[0]).abs() < 1e-15);
    }

    #[test]
    fn reversed_chain_gives_the_inverse_pose(q in joints()) {
        let forward = ur5().fk(&q).unwrap();
        let back = Chain::from_urdf_str(&ur_urdf(UR5), Some("tool0"), Some("base")).unwrap();
        prop_assert_eq!(back.dof(), 6);
        prop_assert!(back.joints().iter().all(|j| j.is_reversed()));
        // The reversed chain lists the joints tip first; the joint values keep their meaning.
        let rq: Vec<f64> = q.iter().rev().copied().collect();
        let pose = back.fk(&rq).unwrap();
        prop_assert!(dq_gap(pose, forward.inverse()) < 1e-12);
        prop_assert!(dq_matrix_gap(pose, &back.fk_matrix(&rq).unwrap()) < 1e-12);
    }

    #[test]
    fn tool_is_appended(q in joints(), t in prop::array::uniform3(-0.3..0.3f64), a in -PI..PI) {
        let tcp = UnitDualQuaternion::from_rotation_translation(
            Quaternion::from_axis_angle([0.6, 0.0, 0.8], a), t);
        let arm = ur5();
        let tool = arm.with_tool(tcp);
        prop_assert_eq!(tool.tip_link(), "tcp");
        let pose = tool.fk(&q).unwrap();
        prop_assert!(dq_gap(pose, arm.fk(&q).unwrap() * tcp) < 1e-12);
        prop_assert!(dq_matrix_gap(pose, &tool.fk_matrix(&q).unwrap()) < 1e-12);
        prop_assert!(dq_gap(pose, tool.link_pose(&q, "tcp").unwrap()) < 1e-15);
    }
}
