//! Holding joints of a chain at fixed values: a seven-joint arm with one joint held is a
//! six-joint arm. The held joint's motion at its value is a constant, folded into the next
//! origin exactly as a fixed joint is, so every evaluation of the new chain runs the same
//! code at the same speed as a chain built that way from the start.

use dq_core::{Quaternion, UnitDualQuaternion};

use crate::matrix_steps::Iso;
use crate::model::{Builder, Joint, JointSpec};
use crate::{Chain, ChainError};

/// A joint held at a value by [`Chain::with_locked_joints`]: it is no longer one of the
/// chain's moving joints.
///
/// ```
/// use chain::{Chain, DhConvention, DhJoint};
/// let arm = Chain::from_dh(DhConvention::Standard, &[
///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
/// ]).unwrap();
/// let held = arm.with_locked_joints(&[("joint_1", 0.5)]).unwrap();
/// assert_eq!(held.locked_joints()[0].name(), "joint_1");
/// assert_eq!(held.locked_joints()[0].value(), 0.5);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct LockedJoint {
    joint: Joint,
    value: f64,
}

impl LockedJoint {
    /// The held joint's name.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// let held = arm.with_locked_joints(&[("joint_1", 0.0)]).unwrap();
    /// assert_eq!(held.locked_joints()[0].name(), "joint_1");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        self.joint.name()
    }

    /// The value it is held at (radians or metres, the joint's own meaning).
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// let held = arm.with_locked_joints(&[("joint_1", -0.25)]).unwrap();
    /// assert_eq!(held.locked_joints()[0].value(), -0.25);
    /// ```
    #[must_use]
    pub fn value(&self) -> f64 {
        self.value
    }

    /// The joint as it was on the chain before it was held (kind, axis, limits).
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint, JointKind};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// let held = arm.with_locked_joints(&[("joint_1", 0.0)]).unwrap();
    /// assert_eq!(held.locked_joints()[0].joint().kind(), JointKind::Revolute);
    /// ```
    #[must_use]
    pub fn joint(&self) -> &Joint {
        &self.joint
    }
}

impl Joint {
    /// The joint's motion at `value`, as a unit dual quaternion and as a matrix with a translation (each
    /// built on its own, as the chain's two representations are).
    fn motion_at(&self, value: f64) -> (UnitDualQuaternion, Iso) {
        let a = self.axis;
        if self.kind.is_rotational() {
            (
                UnitDualQuaternion::from_rotation_translation(
                    Quaternion::from_axis_angle(a, value),
                    [0.0; 3],
                ),
                Iso::rotation_about(a, value),
            )
        } else {
            let t = a.map(|c| c * value);
            (
                UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, t),
                Iso::translation(t),
            )
        }
    }

    /// Checks that the joint can be held at `value`.
    fn check_lock_value(&self, value: f64) -> Result<(), ChainError> {
        if !value.is_finite() {
            return Err(ChainError::LockNotFinite {
                joint: self.name.clone(),
                value,
            });
        }
        match self.limits {
            Some(limits) if !limits.contains(value) => Err(ChainError::LockOutsideLimits {
                joint: self.name.clone(),
                value,
                lower: limits.lower,
                upper: limits.upper,
            }),
            _ => Ok(()),
        }
    }
}

