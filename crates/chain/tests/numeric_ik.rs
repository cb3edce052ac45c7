//! The generic numerical IK solver: convergence on the UR5 and a 7-DOF arm from random
//! seeds, joint limits, honest failure on unreachable poses, determinism, prismatic joints,
//! short chains and argument errors. Every success is re-checked with an independent FK.

mod common;

use common::seven_dof;
use std::f64::consts::{FRAC_PI_2, PI};

use chain::{
    Chain, ChainError, DhConvention, DhJoint, JointKind, NUMERIC_IK_MAX_DOF, NumericIk,
    NumericIkReport,
};
use dq_core::{Quaternion, UnitDualQuaternion};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

fn ur5_rows() -> [DhJoint; 6] {
    [
        DhJoint::revolute(0.089159, 0.0, FRAC_PI_2, 0.0),
        DhJoint::revolute(0.0, -0.425, 0.0, 0.0),
        DhJoint::revolute(0.0, -0.39225, 0.0, 0.0),
        DhJoint::revolute(0.10915, 0.0, FRAC_PI_2, 0.0),
        DhJoint::revolute(0.09465, 0.0, -FRAC_PI_2, 0.0),
        DhJoint::revolute(0.0823, 0.0, 0.0, 0.0),
    ]
}

fn ur5() -> Chain {
    Chain::from_dh(DhConvention::Standard, &ur5_rows()).unwrap()
}

/// The UR5 with the official limits: ±2π, the elbow ±π.
fn ur5_limited() -> Chain {
    let rows = ur5_rows().map(|r| r.with_limits(-2.0 * PI, 2.0 * PI));
    let mut rows = rows;
    rows[2] = rows[2].with_limits(-PI, PI);
    Chain::from_dh(DhConvention::Standard, &rows).unwrap()
}

/// Six joints, two of them prismatic (a gantry-mounted wrist-offset arm), with limits.
fn prismatic_arm() -> Chain {
    Chain::from_dh(
        DhConvention::Standard,
        &[
            DhJoint::prismatic(0.2, 0.0, -FRAC_PI_2, 0.0).with_limits(0.0, 1.0),
            DhJoint::revolute(0.0, 0.35, 0.0, 0.0).with_limits(-3.0, 3.0),
            DhJoint::prismatic(0.1, 0.0, FRAC_PI_2, FRAC_PI_2).with_limits(-0.4, 0.4),
            DhJoint::revolute(0.25, 0.0, -FRAC_PI_2, 0.0).with_limits(-3.0, 3.0),
            DhJoint::revolute(0.0, 0.0, FRAC_PI_2, 0.0).with_limits(-3.0, 3.0),
            DhJoint::revolute(0.1, 0.05, 0.0, 0.0).with_limits(-3.0, 3.0),
        ],
    )
    .unwrap()
}

/// A joint vector drawn uniformly within each joint's limits (±π without limits).
fn random_joints(chain: &Chain, rng: &mut Pcg64) -> Vec<f64> {
    chain
        .joints()
        .iter()
        .map(|j| match j.limits() {
            Some(l) => rng.random_range(l.lower..l.upper),
            None => rng.random_range(-PI..PI),
        })
        .collect()
}

fn within_limits(chain: &Chain, q: &[f64]) -> bool {
    chain
        .joints()
        .iter()
        .zip(q)
        .all(|(j, &x)| j.limits().is_none_or(|l| l.contains(x)))
}

/// Solves and checks a claimed success independently: FK of the answer within the
/// tolerances, answer within the limits, report errors equal to the recomputed ones.
fn solve_checked(
    ik: &NumericIk,
    chain: &Chain,
    target: &UnitDualQuaternion,
    initial: &[f64],
) -> (NumericIkReport, Vec<f64>) {
    let mut out = vec![f64::NAN; chain.dof()];
    let report = ik.solve(chain, target, initial, &mut out).unwrap();
    assert!(
        within_limits(chain, &out),
        "answer {out:?} outside the limits"
    );
    let dq_core::PoseDistance {
        rotation: angle,
        translation: distance,
    } = chain.fk(&out).unwrap().distance(*target);
    assert!((distance - report.position_error).abs() < 1e-15);
    assert!((angle - report.rotation_error).abs() < 1e-12);
    if report.converged {
        assert!(distance <= ik.tolerance_position && angle <= ik.tolerance_rotation);
    } else {
        assert!(distance > ik.tolerance_position || angle > ik.tolerance_rotation);
    }
    (report, out)
}

