//! Random DH tables, both conventions, revolute and prismatic: the dual-quaternion FK
//! against the matrix reference and against the DH formula evaluated directly with
//! nalgebra isometries.

mod common;

use chain::{Chain, DhConvention, DhJoint, JointKind};
use common::*;
use nalgebra::{Isometry3, Vector3};
use proptest::prelude::*;

fn row() -> impl Strategy<Value = DhJoint> {
    let len = -1.0..1.0f64;
    let ang = -3.2..3.2f64;
    let special = prop_oneof![
        Just(0.0),
        Just(std::f64::consts::FRAC_PI_2),
        Just(-std::f64::consts::FRAC_PI_2),
        ang.clone()
    ];
    (len.clone(), len, special, ang, any::<bool>()).prop_map(|(d, a, alpha, theta, prismatic)| {
        if prismatic {
            DhJoint::prismatic(d, a, alpha, theta)
        } else {
            DhJoint::revolute(d, a, alpha, theta)
        }
    })
}

fn table_and_joints() -> impl Strategy<Value = (Vec<DhJoint>, Vec<f64>)> {
    prop::collection::vec(row(), 0..9).prop_flat_map(|rows| {
        let n = rows.len();
        (Just(rows), prop::collection::vec(-4.0..4.0f64, n))
    })
}

fn rz(a: f64) -> Isometry3<f64> {
    Isometry3::rotation(Vector3::z() * a)
}
fn rx(a: f64) -> Isometry3<f64> {
    Isometry3::rotation(Vector3::x() * a)
}
fn tz(d: f64) -> Isometry3<f64> {
    Isometry3::translation(0.0, 0.0, d)
}
fn tx(a: f64) -> Isometry3<f64> {
    Isometry3::translation(a, 0.0, 0.0)
}

/// The DH product written straight from the textbook formulas.
fn direct(convention: DhConvention, rows: &[DhJoint], q: &[f64]) -> Isometry3<f64> {
    let mut t = Isometry3::identity();
    for (r, &qi) in rows.iter().zip(q) {
        let (theta, d) = match r.kind {
            JointKind::Prismatic => (r.theta, r.d + qi),
            _ => (r.theta + qi, r.d),
        };
        t *= match convention {
            DhConvention::Standard => rz(theta) * tz(d) * tx(r.a) * rx(r.alpha),
            DhConvention::Modified => rx(r.alpha) * tx(r.a) * rz(theta) * tz(d),
        };
    }
    t
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn dq_matrix_and_formula_agree((rows, q) in table_and_joints(), modified in any::<bool>()) {
        let convention = if modified { DhConvention::Modified } else { DhConvention::Standard };
        let arm = Chain::from_dh(convention, &rows).unwrap();
        prop_assert_eq!(arm.dof(), rows.len());
        let pose = arm.fk(&q).unwrap();
        let want = direct(convention, &rows, &q).to_homogeneous();
        prop_assert!(dq_matrix_gap(pose, &want) < 1e-12, "{:e}", dq_matrix_gap(pose, &want));
        let m = arm.fk_matrix(&q).unwrap();
        prop_assert!((m - want).abs().max() < 1e-12);
        // DH frame i is link_i.
        for i in 0..=rows.len() {
            let frame = direct(convention, &rows[..i], &q[..i]).to_homogeneous();
            let link = arm.link_pose(&q, &format!("link_{i}")).unwrap();
            prop_assert!(dq_matrix_gap(link, &frame) < 1e-12, "link_{}", i);
        }
    }
}

#[test]
fn names_and_limits() {
    let arm = Chain::from_dh(
        DhConvention::Modified,
        &[
            DhJoint::revolute(0.1, 0.0, 0.0, 0.0).with_limits(-1.0, 1.0),
            DhJoint::prismatic(0.0, 0.2, 0.3, 0.0),
        ],
    )
    .unwrap();
    let names: Vec<_> = arm
        .joints()
        .iter()
        .map(|j| (j.name(), j.child_link()))
        .collect();
    assert_eq!(names, [("joint_1", "link_1"), ("joint_2", "link_2")]);
    assert_eq!((arm.base_link(), arm.tip_link()), ("link_0", "link_2"));
    assert_eq!(arm.joints()[0].limits().unwrap().upper, 1.0);
    assert_eq!(arm.joints()[1].kind(), JointKind::Prismatic);
}

#[test]
fn bad_tables_are_errors() {
    use chain::ChainError;
    let nan = Chain::from_dh(
        DhConvention::Standard,
        &[
            DhJoint::revolute(0.0, 0.0, 0.0, 0.0),
            DhJoint::revolute(0.0, f64::NAN, 0.0, 0.0),
        ],
    );
    assert!(matches!(
        nan,
        Err(ChainError::NonFiniteDh {
            row: 1,
            field: "a",
            ..
        })
    ));
    let inf = Chain::from_dh(
        DhConvention::Modified,
        &[DhJoint::revolute(0.0, 0.0, f64::INFINITY, 0.0)],
    );
    assert!(matches!(
        inf,
        Err(ChainError::NonFiniteDh {
            row: 0,
            field: "alpha",
            ..
        })
    ));
    let limits = Chain::from_dh(
        DhConvention::Standard,
        &[DhJoint::revolute(0.0, 0.0, 0.0, 0.0).with_limits(1.0, -1.0)],
    );
    assert!(
        matches!(limits, Err(ChainError::InvalidLimits { ref joint, .. }) if joint == "joint_1")
    );
}
