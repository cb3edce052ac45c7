//! Section 3 of the report: numerical drift of repeated composition. A screw motion `T` is
//! composed with itself `N` times in each representation, with and without renormalising
//! after every product, and compared with the exact k-fold screw: rotation `k·θ` about the
//! same axis line, slide `k·d` along it.

use dq_core::{Quaternion, UnitDualQuaternion};
use dqk_benches::{self as fx, Matrix3x4, QuatTrans};
use nalgebra::Matrix4;
use rand::RngExt;

/// The screw composed with itself: unit axis direction, a point on the axis, angle per
/// step (rad) and slide per step (m). These f64 values are taken as exact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScrewStep {
    /// Unit direction of the axis.
    pub axis: [f64; 3],
    /// A point of the axis line.
    pub point: [f64; 3],
    /// Rotation per step, radians.
    pub angle: f64,
    /// Translation along the axis per step, metres.
    pub slide: f64,
}

/// The screw of the report: an oblique axis 0.5 m from the origin, 0.7 rad and 1 mm per step.
pub const STEP: ScrewStep = ScrewStep {
    axis: [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0],
    point: [0.4, -0.3, 0.1],
    angle: 0.7,
    slide: 1e-3,
};

/// `2π` as an unevaluated sum `HI + LO` (the f64 `TAU` and its rounding error).
const TAU_HI: f64 = std::f64::consts::TAU;
const TAU_LO: f64 = 2.449_293_598_294_706_4e-16;

/// `k · angle` reduced into about `[−π, π]`, exact to a few units of 1e-16 for any `k`
/// below 2⁵³: the product is formed exactly (fused multiply-add gives its rounding error)
/// and 2π is subtracted in double-double arithmetic.
fn reduced_multiple(k: u64, angle: f64) -> f64 {
    let kf = k as f64;
    let hi = kf * angle;
    let lo = kf.mul_add(angle, -hi);
    let turns = (hi / TAU_HI).round();
    let t_hi = turns * TAU_HI;
    let t_lo = turns.mul_add(TAU_HI, -t_hi);
    ((hi - t_hi) - t_lo) + (lo - turns * TAU_LO)
}

/// The exact k-fold screw, as rotation matrix (row-major) and translation, evaluated to
/// rounding: `R = rot(axis, k θ)`, `t = (I − R) p + k d · axis`.
pub fn exact_power(step: &ScrewStep, k: u64) -> ([[f64; 3]; 3], [f64; 3]) {
    let angle = reduced_multiple(k, step.angle);
    let (s, c) = (0.5 * angle).sin_cos();
    let l = step.axis;
    let r = Quaternion::new(c, s * l[0], s * l[1], s * l[2]).to_rotation_matrix();
    let p = step.point;
    let slide = k as f64 * step.slide;
    let t = std::array::from_fn(|i| {
        p[i] - (r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2]) + slide * l[i]
    });
    (r, t)
}

/// A representation under test: composition, renormalisation, and its rotation and
/// translation as a user would read them (no hidden normalisation).
trait Representation: Sized {
    fn from_transform(t: &UnitDualQuaternion) -> Self;
    fn compose(&self, other: &Self) -> Self;
    fn renormalize(&self) -> Self;
    fn rotation_translation(&self) -> ([[f64; 3]; 3], [f64; 3]);
    /// How far the stored numbers are from satisfying the representation's constraints.
    fn constraint_violation(&self) -> f64;
}

/// `‖RᵀR − I‖_F` of a rotation block.
fn orthogonality_violation(r: &[[f64; 3]; 3]) -> f64 {
    let mut sum = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let g: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
            let d = g - if i == j { 1.0 } else { 0.0 };
            sum += d * d;
        }
    }
    sum.sqrt()
}

impl Representation for UnitDualQuaternion {
    fn from_transform(t: &UnitDualQuaternion) -> Self {
        *t
    }
    fn compose(&self, other: &Self) -> Self {
        fx::compose_dq(self, other)
    }
    fn renormalize(&self) -> Self {
        fx::renormalize_dq(self)
    }
    fn rotation_translation(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        (self.rotation().to_rotation_matrix(), self.translation())
    }
    fn constraint_violation(&self) -> f64 {
        let (r, d) = (self.real(), self.dual());
        (r.norm_squared() - 1.0).hypot(2.0 * r.dot(d))
    }
}

impl Representation for Matrix4<f64> {
    fn from_transform(t: &UnitDualQuaternion) -> Self {
        fx::to_matrix4(t)
    }
    fn compose(&self, other: &Self) -> Self {
        fx::compose_matrix4(self, other)
    }
    fn renormalize(&self) -> Self {
        fx::renormalize_matrix4(self)
    }
    fn rotation_translation(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        (
            std::array::from_fn(|i| std::array::from_fn(|j| self[(i, j)])),
            std::array::from_fn(|i| self[(i, 3)]),
        )
    }
    fn constraint_violation(&self) -> f64 {
        let last = (0..4)
            .map(|j| self[(3, j)] - if j == 3 { 1.0 } else { 0.0 })
            .map(|d| d * d)
            .sum::<f64>();
        orthogonality_violation(&self.rotation_translation().0).hypot(last.sqrt())
    }
}

