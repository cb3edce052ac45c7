//! Chains from Denavit–Hartenberg tables, standard and modified (Craig) conventions.

use dq_core::{Quaternion, UnitDualQuaternion};

use crate::matrix_steps::Iso;
use crate::model::{Builder, JointSpec};
use crate::{Chain, ChainError, JointKind, JointLimits};

/// Which Denavit–Hartenberg convention a table uses.
///
/// ```
/// use chain::{Chain, DhConvention, DhJoint};
/// let row = [DhJoint::revolute(0.0, 1.0, 0.0, 0.0)];
/// let a = Chain::from_dh(DhConvention::Standard, &row).unwrap();
/// let b = Chain::from_dh(DhConvention::Modified, &row).unwrap();
/// // Standard puts `a` after the joint rotation, modified before it.
/// assert!((a.fk(&[1.0]).unwrap().translation()[1] - 1f64.sin()).abs() < 1e-15);
/// assert_eq!(b.fk(&[1.0]).unwrap().translation()[1], 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DhConvention {
    /// Link transform `Rz(θ) · Tz(d) · Tx(a) · Rx(α)` (UR's published tables).
    Standard,
    /// Craig's modified convention: `Rx(α) · Tx(a) · Rz(θ) · Tz(d)`.
    Modified,
}

/// One row of a DH table. For a revolute joint `θ = q + theta` (`theta` is the joint's
/// offset) and `d` is constant; for a prismatic joint `d = q + d` and `theta` is constant.
/// Lengths in metres, angles in radians.
///
/// ```
/// use chain::{DhJoint, JointKind};
/// let row = DhJoint::prismatic(0.1, 0.0, 0.0, 0.0).with_limits(0.0, 0.5);
/// assert_eq!(row.kind, JointKind::Prismatic);
/// assert_eq!(row.limits.unwrap().upper, 0.5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhJoint {
    /// Link offset along the joint's z axis.
    pub d: f64,
    /// Link length along the common normal (x).
    pub a: f64,
    /// Link twist about x.
    pub alpha: f64,
    /// Joint angle offset (revolute) or fixed joint angle (prismatic).
    pub theta: f64,
    /// [`JointKind::Revolute`], [`JointKind::Continuous`] or [`JointKind::Prismatic`].
    pub kind: JointKind,
    /// Position limits, if any.
    pub limits: Option<JointLimits>,
}

impl DhJoint {
    /// A revolute row without limits: `(d, a, α, θ offset)`.
    ///
    /// ```
    /// let row = chain::DhJoint::revolute(0.089159, 0.0, std::f64::consts::FRAC_PI_2, 0.0);
    /// assert_eq!(row.d, 0.089159);
    /// ```
    #[must_use]
    pub fn revolute(d: f64, a: f64, alpha: f64, theta: f64) -> Self {
        Self {
            d,
            a,
            alpha,
            theta,
            kind: JointKind::Revolute,
            limits: None,
        }
    }

    /// A prismatic row without limits: `(d offset, a, α, θ)`.
    ///
    /// ```
    /// let row = chain::DhJoint::prismatic(0.0, 0.2, 0.0, 0.0);
    /// assert_eq!(row.kind, chain::JointKind::Prismatic);
    /// ```
    #[must_use]
    pub fn prismatic(d: f64, a: f64, alpha: f64, theta: f64) -> Self {
        Self {
            kind: JointKind::Prismatic,
            ..Self::revolute(d, a, alpha, theta)
        }
    }

    /// The same row with position limits `[lower, upper]`.
    ///
    /// ```
    /// let row = chain::DhJoint::revolute(0.0, 0.0, 0.0, 0.0).with_limits(-3.0, 3.0);
    /// assert_eq!(row.limits.unwrap().lower, -3.0);
    /// ```
    #[must_use]
    pub fn with_limits(self, lower: f64, upper: f64) -> Self {
        Self {
            limits: Some(JointLimits { lower, upper }),
            ..self
        }
    }
}

fn dq_rot_x(angle: f64) -> UnitDualQuaternion {
    UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(angle), [0.0; 3])
}

fn dq_rot_z(angle: f64) -> UnitDualQuaternion {
    UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(angle), [0.0; 3])
}

fn dq_translation(v: [f64; 3]) -> UnitDualQuaternion {
    UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, v)
}

/// Checks that `limits` are usable: no NaN, `lower ≤ upper`.
pub(crate) fn check_limits(joint: &str, limits: Option<JointLimits>) -> Result<(), ChainError> {
    match limits {
        Some(JointLimits { lower, upper }) if lower.is_nan() || upper.is_nan() || lower > upper => {
            Err(ChainError::InvalidLimits {
                joint: joint.to_owned(),
                lower,
                upper,
            })
        }
        _ => Ok(()),
    }
}

