//! The instruction-count workload of the generic solver behind `Robot` (KUKA KR 6 R900,
//! a spherical wrist): `POSES` random reachable poses solved through `Robot::ik_into`
//! (`robot`), through `GenericSolver::solve_into` on the same chain (`solver`), or only
//! built (`build`), so that `valgrind --tool=callgrind` counts of `robot − build` against
//! `solver − build` give what the robot layer (mounting, tool, limits, answer list) adds.
//!
//! `cargo run --release -p dqk --example generic_ik_cost -- robot|solver|build`

use dqk::{IkSolver, Robot, Solutions};
use rand::{RngExt as _, SeedableRng as _};
use subproblem::JointSolutions;

const POSES: usize = 2_000;
const KUKA: &str = include_str!("../tests/data/kr6_r900.urdf");

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_default();
    let robot = Robot::from_urdf_str(KUKA)
        .build()
        .expect("the test URDF loads");
    let IkSolver::Generic(solver) = robot.solver() else {
        panic!("the KUKA arm has the generic solver");
    };
    let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
    let poses: Vec<_> = (0..POSES)
        .map(|_| {
            let q: Vec<f64> = (0..6).map(|_| rng.random_range(-1.5..1.5)).collect();
            robot.fk(&q).expect("six joints")
        })
        .collect();
    let mut count = 0;
    match mode.as_str() {
        "robot" => {
            let mut out = Solutions::new();
            for pose in &poses {
                robot.ik_into(pose, &mut out).expect("a rigid pose");
                count += out.len();
            }
        }
        "solver" => {
            let mut out = JointSolutions::new();
            for pose in &poses {
                solver.solve_into(pose, &[0.0; 6], &mut out);
                count += out.len();
            }
        }
        "build" => {}
        _ => {
            eprintln!("usage: generic_ik_cost robot|solver|build");
            std::process::exit(2);
        }
    }
    println!("{mode}: {count} solutions for {} poses", poses.len());
}