proptest! {
    // Convergence of a numerical solver is a rate, not a certainty (≈ 99.998 % on random UR5
    // poses, see examples/numeric_ik_rate.rs): these cases are drawn from a fixed seed so the
    // suite is deterministic; every answer, converged or not, is checked by `solve_checked`.
    #![proptest_config(ProptestConfig {
        rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_214),
        ..ProptestConfig::with_cases(256)
    })]

    #[test]
    fn reaches_random_ur5_poses(seed in any::<u64>(), target_seed in any::<u64>()) {
        let chain = ur5();
        let q = random_joints(&chain, &mut Pcg64::seed_from_u64(target_seed));
        let target = chain.fk(&q).unwrap();
        let ik = NumericIk { seed, ..NumericIk::default() };
        let (report, out) = solve_checked(&ik, &chain, &target, &[0.0; 6]);
        prop_assert!(report.converged, "{report:?} for q = {q:?}");
        // Joints without limits come back wrapped into (−π, π].
        prop_assert!(out.iter().all(|x| -PI < *x && *x <= PI));
    }

    #[test]
    fn reaches_random_seven_dof_poses_within_limits(seed in any::<u64>(), target_seed in any::<u64>()) {
        let chain = seven_dof();
        let mut rng = Pcg64::seed_from_u64(target_seed);
        let q = random_joints(&chain, &mut rng);
        let initial = random_joints(&chain, &mut rng);
        let target = chain.fk(&q).unwrap();
        let ik = NumericIk { seed, ..NumericIk::default() };
        let (report, _) = solve_checked(&ik, &chain, &target, &initial);
        prop_assert!(report.converged, "{report:?} for q = {q:?}");
    }

    #[test]
    fn limited_ur5_answers_stay_within_limits(seed in any::<u64>(), target_seed in any::<u64>()) {
        let chain = ur5_limited();
        let mut rng = Pcg64::seed_from_u64(target_seed);
        let q = random_joints(&chain, &mut rng);
        let initial = random_joints(&chain, &mut rng);
        let target = chain.fk(&q).unwrap();
        let ik = NumericIk { seed, ..NumericIk::default() };
        let (report, _) = solve_checked(&ik, &chain, &target, &initial);
        // Within a few hundredths of a radian of a limit (the elbow folded against ±π, say)
        // the reachable region inside the limits is a sliver that projected steps from
        // random restarts may not find: there the solver must only answer honestly, which
        // `solve_checked` asserts. Away from the limits it must converge.
        let margin = chain
            .joints()
            .iter()
            .zip(&q)
            .filter_map(|(j, v)| j.limits().map(|l| (v - l.lower).min(l.upper - v)))
            .fold(f64::INFINITY, f64::min);
        if margin > 0.05 {
            prop_assert!(report.converged, "{report:?} for q = {q:?}");
        }
    }

    #[test]
    fn works_with_prismatic_joints(seed in any::<u64>(), target_seed in any::<u64>()) {
        let chain = prismatic_arm();
        let q = random_joints(&chain, &mut Pcg64::seed_from_u64(target_seed));
        let target = chain.fk(&q).unwrap();
        let ik = NumericIk { seed, ..NumericIk::default() };
        let (report, _) = solve_checked(&ik, &chain, &target, &[0.5, 0.0, 0.0, 0.0, 0.0, 0.0]);
        prop_assert!(report.converged, "{report:?} for q = {q:?}");
    }

    #[test]
    fn short_chains_solve_their_reachable_poses(seed in any::<u64>(), target_seed in any::<u64>()) {
        // Three joints (revolute, prismatic, revolute): fewer than six, so the solver uses
        // the n×n normal equations; targets are FK values, hence reachable.
        let chain = Chain::from_dh(DhConvention::Standard, &[
            DhJoint::revolute(0.3, 0.2, FRAC_PI_2, 0.0),
            DhJoint::prismatic(0.1, 0.0, -FRAC_PI_2, 0.0).with_limits(0.0, 0.8),
            DhJoint::revolute(0.0, 0.25, 0.0, 0.0),
        ]).unwrap();
        let q = random_joints(&chain, &mut Pcg64::seed_from_u64(target_seed));
        let target = chain.fk(&q).unwrap();
        let ik = NumericIk { seed, ..NumericIk::default() };
        let (report, _) = solve_checked(&ik, &chain, &target, &[0.0; 3]);
        prop_assert!(report.converged, "{report:?} for q = {q:?}");
    }
}

