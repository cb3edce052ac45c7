//! What every branch of one pose shares: the rotation's columns, the wrist centre and the
//! rounding slack of the reach conditions (read by the regular and the branch-by-branch
//! solves alike).

use dq_core::{Quaternion, UnitDualQuaternion};

use crate::UrGeometry;

/// |sin(θ5/2)| or |cos(θ5/2)| below this is a wrist singularity: θ6 is then ill-conditioned
/// beyond 1e-6 rad (its error is about ε / |sin θ5|), so it is taken from the caller.
pub const WRIST_SINGULAR: f64 = 1e-10;

/// Slack, in units of the arm's size, on the two reach conditions (wrist centre outside the
/// shoulder cylinder; wrist-1 centre within the elbow's annulus). A pose's coordinates carry a
/// rounding error of a few ulp of the arm's size, so a pose that sits exactly on one of these
/// boundaries can land slightly outside it; within this slack it is solved with the merged
/// root, and its residual stays at the size of the slack (≈ 5e-14 of the reach).
pub(crate) const LENGTH_SLACK: f64 = 256.0 * f64::EPSILON;

/// What every shoulder branch of one pose shares.
#[derive(Clone, Copy)]
pub(crate) struct PoseTerms {
    pub(crate) geometry: UrGeometry,
    /// The pose's rotation and its first two columns.
    pub(crate) r: Quaternion,
    pub(crate) n: [f64; 3],
    pub(crate) o: [f64; 3],
    /// The wrist centre (frame-5 origin).
    pub(crate) p05: [f64; 3],
    /// The arm's size and the rounding slack of its reach conditions (metres).
    pub(crate) scale: f64,
    pub(crate) slack: f64,
    pub(crate) near_miss: f64,
    pub(crate) theta6_if_singular: f64,
}

impl PoseTerms {
    /// The shared terms, or `None` for a non-finite pose or hint.
    #[inline]
    pub(crate) fn new(
        geometry: &UrGeometry,
        pose: &UnitDualQuaternion,
        theta6_if_singular: f64,
        near_miss: f64,
    ) -> Option<Self> {
        let r = pose.rotation();
        let p = pose.translation();
        let coefficients = [r.w, r.x, r.y, r.z, p[0], p[1], p[2]];
        if !coefficients.iter().all(|c| c.is_finite()) || !theta6_if_singular.is_finite() {
            return None;
        }
        let g = geometry;
        // Columns x6 (n), y6 (o), z6 (a) of the rotation matrix.
        let (w, x, y, z) = (r.w, r.x, r.y, r.z);
        let n = [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y + w * z),
            2.0 * (x * z - w * y),
        ];
        let o = [
            2.0 * (x * y - w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + w * x),
        ];
        let a = [
            2.0 * (x * z + w * y),
            2.0 * (y * z - w * x),
            1.0 - 2.0 * (x * x + y * y),
        ];
        let p05 = [p[0] - g.d6 * a[0], p[1] - g.d6 * a[1], p[2] - g.d6 * a[2]];
        let scale = g.to_array().iter().map(|v| v.abs()).sum::<f64>();
        let slack = LENGTH_SLACK * (scale + p[0].abs() + p[1].abs() + p[2].abs());
        Some(Self {
            geometry: *g,
            r,
            n,
            o,
            p05,
            scale,
            slack,
            near_miss,
            theta6_if_singular,
        })
    }
}

/// `(a, b) / |(a, b)|`.
#[inline(always)]
pub(crate) fn unit2(a: f64, b: f64) -> (f64, f64) {
    let inv = 1.0 / (a * a + b * b).sqrt();
    (a * inv, b * inv)
}
