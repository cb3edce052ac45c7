//! # subproblem — analytic inverse kinematics of decomposable arms
//!
//! The generic solver of dqk: the geometric subproblems (Paden–Kahan 1–3 and the further
//! three of IK-Geo), the decomposition of a kinematic chain into a family whose inverse
//! kinematics they solve in closed form, and the solvers of those families.
//!
//! - [`Kinematics`]: a six-revolute chain as lines (axis and point of each joint at zero,
//!   base frame) and its [`Kinematics::reversed`] twin;
//! - [`Family`] and [`DetectionTolerance`]: which axes meet or are parallel, in either
//!   direction, and the closed form that follows; [`NotDecomposable`] says why not.

mod error;
mod family;
mod kinematics;
mod vector;

pub use error::NotDecomposable;
pub use family::{DetectionTolerance, Family, Shoulder};
pub use kinematics::{FAMILY_DOF, Kinematics};
