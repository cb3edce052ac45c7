//! Conversions to and from [nalgebra](https://nalgebra.org) types (same conventions: Hamilton
//! quaternions, dual part `½ t q_r`).

use nalgebra as na;

use crate::{DqError, Quaternion, UnitDualQuaternion};

/// The tolerance of the parameter-less conversions from nalgebra types that may not be rigid
/// or unit (`TryFrom<Quaternion> for UnitQuaternion`, `TryFrom<Matrix4>`): `| |q| − 1 |`,
/// `max |RᵀR − I|`, `|det R − 1|` and the last row are checked against it. Use
/// [`Quaternion::to_unit`] or [`UnitDualQuaternion::try_from_homogeneous`] to choose another.
///
/// ```
/// assert_eq!(dq_core::CONVERSION_TOLERANCE, 1e-6);
/// ```
pub const CONVERSION_TOLERANCE: f64 = 1e-6;

impl From<na::Quaternion<f64>> for Quaternion {
    /// Coefficient-wise: nalgebra's `w, i, j, k` become `w, x, y, z`.
    ///
    /// ```
    /// let q: dq_core::Quaternion = nalgebra::Quaternion::new(1.0, 2.0, 3.0, 4.0).into();
    /// assert_eq!(q.to_array(), [1.0, 2.0, 3.0, 4.0]);
    /// ```
    #[inline]
    fn from(q: na::Quaternion<f64>) -> Self {
        Self::new(q.w, q.i, q.j, q.k)
    }
}

impl From<Quaternion> for na::Quaternion<f64> {
    /// Coefficient-wise.
    ///
    /// ```
    /// let q: nalgebra::Quaternion<f64> = dq_core::Quaternion::new(1.0, 2.0, 3.0, 4.0).into();
    /// assert_eq!((q.w, q.i, q.j, q.k), (1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline]
    fn from(q: Quaternion) -> Self {
        Self::new(q.w, q.x, q.y, q.z)
    }
}

impl From<na::UnitQuaternion<f64>> for Quaternion {
    /// The unit quaternion's coefficients.
    ///
    /// ```
    /// let u = nalgebra::UnitQuaternion::from_axis_angle(&nalgebra::Vector3::z_axis(), 0.5);
    /// let q: dq_core::Quaternion = u.into();
    /// assert!((q - dq_core::Quaternion::rot_z(0.5)).norm() < 1e-16);
    /// ```
    #[inline]
    fn from(q: na::UnitQuaternion<f64>) -> Self {
        q.into_inner().into()
    }
}

impl TryFrom<Quaternion> for na::UnitQuaternion<f64> {
    type Error = DqError;
    /// Checked: finite and norm within [`CONVERSION_TOLERANCE`] of 1, then normalised
    /// (as [`Quaternion::to_unit`]).
    ///
    /// ```
    /// use dq_core::{DqError, Quaternion};
    /// let u = nalgebra::UnitQuaternion::try_from(Quaternion::rot_x(0.2)).unwrap();
    /// assert!((u.angle() - 0.2).abs() < 1e-15);
    /// let e = nalgebra::UnitQuaternion::try_from(Quaternion::new(2.0, 0.0, 0.0, 0.0));
    /// assert!(matches!(e, Err(DqError::NotUnit { .. })));
    /// ```
    #[inline]
    fn try_from(q: Quaternion) -> Result<Self, DqError> {
        let unit = q.to_unit(CONVERSION_TOLERANCE)?;
        Ok(Self::new_unchecked(unit.into()))
    }
}

impl From<UnitDualQuaternion> for na::Isometry3<f64> {
    /// The same rigid transform as rotation + translation.
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_y(1.0), [1.0, 2.0, 3.0]);
    /// let iso: nalgebra::Isometry3<f64> = t.into();
    /// let p = iso * nalgebra::Point3::new(0.5, -1.0, 2.0);
    /// let q = t.transform_point([0.5, -1.0, 2.0]);
    /// assert!((p.x - q[0]).abs() < 1e-15 && (p.y - q[1]).abs() < 1e-15 && (p.z - q[2]).abs() < 1e-15);
    /// ```
    #[inline]
    fn from(t: UnitDualQuaternion) -> Self {
        let (q, p) = t.to_rotation_translation();
        Self::from_parts(
            na::Translation3::new(p[0], p[1], p[2]),
            na::UnitQuaternion::new_unchecked(q.into()),
        )
    }
}

