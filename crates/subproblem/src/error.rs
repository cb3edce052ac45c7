//! Why a chain has no closed-form family here.

/// Why [`crate::Kinematics::from_chain`] or [`crate::GenericSolver::from_chain`] refuses a
/// chain: it is not an arm whose inverse kinematics the family solvers answer in closed form.
///
/// ```
/// use chain::{Chain, DhConvention, DhJoint};
/// use subproblem::{Kinematics, NotDecomposable};
/// let slide = Chain::from_dh(DhConvention::Standard, &[DhJoint::prismatic(0.0, 0.0, 0.0, 0.0)]).unwrap();
/// let err = Kinematics::from_chain(&slide).unwrap_err();
/// assert_eq!(err, NotDecomposable::Prismatic { joint: "joint_1".into() });
/// assert_eq!(err.to_string(), "joint `joint_1` is prismatic; the families are revolute-only");
/// ```
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum NotDecomposable {
    /// A moving joint slides instead of turning.
    #[error("joint `{joint}` is prismatic; the families are revolute-only")]
    Prismatic {
        /// The joint's name.
        joint: String,
    },
    /// The chain has a number of moving joints no family solver takes.
    #[error(
        "the chain has {dof} moving joints; the closed-form families take 6 (the generic solver also 5)"
    )]
    JointCount {
        /// How many moving joints the chain has.
        dof: usize,
    },
    /// Two consecutive axes lie on one line, so the arm loses a degree of freedom.
    #[error("axes {first} and {second} lie on one line (1-based joint numbers)")]
    CoincidentAxes {
        /// The first axis (1-based).
        first: usize,
        /// The second axis (1-based).
        second: usize,
    },
    /// The axes have none of the intersections or parallels that a family needs.
    #[error("no closed-form family: {why}")]
    NoFamily {
        /// What the axes do have, e.g. "axes 1 ∩ 2, 2 ∥ 3; no three axes meet or are parallel".
        why: String,
    },
}
