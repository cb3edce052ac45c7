//! The error type of fallible constructors from user data.

/// What was wrong with data handed to a fallible `dq-core` constructor.
///
/// ```
/// use dq_core::{DqError, Quaternion};
/// let e = Quaternion::new(f64::NAN, 0.0, 0.0, 0.0).to_unit(1e-6).unwrap_err();
/// assert_eq!(e, DqError::NonFinite { what: "quaternion" });
/// assert!(e.to_string().contains("NaN"));
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DqError {
    /// A coefficient is NaN or infinite.
    #[error("{what} has a NaN or infinite coefficient")]
    NonFinite {
        /// Which input: "quaternion", "translation", "matrix", …
        what: &'static str,
    },
    /// A rotation quaternion's norm is too far from 1.
    #[error("quaternion norm {norm} differs from 1 by more than the tolerance {tolerance}")]
    NotUnit {
        /// The norm that was found.
        norm: f64,
        /// The tolerance on `|norm - 1|` that was exceeded.
        tolerance: f64,
    },
    /// A dual quaternion is not a rigid transform: its real part is not unit, or its real and
    /// dual parts are not orthogonal.
    #[error(
        "dual quaternion is not a rigid transform: |real| - 1 = {real_norm_error:e}, \
         real·dual = {real_dot_dual:e} (tolerance {tolerance})"
    )]
    NotRigidDual {
        /// `|real| - 1`.
        real_norm_error: f64,
        /// `real · dual`, which is 0 for a rigid transform.
        real_dot_dual: f64,
        /// The tolerance that was exceeded.
        tolerance: f64,
    },
    /// A rotation matrix is not orthonormal with determinant +1.
    #[error(
        "matrix is not a rotation: max |RᵀR - I| = {orthogonality_error:e}, det = {determinant} \
         (tolerance {tolerance})"
    )]
    NotRotation {
        /// The largest entry of `|RᵀR - I|`.
        orthogonality_error: f64,
        /// The determinant (must be +1).
        determinant: f64,
        /// The tolerance that was exceeded.
        tolerance: f64,
    },
    /// A homogeneous matrix's last row is not `[0, 0, 0, 1]`.
    #[error("homogeneous matrix last row is {row:?}, expected [0, 0, 0, 1]")]
    NotHomogeneous {
        /// The last row that was found.
        row: [f64; 4],
    },
    /// A rotation axis is not of unit length (within the tolerance) or is zero.
    #[error("rotation axis norm {norm} differs from 1 by more than the tolerance {tolerance}")]
    NotUnitAxis {
        /// The norm of the axis that was given.
        norm: f64,
        /// The tolerance on `|norm - 1|` that was exceeded.
        tolerance: f64,
    },
}
