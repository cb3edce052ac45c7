//! Two independent closed forms checking each other: on the nine UR models (the URDFs in
//! `robots/`), the generic solver's solution set equals `ur-analytic`'s to 1e-9 on random
//! poses.

mod common;

use rand::{RngExt, SeedableRng};
use subproblem::{Family, GenericSolver};
use ur_analytic::UrSolver;

const MODELS: [&str; 9] = [
    "ur3", "ur3e", "ur5", "ur5e", "ur10", "ur10e", "ur16e", "ur20", "ur30",
];

#[test]
fn generic_and_ur_closed_forms_agree_on_all_nine_models() {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(13);
    for name in MODELS {
        let chain = common::ur_model(name);
        let generic = GenericSolver::from_chain(&chain).unwrap();
        assert!(
            matches!(generic.family(), Family::ThreeParallel { .. }),
            "{name}: {}",
            generic.family()
        );
        let ur = UrSolver::from_chain(&chain).unwrap();
        let mut total = 0;
        for _ in 0..500 {
            let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.1..3.1));
            let pose = chain.fk(&q).unwrap();
            common::round_trip(&chain, &generic, &q).unwrap();
            let mine = generic.solve(&pose);
            let theirs = ur.solve(&pose);
            assert_eq!(
                mine.len(),
                theirs.len(),
                "{name} at {q:?}: {:?} vs {:?}",
                mine.as_slice(),
                theirs.as_slice()
            );
            for s in &theirs {
                let nearest = common::nearest_gap(mine.iter().map(|m| &m.q), &s.joints);
                assert!(
                    nearest < 1e-9,
                    "{name} at {q:?}: {:?} missing ({nearest:e})",
                    s.joints
                );
            }
            total += mine.len();
        }
        // Most random poses of a UR have all eight branches.
        assert!(
            total > 500 * 6,
            "{name}: only {total} branches over 500 poses"
        );
    }
}
