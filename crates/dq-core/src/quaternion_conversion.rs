//! Quaternion ↔ axis–angle and quaternion ↔ rotation matrix conversions (thesis §3.4.2).

use crate::quaternion::norm3;
use crate::{DqError, Quaternion};

impl Quaternion {
    /// The rotation as `(unit axis, angle)` with the angle in `[0, π]` (thesis eq. 3.47–3.48).
    ///
    /// `q` and `−q` give the same answer. The angle is `2·atan2(|v|, |w|)` rather than the
    /// thesis's `2·arccos(w)`, which loses half the digits near 0 and near π. For the identity
    /// (no axis defined) the axis returned is `[1, 0, 0]` with angle 0. The quaternion is
    /// assumed to be unit length (only its direction matters).
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([0.0, 0.6, 0.8], 2.5);
    /// let (axis, angle) = (-q).to_axis_angle();
    /// assert!((angle - 2.5).abs() < 1e-15);
    /// assert!((axis[1] - 0.6).abs() < 1e-15 && (axis[2] - 0.8).abs() < 1e-15);
    /// assert_eq!(Quaternion::IDENTITY.to_axis_angle(), ([1.0, 0.0, 0.0], 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn to_axis_angle(self) -> ([f64; 3], f64) {
        let q = if self.w < 0.0 { -self } else { self };
        let v = q.vector();
        let s = norm3(v);
        if s == 0.0 {
            return ([1.0, 0.0, 0.0], 0.0);
        }
        ([v[0] / s, v[1] / s, v[2] / s], 2.0 * s.atan2(q.w))
    }

    /// The rotation angle in `[0, π]` of this (unit) quaternion, the same for `q` and `−q`.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// assert!((Quaternion::rot_y(-0.3).rotation_angle() - 0.3).abs() < 1e-16);
    /// assert!((Quaternion::rot_x(1e-12).rotation_angle() - 1e-12).abs() < 1e-28);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation_angle(self) -> f64 {
        2.0 * crate::fast::atan2(norm3(self.vector()), self.w.abs())
    }

    /// The angle in `[0, π]` of the rotation taking `self` to `other` (`self* · other`), both
    /// unit quaternions; independent of their signs.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let a = Quaternion::rot_z(0.25);
    /// let b = Quaternion::rot_z(1.0);
    /// assert!((a.angle_to(b) - 0.75).abs() < 1e-15);
    /// assert!((a.angle_to(-b) - 0.75).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn angle_to(self, other: Self) -> f64 {
        (self.conjugate() * other).rotation_angle()
    }

    /// The rotation matrix (row-major, `m[row][column]`) of this unit quaternion, so that
    /// `R v` equals [`Quaternion::rotate_vector`].
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let r = Quaternion::rot_z(std::f64::consts::FRAC_PI_2).to_rotation_matrix();
    /// // The x axis maps to y: first column is (0, 1, 0).
    /// assert!(r[0][0].abs() < 1e-15 && (r[1][0] - 1.0).abs() < 1e-15 && r[2][0].abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rotation_matrix(self) -> [[f64; 3]; 3] {
        let Self { w, x, y, z } = self;
        let (xx, yy, zz) = (x * x, y * y, z * z);
        let (xy, xz, yz) = (x * y, x * z, y * z);
        let (wx, wy, wz) = (w * x, w * y, w * z);
        [
            [1.0 - 2.0 * (yy + zz), 2.0 * (xy - wz), 2.0 * (xz + wy)],
            [2.0 * (xy + wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz - wx)],
            [2.0 * (xz - wy), 2.0 * (yz + wx), 1.0 - 2.0 * (xx + yy)],
        ]
    }

    /// The unit quaternion (with `w ≥ 0`) of a rotation matrix (row-major) that is already
    /// known to be a rotation. Of the four inverse maps of the thesis (eq. 3.42–3.45) it
    /// uses the one whose divisor is largest — the largest of `1 + trace` and
    /// `1 + 2 rᵢᵢ − trace` — so the result is accurate to rounding everywhere, including
    /// rotations by (nearly) 180°. For matrices from user data use
    /// [`Quaternion::try_from_rotation_matrix`].
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([0.0, 0.6, -0.8], std::f64::consts::PI);
    /// let back = Quaternion::from_rotation_matrix(q.to_rotation_matrix());
    /// assert!(q.angle_to(back) < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_rotation_matrix(m: [[f64; 3]; 3]) -> Self {
        let [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]] = m;
        let trace = r00 + r11 + r22;
        let q = if trace >= r00 && trace >= r11 && trace >= r22 {
            // Branch (a): 4w² = 1 + trace is the largest of the four squares.
            let s = 2.0 * (1.0 + trace).max(0.0).sqrt();
            let inv = 1.0 / s;
            Self::new(
                0.25 * s,
                (r21 - r12) * inv,
                (r02 - r20) * inv,
                (r10 - r01) * inv,
            )
        } else if r00 >= r11 && r00 >= r22 {
            // Branch (b): 4x² = 1 + r00 − r11 − r22.
            let s = 2.0 * (1.0 + r00 - r11 - r22).max(0.0).sqrt();
            let inv = 1.0 / s;
            Self::new(
                (r21 - r12) * inv,
                0.25 * s,
                (r01 + r10) * inv,
                (r02 + r20) * inv,
            )
        } else if r11 >= r22 {
            // Branch (c): 4y² = 1 − r00 + r11 − r22.
            let s = 2.0 * (1.0 - r00 + r11 - r22).max(0.0).sqrt();
            let inv = 1.0 / s;
            Self::new(
                (r02 - r20) * inv,
                (r01 + r10) * inv,
                0.25 * s,
                (r12 + r21) * inv,
            )
        } else {
            // Branch (d): 4z² = 1 − r00 − r11 + r22.
            let s = 2.0 * (1.0 - r00 - r11 + r22).max(0.0).sqrt();
            let inv = 1.0 / s;
            Self::new(
                (r10 - r01) * inv,
                (r02 + r20) * inv,
                (r12 + r21) * inv,
                0.25 * s,
            )
        };
        // Rounding leaves |q| within a few ulp of 1; one division makes it unit to rounding.
        q.scale(1.0 / q.norm()).canonical()
    }

    /// Validates a rotation matrix from user data and converts it: every entry finite,
    /// `max |RᵀR − I| ≤ tolerance` and `|det R − 1| ≤ tolerance`.
    ///
    /// # Errors
    /// [`DqError::NonFinite`] (`what: "rotation matrix"`) or [`DqError::NotRotation`], which
    /// reports the orthogonality error and the determinant (−1 for a reflection).
    ///
    /// ```
    /// use dq_core::{DqError, Quaternion};
    /// let r = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    /// let q = Quaternion::try_from_rotation_matrix(r, 1e-9).unwrap();
    /// assert!(q.angle_to(Quaternion::rot_z(std::f64::consts::FRAC_PI_2)) < 1e-15);
    /// let mirror = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    /// assert!(matches!(
    ///     Quaternion::try_from_rotation_matrix(mirror, 1e-9),
    ///     Err(DqError::NotRotation { determinant, .. }) if determinant == -1.0
    /// ));
    /// ```
    pub fn try_from_rotation_matrix(m: [[f64; 3]; 3], tolerance: f64) -> Result<Self, DqError> {
        check_rotation_matrix(m, tolerance)?;
        Ok(Self::from_rotation_matrix(m))
    }
}

/// Checks that `m` is finite, orthonormal and right-handed within `tolerance`.
pub(crate) fn check_rotation_matrix(m: [[f64; 3]; 3], tolerance: f64) -> Result<(), DqError> {
    if !m.iter().flatten().all(|c| c.is_finite()) {
        return Err(DqError::NonFinite {
            what: "rotation matrix",
        });
    }
    let mut orthogonality_error: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
            let target = if i == j { 1.0 } else { 0.0 };
            orthogonality_error = orthogonality_error.max((dot - target).abs());
        }
    }
    let determinant = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let within = |e: f64| e <= tolerance; // false for a NaN tolerance
    if !within(orthogonality_error) || !within((determinant - 1.0).abs()) {
        return Err(DqError::NotRotation {
            orthogonality_error,
            determinant,
            tolerance,
        });
    }
    Ok(())
}
