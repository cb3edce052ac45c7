//! The error type of `ur-analytic`.

/// Why a UR solver could not be built.
///
/// ```
/// use ur_analytic::{UrError, UrGeometry, UrSolver};
/// let bad = UrGeometry { a2: f64::NAN, ..UrGeometry::UR5 };
/// let err = UrSolver::new(bad).unwrap_err();
/// assert!(matches!(err, UrError::InvalidGeometry { length: "a2", .. }));
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UrError {
    /// A DH length is unusable.
    #[error("UR geometry length {length} = {value} is invalid: {reason}")]
    InvalidGeometry {
        /// Which length (`d1`, `a2`, …).
        length: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The chain does not have the six rotational joints of a UR arm.
    #[error("not a UR-type arm: {0}")]
    WrongJoints(String),
    /// A geometric condition of the UR structure fails by more than the tolerance.
    #[error(
        "not a UR-type arm: {condition} fails by {size:e} (tolerance {tolerance:e}); \
         the closed form needs joints 2–4 parallel, 1 ⟂ 2, 5 ⟂ 4, 6 ⟂ 5 and intersecting axes 1–2, 4–5, 5–6"
    )]
    NotUrShaped {
        /// The condition that failed, naming the joints.
        condition: String,
        /// By how much (radians for angles, metres for distances).
        size: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
    },
    /// An error from the chain crate (FK of a chain with the wrong joint count, …).
    #[error(transparent)]
    Chain(#[from] chain::ChainError),
}
