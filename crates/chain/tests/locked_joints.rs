//! Locked joints: a chain with joints held at values against the full chain with the values
//! inserted — tip and every link pose, the matrix reference, both Jacobians, the numeric IK
//! — on random robots; and the typed refusals.

mod common;

use chain::{Chain, ChainError, DhConvention, DhJoint, NumericIk};
use common::random_urdf::*;
use common::*;
use dq_core::UnitDualQuaternion;
use proptest::prelude::*;

/// A random robot (arbitrary or axis-aligned), a value per moving joint within its limits,
/// and which moving joints to lock.
fn robot_values_and_mask() -> impl Strategy<Value = (Vec<Spec>, Vec<f64>, Vec<bool>)> {
    let specs = prop_oneof![
        prop::collection::vec(spec(), 1..9),
        prop::collection::vec(axis_aligned_spec(), 1..10),
    ];
    specs.prop_flat_map(|specs| {
        let n = specs.iter().filter(|s| s.kind != "fixed").count();
        // urdf_of writes limits of ±3 (revolute) and ±0.5 (prismatic); continuous has none.
        let values: Vec<BoxedStrategy<f64>> = specs
            .iter()
            .filter(|s| s.kind != "fixed")
            .map(|s| match s.kind {
                "revolute" => (-3.0..3.0f64).boxed(),
                "prismatic" => (-0.5..0.5f64).boxed(),
                _ => (-7.0..7.0f64).boxed(),
            })
            .collect();
        (Just(specs), values, prop::collection::vec(any::<bool>(), n))
    })
}

/// The chain's moving-joint names.
fn names(chain: &Chain) -> Vec<String> {
    chain.joints().iter().map(|j| j.name().to_owned()).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn locked_chain_equals_the_full_chain_with_the_values_inserted(
        (specs, q, mask) in robot_values_and_mask()
    ) {
        let full = Chain::from_urdf_str(&urdf_of(&specs), Some("l0"), None).unwrap();
        let locks: Vec<(String, f64)> = full
            .joints()
            .iter()
            .zip(&q)
            .zip(&mask)
            .filter(|(_, locked)| **locked)
            .map(|((j, &v), _)| (j.name().to_owned(), v))
            .collect();
        let held = full.with_locked_joints(&locks).unwrap();
        let free: Vec<f64> = q.iter().zip(&mask).filter(|(_, l)| !**l).map(|(v, _)| *v).collect();
        let free_names: Vec<String> = names(&full)
            .into_iter()
            .zip(&mask)
            .filter(|(_, l)| !**l)
            .map(|(n, _)| n)
            .collect();

        // What the chain reports.
        prop_assert_eq!(held.dof(), free.len());
        prop_assert_eq!(names(&held), free_names);
        let held_names: Vec<&str> = held.locked_joints().iter().map(|l| l.name()).collect();
        let lock_names: Vec<&str> = locks.iter().map(|(n, _)| n.as_str()).collect();
        prop_assert_eq!(held_names, lock_names);
        prop_assert_eq!((held.base_link(), held.tip_link()), (full.base_link(), full.tip_link()));
        let link_names = |c: &Chain| c.links().iter().map(|l| l.name().to_owned()).collect::<Vec<_>>();
        prop_assert_eq!(link_names(&held), link_names(&full));

        // Tip pose, fast path and matrix reference.
        let pose = full.fk(&q).unwrap();
        prop_assert!(dq_gap(held.fk(&free).unwrap(), pose) <= 1e-14,
            "fk gap {:e}", dq_gap(held.fk(&free).unwrap(), pose));
        let m = full.fk_matrix(&q).unwrap();
        prop_assert!((held.fk_matrix(&free).unwrap() - m).abs().max() <= 1e-14);

        // Every link.
        let n = full.links().len();
        let (mut a, mut b) = (vec![UnitDualQuaternion::IDENTITY; n], vec![UnitDualQuaternion::IDENTITY; n]);
        full.fk_all(&q, &mut a).unwrap();
        held.fk_all(&free, &mut b).unwrap();
        for (link, (x, y)) in full.links().iter().zip(a.iter().zip(&b)) {
            prop_assert!(dq_gap(*x, *y) <= 1e-14, "link {}", link.name());
            prop_assert!(dq_gap(held.link_pose(&free, link.name()).unwrap(), *x) <= 1e-14);
        }

        // Jacobian columns: the full chain's free columns.
        let mut jf = vec![[0.0; 6]; full.dof()];
        let mut jh = vec![[0.0; 6]; held.dof()];
        full.jacobian(&q, &mut jf).unwrap();
        held.jacobian(&free, &mut jh).unwrap();
        let free_columns: Vec<[f64; 6]> = jf.iter().zip(&mask).filter(|(_, l)| !**l).map(|(c, _)| *c).collect();
        prop_assert_eq!(free_columns.len(), jh.len());
        for (x, y) in free_columns.iter().zip(&jh) {
            for (u, v) in x.iter().zip(y) {
                prop_assert!((u - v).abs() <= 1e-13, "geometric {:?} vs {:?}", x, y);
            }
        }
        let mut pf = vec![[0.0; 8]; full.dof()];
        let mut ph = vec![[0.0; 8]; held.dof()];
        let xf = full.pose_jacobian(&q, &mut pf).unwrap();
        let xh = held.pose_jacobian(&free, &mut ph).unwrap();
        // The pose Jacobian follows the sign of the pose; compare on the same sign.
        let sign = if xf.real().dot(xh.real()) < 0.0 { -1.0 } else { 1.0 };
        let free_pose: Vec<[f64; 8]> = pf.iter().zip(&mask).filter(|(_, l)| !**l).map(|(c, _)| *c).collect();
        for (x, y) in free_pose.iter().zip(&ph) {
            for (u, v) in x.iter().zip(y) {
                prop_assert!((u - sign * v).abs() <= 1e-13, "pose {:?} vs {:?}", x, y);
            }
        }
    }
}

