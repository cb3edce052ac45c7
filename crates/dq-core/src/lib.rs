#![doc = include_str!("../README.md")]
//!
//! ## What is in it
//!
//! The algebra the rest of dqk stands on, in f64 throughout:
//!
//! - [`Quaternion`]: Hamilton quaternions (rotations when unit), stored as `[w, x, y, z]`;
//! - [`DualQuaternion`]: general dual quaternions `real + ε dual`, for algebra;
//! - [`UnitDualQuaternion`]: rigid transforms `q_r + ε ½ t q_r`, with the specialised
//!   products forward kinematics uses ([`UnitDualQuaternion::mul_rot_z`] and friends);
//! - [`SinCos`]: the sine and cosine of an angle by name, as the joint products take them;
//! - [`wrap_angle`]: an angle brought into (−π, π];
//! - [`fast`]: the fast-math toolkit of the other crates (inlinable `sin_cos`, `atan2`,
//!   and their two-lane forms);
//! - [`DualNumber`]: `re + ε du`, the norm of a dual quaternion;
//! - [`Screw`]: screw parameters (Chasles), behind the dual-quaternion [`log`](UnitDualQuaternion::log),
//!   [`exp`](UnitDualQuaternion::exp), [`powf`](UnitDualQuaternion::powf) and
//!   [`sclerp`](UnitDualQuaternion::sclerp);
//! - [`pair`]: the thesis's quaternion–vector pair formulas (inverse, product);
//! - conversions to rotation matrices, `[R | t]` and homogeneous matrices, axis–angle, and
//!   nalgebra's `Quaternion`, `UnitQuaternion`, `Isometry3`, `Matrix4`, `UnitDualQuaternion`.
//!
//! Conventions: `a * b` applies `b` first; `q` and `−q` are the same rotation, so pose
//! comparison ([`UnitDualQuaternion::approx_eq`], [`UnitDualQuaternion::distance`]) ignores
//! the sign. Constructors from user data validate and return [`DqError`]; nothing panics.

mod angle;
mod dual_number;
mod dual_quaternion;
mod dual_quaternion_ops;
mod error;
pub mod fast;
mod nalgebra_interop;
pub mod pair;
mod quaternion;
mod quaternion_conversion;
mod quaternion_log_exp;
mod screw;
mod sine_cosine;
mod udq_conversion;
mod unit_dual_quaternion;

pub use angle::wrap_angle;
pub use dual_number::DualNumber;
pub use dual_quaternion::DualQuaternion;
pub use error::DqError;
pub use nalgebra_interop::CONVERSION_TOLERANCE;
pub use quaternion::Quaternion;
pub use screw::Screw;
pub use sine_cosine::SinCos;
pub use unit_dual_quaternion::{PoseDistance, UnitDualQuaternion};