#[test]
fn starting_at_the_answer_takes_no_step() {
    let chain = ur5();
    let q = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
    let target = chain.fk(&q).unwrap();
    let (report, out) = solve_checked(&NumericIk::default(), &chain, &target, &q);
    assert!(report.converged);
    assert_eq!((report.iterations, report.restarts), (0, 0));
    assert_eq!(out, q);
}

#[test]
fn reaches_a_pose_next_to_the_wrist_singularity() {
    // q5 is 3.5e-5 rad from π (sin q5 ≈ 0): every attempt first settles onto the singular
    // configuration itself with errors ≈ 1e-6; the solver must still get to 1e-10
    // (found by proptest; it needs the restarts near the best vector).
    let chain = ur5();
    let q = [
        -0.13954133907220445,
        -0.18664168740774523,
        0.5361388253413635,
        -2.9884326662091807,
        3.141557111076051,
        -0.9631355107015329,
    ];
    let target = chain.fk(&q).unwrap();
    let ik = NumericIk {
        seed: 8456945008007,
        ..NumericIk::default()
    };
    let (report, _) = solve_checked(&ik, &chain, &target, &[0.0; 6]);
    assert!(report.converged, "{report:?}");
}

#[test]
fn unreachable_pose_is_reported_as_failure() {
    let chain = ur5();
    let far = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [5.0, 0.0, 0.0]);
    let ik = NumericIk {
        max_restarts: 5,
        ..NumericIk::default()
    };
    let (report, _) = solve_checked(&ik, &chain, &far, &[0.0; 6]);
    assert!(!report.converged);
    assert_eq!(report.restarts, 5);
    // The best the arm can do is to stretch toward it: reach ≈ 0.95 m, so ≥ 4 m short.
    assert!(report.position_error > 4.0, "{report:?}");
}

#[test]
fn pose_reachable_only_outside_tight_limits_is_a_failure() {
    // Shoulder pan limited to ±0.2 rad. The target has q1 = 1.5; the UR5's other shoulder
    // solution is q1 + π − 2·asin(d4/ρ) ≈ 4.2 ≡ −2.1 (ρ ≈ 0.5 m, the wrist centre's distance
    // from the base axis), so every solution of this pose lies outside the limits.
    let mut rows = ur5_rows();
    rows[0] = rows[0].with_limits(-0.2, 0.2);
    let chain = Chain::from_dh(DhConvention::Standard, &rows).unwrap();
    let target = chain.fk(&[1.5, -1.0, 1.2, -0.5, 0.8, 0.3]).unwrap();
    let ik = NumericIk {
        max_restarts: 10,
        ..NumericIk::default()
    };
    let (report, out) = solve_checked(&ik, &chain, &target, &[0.0; 6]);
    assert!(!report.converged, "{report:?} {out:?}");
    assert!((-0.2..=0.2).contains(&out[0]));
    // Widen the limit and the same pose is solved.
    rows[0] = rows[0].with_limits(-2.0, 2.0);
    let wide = Chain::from_dh(DhConvention::Standard, &rows).unwrap();
    assert!(solve_checked(&ik, &wide, &target, &[0.0; 6]).0.converged);
}

