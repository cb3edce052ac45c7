//! Jacobians of a chain: the geometric Jacobian (6×n) at the tip or at any link, and the
//! dual-quaternion pose Jacobian (8×n) of the tip.
//!
//! Both come from one forward-kinematics pass (the same specialised products as
//! [`Chain::fk`], one half-angle `sin_cos` per revolute joint, no other trigonometry) that
//! records, per moving joint, its motion as a line in the base frame: the unit axis `ω` and
//! the moment `m = p × ω` about the base origin (`p` any point of the axis) for a rotation,
//! `ω = 0` and `m = axis` for a translation. The joint's velocity twist is then `ξ = ω + ε m`
//! and, for the tip pose `x`:
//!
//! - geometric column: linear velocity of the tip point `m + ω × p_tip` (which is
//!   `ω × (p_tip − p)` for a revolute joint, the axis for a prismatic one), angular `ω`;
//! - pose column: `∂x/∂qᵢ = ½ ξᵢ x`, eight coefficients `[w, x, y, z]` of the real part, then
//!   of the dual part.
//!
//! The buffers are caller-owned columns (`&mut [[f64; 6]]`, `&mut [[f64; 8]]`), one per
//! moving joint, so nothing allocates.

use dq_core::{Quaternion, UnitDualQuaternion};

use crate::{Chain, ChainError};