impl Chain {
    /// Builds a chain from a DH table. Joints are named `joint_1`…`joint_n`, links
    /// `link_0` (the base) … `link_n` (the tip, DH frame n); joint axes are the DH z axes.
    ///
    /// # Errors
    /// [`ChainError::NonFiniteDh`] for a NaN/infinite parameter,
    /// [`ChainError::InvalidLimits`] for NaN limits or `lower > upper`.
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// use std::f64::consts::FRAC_PI_2;
    /// // UR5, UR's published table (d, a, α).
    /// let ur5 = Chain::from_dh(DhConvention::Standard, &[
    ///     DhJoint::revolute(0.089159, 0.0, FRAC_PI_2, 0.0),
    ///     DhJoint::revolute(0.0, -0.425, 0.0, 0.0),
    ///     DhJoint::revolute(0.0, -0.39225, 0.0, 0.0),
    ///     DhJoint::revolute(0.10915, 0.0, FRAC_PI_2, 0.0),
    ///     DhJoint::revolute(0.09465, 0.0, -FRAC_PI_2, 0.0),
    ///     DhJoint::revolute(0.0823, 0.0, 0.0, 0.0),
    /// ]).unwrap();
    /// let p = ur5.fk(&[0.0; 6]).unwrap().translation();
    /// assert!((p[0] + 0.81725).abs() < 1e-12 && (p[1] + 0.19145).abs() < 1e-12);
    /// ```
    pub fn from_dh(convention: DhConvention, rows: &[DhJoint]) -> Result<Chain, ChainError> {
        let mut b = Builder::new();
        b.link("link_0");
        for (row, j) in rows.iter().enumerate() {
            let name = format!("joint_{}", row + 1);
            for (field, value) in [
                ("a", j.a),
                ("alpha", j.alpha),
                ("d", j.d),
                ("theta", j.theta),
            ] {
                if !value.is_finite() {
                    return Err(ChainError::NonFiniteDh { row, field, value });
                }
            }
            check_limits(&name, j.limits)?;
            let prismatic = !j.kind.is_rotational();
            let spec = JointSpec {
                name,
                child_link: format!("link_{}", row + 1),
                kind: j.kind,
                axis: [0.0, 0.0, 1.0],
                limits: j.limits,
            };
            match (convention, prismatic) {
                (DhConvention::Standard, false) => {
                    b.constant(dq_rot_z(j.theta), Iso::rot_z(j.theta));
                    b.joint(spec, false);
                    b.constant(
                        dq_translation([j.a, 0.0, j.d]),
                        Iso::translation([j.a, 0.0, j.d]),
                    );
                    b.constant(dq_rot_x(j.alpha), Iso::rot_x(j.alpha));
                }
                (DhConvention::Standard, true) => {
                    b.constant(dq_rot_z(j.theta), Iso::rot_z(j.theta));
                    b.constant(
                        dq_translation([0.0, 0.0, j.d]),
                        Iso::translation([0.0, 0.0, j.d]),
                    );
                    b.joint(spec, false);
                    b.constant(
                        dq_translation([j.a, 0.0, 0.0]),
                        Iso::translation([j.a, 0.0, 0.0]),
                    );
                    b.constant(dq_rot_x(j.alpha), Iso::rot_x(j.alpha));
                }
                (DhConvention::Modified, false) => {
                    b.constant(dq_rot_x(j.alpha), Iso::rot_x(j.alpha));
                    b.constant(
                        dq_translation([j.a, 0.0, 0.0]),
                        Iso::translation([j.a, 0.0, 0.0]),
                    );
                    b.constant(dq_rot_z(j.theta), Iso::rot_z(j.theta));
                    b.joint(spec, false);
                    b.constant(
                        dq_translation([0.0, 0.0, j.d]),
                        Iso::translation([0.0, 0.0, j.d]),
                    );
                }
                (DhConvention::Modified, true) => {
                    b.constant(dq_rot_x(j.alpha), Iso::rot_x(j.alpha));
                    b.constant(
                        dq_translation([j.a, 0.0, 0.0]),
                        Iso::translation([j.a, 0.0, 0.0]),
                    );
                    b.constant(dq_rot_z(j.theta), Iso::rot_z(j.theta));
                    b.constant(
                        dq_translation([0.0, 0.0, j.d]),
                        Iso::translation([0.0, 0.0, j.d]),
                    );
                    b.joint(spec, false);
                }
            }
            b.link(&format!("link_{}", row + 1));
        }
        let tip = format!("link_{}", rows.len());
        Ok(b.finish("link_0", &tip))
    }
}
