//! The workload of the instruction counts: 20,000 UR5 poses from uniform random joints,
//! solved by the path named on the command line. Run it under
//! `valgrind --tool=callgrind` once with `none` (pose generation only) and once with a path;
//! the difference divided by the pose count is the path's instructions per pose.
//!
//! ```text
//! cargo build --release -p dqk-ur-analytic --example count_instructions
//! valgrind --tool=callgrind target/release/examples/count_instructions checked
//! ```

use std::hint::black_box;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use ur_analytic::{IkSolutions, UrGeometry, UrSolver, solve_dh_into};

/// Poses per run.
const POSES: usize = 20_000;

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| "checked".into());
    let solver = UrSolver::new(UrGeometry::UR5).expect("the UR5 geometry is valid");
    let mut rng = Pcg64::seed_from_u64(15);
    let poses: Vec<_> = (0..POSES)
        .map(|_| {
            let q: [f64; 6] = core::array::from_fn(|_| {
                rng.random_range(-core::f64::consts::PI..core::f64::consts::PI)
            });
            solver.fk(&q)
        })
        .collect();
    let seed = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
    let mut out = IkSolutions::new();
    let mut found = 0usize;
    for pose in &poses {
        match path.as_str() {
            "none" => {}
            "closed" => solve_dh_into(&UrGeometry::UR5, black_box(pose), 0.0, &mut out),
            "checked" => solver.solve_into(black_box(pose), &mut out),
            "nearest" => {
                found += usize::from(solver.nearest(black_box(pose), &seed, &[1.0; 6]).is_some());
            }
            other => {
                eprintln!("unknown path {other}: none, closed, checked or nearest");
                std::process::exit(2);
            }
        }
        found += black_box(&out).len();
    }
    println!("{path}: {found} solutions over {POSES} poses");
}
