//! The workload of the instruction counts and of the same-run peer comparison
//! (`benches/peers/ur_analytic_ik/run.sh`): UR5 poses from uniform random joints, solved by
//! the workload named on the command line.
//!
//! ```text
//! count_instructions WORKLOAD [--poses FILE] [--write-poses FILE] [--repeat N]
//! ```
//!
//! `WORKLOAD` is `none` (the poses only), `closed` (the bare closed form, all branches, as the
//! bench `ik/ur5_all_branches`), `checked` (`UrSolver::solve_into`, as
//! `ik/ur5_all_branches_checked`) or `nearest`. Under `valgrind --tool=callgrind`, the
//! difference of a workload's count and `none`'s divided by the pose count is the workload's
//! instructions per pose. `--poses` reads poses (one per line: `x y z qw qx qy qz`, DH frames
//! base → tool0) instead of drawing 20,000; `--write-poses` writes the drawn ones;
//! `--repeat N` solves them N times and prints the mean time per pose.

use std::hint::black_box;
use std::io::{BufRead, Write};
use std::time::Instant;

use dq_core::{Quaternion, UnitDualQuaternion};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use ur_analytic::{IkSolutions, UrGeometry, UrSolver, solve_dh_into};

/// Poses drawn when no file is given.
const POSES: usize = 20_000;

fn usage(message: &str) -> ! {
    eprintln!("count_instructions: {message}");
    eprintln!(
        "usage: count_instructions none|closed|checked|nearest [--poses FILE] [--write-poses FILE] [--repeat N]"
    );
    std::process::exit(2);
}

fn read_poses(file_name: &str) -> Vec<UnitDualQuaternion> {
    let file =
        std::fs::File::open(file_name).unwrap_or_else(|e| usage(&format!("{file_name}: {e}")));
    std::io::BufReader::new(file)
        .lines()
        .enumerate()
        .map(|(n, line)| {
            let line = line.unwrap_or_else(|e| usage(&format!("{file_name}: {e}")));
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|w| {
                    w.parse()
                        .unwrap_or_else(|_| usage(&format!("{file_name}:{}: not a number", n + 1)))
                })
                .collect();
            if v.len() != 7 {
                usage(&format!(
                    "{file_name}:{}: expected x y z qw qx qy qz",
                    n + 1
                ));
            }
            let rotation = Quaternion::new(v[3], v[4], v[5], v[6]);
            UnitDualQuaternion::from_rotation_translation(rotation, [v[0], v[1], v[2]])
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(workload) = args.first().cloned() else {
        usage("no workload named");
    };
    let option = |name: &str| {
        args.iter().position(|a| a == name).map(|i| {
            args.get(i + 1)
                .cloned()
                .unwrap_or_else(|| usage(&format!("{name} needs a value")))
        })
    };
    let solver = UrSolver::new(UrGeometry::UR5).expect("the UR5 geometry is valid");
    let poses = match option("--poses") {
        Some(file) => read_poses(&file),
        None => {
            let mut rng = Pcg64::seed_from_u64(15);
            (0..POSES)
                .map(|_| {
                    let q: [f64; 6] = core::array::from_fn(|_| {
                        rng.random_range(-core::f64::consts::PI..core::f64::consts::PI)
                    });
                    solver.fk(&q)
                })
                .collect()
        }
    };
    if let Some(file) = option("--write-poses") {
        let mut out = std::io::BufWriter::new(
            std::fs::File::create(&file).unwrap_or_else(|e| usage(&format!("{file}: {e}"))),
        );
        for pose in &poses {
            let (t, r) = (pose.translation(), pose.rotation());
            writeln!(
                out,
                "{:e} {:e} {:e} {:e} {:e} {:e} {:e}",
                t[0], t[1], t[2], r.w, r.x, r.y, r.z
            )
            .unwrap_or_else(|e| usage(&format!("{file}: {e}")));
        }
    }
    let repeat: usize = option("--repeat")
        .map(|n| {
            n.parse()
                .unwrap_or_else(|_| usage("--repeat needs a whole number"))
        })
        .unwrap_or(1);
    let seed = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
    let mut out = IkSolutions::new();
    let mut found = 0usize;
    let start = Instant::now();
    for _ in 0..repeat {
        for pose in &poses {
            match workload.as_str() {
                "none" => {}
                "closed" => solve_dh_into(&UrGeometry::UR5, black_box(pose), 0.0, &mut out),
                "checked" => solver.solve_into(black_box(pose), &mut out),
                "nearest" => {
                    found +=
                        usize::from(solver.nearest(black_box(pose), &seed, &[1.0; 6]).is_some());
                }
                other => usage(&format!("unknown workload {other}")),
            }
            found += black_box(&out).len();
        }
    }
    let per_pose = start.elapsed().as_secs_f64() * 1e9 / (repeat * poses.len()) as f64;
    println!(
        "{workload}: {found} solutions over {} poses, {per_pose:.1} ns per pose",
        repeat * poses.len()
    );
}
