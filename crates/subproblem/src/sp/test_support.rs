//! Random instances for the subproblems' tests: proptest strategies and seeded generators.

use super::solutions::Solutions;
use super::vector::{Vec3, norm, scale};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

/// A vector with components in [−2, 2].
pub fn point() -> impl Strategy<Value = Vec3> {
    [-2.0..2.0_f64, -2.0..2.0_f64, -2.0..2.0_f64]
}

/// A unit vector (directions from a cube, normalised; near-zero draws are rejected).
pub fn unit() -> impl Strategy<Value = Vec3> {
    [-1.0..1.0_f64, -1.0..1.0_f64, -1.0..1.0_f64]
        .prop_filter("long enough to normalise", |v| norm(*v) > 0.1)
        .prop_map(|v| scale(1.0 / norm(v), v))
}

/// An angle in (−π, π).
pub fn angle() -> impl Strategy<Value = f64> {
    -std::f64::consts::PI..std::f64::consts::PI
}

/// The distance between two angles on the circle, in [0, π].
pub fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// Checks the answer to an instance built from the `generating` angles: exact, each solution
/// within `1e-13 size` of satisfying the equation (`residual`), the generating angles among
/// them to `angle_tolerance`.
pub fn assert_exact_with_generating<const M: usize, const N: usize>(
    s: &Solutions<[f64; M], N>,
    residual: impl Fn([f64; M]) -> f64,
    size: f64,
    generating: [f64; M],
    angle_tolerance: f64,
) {
    assert!(s.is_exact());
    for &t in s.iter() {
        assert!(residual(t) <= 1e-13 * size, "{t:?} leaves {}", residual(t));
    }
    assert!(
        s.iter()
            .any(|t| (0..M).all(|j| angle_gap(t[j], generating[j]) < angle_tolerance)),
        "generating {generating:?} not among {:?}",
        s.as_slice()
    );
}

/// A seeded generator of random instances, for bulk loops too slow for proptest.
pub struct Instances(Pcg64);

impl Instances {
    /// The generator for `seed`.
    pub fn new(seed: u64) -> Self {
        Self(Pcg64::seed_from_u64(seed))
    }

    /// A vector with components in [−2, 2].
    pub fn point(&mut self) -> Vec3 {
        [0, 1, 2].map(|_| self.0.random_range(-2.0..2.0))
    }

    /// A unit vector.
    pub fn unit(&mut self) -> Vec3 {
        loop {
            let v = [0, 1, 2].map(|_| self.0.random_range(-1.0..1.0));
            if norm(v) > 0.1 {
                return scale(1.0 / norm(v), v);
            }
        }
    }
}

/// The smallest value of `f` on a grid of `n` angles over the circle and at `theta ± δ` for a
/// few small `δ`: a least-squares `theta` must do at least as well as all of them.
pub fn best_nearby_or_on_grid(f: impl Fn(f64) -> f64, theta: f64, n: usize) -> f64 {
    let grid = (0..n).map(|i| std::f64::consts::TAU * i as f64 / n as f64);
    let near = [1e-1, 1e-2, 1e-3, 1e-4, -1e-4, -1e-3, -1e-2, -1e-1].map(|d| theta + d);
    grid.chain(near).map(f).fold(f64::INFINITY, f64::min)
}

impl Instances {
    /// An angle in (−π, π).
    pub fn angle(&mut self) -> f64 {
        self.0
            .random_range(-std::f64::consts::PI..std::f64::consts::PI)
    }
}

/// Vectors that break naive formulas: zero, tiny, huge, along a coordinate axis, or random.
pub fn awkward_point() -> impl Strategy<Value = Vec3> {
    prop_oneof![
        point(),
        Just([0.0; 3]),
        point().prop_map(|v| scale(1e-14, v)),
        point().prop_map(|v| scale(1e9, v)),
        Just([0.0, 0.0, 1.0]),
        Just([1.0, 0.0, 0.0]),
    ]
}

/// Axes that are often parallel, antiparallel or equal to each other.
pub fn awkward_axis() -> impl Strategy<Value = Vec3> {
    prop_oneof![
        unit(),
        Just([0.0, 0.0, 1.0]),
        Just([0.0, 0.0, -1.0]),
        Just([1.0, 0.0, 0.0]),
    ]
}

/// An independent count of the solutions of a two-angle system, for checking that a
/// subproblem finds them all: for `n` grid angles `θ`, `branches(θ)` gives the remaining
/// condition's signed residual on each of the (at most two) branches that solve the first
/// condition, or `None` where they do not exist. Roots are sign changes along a branch
/// between neighbouring angles, and between the two branches where they end (they join
/// there). Two roots within one grid step cancel: callers skip such instances.
pub fn count_roots_on_two_branches(n: usize, branches: impl Fn(f64) -> [Option<f64>; 2]) -> usize {
    let values: Vec<_> = (0..n)
        .map(|i| branches(std::f64::consts::TAU * i as f64 / n as f64))
        .collect();
    let opposite =
        |x: Option<f64>, y: Option<f64>| matches!((x, y), (Some(x), Some(y)) if x * y < 0.0);
    let mut count = 0;
    for i in 0..n {
        let j = (i + 1) % n;
        count += (0..2)
            .filter(|&b| opposite(values[i][b], values[j][b]))
            .count();
        let (here, next) = (values[i][0].is_some(), values[j][0].is_some());
        if here != next {
            let end = if here { i } else { j };
            count += usize::from(opposite(values[end][0], values[end][1]));
        }
    }
    count
}

/// Whether two of the solutions have first angles closer than `gap` (a grid scan would not
/// tell them apart).
pub fn first_angles_closer_than<const M: usize, const N: usize>(
    s: &Solutions<[f64; M], N>,
    gap: f64,
) -> bool {
    let all = s.as_slice();
    all.iter()
        .enumerate()
        .any(|(i, x)| all[i + 1..].iter().any(|y| angle_gap(x[0], y[0]) < gap))
}