#[test]
fn single_joint_target_outside_limits_fails_at_the_limit() {
    let chain = Chain::from_dh(
        DhConvention::Standard,
        &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0).with_limits(-0.5, 0.5)],
    )
    .unwrap();
    let target = chain.fk(&[0.5]).unwrap();
    let beyond = Chain::from_dh(
        DhConvention::Standard,
        &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)],
    )
    .unwrap()
    .fk(&[1.0])
    .unwrap();
    let ik = NumericIk::default();
    assert!(solve_checked(&ik, &chain, &target, &[0.0]).0.converged);
    let (report, out) = solve_checked(&ik, &chain, &beyond, &[0.0]);
    assert!(!report.converged);
    // The closest reachable joint value is the upper limit: 0.5 rad short of the target.
    assert_eq!(out, [0.5]);
    assert!((report.rotation_error - 0.5).abs() < 1e-12);
}

#[test]
fn same_seed_same_answer_other_seed_other_path() {
    let chain = seven_dof();
    // Start at a limit-pressed vector, and take the first random target the attempt from
    // there does not reach, so that the answer depends on the restarts.
    let initial = [2.96, -2.09, 2.96, -2.09, 2.96, -2.09, 3.05];
    let settings = |seed, max_restarts| NumericIk {
        seed,
        max_iterations: 8,
        max_restarts,
        ..NumericIk::default()
    };
    let target = (0..100)
        .map(|k| {
            let q = random_joints(&chain, &mut Pcg64::seed_from_u64(k));
            chain.fk(&q).unwrap()
        })
        .find(|target| {
            !solve_checked(&settings(0, 0), &chain, target, &initial)
                .0
                .converged
        })
        .expect("a target the first attempt misses");
    let run = |seed| solve_checked(&settings(seed, 200), &chain, &target, &initial);
    let (a, qa) = run(7);
    let (b, qb) = run(7);
    assert_eq!(a, b);
    assert_eq!(qa, qb);
    assert!(a.restarts > 0, "{a:?}");
    // Another seed draws other restart vectors, so it takes another path.
    let (c, qc) = run(8);
    assert!(a.converged && c.converged, "{a:?} {c:?}");
    assert_ne!((a.iterations, &qa), (c.iterations, &qc));
}

#[test]
fn continuous_joints_are_unbounded_and_wrapped() {
    let rows = ur5_rows().map(|r| DhJoint {
        kind: JointKind::Continuous,
        ..r
    });
    let chain = Chain::from_dh(DhConvention::Standard, &rows).unwrap();
    let q = [3.0, -2.5, 2.0, 3.1, -3.1, 2.9];
    let target = chain.fk(&q).unwrap();
    // Start beyond ±π: the solver must not treat that as a limit violation.
    let (report, out) = solve_checked(&NumericIk::default(), &chain, &target, &[7.0; 6]);
    assert!(report.converged, "{report:?}");
    assert!(out.iter().all(|x| -PI < *x && *x <= PI), "{out:?}");
}

#[test]
fn non_finite_initial_values_are_replaced() {
    let chain = ur5_limited();
    let target = chain.fk(&[0.3, -1.0, 1.0, 0.2, 0.4, -0.2]).unwrap();
    let initial = [f64::NAN, f64::INFINITY, 0.0, f64::NEG_INFINITY, 0.0, 0.0];
    assert!(
        solve_checked(&NumericIk::default(), &chain, &target, &initial)
            .0
            .converged
    );
}

#[test]
fn wrong_lengths_and_too_many_joints_are_errors() {
    let chain = ur5();
    let target = chain.fk(&[0.0; 6]).unwrap();
    let ik = NumericIk::default();
    let mut out = [0.0; 6];
    let mut short = [0.0; 5];
    let count = |expected, found| Err(ChainError::JointCount { expected, found });
    assert_eq!(ik.solve(&chain, &target, &[0.0; 5], &mut out), count(6, 5));
    assert_eq!(
        ik.solve(&chain, &target, &[0.0; 6], &mut short),
        count(6, 5)
    );
    let rows = vec![DhJoint::revolute(0.0, 0.1, 0.3, 0.0); NUMERIC_IK_MAX_DOF + 1];
    let long = Chain::from_dh(DhConvention::Standard, &rows).unwrap();
    let q = vec![0.0; long.dof()];
    let mut out = q.clone();
    let target = long.fk(&q).unwrap();
    assert_eq!(
        ik.solve(&long, &target, &q, &mut out),
        count(NUMERIC_IK_MAX_DOF, NUMERIC_IK_MAX_DOF + 1)
    );
}
