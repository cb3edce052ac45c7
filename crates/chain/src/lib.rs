//! # chain — serial kinematic chains with dual-quaternion forward kinematics
//!
//! A [`Chain`] is an immutable model of a serial arm from a base link to a tip link: per
//! moving joint its type, unit axis, constant origin and limits, with fixed joints folded
//! into the constants. Build it from URDF ([`Chain::from_urdf_str`],
//! [`Chain::from_urdf_file`]) or from a DH table ([`Chain::from_dh`]), optionally append a
//! tool with [`Chain::with_tool`], then evaluate:
//!
//! - [`Chain::fk`]: the tip pose as a [`dq_core::UnitDualQuaternion`], one half-angle
//!   `sin_cos` per revolute joint and specialised products (rotations about coordinate
//!   axes, pure translations) precomputed per joint — no allocation. Chains whose joints
//!   turn about coordinate axes behind quarter-turn origins (every DH table, every UR URDF)
//!   carry those turns to the tip and run the rest as one straight line of two-lane
//!   arithmetic (under 50 ns for a UR5 here);
//! - [`Chain::fk_all`] / [`Chain::link_pose`]: every link frame the chain carries (also the
//!   ones hanging off it by fixed joints, such as `flange` or `tool0`);
//! - [`Chain::fk_matrix`] and friends: an independent homogeneous-matrix reference built
//!   with nalgebra from the same source data, for cross-checks and benchmarks.
//!
//! ```
//! use chain::{Chain, DhConvention, DhJoint};
//! let planar = Chain::from_dh(DhConvention::Standard, &[
//!     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
//!     DhJoint::prismatic(0.0, 0.0, 0.0, 0.0),
//! ]).unwrap();
//! let pose = planar.fk(&[std::f64::consts::FRAC_PI_2, 0.25]).unwrap();
//! let m = planar.fk_matrix(&[std::f64::consts::FRAC_PI_2, 0.25]).unwrap();
//! let p = pose.translation();
//! assert!((p[1] - 1.0).abs() < 1e-15 && (p[2] - 0.25).abs() < 1e-15);
//! assert!((m[(1, 3)] - p[1]).abs() < 1e-15 && (m[(2, 3)] - p[2]).abs() < 1e-15);
//! ```

mod axis_steps;
mod dh;
mod error;
mod fk;
mod jacobian;
mod model;
mod numeric_ik;
mod steps;
pub mod turns;
mod urdf;

pub use dh::{DhConvention, DhJoint};
pub use error::ChainError;
pub use model::{Chain, Joint, JointKind, JointLimits, Link};
pub use numeric_ik::{NUMERIC_IK_MAX_DOF, NumericIk, NumericIkReport, SplitMix64};