impl Representation for Matrix3x4 {
    fn from_transform(t: &UnitDualQuaternion) -> Self {
        t.to_matrix3x4()
    }
    fn compose(&self, other: &Self) -> Self {
        fx::compose_isometry3x4(self, other)
    }
    fn renormalize(&self) -> Self {
        fx::renormalize_isometry3x4(self)
    }
    fn rotation_translation(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        (
            std::array::from_fn(|i| [self[i][0], self[i][1], self[i][2]]),
            std::array::from_fn(|i| self[i][3]),
        )
    }
    fn constraint_violation(&self) -> f64 {
        orthogonality_violation(&self.rotation_translation().0)
    }
}

impl Representation for QuatTrans {
    fn from_transform(t: &UnitDualQuaternion) -> Self {
        t.to_rotation_translation()
    }
    fn compose(&self, other: &Self) -> Self {
        fx::compose_quat_trans(self, other)
    }
    fn renormalize(&self) -> Self {
        fx::renormalize_quat_trans(self)
    }
    fn rotation_translation(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        (self.0.to_rotation_matrix(), self.1)
    }
    fn constraint_violation(&self) -> f64 {
        (self.0.norm_squared() - 1.0).abs()
    }
}

/// Error of `N`-fold products against the exact powers: medians over the screws, and the
/// worst rotation error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftPoint {
    /// Number of factors `N`.
    pub n: u64,
    /// Median Frobenius norm of `R − R_exact` (≈ √2 × the rotation error in radians for an
    /// orthogonal `R`; also counts loss of orthogonality or of unit norm).
    pub rotation: f64,
    /// Largest rotation error over the screws.
    pub rotation_max: f64,
    /// Median `|t − t_exact| / |t_exact|`.
    pub translation: f64,
    /// Median constraint violation: `√((|q_r|² − 1)² + (2 q_r·q_d)²)` for a DQ,
    /// `‖RᵀR − I‖_F` for a matrix (and the last row of a 4×4), `||q|² − 1|` for a pair.
    pub constraint: f64,
}

/// One curve: a representation with or without renormalisation.
#[derive(Clone, Debug, PartialEq)]
pub struct DriftSeries {
    /// Representation name (the bench ID suffix).
    pub representation: &'static str,
    /// Whether every product was renormalised.
    pub renormalized: bool,
    /// Errors at the checkpoints.
    pub points: Vec<DriftPoint>,
}

impl DriftSeries {
    /// Display label, e.g. `dq + renormalise`.
    pub fn label(&self) -> String {
        if self.renormalized {
            format!("{} + renormalise", self.representation)
        } else {
            self.representation.to_owned()
        }
    }
}

/// The checkpoints 1, 2, 5, 10, 20, 50, … up to `max_n` (and `max_n` itself).
pub fn checkpoints(max_n: u64) -> Vec<u64> {
    let mut out = Vec::new();
    let mut decade = 1u64;
    'outer: loop {
        for m in [1, 2, 5] {
            let n = m * decade;
            if n > max_n {
                break 'outer;
            }
            out.push(n);
        }
        decade = decade.saturating_mul(10);
    }
    if out.last() != Some(&max_n) {
        out.push(max_n);
    }
    out
}