impl From<na::Isometry3<f64>> for UnitDualQuaternion {
    /// The same rigid transform (nalgebra keeps its rotation unit, so this is infallible).
    ///
    /// ```
    /// use dq_core::UnitDualQuaternion;
    /// let iso = nalgebra::Isometry3::new(nalgebra::Vector3::new(1.0, 2.0, 3.0), nalgebra::Vector3::new(0.1, 0.2, 0.3));
    /// let t = UnitDualQuaternion::from(iso);
    /// assert!(UnitDualQuaternion::from(nalgebra::Isometry3::from(t)).approx_eq(t, 1e-15));
    /// ```
    #[inline]
    fn from(iso: na::Isometry3<f64>) -> Self {
        let v = iso.translation.vector;
        Self::from_rotation_translation(iso.rotation.into(), [v.x, v.y, v.z])
    }
}

impl From<UnitDualQuaternion> for na::Matrix4<f64> {
    /// The homogeneous matrix ([`UnitDualQuaternion::to_homogeneous`]).
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [1.0, 2.0, 3.0]);
    /// let m: nalgebra::Matrix4<f64> = t.into();
    /// assert_eq!(m[(1, 3)], 2.0);
    /// ```
    #[inline]
    fn from(t: UnitDualQuaternion) -> Self {
        let m = t.to_homogeneous();
        Self::from_fn(|i, j| m[i][j])
    }
}

impl TryFrom<na::Matrix4<f64>> for UnitDualQuaternion {
    type Error = DqError;
    /// Checked with [`UnitDualQuaternion::try_from_homogeneous`] at
    /// [`CONVERSION_TOLERANCE`].
    ///
    /// ```
    /// use dq_core::{DqError, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::try_from(nalgebra::Matrix4::<f64>::identity()).unwrap();
    /// assert_eq!(t, UnitDualQuaternion::IDENTITY);
    /// let e = UnitDualQuaternion::try_from(nalgebra::Matrix4::<f64>::zeros());
    /// assert!(matches!(e, Err(DqError::NotHomogeneous { .. })));
    /// ```
    #[inline]
    fn try_from(m: na::Matrix4<f64>) -> Result<Self, DqError> {
        let rows: [[f64; 4]; 4] = core::array::from_fn(|i| core::array::from_fn(|j| m[(i, j)]));
        Self::try_from_homogeneous(rows, CONVERSION_TOLERANCE)
    }
}

impl From<UnitDualQuaternion> for na::UnitDualQuaternion<f64> {
    /// Coefficient-wise (both use the dual part `½ t q_r`).
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(0.3), [1.0, 2.0, 3.0]);
    /// let n: nalgebra::UnitDualQuaternion<f64> = t.into();
    /// assert!((n.translation().vector.y - 2.0).abs() < 1e-15);
    /// ```
    #[inline]
    fn from(t: UnitDualQuaternion) -> Self {
        Self::new_unchecked(na::DualQuaternion::from_real_and_dual(
            t.real().into(),
            t.dual().into(),
        ))
    }
}

impl From<na::UnitDualQuaternion<f64>> for UnitDualQuaternion {
    /// Coefficient-wise (nalgebra keeps it unit; checked in debug builds).
    ///
    /// ```
    /// use dq_core::UnitDualQuaternion;
    /// let n = nalgebra::UnitDualQuaternion::from_parts(
    ///     nalgebra::Translation3::new(1.0, 2.0, 3.0), nalgebra::UnitQuaternion::identity());
    /// assert_eq!(UnitDualQuaternion::from(n).translation(), [1.0, 2.0, 3.0]);
    /// ```
    #[inline]
    fn from(t: na::UnitDualQuaternion<f64>) -> Self {
        let dq = t.into_inner();
        Self::from_parts_unchecked(dq.real.into(), dq.dual.into())
    }
}
