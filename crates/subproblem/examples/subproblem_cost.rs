//! Runs one subproblem on seeded random instances, for counting its instructions with
//! callgrind (the count is the same on any machine; time is not):
//!
//! ```text
//! cargo build --release -p dqk-subproblem --example subproblem_cost
//! valgrind --tool=callgrind target/release/examples/subproblem_cost sp5 1000
//! valgrind --tool=callgrind target/release/examples/subproblem_cost sp5 2000
//! ```
//!
//! The difference of the two totals over 1000 is the cost of one instance and its call; the
//! same with a third argument `build-only` is the instance's part alone.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use std::hint::black_box;
use subproblem::sp::vector::{Vec3, add, dot, norm, rotate, scale, sub};
use subproblem::sp::{sp1, sp2, sp3, sp4, sp5, sp6};

fn point(rng: &mut Pcg64) -> Vec3 {
    [0, 1, 2].map(|_| rng.random_range(-2.0..2.0))
}

fn unit(rng: &mut Pcg64) -> Vec3 {
    let v = point(rng);
    scale(1.0 / norm(v), v)
}

fn angle(rng: &mut Pcg64) -> f64 {
    rng.random_range(-3.0..3.0)
}

/// One random instance of each subproblem, built from random angles so that it has solutions.
enum Instance {
    Sp1(Vec3, Vec3, Vec3),
    Sp2(Vec3, Vec3, Vec3, Vec3),
    Sp3(Vec3, Vec3, Vec3, f64),
    Sp4(Vec3, Vec3, Vec3, f64),
    Sp5([Vec3; 4], [Vec3; 3]),
    Sp6([Vec3; 4], [Vec3; 4], [Vec3; 4], f64, f64),
}

fn instance(name: &str, rng: &mut Pcg64) -> Instance {
    let (p1, p2, k1, k2) = (point(rng), point(rng), unit(rng), unit(rng));
    let (t1, t2) = (angle(rng), angle(rng));
    match name {
        "sp1" => Instance::Sp1(p1, rotate(k1, t1, p1), k1),
        "sp2" => Instance::Sp2(p1, rotate(k2, -t2, rotate(k1, t1, p1)), k1, k2),
        "sp3" => Instance::Sp3(p1, p2, k1, norm(sub(rotate(k1, t1, p1), p2))),
        "sp4" => Instance::Sp4(p2, p1, k1, dot(p2, rotate(k1, t1, p1))),
        "sp5" => {
            let (p3, k3, t3) = (point(rng), unit(rng), angle(rng));
            let y = add(p2, rotate(k2, t2, p3));
            let p0 = sub(rotate(k3, t3, y), rotate(k1, t1, p1));
            Instance::Sp5([p0, p1, p2, p3], [k1, k3, k2])
        }
        _ => {
            let h = [p1, p2, point(rng), point(rng)];
            let k = [k1, k2, unit(rng), unit(rng)];
            let p = [point(rng), point(rng), point(rng), point(rng)];
            let side = |i: usize, t: f64| dot(h[i], rotate(k[i], t, p[i]));
            Instance::Sp6(
                h,
                k,
                p,
                side(0, t1) + side(1, t2),
                side(2, t1) + side(3, t2),
            )
        }
    }
}

/// The number of solutions (0 for an error), so that nothing is optimised away.
fn solve(instance: &Instance) -> usize {
    match *instance {
        Instance::Sp1(p1, p2, k) => sp1(p1, p2, k).map_or(0, |s| s.len()),
        Instance::Sp2(p1, p2, k1, k2) => sp2(p1, p2, k1, k2).map_or(0, |s| s.len()),
        Instance::Sp3(p1, p2, k, d) => sp3(p1, p2, k, d).map_or(0, |s| s.len()),
        Instance::Sp4(h, p, k, d) => sp4(h, p, k, d).map_or(0, |s| s.len()),
        Instance::Sp5([p0, p1, p2, p3], [k1, k2, k3]) => {
            sp5(p0, p1, p2, p3, k1, k2, k3).map_or(0, |s| s.len())
        }
        Instance::Sp6(h, k, p, d1, d2) => sp6(h, k, p, d1, d2).map_or(0, |s| s.len()),
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "sp5".into());
    let count: usize = args.next().and_then(|n| n.parse().ok()).unwrap_or(1000);
    let build_only = args.next().as_deref() == Some("build-only");
    if !["sp1", "sp2", "sp3", "sp4", "sp5", "sp6"].contains(&name.as_str()) {
        eprintln!("usage: subproblem_cost sp1|sp2|sp3|sp4|sp5|sp6 [count] [build-only]");
        std::process::exit(2);
    }
    let mut rng = Pcg64::seed_from_u64(1);
    let mut solutions = 0;
    for _ in 0..count {
        let instance = black_box(instance(&name, &mut rng));
        if !build_only {
            solutions += solve(&instance);
        }
    }
    println!("{name}: {count} instances, {solutions} solutions");
}