/// The UR5 as its URDF describes it (base_link to tool0, fixed joints on the way).
fn ur5_urdf() -> Chain {
    Chain::from_urdf_str(&ur_urdf(UR5), Some("base_link"), Some("tool0")).unwrap()
}

#[test]
fn locking_in_steps_equals_locking_at_once_and_nothing_changes_nothing() {
    let arm = ur5_urdf();
    let none: [(&str, f64); 0] = [];
    assert_eq!(arm.with_locked_joints(&none).unwrap(), arm);
    let at_once = arm
        .with_locked_joints(&[("wrist_3_joint", 0.4), ("shoulder_pan_joint", -1.0)])
        .unwrap();
    let in_steps = arm
        .with_locked_joints(&[("shoulder_pan_joint", -1.0)])
        .unwrap()
        .with_locked_joints(&[("wrist_3_joint", 0.4)])
        .unwrap();
    let q = [-1.2, 1.1, 0.3, -0.6];
    assert!(dq_gap(at_once.fk(&q).unwrap(), in_steps.fk(&q).unwrap()) <= 1e-15);
    let values: Vec<(&str, f64)> = at_once
        .locked_joints()
        .iter()
        .map(|l| (l.name(), l.value()))
        .collect();
    assert_eq!(
        values,
        [("shoulder_pan_joint", -1.0), ("wrist_3_joint", 0.4)]
    );
    // A tool appended to a locked chain keeps the locks.
    let tool = at_once.with_tool(UnitDualQuaternion::IDENTITY);
    assert_eq!(tool.locked_joints(), at_once.locked_joints());
}

#[test]
fn numeric_ik_solves_the_locked_chain() {
    // A 7-joint arm with its third joint held is a 6-joint arm.
    let arm = seven_dof();
    let held = arm.with_locked_joints(&[("joint_3", 0.7)]).unwrap();
    assert_eq!(held.dof(), 6);
    let goal = [0.3, -0.8, 1.1, 0.4, -0.9, 0.2];
    let target = held.fk(&goal).unwrap();
    let mut out = [0.0; 6];
    let report = NumericIk::default()
        .solve(&held, &target, &[0.0; 6], &mut out)
        .unwrap();
    assert!(report.converged, "{report:?}");
    let mut full_q = out.to_vec();
    full_q.insert(2, 0.7);
    assert!(
        arm.fk(&full_q)
            .unwrap()
            .distance(target)
            .within(1e-10, 1e-10)
    );
}

#[test]
fn bad_locks_are_refused_with_their_reason() {
    let arm = ur5_urdf();
    let refused =
        |chain: &Chain, locks: &[(&str, f64)]| chain.with_locked_joints(locks).unwrap_err();
    let unknown = |name: &str| ChainError::UnknownJoint {
        joint: name.to_owned(),
    };
    let fixed = |name: &str| ChainError::LockFixedJoint {
        joint: name.to_owned(),
    };
    let twice = |name: &str| ChainError::LockTwice {
        joint: name.to_owned(),
    };
    let held = arm.with_locked_joints(&[("elbow_joint", 0.0)]).unwrap();
    let elbow_twice = [("elbow_joint", 0.0), ("elbow_joint", 0.1)];
    for (chain, locks, error) in [
        (
            &arm,
            &[("no_such_joint", 0.0)][..],
            unknown("no_such_joint"),
        ),
        (&arm, &[("flange-tool0", 0.0)], fixed("flange-tool0")),
        (
            &arm,
            &[("base_link-base_link_inertia", 0.0)],
            fixed("base_link-base_link_inertia"),
        ),
        (&arm, &elbow_twice, twice("elbow_joint")),
        (&held, &[("elbow_joint", 0.0)], twice("elbow_joint")),
        // Fixed joints stay known as fixed on a locked chain.
        (&held, &[("flange-tool0", 0.0)], fixed("flange-tool0")),
    ] {
        assert_eq!(refused(chain, locks), error, "{locks:?}");
    }
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let err = refused(&arm, &[("elbow_joint", bad)]);
        assert!(
            matches!(&err, ChainError::LockNotFinite { joint, .. } if joint == "elbow_joint"),
            "{err}"
        );
    }
    // The UR URDF limits are ±2π.
    let err = arm.with_locked_joints(&[("elbow_joint", 6.3)]).unwrap_err();
    assert!(
        matches!(err, ChainError::LockOutsideLimits { value, upper, .. }
            if value == 6.3 && upper == std::f64::consts::TAU),
        "{err}"
    );
    // A joint without limits may be held at any finite value.
    let dh = Chain::from_dh(
        DhConvention::Standard,
        &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)],
    )
    .unwrap();
    assert_eq!(
        dh.with_locked_joints(&[("joint_1", 100.0)]).unwrap().dof(),
        0
    );
}