impl Chain {
    /// The same chain with the named joints held at the given values: a new chain whose
    /// moving joints are the others, in chain order, so joint vectors in and out of
    /// [`Chain::fk`], [`Chain::fk_all`], the Jacobians and [`crate::NumericIk`] hold the
    /// free joints only. Links, base and tip stay; each held joint is listed in
    /// [`Chain::locked_joints`]. An empty list gives an equal chain.
    ///
    /// # Errors
    /// [`ChainError::UnknownJoint`] for a name that is no joint of the chain,
    /// [`ChainError::LockFixedJoint`] for a fixed joint, [`ChainError::LockTwice`] for a
    /// joint named twice or held already, [`ChainError::LockNotFinite`] for a NaN or
    /// infinite value and [`ChainError::LockOutsideLimits`] for a value outside the joint's
    /// limits.
    ///
    /// ```
    /// use chain::{Chain, ChainError, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    /// ]).unwrap();
    /// let held = arm.with_locked_joints(&[("joint_2", 0.3)]).unwrap();
    /// assert_eq!(held.dof(), 2);
    /// let full = arm.fk(&[0.1, 0.3, -0.4]).unwrap();
    /// assert!(held.fk(&[0.1, -0.4]).unwrap().approx_eq(full, 1e-15));
    /// assert!(matches!(
    ///     held.with_locked_joints(&[("joint_2", 0.0)]),
    ///     Err(ChainError::LockTwice { .. })
    /// ));
    /// ```
    pub fn with_locked_joints<S: AsRef<str>>(
        &self,
        locks: &[(S, f64)],
    ) -> Result<Chain, ChainError> {
        let mut values: Vec<Option<f64>> = vec![None; self.joints.len()];
        for (name, value) in locks {
            let name = name.as_ref();
            let Some(index) = self.joints.iter().position(|j| j.name == name) else {
                return Err(self.not_lockable(name));
            };
            let slot = values
                .get_mut(index)
                .ok_or_else(|| self.not_lockable(name))?;
            if slot.is_some() {
                return Err(ChainError::LockTwice {
                    joint: name.to_owned(),
                });
            }
            self.joints[index].check_lock_value(*value)?;
            *slot = Some(*value);
        }

        let mut b = Builder::new();
        let mut links = self.links.iter().peekable();
        let mut locked = self.locked.clone();
        for (i, (joint, value)) in self.joints.iter().zip(&values).enumerate() {
            while let Some(l) = links.next_if(|l| l.joints_before == i) {
                b.link_at(&l.name, l.offset, l.offset_matrix);
            }
            b.constant(joint.origin, joint.origin_matrix);
            match *value {
                Some(value) => {
                    let (dq, matrix) = joint.motion_at(value);
                    b.constant(dq, matrix);
                    locked.push(LockedJoint {
                        joint: joint.clone(),
                        value,
                    });
                }
                None => b.joint(JointSpec::of(joint), joint.reversed),
            }
        }
        for l in links {
            b.link_at(&l.name, l.offset, l.offset_matrix);
        }
        b.constant(self.tip_offset, self.tip_offset_matrix);
        for name in &self.fixed_joints {
            b.fixed_joint(name);
        }
        Ok(Chain {
            locked,
            ..b.finish(&self.base_link, &self.tip_link)
        })
    }

    /// The joints held by [`Chain::with_locked_joints`] (on this chain or the chains it was
    /// made from), with their values, in the order they were held along the chain.
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// assert!(arm.locked_joints().is_empty());
    /// ```
    #[must_use]
    pub fn locked_joints(&self) -> &[LockedJoint] {
        &self.locked
    }

    /// Why `name` cannot be held: held already, fixed, or not on the chain at all.
    fn not_lockable(&self, name: &str) -> ChainError {
        let joint = name.to_owned();
        if self.locked.iter().any(|l| l.name() == name) {
            ChainError::LockTwice { joint }
        } else if self.fixed_joints.iter().any(|f| f == name) {
            ChainError::LockFixedJoint { joint }
        } else {
            ChainError::UnknownJoint { joint }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::test_arms::ur5_dh as ur5;

    #[test]
    fn a_lock_at_a_quarter_turn_keeps_the_lane_product_and_any_other_falls_back() {
        let arm = ur5();
        let q = [0.3, -1.2, 2.0, 0.4, -0.7];
        for (value, lanes) in [
            (0.0, true),
            (core::f64::consts::FRAC_PI_2, true),
            (-core::f64::consts::PI, true),
            (0.3, false),
        ] {
            let held = arm.with_locked_joints(&[("joint_3", value)]).unwrap();
            assert_eq!(held.dq_tip_axis_steps.is_some(), lanes, "held at {value}");
            let mut full = q.to_vec();
            full.insert(2, value);
            assert!(
                held.fk(&q)
                    .unwrap()
                    .approx_eq(arm.fk(&full).unwrap(), 1e-14)
            );
        }
        // The last joint folds into the tip constant, which may rotate generally.
        let held = arm.with_locked_joints(&[("joint_6", 0.3)]).unwrap();
        assert!(held.dq_tip_axis_steps.is_some());
    }
}
