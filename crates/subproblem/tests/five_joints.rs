//! Five-joint arms of a decomposable family (hobby and teaching arms): solved through a
//! virtual sixth joint held at 0; poses the arm can take round-trip, the others are refused
//! with their reason.

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use chain::{Chain, DhConvention, DhJoint};
use dq_core::{Quaternion, UnitDualQuaternion};
use proptest::prelude::*;
use subproblem::{GenericSolver, NoSolution, RESIDUAL_TOLERANCE};

/// The usual five-joint layout: base yaw, three parallel pitches, a roll whose axis meets
/// the last pitch (random lengths).
fn hobby_arm(d1: f64, a2: f64, a3: f64, d5: f64) -> Chain {
    Chain::from_dh(
        DhConvention::Standard,
        &[
            DhJoint::revolute(d1, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(0.0, a2, 0.0, 0.0),
            DhJoint::revolute(0.0, a3, 0.0, 0.0),
            DhJoint::revolute(0.0, 0.0, FRAC_PI_2, FRAC_PI_2),
            DhJoint::revolute(d5, 0.0, 0.0, 0.0),
        ],
    )
    .unwrap()
}

fn five(q: &[f64; 5]) -> [f64; 6] {
    [q[0], q[1], q[2], q[3], q[4], 0.0]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn reachable_poses_round_trip(
        d1 in 0.05..0.3f64, a2 in 0.1..0.4f64, a3 in 0.1..0.4f64, d5 in 0.02..0.2f64,
        q in prop::array::uniform5(-PI..PI),
    ) {
        let chain = hobby_arm(d1, a2, a3, d5);
        let solver = GenericSolver::from_chain(&chain).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let pose = chain.fk(&q).unwrap();
        let out = solver.solve(&pose);
        prop_assert!(!out.is_empty(), "{:?}", out.reason());
        for s in &out {
            prop_assert_eq!(s.q[5], 0.0);
            let d = chain.fk(&s.q[..5]).unwrap().distance(pose);
            prop_assert!(d.within(RESIDUAL_TOLERANCE, RESIDUAL_TOLERANCE), "{:?}", s);
        }
        let nearest = common::nearest_gap(out.iter().map(|s| &s.q), &five(&q));
        prop_assert!(nearest < 1e-8, "{q:?} not among {:?}", out.as_slice());
    }
}

/// Turning the tip about its own x axis (square to the roll axis) needs a motion the arm
/// lacks: such poses are refused with their reason, unless the turn lands on another
/// orientation the arm can take, which is then solved exactly.
#[test]
fn a_turn_the_arm_lacks_is_refused_with_its_reason() {
    use rand::{RngExt, SeedableRng};
    let chain = hobby_arm(0.1, 0.3, 0.25, 0.08);
    let solver = GenericSolver::from_chain(&chain).unwrap();
    assert!(
        subproblem::Kinematics::from_chain(&chain).is_err(),
        "five joints are not six"
    );
    let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
    let mut refused = 0;
    for _ in 0..200 {
        let q: [f64; 5] = std::array::from_fn(|_| rng.random_range(-PI..PI));
        let twist = UnitDualQuaternion::from_rotation_translation(
            Quaternion::from_axis_angle([1.0, 0.0, 0.0], rng.random_range(0.01..3.0)),
            [0.0; 3],
        );
        let off = chain.fk(&q).unwrap() * twist;
        let out = solver.solve(&off);
        if out.is_empty() {
            assert_eq!(out.reason(), Some(NoSolution::NeedsSixthJoint));
            refused += 1;
        }
        for s in &out {
            let d = chain.fk(&s.q[..5]).unwrap().distance(off);
            assert!(d.within(RESIDUAL_TOLERANCE, RESIDUAL_TOLERANCE), "{s:?}");
        }
    }
    assert!(refused > 150, "only {refused} of 200 refused");
}

#[test]
fn the_hobby_arm_is_a_spherical_wrist_with_its_virtual_joint() {
    let solver = GenericSolver::from_chain(&hobby_arm(0.1, 0.3, 0.25, 0.08)).unwrap();
    assert_eq!(
        solver.family().to_string(),
        "spherical wrist (axes 4–6 meet at a point), joints 2 ∥ 3"
    );
}
