//! The sine and cosine of one angle (or of several, lane by lane) as named fields.

/// The sine and cosine of an angle, by name: every function of dqk that takes or returns
/// both uses this type, so the two cannot be passed in the wrong order. `T` is `f64` for one
/// angle and `[f64; N]` for `N` angles at once ([`crate::fast::sin_cos_batch`]). The
/// dual-quaternion joint products take the sine and cosine of the *half* angle; the doc of
/// each says which.
///
/// ```
/// use dq_core::{SinCos, fast::sin_cos};
/// let SinCos { sin, cos } = sin_cos(0.5);
/// assert!((sin - 0.5f64.sin()).abs() < 1e-16 && (cos - 0.5f64.cos()).abs() < 1e-16);
/// assert_eq!(SinCos::ZERO, sin_cos(0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SinCos<T = f64> {
    /// The sine.
    pub sin: T,
    /// The cosine.
    pub cos: T,
}

impl SinCos {
    /// The angle zero: sine 0, cosine 1.
    ///
    /// ```
    /// assert_eq!(dq_core::SinCos::ZERO.cos, 1.0);
    /// ```
    pub const ZERO: Self = Self { sin: 0.0, cos: 1.0 };

    /// The sine scaled by `factor` (±1 turns the rotation's sense about an axis), cosine
    /// kept.
    ///
    /// ```
    /// let a = dq_core::fast::sin_cos(0.3);
    /// assert_eq!(a.with_sin_scaled(-1.0), dq_core::fast::sin_cos(-0.3));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn with_sin_scaled(self, factor: f64) -> Self {
        Self {
            sin: factor * self.sin,
            cos: self.cos,
        }
    }
}

impl<const N: usize> SinCos<[f64; N]> {
    /// The sine and cosine of angle number `k`.
    ///
    /// # Panics
    /// If `k ≥ N`, as indexing an array does.
    ///
    /// ```
    /// let both = dq_core::fast::sin_cos_array(&[0.2, 0.4], 1.0);
    /// assert_eq!(both.at(1), dq_core::fast::sin_cos(0.4));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn at(&self, k: usize) -> SinCos {
        SinCos {
            sin: self.sin[k],
            cos: self.cos[k],
        }
    }
}
