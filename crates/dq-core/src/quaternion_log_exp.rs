//! Quaternion logarithm, exponential, powers and spherical linear interpolation.

use crate::Quaternion;
use crate::quaternion::norm3;

/// Below this argument the series of `sin x / x` is used (its first omitted term,
/// `x⁶/5040`, is then below 2e-22).
const SERIES_LIMIT: f64 = 1e-3;

/// `sin x / x` and `cos x`, accurate at and near `x = 0`.
#[inline]
pub(crate) fn sinc_cos(x: f64) -> (f64, f64) {
    let crate::SinCos { sin: s, cos: c } = crate::fast::sin_cos(x);
    if x.abs() < SERIES_LIMIT {
        let x2 = x * x;
        (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0), c)
    } else {
        (s / x, c)
    }
}

impl Quaternion {
    /// The natural logarithm `ln|q| + (v/|v|)·atan2(|v|, w)`.
    ///
    /// For a unit quaternion `cos φ + n sin φ` (with φ in `[0, π]`) this is the pure quaternion
    /// `φ n` — half the rotation vector. The angle comes from `atan2`, so it is accurate at
    /// tiny and near-π angles. When the vector part is exactly zero: a positive real `q` has
    /// log `ln q`; a negative one, whose log is ambiguous, gets `ln|q| + π i`; zero gets
    /// `−∞`. Never NaN for finite input.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([0.0, 0.0, 1.0], 1.0);
    /// let l = q.log();
    /// assert!(l.w.abs() < 1e-16 && (l.z - 0.5).abs() < 1e-16);
    /// assert_eq!(Quaternion::IDENTITY.log(), Quaternion::ZERO);
    /// ```
    #[inline]
    #[must_use]
    pub fn log(self) -> Self {
        let v = self.vector();
        let s = norm3(v);
        let ln_norm = self.norm().ln();
        if s == 0.0 {
            let angle = if self.w < 0.0 {
                core::f64::consts::PI
            } else {
                0.0
            };
            return Self::new(ln_norm, angle, 0.0, 0.0);
        }
        // atan2(s, w)/s is accurate for every s > 0 (atan2 keeps relative precision).
        let k = s.atan2(self.w) / s;
        Self::new(ln_norm, k * v[0], k * v[1], k * v[2])
    }

    /// The exponential `e^w (cos|v| + (v/|v|) sin|v|)`, with the series of `sin|v|/|v|` near
    /// zero so tiny vectors are exact and zero gives no NaN.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::new(0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_4).exp();
    /// assert!((q.z - q.w).abs() < 1e-15 && (q.norm() - 1.0).abs() < 1e-15);
    /// let q = Quaternion::from_axis_angle([0.6, 0.8, 0.0], 2.0);
    /// let back = q.log().exp();
    /// assert!((back - q).norm() < 1e-15);
    /// ```
    #[inline]
    #[must_use]
    pub fn exp(self) -> Self {
        let v = self.vector();
        let (sinc, cos) = sinc_cos(norm3(v));
        let scale = self.w.exp();
        let k = scale * sinc;
        Self::new(scale * cos, k * v[0], k * v[1], k * v[2])
    }

    /// The power `qᵗ = exp(t · ln q)`. For a unit quaternion this is the rotation about the
    /// same axis by `t` times the angle (along the arc `q` itself describes: `−q` gives the
    /// other way round; use [`Quaternion::slerp`] for the shortest path).
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::rot_x(0.8).powf(0.25);
    /// assert!((q - Quaternion::rot_x(0.2)).norm() < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn powf(self, t: f64) -> Self {
        self.log().scale(t).exp()
    }

    /// Spherical linear interpolation between unit quaternions along the shortest arc:
    /// `self · (self* · other)ᵗ` with `other` negated first if `self · other < 0`, so the
    /// path turns by at most π. `t = 0` gives `self`, `t = 1` gives `other` (or `−other`,
    /// the same rotation). Constant angular velocity; no NaN when the two are equal.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let a = Quaternion::rot_z(0.2);
    /// let b = -Quaternion::rot_z(1.0); // same rotation as rot_z(1.0)
    /// let mid = a.slerp(b, 0.5);
    /// assert!(mid.angle_to(Quaternion::rot_z(0.6)) < 1e-15);
    /// assert!(a.slerp(a, 0.3).angle_to(a) < 1e-16);
    /// ```
    #[inline]
    #[must_use]
    pub fn slerp(self, other: Self, t: f64) -> Self {
        let other = if self.dot(other) < 0.0 { -other } else { other };
        self * (self.conjugate() * other).powf(t)
    }
}
