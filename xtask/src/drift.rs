//! Section 3 of the report: numerical drift of repeated composition. A screw motion `T` is
//! composed with itself `N` times in each representation, with and without renormalising
//! after every product, and compared with the exact k-fold screw: rotation `k·θ` about the
//! same axis line, slide `k·d` along it.

use dq_core::{Quaternion, UnitDualQuaternion};
use dqk_benches::{self as fx, Matrix3x4, QuatTrans};
use nalgebra::Matrix4;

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
}

/// Error of one result against the exact power.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftPoint {
    /// Number of factors `N`.
    pub n: u64,
    /// Frobenius norm of `R − R_exact` (≈ the rotation error in radians, times √2, for
    /// an orthogonal `R`; also counts loss of orthogonality).
    pub rotation: f64,
    /// `|t − t_exact| / |t_exact|`.
    pub translation: f64,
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

fn series<R: Representation>(
    name: &'static str,
    renormalized: bool,
    step: &ScrewStep,
    max_n: u64,
) -> DriftSeries {
    let start = UnitDualQuaternion::from_screw(dq_core::Screw::through_point(
        step.axis, step.point, step.angle, step.slide,
    ));
    let start = R::from_transform(&start);
    let marks = checkpoints(max_n);
    let mut next_mark = marks.iter().copied().peekable();
    let mut points = Vec::with_capacity(marks.len());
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
            points.push(DriftPoint {
                n: k,
                rotation: frobenius(&r, &r_exact),
                translation: norm(dt) / norm(t_exact),
            });
        }
    }
    DriftSeries {
        representation: name,
        renormalized,
        points,
    }
}

/// Every representation with and without renormalisation, up to `max_n` factors, in
/// parallel (the result does not depend on the thread count).
pub fn run(step: &ScrewStep, max_n: u64) -> Vec<DriftSeries> {
    use rayon::prelude::*;
    let jobs: Vec<(usize, bool)> = (0..4).flat_map(|r| [(r, false), (r, true)]).collect();
    jobs.par_iter()
        .map(|&(rep, renorm)| match rep {
            0 => series::<UnitDualQuaternion>("dq", renorm, step, max_n),
            1 => series::<Matrix4<f64>>("matrix4", renorm, step, max_n),
            2 => series::<Matrix3x4>("isometry3x4", renorm, step, max_n),
            _ => series::<QuatTrans>("quat_trans", renorm, step, max_n),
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
        for s in run(&STEP, 10) {
            let first = s.points[0];
            assert!(first.rotation < 1e-15 && first.translation < 1e-15, "{s:?}");
        }
    }
}
