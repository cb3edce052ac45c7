//! Shared fixtures of the chain integration tests: UR geometry, URDF text, comparisons.
#![allow(dead_code)]

pub mod random_urdf;

use chain::{Chain, DhConvention, DhJoint};
use dq_core::UnitDualQuaternion;
use nalgebra::Matrix4;
use std::f64::consts::{FRAC_PI_2, PI};

/// UR's published DH parameters (Universal Robots' "DH parameters for calculations of
/// kinematics and dynamics"): name, d1, a2, a3, d4, d5, d6.
pub const UR_MODELS: [(&str, [f64; 6]); 9] = [
    (
        "ur3",
        [0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819],
    ),
    (
        "ur5",
        [0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823],
    ),
    ("ur10", [0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922]),
    (
        "ur3e",
        [0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921],
    ),
    ("ur5e", [0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996]),
    (
        "ur10e",
        [0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655],
    ),
    ("ur16e", [0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655]),
    ("ur20", [0.2363, -0.862, -0.7287, 0.201, 0.1593, 0.1543]),
    ("ur30", [0.2363, -0.637, -0.5037, 0.201, 0.1593, 0.1543]),
];

pub const UR5: [f64; 6] = UR_MODELS[1].1;
pub const UR3: [f64; 6] = UR_MODELS[0].1;

/// The standard-DH chain of a UR arm: frame 0 = `base`, frame 6 = `tool0`.
pub fn ur_dh(p: [f64; 6]) -> Chain {
    let [d1, a2, a3, d4, d5, d6] = p;
    Chain::from_dh(
        DhConvention::Standard,
        &[
            DhJoint::revolute(d1, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(0.0, a2, 0.0, 0.0),
            DhJoint::revolute(0.0, a3, 0.0, 0.0),
            DhJoint::revolute(d4, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(d5, 0.0, -FRAC_PI_2, 0.0),
            DhJoint::revolute(d6, 0.0, 0.0, 0.0),
        ],
    )
    .unwrap()
}

/// A URDF with the structure of the official UR description and ideal geometry (angles
/// written with full f64 digits).
pub fn ur_urdf(p: [f64; 6]) -> String {
    let [d1, a2, a3, d4, d5, d6] = p;
    let (h, pi) = (FRAC_PI_2, PI);
    let joint = |name: &str, kind: &str, parent: &str, child: &str, xyz: String, rpy: String| {
        let extra = if kind == "fixed" {
            String::new()
        } else {
            r#"<axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14"/>"#
                .to_owned()
        };
        format!(
            r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="{xyz}" rpy="{rpy}"/>{extra}</joint>
"#
        )
    };
    let mut s = String::from("<?xml version=\"1.0\"?>\n<robot name=\"ur\">\n");
    for link in [
        "base_link",
        "base_link_inertia",
        "shoulder_link",
        "upper_arm_link",
        "forearm_link",
        "wrist_1_link",
        "wrist_2_link",
        "wrist_3_link",
        "flange",
        "tool0",
        "ft_frame",
        "base",
    ] {
        s += &format!("<link name=\"{link}\"/>\n");
    }
    s += &joint(
        "base_link-base_link_inertia",
        "fixed",
        "base_link",
        "base_link_inertia",
        "0 0 0".into(),
        format!("0 0 {pi}"),
    );
    s += &joint(
        "shoulder_pan_joint",
        "revolute",
        "base_link_inertia",
        "shoulder_link",
        format!("0 0 {d1}"),
        "0 0 0".into(),
    );
    s += &joint(
        "shoulder_lift_joint",
        "revolute",
        "shoulder_link",
        "upper_arm_link",
        "0 0 0".into(),
        format!("{h} 0 0"),
    );
    s += &joint(
        "elbow_joint",
        "revolute",
        "upper_arm_link",
        "forearm_link",
        format!("{a2} 0 0"),
        "0 0 0".into(),
    );
    s += &joint(
        "wrist_1_joint",
        "revolute",
        "forearm_link",
        "wrist_1_link",
        format!("{a3} 0 {d4}"),
        "0 0 0".into(),
    );
    s += &joint(
        "wrist_2_joint",
        "revolute",
        "wrist_1_link",
        "wrist_2_link",
        format!("0 {} 0", -d5),
        format!("{h} 0 0"),
    );
    s += &joint(
        "wrist_3_joint",
        "revolute",
        "wrist_2_link",
        "wrist_3_link",
        format!("0 {d6} 0"),
        format!("{h} {pi} {pi}"),
    );
    s += &joint(
        "wrist_3-flange",
        "fixed",
        "wrist_3_link",
        "flange",
        "0 0 0".into(),
        format!("0 {} {}", -h, -h),
    );
    s += &joint(
        "flange-tool0",
        "fixed",
        "flange",
        "tool0",
        "0 0 0".into(),
        format!("{h} 0 {h}"),
    );
    s += &joint(
        "tool0-ft_frame",
        "fixed",
        "tool0",
        "ft_frame",
        "0 0 0".into(),
        format!("{pi} 0 0"),
    );
    s += &joint(
        "base_link-base_fixed_joint",
        "fixed",
        "base_link",
        "base",
        "0 0 0".into(),
        format!("0 0 {pi}"),
    );
    s += "</robot>\n";
    s
}

/// The largest entry difference between a dual-quaternion pose and a 4×4 matrix, after
/// converting the pose with nalgebra.
pub fn dq_matrix_gap(t: UnitDualQuaternion, m: &Matrix4<f64>) -> f64 {
    let r = t.real();
    let rot =
        nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(r.w, r.x, r.y, r.z))
            .to_rotation_matrix();
    let p = t.translation();
    let mut gap: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            gap = gap.max((rot[(i, j)] - m[(i, j)]).abs());
        }
        gap = gap.max((p[i] - m[(i, 3)]).abs());
    }
    for j in 0..4 {
        let expected = if j == 3 { 1.0 } else { 0.0 };
        gap = gap.max((m[(3, j)] - expected).abs());
    }
    gap
}

/// The largest coefficient difference between two poses, up to the q/−q sign.
pub fn dq_gap(a: UnitDualQuaternion, b: UnitDualQuaternion) -> f64 {
    let x = [a.real().to_array(), a.dual().to_array()];
    let y = [b.real().to_array(), b.dual().to_array()];
    let gap = |sign: f64| {
        x.iter()
            .flatten()
            .zip(y.iter().flatten())
            .map(|(u, v)| (u - sign * v).abs())
            .fold(0.0, f64::max)
    };
    gap(1.0).min(gap(-1.0))
}

/// A 7-DOF anthropomorphic arm (spherical shoulder and wrist, iiwa-like proportions).
pub fn seven_dof() -> Chain {
    let h = std::f64::consts::FRAC_PI_2;
    let limits = [2.96, 2.09, 2.96, 2.09, 2.96, 2.09, 3.05];
    let rows = [
        (0.34, -h),
        (0.0, h),
        (0.40, h),
        (0.0, -h),
        (0.40, -h),
        (0.0, h),
        (0.126, 0.0),
    ];
    let rows: Vec<DhJoint> = rows
        .iter()
        .zip(limits)
        .map(|(&(d, alpha), l)| DhJoint::revolute(d, 0.0, alpha, 0.0).with_limits(-l, l))
        .collect();
    Chain::from_dh(DhConvention::Standard, &rows).unwrap()
}
