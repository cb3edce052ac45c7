//! Angle bookkeeping (re-exported from dq-core, where the trigonometry lives).

pub use dq_core::wrap_angle;
