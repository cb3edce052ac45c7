//! Forward kinematics: the dual-quaternion fast path and the homogeneous-matrix reference.

use dq_core::fast::{SIN_COS_BATCH as BATCH, sin_cos_batch};
use dq_core::{SinCos, UnitDualQuaternion};
use nalgebra::Matrix4;

use crate::axis_steps::axis_product;
use crate::matrix_steps::Iso;
use crate::{Chain, ChainError};

/// Calls `visit(index, step, q, sin_cos)` for each joint in order, with the sine and
/// cosine of `scale · q` computed a batch at a time, branch-free.
#[inline(always)]
fn sweep<S>(steps: &[S], q: &[f64], scale: f64, mut visit: impl FnMut(usize, &S, f64, SinCos)) {
    for (batch, (steps, q)) in steps.chunks(BATCH).zip(q.chunks(BATCH)).enumerate() {
        let SinCos { sin, cos } = sin_cos_batch(q, scale);
        let angles = sin
            .into_iter()
            .zip(cos)
            .map(|(sin, cos)| SinCos { sin, cos });
        for (k, ((step, &qk), angle)) in steps.iter().zip(q).zip(angles).enumerate() {
            visit(batch * BATCH + k, step, qk, angle);
        }
    }
}

impl Chain {
    #[inline]
    fn check_joint_count(&self, q: &[f64]) -> Result<(), ChainError> {
        if q.len() == self.dq_steps.len() {
            Ok(())
        } else {
            Err(ChainError::JointCount {
                expected: self.dq_steps.len(),
                found: q.len(),
            })
        }
    }

    /// The pose after the first `q.len()` moving joints (no tip offset).
    #[inline(always)]
    fn dq_prefix(&self, q: &[f64]) -> UnitDualQuaternion {
        let mut t = UnitDualQuaternion::IDENTITY;
        sweep(&self.dq_steps, q, 0.5, |k, step, qk, angle| {
            t = match (k, self.joints.first()) {
                (0, Some(first)) => step.motion_with(first.origin, qk, angle),
                _ => step.apply_with(t, qk, angle),
            }
        });
        t
    }

    #[inline(always)]
    fn matrix_prefix(&self, q: &[f64]) -> Iso {
        let mut t = Iso::IDENTITY;
        sweep(&self.matrix_steps, q, 1.0, |k, step, qk, angle| {
            match (k, self.joints.first()) {
                (0, Some(first)) => {
                    t = first.origin_matrix;
                    step.motion_with(&mut t, qk, angle);
                }
                _ => step.apply_with(&mut t, qk, angle),
            }
        });
        t
    }

    /// Forward kinematics: the pose of the tip link in the base frame, as a unit dual
    /// quaternion. One half-angle `sin_cos` per revolute joint, no allocation.
    ///
    /// # Errors
    /// [`ChainError::JointCount`] if `q.len()` differs from [`Chain::dof`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// let p = arm.fk(&[std::f64::consts::FRAC_PI_2]).unwrap().translation();
    /// assert!(p[0].abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15);
    /// assert!(arm.fk(&[0.0, 0.0]).is_err());
    /// ```
    #[inline]
    pub fn fk(&self, q: &[f64]) -> Result<UnitDualQuaternion, ChainError> {
        self.check_joint_count(q)?;
        if let Some((steps, tip)) = &self.dq_tip_axis_steps {
            return Ok(axis_product(steps, q, tip));
        }
        let mut t = UnitDualQuaternion::IDENTITY;
        sweep(&self.dq_tip_steps, q, 0.5, |_, step, qk, angle| {
            t = step.apply_with(t, qk, angle);
        });
        Ok(self.dq_tip_carried.apply(t))
    }

    /// The pose of every link in [`Chain::links`] order into `out`, in one pass.
    ///
    /// # Errors
    /// [`ChainError::JointCount`] for a wrong `q` length, [`ChainError::BufferLength`] if
    /// `out.len()` differs from `links().len()`.
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// use dq_core::UnitDualQuaternion;
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// let mut poses = [UnitDualQuaternion::IDENTITY; 2];
    /// arm.fk_all(&[0.0], &mut poses).unwrap();
    /// assert_eq!(poses[1].translation(), [1.0, 0.0, 0.0]);
    /// ```
    pub fn fk_all(&self, q: &[f64], out: &mut [UnitDualQuaternion]) -> Result<(), ChainError> {
        self.check_joint_count(q)?;
        if out.len() != self.links.len() {
            return Err(ChainError::BufferLength {
                expected: self.links.len(),
                found: out.len(),
            });
        }
        let mut pending = self.links.iter().zip(out.iter_mut()).peekable();
        let mut t = UnitDualQuaternion::IDENTITY;
        let mut emit = |t: UnitDualQuaternion, done: usize| {
            while let Some((link, slot)) = pending.next_if(|(l, _)| l.joints_before == done) {
                *slot = link.dq_step.apply(t);
            }
        };
        emit(t, 0);
        sweep(&self.dq_steps, q, 0.5, |k, step, qk, angle| {
            t = step.apply_with(t, qk, angle);
            emit(t, k + 1);
        });
        Ok(())
    }

