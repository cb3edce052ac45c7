//! The generic solver on arms built from published data (see `data/published_arms.rs` for
//! each source): the family it detects, and round trips on random joints.

mod common;
#[path = "data/published_arms.rs"]
mod published;

use chain::Chain;
use rand::{RngExt, SeedableRng};
use subproblem::GenericSolver;

/// Solves the poses of `samples` random configurations, checking each round trip; returns
/// how many poses had each number of solutions.
fn round_trips(chain: &Chain, solver: &GenericSolver, samples: usize, seed: u64) -> [usize; 9] {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let mut counts = [0; 9];
    for _ in 0..samples {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.1..3.1));
        let n = common::round_trip(chain, solver, &q).unwrap();
        counts[n] += 1;
    }
    counts
}

fn check(chain: &Chain, family: &str, seed: u64) {
    let solver = GenericSolver::from_chain(chain).unwrap();
    assert_eq!(solver.family().to_string(), family);
    let counts = round_trips(chain, &solver, 2000, seed);
    // Spherical wrists and three-parallel arms reach many poses in all eight ways.
    assert!(counts[8] > 0, "{family}: never eight branches: {counts:?}");
}

#[test]
fn puma_560() {
    check(
        &published::puma_560(),
        "spherical wrist (axes 4–6 meet at a point), joints 2 ∥ 3",
        1,
    );
}

#[test]
fn kuka_kr6_r900_from_urdf() {
    check(
        &published::kuka_kr6_r900(),
        "spherical wrist (axes 4–6 meet at a point), joints 2 ∥ 3",
        2,
    );
}

#[test]
fn abb_irb_6640() {
    check(
        &published::abb_irb_6640(),
        "spherical wrist (axes 4–6 meet at a point), joints 2 ∥ 3",
        3,
    );
}

#[test]
fn staubli_tx2_60() {
    check(
        &published::staubli_tx2_60(),
        "spherical wrist (axes 4–6 meet at a point), joints 2 ∥ 3",
        4,
    );
}

#[test]
fn aubo_i5_three_parallel_axes() {
    check(&published::aubo_i5(), "axes 2 ∥ 3 ∥ 4, axes 5 ∩ 6", 5);
}

/// A seven-joint arm with joint 7 held is a six-joint arm: its axes 1–3 meet (the shoulder)
/// and 5 ∩ 6, a family solved on the reversed chain.
#[test]
fn franka_panda_with_joint_7_held() {
    let panda = published::franka_panda();
    assert!(GenericSolver::from_chain(&panda).is_err(), "seven joints");
    for held in [-2.0, 0.0, 0.785, 2.5] {
        let six = panda.with_locked_joints(&[("joint_7", held)]).unwrap();
        check(
            &six,
            "spherical shoulder (axes 1–3 meet at a point), joints 5 ∩ 6",
            6,
        );
    }
}
