//! General dual quaternions `real + ε dual` (ε² = 0), for algebra.

use core::ops::{Add, Mul, Neg, Sub};

use crate::Quaternion;

/// A general dual quaternion `real + ε dual` with `ε² = 0`; eight f64 coefficients.
///
/// Unlike [`crate::UnitDualQuaternion`] it carries no invariant: sums, scalings and
/// differences of transforms live here.
///
/// ```
/// use dq_core::{DualQuaternion, Quaternion};
/// let e = DualQuaternion::new(Quaternion::ZERO, Quaternion::IDENTITY); // ε
/// assert_eq!(e * e, DualQuaternion::new(Quaternion::ZERO, Quaternion::ZERO));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct DualQuaternion {
    /// The real part.
    pub real: Quaternion,
    /// The dual part (coefficient of ε).
    pub dual: Quaternion,
}

impl DualQuaternion {
    /// Builds `real + ε dual`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let d = DualQuaternion::new(Quaternion::IDENTITY, Quaternion::ZERO);
    /// assert_eq!(d.real, Quaternion::IDENTITY);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(real: Quaternion, dual: Quaternion) -> Self {
        Self { real, dual }
    }

    /// The eight coefficients `[rw, rx, ry, rz, dw, dx, dy, dz]`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let d = DualQuaternion::new(Quaternion::IDENTITY, Quaternion::new(0.0, 1.0, 0.0, 0.0));
    /// assert_eq!(d.to_array(), [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [f64; 8] {
        let (r, d) = (self.real, self.dual);
        [r.w, r.x, r.y, r.z, d.w, d.x, d.y, d.z]
    }

    /// Builds from `[rw, rx, ry, rz, dw, dx, dy, dz]`.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let a = [1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0];
    /// assert_eq!(DualQuaternion::from_array(a).to_array(), a);
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_array(a: [f64; 8]) -> Self {
        Self::new(
            Quaternion::new(a[0], a[1], a[2], a[3]),
            Quaternion::new(a[4], a[5], a[6], a[7]),
        )
    }

    /// Multiplies every coefficient by `s`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let d = DualQuaternion::new(Quaternion::IDENTITY, Quaternion::IDENTITY).scale(2.0);
    /// assert_eq!(d.dual.w, 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn scale(self, s: f64) -> Self {
        Self::new(self.real.scale(s), self.dual.scale(s))
    }
}

impl Mul for DualQuaternion {
    type Output = Self;
    /// `(a + ε b)(c + ε d) = ac + ε (ad + bc)` (thesis eq. 3.53–3.54).
    #[inline]
    fn mul(self, r: Self) -> Self {
        Self::new(self.real * r.real, self.real * r.dual + self.dual * r.real)
    }
}

impl Add for DualQuaternion {
    type Output = Self;
    #[inline]
    fn add(self, r: Self) -> Self {
        Self::new(self.real + r.real, self.dual + r.dual)
    }
}

impl Sub for DualQuaternion {
    type Output = Self;
    #[inline]
    fn sub(self, r: Self) -> Self {
        Self::new(self.real - r.real, self.dual - r.dual)
    }
}

impl Neg for DualQuaternion {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.real, -self.dual)
    }
}
