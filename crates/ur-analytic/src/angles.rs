//! Angle bookkeeping.

use core::f64::consts::{PI, TAU};

/// Wraps an angle into (−π, π].
///
/// ```
/// use ur_analytic::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
/// assert_eq!(wrap_angle(-PI), PI);
/// ```
#[inline]
#[must_use]
pub fn wrap_angle(angle: f64) -> f64 {
    let wrapped = angle - TAU * (angle / TAU).round();
    if wrapped <= -PI {
        wrapped + TAU
    } else {
        wrapped
    }
}
