//! Runs the first `N` of 1000 fixed solves, for instruction counts under callgrind: the
//! count of one solve is `(count(N) − count(0)) / N`, the setup cancelling out.
//!
//! `cargo run --release -p dqk-subproblem --example solve_instructions -- <arm> <N>` with
//! `<arm>` one of `puma-generic` (a spherical wrist), `ur5-generic`, `ur5-analytic`.

#[path = "../tests/data/published_arms.rs"]
#[allow(dead_code)]
mod published;

use std::hint::black_box;

use rand::{RngExt, SeedableRng};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (arm, n) = match args.as_slice() {
        [_, arm, n] => (arm.as_str(), n.parse::<usize>().unwrap_or(0).min(1000)),
        _ => {
            eprintln!(
                "usage: solve_instructions <puma-generic|ur5-generic|ur5-analytic> <N ≤ 1000>"
            );
            std::process::exit(2);
        }
    };
    let ur5_path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    let chain = match arm {
        "puma-generic" => published::puma_560(),
        _ => chain::Chain::from_urdf_file(ur5_path, None, None).expect("robots/ur5.urdf"),
    };
    let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
    let poses: Vec<_> = (0..1000)
        .map(|_| {
            let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.1..3.1));
            chain.fk(&q).expect("six joints")
        })
        .collect();
    let mut branches = 0;
    if arm == "ur5-analytic" {
        let solver = ur_analytic::UrSolver::from_chain(&chain).expect("a UR");
        let mut out = ur_analytic::IkSolutions::new();
        for pose in &poses[..n] {
            solver.solve_into(black_box(pose), &mut out);
            branches += black_box(&out).len();
        }
    } else {
        let solver = subproblem::GenericSolver::from_chain(&chain).expect("a family");
        let mut out = subproblem::JointSolutions::new();
        for pose in &poses[..n] {
            solver.solve_into(black_box(pose), &[0.0; 6], &mut out);
            branches += black_box(&out).len();
        }
    }
    println!("{arm}: {n} solves, {branches} branches");
}
