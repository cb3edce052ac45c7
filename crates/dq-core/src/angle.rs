//! Angles brought into one turn.

use crate::fast::round_small;

/// Wraps an angle into (−π, π].
///
/// ```
/// use dq_core::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
/// assert_eq!(wrap_angle(-PI), PI);
/// assert_eq!(wrap_angle(1e300).abs() <= PI, true);
/// ```
#[inline]
#[must_use]
pub fn wrap_angle(angle: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    let turns = angle * (1.0 / TAU);
    let whole = if turns.abs() < 1e15 {
        round_small(turns)
    } else {
        turns.round()
    };
    let wrapped = angle - TAU * whole;
    if wrapped <= -PI {
        wrapped + TAU
    } else if wrapped > PI {
        wrapped - TAU
    } else {
        wrapped
    }
}
