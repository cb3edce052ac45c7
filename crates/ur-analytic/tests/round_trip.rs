//! Round trips over random joint vectors of all nine models: IK of FK contains the input
//! (modulo 2π), every solution reproduces the pose, and no solution is listed twice.

mod common;

use common::{Rng, closest, min_solution_gap, recovery_bound};
use proptest::prelude::*;
use ur_analytic::{UrGeometry, UrSolver, wrap_angle};

/// Joint vectors per model; every one is a full solve of up to eight branches.
const SAMPLES: usize = 100_000;

/// Pose error of the exact mode's answers, measured by the chain's own forward kinematics
/// (an independent computation). Each solution is built from about 40 rounded operations on
/// lengths below 1 m, so its FK error is a few ulp of the reach: 1e-14 leaves an order of
/// magnitude of headroom and is 10 000× tighter than the 1e-10.
const RESIDUAL: f64 = 1e-14;

/// The reported residual is a bound: the computed forward check plus what turning the
/// closed form's sine/cosine arguments into angles can add (a few ulp of π per joint, times the
/// joint's lever of at most ~4.5 m summed over the six joints on the largest model). It
/// must cover the measured error and stay far below the polish threshold (1e-13).
const REPORTED_BOUND: f64 = 5e-14;

/// The pose error of `s`'s joints by the solver's chain FK, checked against the reported
/// bound.
fn true_error_within_reported(
    solver: &UrSolver,
    pose: &dq_core::UnitDualQuaternion,
    s: &ur_analytic::IkSolution,
) -> bool {
    let d = solver.fk(&s.joints).distance(*pose);
    let error = d.rotation.max(d.translation);
    error <= RESIDUAL && error <= s.residual && s.residual <= REPORTED_BOUND
}

#[test]
fn every_model_round_trips_on_random_joints() {
    for (index, (name, geometry)) in UrGeometry::MODELS.iter().enumerate() {
        let solver = UrSolver::new(*geometry).unwrap();
        let mut rng = Rng::new(index as u64 + 1);
        let (mut worst_residual, mut worst_gap, mut total) = (0.0f64, 0.0f64, 0usize);
        for _ in 0..SAMPLES {
            let q = rng.joints();
            let pose = solver.fk(&q);
            let sols = solver.solve(&pose);
            assert!(!sols.is_empty(), "{name}: no solution for {q:?}");
            total += sols.len();
            for s in &sols {
                assert!(
                    true_error_within_reported(&solver, &pose, s),
                    "{name}: residual {:e} at {q:?}",
                    s.residual
                );
                assert!(s.joints.iter().all(|v| v.is_finite()));
                worst_residual = worst_residual.max(s.residual);
            }
            let (_, gap) = closest(&sols, &q).unwrap();
            assert!(
                gap <= recovery_bound(geometry, &q),
                "{name}: input {q:?} not recovered (gap {gap:e})"
            );
            worst_gap = worst_gap.max(gap);
            assert!(
                min_solution_gap(&sols) > 1e-6,
                "{name}: duplicate solutions at {q:?}"
            );
        }
        eprintln!(
            "{name}: {SAMPLES} poses, {:.3} solutions/pose, worst residual {worst_residual:.2e}, \
             worst recovery gap {worst_gap:.2e}",
            total as f64 / SAMPLES as f64
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The same property with shrinking, over joints beyond ±π (every UR joint spans ±2π).
    #[test]
    fn ur5e_round_trip_property(q in proptest::array::uniform6(-std::f64::consts::TAU..std::f64::consts::TAU)) {
        let solver = UrSolver::new(UrGeometry::UR5E).unwrap();
        let pose = solver.fk(&q);
        let sols = solver.solve(&pose);
        prop_assert!(sols.iter().all(|s| true_error_within_reported(&solver, &pose, s)));
        let wrapped: [f64; 6] = std::array::from_fn(|i| wrap_angle(q[i]));
        let (_, gap) = closest(&sols, &wrapped).unwrap();
        prop_assert!(gap <= recovery_bound(&UrGeometry::UR5E, &q));
    }
}