#[inline(always)]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Chain {
    /// Checks that `q` holds one value and the Jacobian buffer one column per moving joint.
    #[inline]
    fn check_jacobian_lengths(&self, q: usize, columns: usize) -> Result<(), ChainError> {
        match [q, columns].into_iter().find(|&n| n != self.dof()) {
            None => Ok(()),
            Some(found) => Err(ChainError::JointCount {
                expected: self.dof(),
                found,
            }),
        }
    }

    /// One FK pass over the first `joints` moving joints: calls `record(i, ω, m)` with each
    /// joint's line (direction `ω` and moment `m`, base frame; see the module docs) and
    /// returns the pose after those joints. `joints ≤ q.len()` is the caller's
    /// responsibility.
    #[inline(always)]
    fn joint_lines(
        &self,
        q: &[f64],
        joints: usize,
        mut record: impl FnMut(usize, [f64; 3], [f64; 3]),
    ) -> UnitDualQuaternion {
        let mut t = UnitDualQuaternion::IDENTITY;
        for (i, ((step, joint), &qi)) in self
            .dq_steps
            .iter()
            .zip(&self.joints)
            .zip(q)
            .take(joints)
            .enumerate()
        {
            // The motion leaves the axis (and, for a rotation, every point of it) fixed, so
            // the frame after the motion gives the same line as the frame before it.
            t = step.apply(t, qi);
            let w = t.transform_vector(joint.axis);
            if step.prismatic {
                record(i, [0.0; 3], w);
            } else {
                record(i, w, cross(t.translation(), w));
            }
        }
        t
    }

    /// Fills `columns` with geometric Jacobian columns at `point` of the first
    /// `columns.len()` joints, from one pass; returns the pose after them.
    #[inline(always)]
    fn geometric_columns(
        &self,
        q: &[f64],
        columns: &mut [[f64; 6]],
        finish: impl FnOnce(UnitDualQuaternion) -> UnitDualQuaternion,
    ) -> UnitDualQuaternion {
        let after = self.joint_lines(q, columns.len(), |i, w, m| {
            if let Some(c) = columns.get_mut(i) {
                *c = [m[0], m[1], m[2], w[0], w[1], w[2]];
            }
        });
        let pose = finish(after);
        Self::lines_to_geometric(columns, pose.translation());
        pose
    }

    /// Turns the lines `[m, ω]` in `columns` into geometric Jacobian columns at `point`.
    #[inline(always)]
    fn lines_to_geometric(columns: &mut [[f64; 6]], point: [f64; 3]) {
        for c in columns {
            let v = cross([c[3], c[4], c[5]], point);
            c[0] += v[0];
            c[1] += v[1];
            c[2] += v[2];
        }
    }

    /// The geometric Jacobian of the tip in the base frame, written into `out` (one column
    /// per moving joint, `out.len() == dof()`): column `i` is `[v; ω]`, the linear velocity
    /// of the tip point (rows 0–2) and the angular velocity (rows 3–5) per unit speed of
    /// joint `i` — `[ω × (p_tip − p_joint); ω]` for a revolute joint, `[axis; 0]` for a
    /// prismatic one. Returns the tip pose (the same as [`Chain::fk`]), computed in the same
    /// single pass.
    ///
    /// # Errors
    /// [`ChainError::JointCount`] if `q.len()` or `out.len()` differs from [`Chain::dof`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// // Planar 2R arm with unit links, stretched along x.
    /// let arm = Chain::from_dh(DhConvention::Standard, &[
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    /// ]).unwrap();
    /// let mut j = [[0.0; 6]; 2];
    /// let tip = arm.jacobian(&[0.0, 0.0], &mut j).unwrap();
    /// assert_eq!(tip.translation(), [2.0, 0.0, 0.0]);
    /// // Joint 1 moves the tip (2 m out) at 2 m/s along y, joint 2 at 1 m/s; both about z.
    /// assert_eq!(j[0], [0.0, 2.0, 0.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(j[1], [0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    /// ```
    pub fn jacobian(
        &self,
        q: &[f64],
        out: &mut [[f64; 6]],
    ) -> Result<UnitDualQuaternion, ChainError> {
        self.check_jacobian_lengths(q.len(), out.len())?;
        Ok(self.geometric_columns(q, out, |t| self.dq_tip.apply(t)))
    }

    /// The geometric Jacobian of the link at position `link` of [`Chain::links`] (layout
    /// as in [`Chain::jacobian`]): the columns of joints beyond the link are zero. Returns
    /// the link's pose (as [`Chain::link_pose`]).
    ///
    /// # Errors
    /// [`ChainError::UnknownLink`] if `link ≥ links().len()`, [`ChainError::JointCount`]
    /// if `q.len()` or `out.len()` differs from [`Chain::dof`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    /// ]).unwrap();
    /// let elbow = arm.link_index("link_1").unwrap();
    /// let mut j = [[0.0; 6]; 2];
    /// let pose = arm.link_jacobian_at(&[0.0, 0.0], elbow, &mut j).unwrap();
    /// assert_eq!(pose.translation(), [1.0, 0.0, 0.0]);
    /// assert_eq!(j, [[0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0; 6]]);
    /// ```
    pub fn link_jacobian_at(
        &self,
        q: &[f64],
        link: usize,
        out: &mut [[f64; 6]],
    ) -> Result<UnitDualQuaternion, ChainError> {
        self.check_jacobian_lengths(q.len(), out.len())?;
        let Some(l) = self.links().get(link) else {
            return Err(ChainError::UnknownLink {
                link: format!("#{link} (the chain has {} links)", self.links().len()),
                role: "queried",
            });
        };
        let (moving, fixed) = out.split_at_mut(l.joints_before().min(out.len()));
        fixed.fill([0.0; 6]);
        Ok(self.geometric_columns(q, moving, |t| l.dq_step.apply(t)))
    }

    /// [`Chain::link_jacobian_at`] for the link called `name`.
    ///
    /// # Errors
    /// [`ChainError::UnknownLink`] if the chain has no such link, [`ChainError::JointCount`]
    /// if `q.len()` or `out.len()` differs from [`Chain::dof`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[
    ///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
    ///     DhJoint::prismatic(0.0, 0.0, 0.0, 0.0),
    /// ]).unwrap();
    /// let mut j = [[0.0; 6]; 2];
    /// arm.link_jacobian(&[0.0, 0.5], "link_2", &mut j).unwrap();
    /// // The prismatic joint slides along the base z axis.
    /// assert_eq!(j[1], [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    /// assert!(arm.link_jacobian(&[0.0, 0.5], "tool0", &mut j).is_err());
    /// ```
    pub fn link_jacobian(
        &self,
        q: &[f64],
        name: &str,
        out: &mut [[f64; 6]],
    ) -> Result<UnitDualQuaternion, ChainError> {
        let Some(index) = self.link_index(name) else {
            return Err(ChainError::UnknownLink {
                link: name.to_owned(),
                role: "queried",
            });
        };
        self.link_jacobian_at(q, index, out)
    }

    /// The dual-quaternion pose Jacobian of the tip, written into `out` (one column per
    /// moving joint, `out.len() == dof()`): column `i` holds `∂x/∂qᵢ`, the derivative of the
    /// eight coefficients of the tip's unit dual quaternion `x` (real `[w, x, y, z]`, then
    /// dual `[w, x, y, z]`, as [`Chain::fk`] returns it — same sign). It is `½ ξᵢ x`, with
    /// `ξᵢ` the joint's twist in the base frame. Returns the tip pose `x`.
    ///
    /// # Errors
    /// [`ChainError::JointCount`] if `q.len()` or `out.len()` differs from [`Chain::dof`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.0, 0.0, 0.0)]).unwrap();
    /// let mut j = [[0.0; 8]; 1];
    /// let x = arm.pose_jacobian(&[0.0], &mut j).unwrap();
    /// // x(q) = cos(q/2) + k sin(q/2): the derivative at 0 is ½ k.
    /// assert_eq!(x.real().w, 1.0);
    /// assert_eq!(j[0], [0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0]);
    /// ```
    pub fn pose_jacobian(
        &self,
        q: &[f64],
        out: &mut [[f64; 8]],
    ) -> Result<UnitDualQuaternion, ChainError> {
        self.check_jacobian_lengths(q.len(), out.len())?;
        let after = self.joint_lines(q, out.len(), |i, w, m| {
            if let Some(c) = out.get_mut(i) {
                *c = [w[0], w[1], w[2], m[0], m[1], m[2], 0.0, 0.0];
            }
        });
        let x = self.dq_tip.apply(after);
        let (r, d) = (x.real(), x.dual());
        for c in out.iter_mut() {
            let omega = Quaternion::pure([0.5 * c[0], 0.5 * c[1], 0.5 * c[2]]);
            let moment = Quaternion::pure([0.5 * c[3], 0.5 * c[4], 0.5 * c[5]]);
            // ½ (ω + ε m)(r + ε d) = ½ ω r + ε ½ (ω d + m r)
            let real = omega * r;
            let dual = omega * d + moment * r;
            *c = [
                real.w, real.x, real.y, real.z, dual.w, dual.x, dual.y, dual.z,
            ];
        }
        Ok(x)
    }
}
