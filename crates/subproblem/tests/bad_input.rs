//! Bad input gets a typed answer, never a panic: degenerate chains are refused with their
//! reason, bad and unreachable poses give an empty list with its reason.

mod common;

use std::f64::consts::FRAC_PI_2;

use chain::{Chain, DhConvention, DhJoint};
use dq_core::{Quaternion, UnitDualQuaternion};
use subproblem::{GenericSolver, NoSolution, NotDecomposable, RESIDUAL_TOLERANCE};

#[test]
fn all_axes_parallel_is_refused_with_what_the_axes_do() {
    let planar = Chain::from_dh(
        DhConvention::Standard,
        &[DhJoint::revolute(0.0, 0.3, 0.0, 0.0); 6],
    )
    .unwrap();
    let err = GenericSolver::from_chain(&planar).unwrap_err();
    assert_eq!(
        err,
        NotDecomposable::NoFamily {
            why: "consecutive axes 1 ∥ 2, 2 ∥ 3, 3 ∥ 4, 4 ∥ 5, 5 ∥ 6, which match no solved family"
                .into()
        }
    );
}

#[test]
fn zero_length_links_make_coincident_axes() {
    let stacked = Chain::from_dh(
        DhConvention::Standard,
        &[DhJoint::revolute(0.0, 0.0, 0.0, 0.0); 6],
    )
    .unwrap();
    assert_eq!(
        GenericSolver::from_chain(&stacked).unwrap_err(),
        NotDecomposable::CoincidentAxes {
            first: 1,
            second: 2
        }
    );
}

#[test]
fn seven_joints_and_a_general_five_joint_arm_are_refused() {
    let general = |n| {
        let rows = vec![DhJoint::revolute(0.1, 0.2, FRAC_PI_2, 0.0); n];
        GenericSolver::from_chain(&Chain::from_dh(DhConvention::Standard, &rows).unwrap())
            .unwrap_err()
    };
    assert_eq!(general(7), NotDecomposable::JointCount { dof: 7 });
    assert_eq!(general(4), NotDecomposable::JointCount { dof: 4 });
    assert_eq!(
        general(5),
        NotDecomposable::NoFamily {
            why: "five joints, and no virtual sixth axis through axis 5 completes a family".into()
        }
    );
}

#[test]
fn unreachable_poses_give_their_reason() {
    let chain = common::ur_model("ur5");
    let solver = GenericSolver::from_chain(&chain).unwrap();
    // NaN and non-unit poses cannot be built with debug assertions on (dq-core checks at
    // construction); the solver's own check of them is a unit test in the crate.
    let far = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [3.0, 0.0, 0.0]);
    let none = solver.solve(&far);
    assert!(none.is_empty());
    assert_eq!(
        none.reason(),
        Some(NoSolution::Unreachable {
            tolerance: RESIDUAL_TOLERANCE
        })
    );
    // A reachable pose after an unreachable one: the kept list is emptied and refilled.
    let mut out = none;
    let pose = chain.fk(&[0.1, -1.0, 1.0, 0.2, 0.3, 0.4]).unwrap();
    solver.solve_into(&pose, &[0.0; 6], &mut out);
    assert_eq!(out, solver.solve(&pose));
    assert!(out.reason().is_none() && !out.is_empty());
}

#[test]
fn prismatic_joint_is_named() {
    let mut rows = [DhJoint::revolute(0.1, 0.2, FRAC_PI_2, 0.0); 6];
    rows[2] = DhJoint::prismatic(0.0, 0.1, 0.0, 0.0);
    let arm = Chain::from_dh(DhConvention::Standard, &rows).unwrap();
    assert_eq!(
        GenericSolver::from_chain(&arm).unwrap_err(),
        NotDecomposable::Prismatic {
            joint: "joint_3".into()
        }
    );
}
