//! Conjugates, dual-number norm, inverse and normalisation of general dual quaternions.

use crate::{DualNumber, DualQuaternion, UnitDualQuaternion};

impl DualQuaternion {
    /// The quaternion conjugate `r* + ε d*` (conjugates both parts). For a unit dual
    /// quaternion it is the inverse transform.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let d = DualQuaternion::from_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    /// assert_eq!(d.conjugate().to_array(), [1.0, -2.0, -3.0, -4.0, 5.0, -6.0, -7.0, -8.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn conjugate(self) -> Self {
        Self::new(self.real.conjugate(), self.dual.conjugate())
    }

    /// The dual-number conjugate `r − ε d`.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let d = DualQuaternion::from_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    /// assert_eq!(d.dual_conjugate().to_array(), [1.0, 2.0, 3.0, 4.0, -5.0, -6.0, -7.0, -8.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn dual_conjugate(self) -> Self {
        Self::new(self.real, -self.dual)
    }

    /// The combined conjugate `r* − ε d*` (both conjugations at once). For a unit dual
    /// quaternion `Q`, `Q (ε v) Q̄` with this conjugate moves the point `1 + ε v`.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let d = DualQuaternion::from_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    /// assert_eq!(d.combined_conjugate().to_array(), [1.0, -2.0, -3.0, -4.0, -5.0, 6.0, 7.0, 8.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn combined_conjugate(self) -> Self {
        Self::new(self.real.conjugate(), -self.dual.conjugate())
    }

    /// The product with a dual number: `(r + ε d)(a + ε b) = a r + ε (a d + b r)`.
    ///
    /// ```
    /// use dq_core::{DualNumber, DualQuaternion};
    /// let d = DualQuaternion::from_array([1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    /// let p = d.mul_dual_number(DualNumber::new(2.0, 3.0));
    /// assert_eq!(p.to_array(), [2.0, 0.0, 0.0, 0.0, 3.0, 2.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn mul_dual_number(self, n: DualNumber) -> Self {
        Self::new(
            self.real.scale(n.re),
            self.dual.scale(n.re) + self.real.scale(n.du),
        )
    }

    /// The squared norm `Q Q* = |r|² + ε 2 (r · d)`, a dual number.
    ///
    /// ```
    /// use dq_core::{DualNumber, DualQuaternion};
    /// let d = DualQuaternion::from_array([1.0, 2.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0]);
    /// assert_eq!(d.norm_squared(), DualNumber::new(5.0, 6.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn norm_squared(self) -> DualNumber {
        DualNumber::new(self.real.norm_squared(), 2.0 * self.real.dot(self.dual))
    }

    /// The norm `√(Q Q*) = |r| + ε (r · d)/|r|`, a dual number. A unit dual quaternion has
    /// norm `1 + ε 0`. When the real part is zero the norm is taken as `0 + ε 0`.
    ///
    /// ```
    /// use dq_core::{DualNumber, DualQuaternion, Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(0.3), [1.0, 2.0, 3.0]);
    /// let n = t.to_dual_quaternion().norm();
    /// assert!((n.re - 1.0).abs() < 1e-15 && n.du.abs() < 1e-15);
    /// let d = DualQuaternion::from_array([0.0, 3.0, 4.0, 0.0, 0.0, 5.0, 0.0, 0.0]);
    /// assert_eq!(d.norm(), DualNumber::new(5.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn norm(self) -> DualNumber {
        self.norm_squared()
            .sqrt()
            .unwrap_or(DualNumber::new(0.0, 0.0))
    }

    /// The general inverse `Q* / (Q Q*)`, defined whenever the real part is non-zero
    /// (`None` otherwise, or when the result is not finite).
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let d = DualQuaternion::from_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    /// let one = d * d.inverse().unwrap();
    /// let expect = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    /// assert!(one.to_array().iter().zip(expect).all(|(a, b)| (a - b).abs() < 1e-15));
    /// assert!(DualQuaternion::from_array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]).inverse().is_none());
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Option<Self> {
        let inv_norm_squared = self.norm_squared().inverse()?;
        let r = self.conjugate().mul_dual_number(inv_norm_squared);
        r.to_array().iter().all(|c| c.is_finite()).then_some(r)
    }

    /// The unit dual quaternion `Q / |Q|` (division by the dual-number norm): the real part
    /// becomes unit and the dual part orthogonal to it, so the result is a rigid transform.
    /// `None` if the real part is zero or any coefficient is not finite.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let d = DualQuaternion::from_array([2.0, 0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0]);
    /// let u = d.normalize().unwrap();
    /// assert_eq!(u.real().w, 1.0);
    /// assert!(u.real().dot(u.dual()).abs() < 1e-16);
    /// assert_eq!(u.translation(), [1.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn normalize(self) -> Option<UnitDualQuaternion> {
        let finite = self.to_array().iter().all(|c| c.is_finite());
        let n2 = self.real.norm_squared();
        (finite && n2 > 0.0 && n2.is_finite())
            .then(|| UnitDualQuaternion::normalize_parts(self.real, self.dual))
    }
}
