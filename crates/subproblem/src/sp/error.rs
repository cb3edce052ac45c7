//! Why a subproblem has no answer to give: invalid input, or a degenerate instance whose
//! solutions are not a finite set. The checks every subproblem shares live here too.
//!
//! ```
//! use subproblem::sp::{sp2, SubproblemError};
//! let z = [0.0, 0.0, 1.0];
//! let e = sp2([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], z, z).unwrap_err();
//! assert_eq!(e, SubproblemError::ParallelAxes { first: "k1", second: "k2" });
//! assert_eq!(e.to_string(), "axes k1 and k2 are parallel");
//! ```

use super::vector::{Vec3, cross, dot, is_finite, norm, perpendicular};

/// How far an axis's length may be from 1: inputs normalised in double precision are within
/// a few 1e-16, and a larger error would show up in every residual.
///
/// ```
/// assert!(subproblem::sp::UNIT_AXIS_TOLERANCE <= 1e-12);
/// ```
pub const UNIT_AXIS_TOLERANCE: f64 = 1e-12;

/// Relative size below which a length that decides the geometry counts as zero: a point this
/// close to an axis (relative to the instance's size) is on it, axes whose cross product is
/// this short are parallel.
///
/// ```
/// assert!(subproblem::sp::DEGENERACY_TOLERANCE < 1e-9);
/// ```
pub const DEGENERACY_TOLERANCE: f64 = 1e-12;

/// A subproblem instance that has no finite set of solutions to return, or invalid input.
/// Each variant names the offending input by its name in the subproblem's equation.
///
/// ```
/// use subproblem::sp::{sp1, SubproblemError};
/// let e = sp1([0.0, 0.0, 2.0], [0.0, 0.0, 2.0], [0.0, 0.0, 1.0]).unwrap_err();
/// assert_eq!(e, SubproblemError::PointOnAxis { point: "p1", axis: "k" });
/// ```
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SubproblemError {
    /// An input has a NaN or infinite component.
    #[error("input {input} is not finite")]
    NotFinite {
        /// The input's name.
        input: &'static str,
    },
    /// A rotation axis is not of unit length.
    #[error("axis {axis} has length {length}, not 1 (within {UNIT_AXIS_TOLERANCE:e})")]
    NotUnitAxis {
        /// The axis's name.
        axis: &'static str,
        /// Its length.
        length: f64,
    },
    /// Two axes that must be skew or intersecting are parallel (or antiparallel).
    #[error("axes {first} and {second} are parallel")]
    ParallelAxes {
        /// The first axis's name.
        first: &'static str,
        /// The second axis's name.
        second: &'static str,
    },
    /// A rotated vector lies on its axis, so every angle moves it to the same place: the
    /// equation holds for every angle or for none.
    #[error("{point} lies on axis {axis}: every angle gives the same result")]
    PointOnAxis {
        /// The vector's name.
        point: &'static str,
        /// The axis's name.
        axis: &'static str,
    },
    /// A projection direction is zero or along the rotation axis, so the projected value
    /// does not depend on the angle.
    #[error(
        "{direction} is zero or along axis {axis}: the projection does not depend on the angle"
    )]
    DirectionAlongAxis {
        /// The direction's name.
        direction: &'static str,
        /// The axis's name.
        axis: &'static str,
    },
    /// A distance is negative.
    #[error("distance {input} is negative ({value})")]
    NegativeDistance {
        /// The distance's name.
        input: &'static str,
        /// Its value.
        value: f64,
    },
    /// The instance is degenerate in a way that leaves a continuum of solutions (or an
    /// equation that does not determine them).
    #[error("degenerate instance: {why}")]
    Degenerate {
        /// What makes it degenerate.
        why: &'static str,
    },
}

/// Checks that `v` is finite.
pub(crate) fn finite(v: Vec3, input: &'static str) -> Result<(), SubproblemError> {
    if is_finite(v) {
        Ok(())
    } else {
        Err(SubproblemError::NotFinite { input })
    }
}

/// Checks that the scalar `x` is finite.
pub(crate) fn finite_scalar(x: f64, input: &'static str) -> Result<(), SubproblemError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(SubproblemError::NotFinite { input })
    }
}

/// Checks that `k` is a finite unit axis.
pub(crate) fn unit_axis(k: Vec3, axis: &'static str) -> Result<(), SubproblemError> {
    finite(k, axis)?;
    let length = norm(k);
    if (length - 1.0).abs() <= UNIT_AXIS_TOLERANCE {
        Ok(())
    } else {
        Err(SubproblemError::NotUnitAxis { axis, length })
    }
}

/// Checks that the unit axes `a` and `b` are not parallel.
pub(crate) fn not_parallel(
    a: Vec3,
    b: Vec3,
    first: &'static str,
    second: &'static str,
) -> Result<(), SubproblemError> {
    if norm(cross(a, b)) <= DEGENERACY_TOLERANCE {
        Err(SubproblemError::ParallelAxes { first, second })
    } else {
        Ok(())
    }
}

/// Checks that `p` is not on the unit axis `k` (its part ⊥ `k` not negligible against the
/// instance's `size`).
pub(crate) fn off_axis(
    p: Vec3,
    k: Vec3,
    size: f64,
    point: &'static str,
    axis: &'static str,
) -> Result<(), SubproblemError> {
    if negligible(perpendicular(p, k), size) {
        Err(SubproblemError::PointOnAxis { point, axis })
    } else {
        Ok(())
    }
}

/// Whether the perpendicular part `perp` (of a vector about an axis) is negligible against
/// the instance's `size`.
pub(crate) fn negligible(perp: Vec3, size: f64) -> bool {
    dot(perp, perp).sqrt() <= DEGENERACY_TOLERANCE * size
}