fn frobenius(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Errors of one screw at the checkpoints: `(n, rotation, translation, constraint)`.
fn single<R: Representation>(
    renormalized: bool,
    step: &ScrewStep,
    max_n: u64,
) -> Vec<(u64, f64, f64, f64)> {
    let start = UnitDualQuaternion::from_screw(dq_core::Screw::through_point(
        step.axis, step.point, step.angle, step.slide,
    ));
    let start = R::from_transform(&start);
    let marks = checkpoints(max_n);
    let mut next_mark = marks.iter().copied().peekable();
    let mut out = Vec::with_capacity(marks.len());
    let mut acc = R::from_transform(&UnitDualQuaternion::IDENTITY);
    for k in 1..=max_n {
        acc = acc.compose(&start);
        if renormalized {
            acc = acc.renormalize();
        }
        if next_mark.next_if_eq(&k).is_some() {
            let (r, t) = acc.rotation_translation();
            let (r_exact, t_exact) = exact_power(step, k);
            let dt = [t[0] - t_exact[0], t[1] - t_exact[1], t[2] - t_exact[2]];
            let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            out.push((
                k,
                frobenius(&r, &r_exact),
                norm(dt) / norm(t_exact),
                acc.constraint_violation(),
            ));
        }
    }
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => 0.0,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// The report's screws: [`STEP`] and `count − 1` more from a fixed-seed generator (axis
/// uniform on the sphere, point in [−0.5, 0.5)³ m, angle in [0.1, 3) rad, slide in
/// [−2, 2) mm per step).
pub fn screws(count: usize, seed: u64) -> Vec<ScrewStep> {
    let mut rng = dqk_benches::rng(seed);
    let mut out = vec![STEP];
    while out.len() < count {
        let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if !(0.1..=1.0).contains(&n) {
            continue;
        }
        out.push(ScrewStep {
            axis: [v[0] / n, v[1] / n, v[2] / n],
            point: std::array::from_fn(|_| rng.random_range(-0.5..0.5)),
            angle: rng.random_range(0.1..3.0),
            slide: rng.random_range(-2e-3..2e-3),
        });
    }
    out.truncate(count.max(1));
    out
}

/// The representations compared, by bench-ID suffix.
pub const REPRESENTATIONS: [&str; 4] = ["dq", "matrix4", "isometry3x4", "quat_trans"];

/// Every representation with and without renormalisation over every screw, up to `max_n`
/// factors, in parallel (the result does not depend on the thread count).
pub fn run(steps: &[ScrewStep], max_n: u64) -> Vec<DriftSeries> {
    use rayon::prelude::*;
    let jobs: Vec<(usize, bool, usize)> = (0..REPRESENTATIONS.len())
        .flat_map(|r| [false, true].map(|b| (r, b)))
        .flat_map(|(r, b)| (0..steps.len()).map(move |s| (r, b, s)))
        .collect();
    let results: Vec<Vec<(u64, f64, f64, f64)>> = jobs
        .par_iter()
        .map(|&(rep, renorm, s)| match rep {
            0 => single::<UnitDualQuaternion>(renorm, &steps[s], max_n),
            1 => single::<Matrix4<f64>>(renorm, &steps[s], max_n),
            2 => single::<Matrix3x4>(renorm, &steps[s], max_n),
            _ => single::<QuatTrans>(renorm, &steps[s], max_n),
        })
        .collect();
    let marks = checkpoints(max_n);
    results
        .chunks(steps.len().max(1))
        .zip(jobs.chunks(steps.len().max(1)))
        .map(|(per_screw, job)| {
            let (rep, renormalized, _) = job[0];
            let column = |m: usize, f: fn(&(u64, f64, f64, f64)) -> f64| {
                per_screw
                    .iter()
                    .filter_map(|v| v.get(m).map(f))
                    .collect::<Vec<f64>>()
            };
            let points = marks
                .iter()
                .enumerate()
                .map(|(m, &n)| DriftPoint {
                    n,
                    rotation: median(column(m, |x| x.1)),
                    rotation_max: column(m, |x| x.1).into_iter().fold(0.0, f64::max),
                    translation: median(column(m, |x| x.2)),
                    constraint: median(column(m, |x| x.3)),
                })
                .collect();
            DriftSeries {
                representation: REPRESENTATIONS[rep],
                renormalized,
                points,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_reduction_matches_direct_product_for_small_k() {
        for k in [1u64, 2, 3, 8] {
            let direct = k as f64 * STEP.angle;
            let reduced = reduced_multiple(k, STEP.angle);
            let diff = (direct - reduced) / std::f64::consts::TAU;
            assert!(
                (diff - diff.round()).abs() < 1e-15,
                "k = {k}: {direct} vs {reduced}"
            );
        }
        // 10⁶ · 0.7 = 700000 exactly in reals (0.7 is not exact, but the product of the
        // stored value is formed exactly): compare with a reduction done in two halves.
        let whole = reduced_multiple(1_000_000, STEP.angle);
        let half = reduced_multiple(500_000, STEP.angle);
        let twice = 2.0 * half;
        let d = (whole - twice) / std::f64::consts::TAU;
        assert!(
            (d - d.round()).abs() * std::f64::consts::TAU < 1e-14,
            "{whole} vs {twice}"
        );
    }

    #[test]
    fn exact_power_agrees_with_screw_power_of_dq_core() {
        let t = UnitDualQuaternion::from_screw(dq_core::Screw::through_point(
            STEP.axis, STEP.point, STEP.angle, STEP.slide,
        ));
        for k in [1u64, 3, 10] {
            let (r, p) = exact_power(&STEP, k);
            let tk = t.powf(k as f64);
            let r2 = tk.rotation().to_rotation_matrix();
            let p2 = tk.translation();
            assert!(frobenius(&r, &r2) < 1e-14, "k = {k}");
            assert!(
                (0..3).all(|i| (p[i] - p2[i]).abs() < 1e-14),
                "k = {k}: {p:?} {p2:?}"
            );
        }
    }

    #[test]
    fn checkpoints_are_one_two_five() {
        assert_eq!(checkpoints(100), vec![1, 2, 5, 10, 20, 50, 100]);
        assert_eq!(checkpoints(30), vec![1, 2, 5, 10, 20, 30]);
    }

    #[test]
    fn errors_start_at_rounding_level() {
        let all = run(&screws(5, 3), 10);
        assert_eq!(all.len(), 8);
        for s in all {
            let first = s.points[0];
            assert!(
                first.rotation_max < 2e-15 && first.translation < 2e-15,
                "{s:?}"
            );
            assert!(first.constraint < 2e-15, "{s:?}");
        }
    }

    #[test]
    fn renormalising_restores_the_constraints() {
        for s in run(&screws(3, 4), 1000) {
            let last = s.points.last().unwrap();
            if s.renormalized {
                assert!(last.constraint < 1e-15, "{s:?}");
            }
        }
    }
}
