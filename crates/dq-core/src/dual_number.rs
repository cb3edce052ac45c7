//! Dual numbers `re + ε du` with `ε² = 0`: the norm of a dual quaternion is one.

use core::ops::{Add, Mul, Neg, Sub};

/// A dual number `re + ε du` with `ε² = 0`.
///
/// The norm of a dual quaternion is a dual number ([`crate::DualQuaternion::norm`]); so is the
/// dual angle `θ + ε d` of a screw motion.
///
/// ```
/// use dq_core::DualNumber;
/// let a = DualNumber::new(2.0, 3.0);
/// assert_eq!(a * a, DualNumber::new(4.0, 12.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct DualNumber {
    /// The real part.
    pub re: f64,
    /// The dual part (coefficient of ε).
    pub du: f64,
}

impl DualNumber {
    /// Builds `re + ε du`.
    ///
    /// ```
    /// use dq_core::DualNumber;
    /// assert_eq!(DualNumber::new(1.0, 0.5).du, 0.5);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(re: f64, du: f64) -> Self {
        Self { re, du }
    }

    /// The inverse `1/re − ε du/re²`, or `None` when `re` is zero or the result not finite
    /// (a pure dual number `ε du` has no inverse).
    ///
    /// ```
    /// use dq_core::DualNumber;
    /// let a = DualNumber::new(2.0, 1.0);
    /// assert_eq!(a * a.inverse().unwrap(), DualNumber::new(1.0, 0.0));
    /// assert!(DualNumber::new(0.0, 1.0).inverse().is_none());
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Option<Self> {
        let inv = 1.0 / self.re;
        let r = Self::new(inv, -self.du * inv * inv);
        (self.re != 0.0 && r.re.is_finite() && r.du.is_finite()).then_some(r)
    }

    /// The square root `√re + ε du/(2√re)` for `re > 0`, or `None` otherwise (or when not
    /// finite).
    ///
    /// ```
    /// use dq_core::DualNumber;
    /// let r = DualNumber::new(4.0, 2.0).sqrt().unwrap();
    /// assert_eq!(r, DualNumber::new(2.0, 0.5));
    /// assert_eq!(r * r, DualNumber::new(4.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn sqrt(self) -> Option<Self> {
        let root = self.re.sqrt();
        let r = Self::new(root, 0.5 * self.du / root);
        (self.re > 0.0 && r.re.is_finite() && r.du.is_finite()).then_some(r)
    }
}

impl Add for DualNumber {
    type Output = Self;
    #[inline]
    fn add(self, r: Self) -> Self {
        Self::new(self.re + r.re, self.du + r.du)
    }
}

impl Sub for DualNumber {
    type Output = Self;
    #[inline]
    fn sub(self, r: Self) -> Self {
        Self::new(self.re - r.re, self.du - r.du)
    }
}

impl Mul for DualNumber {
    type Output = Self;
    /// `(a + ε b)(c + ε d) = ac + ε (ad + bc)`.
    #[inline]
    fn mul(self, r: Self) -> Self {
        Self::new(self.re * r.re, self.re * r.du + self.du * r.re)
    }
}

impl Neg for DualNumber {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.re, -self.du)
    }
}
