//! Unit dual quaternion ↔ matrices, axis–angle + translation, and the quaternion–vector pair.

use crate::quaternion::norm3;
use crate::quaternion_conversion::check_rotation_matrix;
use crate::{DqError, Quaternion, UnitDualQuaternion};

/// The rotation block of a `[R | t]` matrix with rows of four.
#[inline]
fn rotation_block<const N: usize>(m: &[[f64; 4]; N]) -> [[f64; 3]; 3] {
    core::array::from_fn(|i| [m[i][0], m[i][1], m[i][2]])
}

impl UnitDualQuaternion {
    /// The transform "rotate by `angle` about the unit `axis`, then translate by
    /// `translation`". The axis must be unit length (use
    /// [`UnitDualQuaternion::try_from_axis_angle_translation`] for user data).
    ///
    /// ```
    /// use dq_core::UnitDualQuaternion;
    /// let t = UnitDualQuaternion::from_axis_angle_translation(
    ///     [0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2, [0.0, 0.0, 1.0]);
    /// let p = t.transform_point([1.0, 0.0, 0.0]);
    /// assert!(p[0].abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15 && p[2] == 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_axis_angle_translation(axis: [f64; 3], angle: f64, translation: [f64; 3]) -> Self {
        Self::from_rotation_translation(Quaternion::from_axis_angle(axis, angle), translation)
    }

    /// Validating form of [`UnitDualQuaternion::from_axis_angle_translation`]: the axis is
    /// normalised if its norm is within `tolerance` of 1.
    ///
    /// # Errors
    /// [`DqError::NonFinite`] (`"axis"`, `"angle"` or `"translation"`) or
    /// [`DqError::NotUnitAxis`].
    ///
    /// ```
    /// use dq_core::{DqError, UnitDualQuaternion};
    /// assert!(UnitDualQuaternion::try_from_axis_angle_translation([0.0, 0.0, 1.0001], 1.0, [0.0; 3], 1e-3).is_ok());
    /// let e = UnitDualQuaternion::try_from_axis_angle_translation([0.0, 0.0, 0.0], 1.0, [0.0; 3], 1e-3);
    /// assert!(matches!(e, Err(DqError::NotUnitAxis { norm, .. }) if norm == 0.0));
    /// ```
    pub fn try_from_axis_angle_translation(
        axis: [f64; 3],
        angle: f64,
        translation: [f64; 3],
        tolerance: f64,
    ) -> Result<Self, DqError> {
        if !axis.iter().all(|c| c.is_finite()) {
            return Err(DqError::NonFinite { what: "axis" });
        }
        if !angle.is_finite() {
            return Err(DqError::NonFinite { what: "angle" });
        }
        if !translation.iter().all(|c| c.is_finite()) {
            return Err(DqError::NonFinite {
                what: "translation",
            });
        }
        let norm = norm3(axis);
        if (norm - 1.0).abs() > tolerance || tolerance.is_nan() {
            return Err(DqError::NotUnitAxis { norm, tolerance });
        }
        let unit = [axis[0] / norm, axis[1] / norm, axis[2] / norm];
        Ok(Self::from_axis_angle_translation(unit, angle, translation))
    }

    /// The thesis's quaternion–vector pair `(q, p)` (eq. 3.49): the rotation quaternion and
    /// the translation vector of this transform.
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(0.5), [1.0, 2.0, 3.0]);
    /// let (q, p) = t.to_rotation_translation();
    /// assert_eq!(q, Quaternion::rot_z(0.5));
    /// assert!((p[1] - 2.0).abs() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rotation_translation(self) -> (Quaternion, [f64; 3]) {
        (self.rotation(), self.translation())
    }

    /// The 3×4 matrix `[R | t]`, row-major (`m[row][column]`, last column the translation).
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let m = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [1.0, 2.0, 3.0])
    ///     .to_matrix3x4();
    /// assert_eq!(m, [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0]]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_matrix3x4(self) -> [[f64; 4]; 3] {
        let r = self.rotation().to_rotation_matrix();
        let t = self.translation();
        core::array::from_fn(|i| [r[i][0], r[i][1], r[i][2], t[i]])
    }

    /// The 4×4 homogeneous matrix `[[R, t], [0, 0, 0, 1]]`, row-major.
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(0.3), [1.0, 2.0, 3.0]);
    /// let m = t.to_homogeneous();
    /// assert_eq!(m[3], [0.0, 0.0, 0.0, 1.0]);
    /// // The matrix moves points exactly as the dual quaternion does.
    /// let p = [0.5, -1.0, 2.0];
    /// let q = t.transform_point(p);
    /// for i in 0..3 {
    ///     let mp = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
    ///     assert!((mp - q[i]).abs() < 1e-15);
    /// }
    /// ```
    #[inline]
    #[must_use]
    pub fn to_homogeneous(self) -> [[f64; 4]; 4] {
        let [r0, r1, r2] = self.to_matrix3x4();
        [r0, r1, r2, [0.0, 0.0, 0.0, 1.0]]
    }

    /// The transform of a `[R | t]` matrix (row-major) already known to be rigid; the rotation
    /// is converted with [`Quaternion::from_rotation_matrix`]. For user data use
    /// [`UnitDualQuaternion::try_from_matrix3x4`].
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_y(2.0), [1.0, 2.0, 3.0]);
    /// assert!(UnitDualQuaternion::from_matrix3x4(t.to_matrix3x4()).approx_eq(t, 1e-15));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_matrix3x4(m: [[f64; 4]; 3]) -> Self {
        let q = Quaternion::from_rotation_matrix(rotation_block(&m));
        Self::from_rotation_translation(q, [m[0][3], m[1][3], m[2][3]])
    }

    /// The transform of a homogeneous matrix (row-major) already known to be rigid; the last
    /// row is not looked at. For user data use [`UnitDualQuaternion::try_from_homogeneous`].
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(-1.0), [0.0, 2.0, 0.0]);
    /// assert!(UnitDualQuaternion::from_homogeneous(t.to_homogeneous()).approx_eq(t, 1e-15));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_homogeneous(m: [[f64; 4]; 4]) -> Self {
        Self::from_matrix3x4([m[0], m[1], m[2]])
    }

    /// Validates a `[R | t]` matrix from user data and converts it: every entry finite,
    /// `R` orthonormal with determinant +1 within `tolerance` (see
    /// [`Quaternion::try_from_rotation_matrix`]).
    ///
    /// # Errors
    /// [`DqError::NonFinite`] (`what: "matrix"`) or [`DqError::NotRotation`].
    ///
    /// ```
    /// use dq_core::{DqError, UnitDualQuaternion};
    /// let ok = [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]];
    /// assert!(UnitDualQuaternion::try_from_matrix3x4(ok, 1e-9).is_ok());
    /// let sheared = [[1.0, 0.1, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]];
    /// assert!(matches!(
    ///     UnitDualQuaternion::try_from_matrix3x4(sheared, 1e-9),
    ///     Err(DqError::NotRotation { .. })
    /// ));
    /// ```
    pub fn try_from_matrix3x4(m: [[f64; 4]; 3], tolerance: f64) -> Result<Self, DqError> {
        if !m.iter().flatten().all(|c| c.is_finite()) {
            return Err(DqError::NonFinite { what: "matrix" });
        }
        check_rotation_matrix(rotation_block(&m), tolerance)?;
        Ok(Self::from_matrix3x4(m))
    }

    /// Validates a homogeneous matrix from user data and converts it: as
    /// [`UnitDualQuaternion::try_from_matrix3x4`], and the last row must be `[0, 0, 0, 1]`
    /// within `tolerance`.
    ///
    /// # Errors
    /// [`DqError::NonFinite`] (`what: "matrix"`), [`DqError::NotHomogeneous`] or
    /// [`DqError::NotRotation`].
    ///
    /// ```
    /// use dq_core::{DqError, UnitDualQuaternion};
    /// let mut m = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    /// assert_eq!(UnitDualQuaternion::try_from_homogeneous(m, 1e-9), Ok(UnitDualQuaternion::IDENTITY));
    /// m[3] = [0.0, 0.0, 1.0, 1.0];
    /// assert_eq!(
    ///     UnitDualQuaternion::try_from_homogeneous(m, 1e-9),
    ///     Err(DqError::NotHomogeneous { row: [0.0, 0.0, 1.0, 1.0] })
    /// );
    /// ```
    pub fn try_from_homogeneous(m: [[f64; 4]; 4], tolerance: f64) -> Result<Self, DqError> {
        if !m.iter().flatten().all(|c| c.is_finite()) {
            return Err(DqError::NonFinite { what: "matrix" });
        }
        let row = m[3];
        let expected = [0.0, 0.0, 0.0, 1.0];
        if !row
            .iter()
            .zip(expected)
            .all(|(a, b)| (a - b).abs() <= tolerance)
        {
            return Err(DqError::NotHomogeneous { row });
        }
        Self::try_from_matrix3x4([m[0], m[1], m[2]], tolerance)
    }
}