    /// The pose of the link called `name` (any link of [`Chain::links`]) in the base frame.
    ///
    /// # Errors
    /// [`ChainError::UnknownLink`] if the chain has no such link, [`ChainError::JointCount`]
    /// for a wrong `q` length.
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.link_pose(&[0.0], "link_1").unwrap().translation(), [1.0, 0.0, 0.0]);
    /// assert!(arm.link_pose(&[0.0], "flange").is_err());
    /// ```
    pub fn link_pose(&self, q: &[f64], name: &str) -> Result<UnitDualQuaternion, ChainError> {
        self.check_joint_count(q)?;
        let link = self.find_link(name)?;
        let prefix = q.get(..link.joints_before).unwrap_or(q);
        Ok(link.dq_step.apply(self.dq_prefix(prefix)))
    }

    fn find_link(&self, name: &str) -> Result<&crate::Link, ChainError> {
        self.links
            .iter()
            .find(|l| l.name == name)
            .ok_or_else(|| ChainError::UnknownLink {
                link: name.to_owned(),
                role: "queried",
            })
    }

    /// Reference forward kinematics with homogeneous matrices (nalgebra), computed from
    /// the model's independently built matrix constants: the tip pose as a 4×4 matrix.
    ///
    /// # Errors
    /// [`ChainError::JointCount`] if `q.len()` differs from [`Chain::dof`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// let m = arm.fk_matrix(&[std::f64::consts::FRAC_PI_2]).unwrap();
    /// assert!((m[(1, 3)] - 1.0).abs() < 1e-15 && (m[(1, 0)] - 1.0).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn fk_matrix(&self, q: &[f64]) -> Result<Matrix4<f64>, ChainError> {
        self.check_joint_count(q)?;
        let mut t = self.matrix_prefix(q);
        self.matrix_tip.apply(&mut t);
        Ok(t.to_matrix4())
    }

    /// Reference counterpart of [`Chain::fk_all`]: every link pose as a 4×4 matrix.
    ///
    /// # Errors
    /// As [`Chain::fk_all`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// let mut poses = [nalgebra::Matrix4::identity(); 2];
    /// arm.fk_all_matrix(&[0.0], &mut poses).unwrap();
    /// assert_eq!(poses[1][(0, 3)], 1.0);
    /// ```
    pub fn fk_all_matrix(&self, q: &[f64], out: &mut [Matrix4<f64>]) -> Result<(), ChainError> {
        self.check_joint_count(q)?;
        if out.len() != self.links.len() {
            return Err(ChainError::BufferLength {
                expected: self.links.len(),
                found: out.len(),
            });
        }
        let mut pending = self.links.iter().zip(out.iter_mut()).peekable();
        let mut t = Iso::IDENTITY;
        let mut emit = |t: &Iso, done: usize| {
            while let Some((link, slot)) = pending.next_if(|(l, _)| l.joints_before == done) {
                let mut pose = *t;
                link.matrix_step.apply(&mut pose);
                *slot = pose.to_matrix4();
            }
        };
        emit(&t, 0);
        sweep(&self.matrix_steps, q, 1.0, |k, step, qk, angle| {
            step.apply_with(&mut t, qk, angle);
            emit(&t, k + 1);
        });
        Ok(())
    }

    /// Reference counterpart of [`Chain::link_pose`].
    ///
    /// # Errors
    /// As [`Chain::link_pose`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.link_pose_matrix(&[0.0], "link_1").unwrap()[(0, 3)], 1.0);
    /// ```
    pub fn link_pose_matrix(&self, q: &[f64], name: &str) -> Result<Matrix4<f64>, ChainError> {
        self.check_joint_count(q)?;
        let link = self.find_link(name)?;
        let prefix = q.get(..link.joints_before).unwrap_or(q);
        let mut t = self.matrix_prefix(prefix);
        link.matrix_step.apply(&mut t);
        Ok(t.to_matrix4())
    }
}
