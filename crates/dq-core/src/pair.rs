//! The thesis's quaternion–vector pair `(q, p)` (eq. 3.49): a rigid transform written as a
//! unit rotation quaternion `q` and a translation vector `p`, with its own inverse and product
//! formulas. [`crate::UnitDualQuaternion`] is the 8-number form of the same transform
//! (convert with [`crate::UnitDualQuaternion::from_rotation_translation`] and
//! [`crate::UnitDualQuaternion::to_rotation_translation`]); these functions exist to state the
//! thesis's formulas exactly and to cross-check the dual-quaternion algebra against them.

use crate::Quaternion;

/// The inverse of the pair `(q, p)`: `(q⁻¹, −q⁻¹ p q)` (thesis eq. 3.51), the vector part
/// evaluated as in eq. 3.52 by rotating `−p` with `q⁻¹ = q*` (`q` unit).
///
/// ```
/// use dq_core::{pair, Quaternion};
/// let q = Quaternion::rot_z(std::f64::consts::FRAC_PI_2);
/// let (qi, pi) = pair::inverse(q, [1.0, 0.0, 0.0]);
/// assert_eq!(qi, q.conjugate());
/// // Undo "turn 90° about z, then move 1 along x": move back, then turn back.
/// assert!(pi[0].abs() < 1e-15 && (pi[1] - 1.0).abs() < 1e-15 && pi[2] == 0.0);
/// ```
#[inline]
#[must_use]
pub fn inverse(q: Quaternion, p: [f64; 3]) -> (Quaternion, [f64; 3]) {
    let q_inv = q.conjugate();
    (q_inv, q_inv.rotate_vector([-p[0], -p[1], -p[2]]))
}

/// The product of pairs `(q₁, p₁)(q₂, p₂) = (q₁ q₂, q₁ p₂ q₁⁻¹ + p₁)` (thesis eq. 3.53–3.54):
/// the second transform expressed in the frame of the first (`q₁` unit).
///
/// ```
/// use dq_core::{pair, Quaternion};
/// let q = Quaternion::rot_z(std::f64::consts::FRAC_PI_2);
/// let (q12, p12) = pair::compose((q, [1.0, 0.0, 0.0]), (q, [1.0, 0.0, 0.0]));
/// assert!(q12.angle_to(Quaternion::rot_z(std::f64::consts::PI)) < 1e-15);
/// assert!((p12[0] - 1.0).abs() < 1e-15 && (p12[1] - 1.0).abs() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn compose(
    first: (Quaternion, [f64; 3]),
    second: (Quaternion, [f64; 3]),
) -> (Quaternion, [f64; 3]) {
    let ((q1, p1), (q2, p2)) = (first, second);
    let r = q1.rotate_vector(p2);
    (q1 * q2, [r[0] + p1[0], r[1] + p1[1], r[2] + p1[2]])
}
