//! Runs one subproblem on seeded random instances, for counting its instructions with
//! callgrind (the count is the same on any machine; time is not):
//!
//! ```text
//! cargo build --release -p dqk-subproblem --example subproblem_cost
//! valgrind --tool=callgrind target/release/examples/subproblem_cost sp5 1000
//! valgrind --tool=callgrind target/release/examples/subproblem_cost sp5 2000
//! ```
//!
//! The difference of the two totals over 1000 is the cost of one call (instance generation
//! included, which is small next to it; `none` measures that part alone).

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

/// One call of the named subproblem on an instance built from random angles (so that it has
/// solutions); returns a number that depends on the answer, so that nothing is optimised away.
fn run(name: &str, rng: &mut Pcg64) -> f64 {
    let (p1, p2, k1, k2) = (point(rng), point(rng), unit(rng), unit(rng));
    let (t1, t2) = (angle(rng), angle(rng));
    let first = |s: Option<f64>| s.unwrap_or(0.0);
    match name {
        "sp1" => first(sp1(p1, rotate(k1, t1, p1), k1).ok().and_then(|s| s.first())),
        "sp2" => {
            let q = rotate(k2, -t2, rotate(k1, t1, p1));
            sp2(p1, q, k1, k2).map_or(0.0, |s| s.len() as f64)
        }
        "sp3" => {
            let d = norm(sub(rotate(k1, t1, p1), p2));
            sp3(p1, p2, k1, d).map_or(0.0, |s| s.len() as f64)
        }
        "sp4" => {
            let d = dot(p2, rotate(k1, t1, p1));
            sp4(p2, p1, k1, d).map_or(0.0, |s| s.len() as f64)
        }
        "sp5" => {
            let (p3, k3, t3) = (point(rng), unit(rng), angle(rng));
            let y = add(p2, rotate(k2, t2, p3));
            let p0 = sub(rotate(k3, t3, y), rotate(k1, t1, p1));
            sp5(p0, p1, p2, p3, k1, k3, k2).map_or(0.0, |s| s.len() as f64)
        }
        "sp6" => {
            let h = [p1, p2, point(rng), point(rng)];
            let k = [k1, k2, unit(rng), unit(rng)];
            let p = [point(rng), point(rng), point(rng), point(rng)];
            let side = |i: usize, t: f64| dot(h[i], rotate(k[i], t, p[i]));
            let (d1, d2) = (side(0, t1) + side(1, t2), side(2, t1) + side(3, t2));
            sp6(h, k, p, d1, d2).map_or(0.0, |s| s.len() as f64)
        }
        _ => p1[0] + p2[1] + k1[2] + k2[0] + t1 + t2,
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "sp5".into());
    let count: usize = args.next().and_then(|n| n.parse().ok()).unwrap_or(1000);
    if !["sp1", "sp2", "sp3", "sp4", "sp5", "sp6", "none"].contains(&name.as_str()) {
        eprintln!("usage: subproblem_cost sp1|sp2|sp3|sp4|sp5|sp6|none [count]");
        std::process::exit(2);
    }
    let mut rng = Pcg64::seed_from_u64(1);
    let total: f64 = (0..count).map(|_| run(black_box(&name), &mut rng)).sum();
    println!("{name}: {count} calls, checksum {total}");
}
