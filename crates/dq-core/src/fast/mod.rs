//! The fast-math toolkit the dqk crates build their hot paths from: an inlinable `sin`/`cos`
//! and `atan2` of full f64 precision (about one and two units in the last place), and their
//! two-lane forms (`wide`'s `f64x2`: SSE2 on every x86-64, NEON on aarch64) for a joint
//! vector or a batch of angles at a time. The algebra does not need them to be used; they are
//! public so that forward and inverse kinematics in the other crates share one
//! implementation. Each lane form gives the same bits as its scalar form.
//!
//! ```
//! use dq_core::fast::{atan2, sin_cos};
//! let a = sin_cos(0.7);
//! assert!((atan2(a.sin, a.cos) - 0.7).abs() < 1e-15);
//! ```

mod atan;
mod trig;

pub use atan::{atan2, atan2_array, atan2_lanes, atan2_lanes_regular};
pub(crate) use trig::round_small;
pub use trig::{SIN_COS_BATCH, sin_cos, sin_cos_array, sin_cos_batch, wrap_angle_lanes};
