//! The immutable chain model: joints, link frames and the precomputed products.

use dq_core::UnitDualQuaternion;

use crate::axes::AxisKind;
use crate::axis_steps::{AxisStep, AxisTip};
use crate::carried::carried_rotation_steps;
use crate::dq_steps::{DqConstant, DqJointStep};
use crate::matrix_steps::{Iso, MatrixConstant, MatrixJointStep};

/// The type of a moving joint.
///
/// ```
/// use chain::JointKind;
/// assert!(JointKind::Continuous.is_rotational());
/// assert!(!JointKind::Prismatic.is_rotational());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about the axis, within position limits.
    Revolute,
    /// Rotation about the axis without position limits.
    Continuous,
    /// Translation along the axis.
    Prismatic,
}

impl JointKind {
    /// Whether the joint rotates (revolute or continuous) rather than slides.
    ///
    /// ```
    /// assert!(chain::JointKind::Revolute.is_rotational());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_rotational(self) -> bool {
        !matches!(self, Self::Prismatic)
    }
}

/// Position limits of a joint, in radians or metres. A bound may be infinite (URDF 1.2
/// omits missing limits); NaN and `lower > upper` are rejected when the chain is built.
///
/// ```
/// use chain::JointLimits;
/// let l = JointLimits { lower: -1.0, upper: 1.0 };
/// assert!(l.contains(0.5) && !l.contains(1.5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

impl JointLimits {
    /// Whether `value` lies within `[lower, upper]`.
    ///
    /// ```
    /// let l = chain::JointLimits { lower: 0.0, upper: 2.0 };
    /// assert!(l.contains(2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn contains(self, value: f64) -> bool {
        self.lower <= value && value <= self.upper
    }
}

/// One moving joint of a [`Chain`]: its transform is `origin · motion(q)`, where the motion
/// is a rotation by `q` about `axis` (revolute, continuous) or a translation by `q · axis`
/// (prismatic), both in the frame after `origin`.
///
/// ```
/// use chain::{Chain, DhConvention, DhJoint};
/// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
/// let j = &arm.joints()[0];
/// assert_eq!((j.name(), j.child_link(), j.axis()), ("joint_1", "link_1", [0.0, 0.0, 1.0]));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub(crate) name: String,
    pub(crate) child_link: String,
    pub(crate) kind: JointKind,
    pub(crate) axis: [f64; 3],
    pub(crate) origin: UnitDualQuaternion,
    pub(crate) origin_matrix: Iso,
    pub(crate) limits: Option<JointLimits>,
    pub(crate) reversed: bool,
}

impl Joint {
    /// The joint's name (URDF name, or `joint_1`… for DH tables).
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.joints()[0].name(), "joint_1");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The link that follows this joint along the chain (for a joint traversed against its
    /// URDF direction, see [`Joint::is_reversed`], that is the URDF parent link).
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.joints()[0].child_link(), "link_1");
    /// ```
    #[must_use]
    pub fn child_link(&self) -> &str {
        &self.child_link
    }

    /// The joint type.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint, JointKind};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.joints()[0].kind(), JointKind::Revolute);
    /// ```
    #[must_use]
    pub fn kind(&self) -> JointKind {
        self.kind
    }

    /// The unit axis of motion in the frame after [`Joint::origin`] (normalised from the
    /// URDF; negated for a reversed joint, so that the chain's joint value is the URDF's).
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.joints()[0].axis(), [0.0, 0.0, 1.0]);
    /// ```
    #[must_use]
    pub fn axis(&self) -> [f64; 3] {
        self.axis
    }

    /// The constant transform from the frame after the previous moving joint (or the base
    /// frame) to this joint's frame, before its motion. Fixed joints are folded in.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.joints()[0].origin().translation(), [0.0; 3]);
    /// ```
    #[must_use]
    pub fn origin(&self) -> UnitDualQuaternion {
        self.origin
    }

    /// Position limits; `None` for a continuous joint (or a URDF joint without limits).
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.joints()[0].limits(), None);
    /// ```
    #[must_use]
    pub fn limits(&self) -> Option<JointLimits> {
        self.limits
    }

    /// Whether the chain runs through this joint from its URDF child to its URDF parent
    /// (a base link below the tip's branch). The joint value keeps the URDF's meaning.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert!(!arm.joints()[0].is_reversed());
    /// ```
    #[must_use]
    pub fn is_reversed(&self) -> bool {
        self.reversed
    }
}

/// A named link frame rigidly attached to the chain: its pose is the pose after the first
/// [`Link::joints_before`] moving joints, times [`Link::offset`].
///
/// ```
/// use chain::{Chain, DhConvention, DhJoint};
/// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
/// let tip = &arm.links()[1];
/// assert_eq!((tip.name(), tip.joints_before()), ("link_1", 1));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    pub(crate) name: String,
    pub(crate) joints_before: usize,
    pub(crate) offset: UnitDualQuaternion,
    pub(crate) offset_matrix: Iso,
    pub(crate) dq_step: DqConstant,
    pub(crate) matrix_step: MatrixConstant,
}

impl Link {
    /// The link's name.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.links()[0].name(), "link_0");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// How many moving joints of the chain lie between the base and this link.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.links()[0].joints_before(), 0);
    /// ```
    #[must_use]
    pub fn joints_before(&self) -> usize {
        self.joints_before
    }

    /// The constant transform from the frame after moving joint number
    /// [`Link::joints_before`] (the base frame if 0) to this link.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// let p = arm.links()[1].offset().translation();
    /// assert!((p[0] - 0.5).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn offset(&self) -> UnitDualQuaternion {
        self.offset
    }

    pub(crate) fn new(
        name: String,
        joints_before: usize,
        offset: UnitDualQuaternion,
        offset_matrix: Iso,
    ) -> Self {
        Self {
            name,
            joints_before,
            offset,
            offset_matrix,
            dq_step: DqConstant::of(offset),
            matrix_step: MatrixConstant::of(offset_matrix),
        }
    }
}

/// An immutable serial kinematic chain from a base link to a tip link.
///
/// Built once (from URDF with [`Chain::from_urdf_str`] / [`Chain::from_urdf_file`], or from
/// a DH table with [`Chain::from_dh`]); forward kinematics reads it and never mutates it.
/// The tip pose is `origin₁ · motion₁(q₁) · … · originₙ · motionₙ(qₙ) · tip_offset`.
///
/// ```
/// use chain::{Chain, DhConvention, DhJoint};
/// let arm = Chain::from_dh(DhConvention::Standard, &[
///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
///     DhJoint::revolute(0.0, 1.0, 0.0, 0.0),
/// ]).unwrap();
/// let p = arm.fk(&[std::f64::consts::FRAC_PI_2, 0.0]).unwrap().translation();
/// assert!(p[0].abs() < 1e-15 && (p[1] - 2.0).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    pub(crate) base_link: String,
    pub(crate) tip_link: String,
    pub(crate) joints: Vec<Joint>,
    pub(crate) links: Vec<Link>,
    pub(crate) tip_offset: UnitDualQuaternion,
    pub(crate) tip_offset_matrix: Iso,
    pub(crate) dq_steps: Vec<DqJointStep>,
    /// The tip pose's steps with the coordinate-axis rotations carried to the end
    /// ([`crate::carried::carried_rotation_steps`]).
    pub(crate) dq_tip_steps: Vec<DqJointStep>,
    pub(crate) dq_tip_carried: DqConstant,
    /// `dq_tip_steps` and `dq_tip_carried` as coordinate-axis data, when every one of them
    /// is such a step.
    pub(crate) dq_tip_axis_steps: Option<(Vec<AxisStep>, AxisTip)>,
    pub(crate) matrix_steps: Vec<MatrixJointStep>,
    pub(crate) dq_tip: DqConstant,
    pub(crate) matrix_tip: MatrixConstant,
    /// Names of the fixed joints folded into the constants (so that asking to lock one
    /// can say it is fixed rather than unknown).
    pub(crate) fixed_joints: Vec<String>,
    /// The joints held at a value and folded into the constants, in chain order.
    pub(crate) locked: Vec<crate::LockedJoint>,
}

impl Chain {
    /// Assembles a chain and precomputes its specialised products. `links` must be sorted
    /// by `joints_before`.
    pub(crate) fn assemble(
        base_link: String,
        tip_link: String,
        joints: Vec<Joint>,
        links: Vec<Link>,
        tip_offset: UnitDualQuaternion,
        tip_offset_matrix: Iso,
    ) -> Self {
        debug_assert!(
            links
                .windows(2)
                .all(|w| w[0].joints_before <= w[1].joints_before)
        );
        let dq_steps = joints
            .iter()
            .map(|j| DqJointStep {
                origin: DqConstant::of(j.origin),
                axis: AxisKind::of(j.axis),
                prismatic: !j.kind.is_rotational(),
            })
            .collect();
        let motions: Vec<_> = joints
            .iter()
            .map(|j| (j.origin, j.axis, !j.kind.is_rotational()))
            .collect();
        let (dq_tip_steps, carried_tip) = carried_rotation_steps(&motions, tip_offset);
        let dq_tip_carried = DqConstant::of(carried_tip);
        let dq_tip_axis_steps = dq_tip_steps
            .iter()
            .map(AxisStep::of)
            .collect::<Option<Vec<_>>>()
            .filter(|steps| !steps.is_empty())
            .map(|steps| (steps, AxisTip::of(&dq_tip_carried)));
        let matrix_steps = joints
            .iter()
            .map(|j| MatrixJointStep {
                origin: MatrixConstant::of(j.origin_matrix),
                axis: AxisKind::of(j.axis),
                prismatic: !j.kind.is_rotational(),
            })
            .collect();
        Self {
            base_link,
            tip_link,
            joints,
            links,
            dq_tip: DqConstant::of(tip_offset),
            matrix_tip: MatrixConstant::of(tip_offset_matrix),
            tip_offset,
            tip_offset_matrix,
            dq_steps,
            dq_tip_steps,
            dq_tip_carried,
            dq_tip_axis_steps,
            matrix_steps,
            fixed_joints: Vec::new(),
            locked: Vec::new(),
        }
    }

    /// The moving joints, base to tip.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.joints().len(), 1);
    /// ```
    #[must_use]
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The number of moving joints (degrees of freedom).
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.dof(), 1);
    /// ```
    #[inline]
    #[must_use]
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The base link: poses are expressed in its frame.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.base_link(), "link_0");
    /// ```
    #[must_use]
    pub fn base_link(&self) -> &str {
        &self.base_link
    }

    /// The tip link: [`Chain::fk`] returns its pose.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.tip_link(), "link_1");
    /// ```
    #[must_use]
    pub fn tip_link(&self) -> &str {
        &self.tip_link
    }

    /// The constant transform from the frame after the last moving joint to the tip link.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert!((arm.tip_offset().translation()[0] - 0.5).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn tip_offset(&self) -> UnitDualQuaternion {
        self.tip_offset
    }

    /// Every link frame the chain carries: the links along the chain and those hanging off
    /// it by fixed joints, sorted by [`Link::joints_before`] (base side first). This is the
    /// order [`Chain::fk_all`] writes in.
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// let names: Vec<_> = arm.links().iter().map(|l| l.name()).collect();
    /// assert_eq!(names, ["link_0", "link_1"]);
    /// ```
    #[must_use]
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The position of the link called `name` in [`Chain::links`].
    ///
    /// ```
    /// # use chain::{Chain, DhConvention, DhJoint};
    /// # let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// assert_eq!(arm.link_index("link_1"), Some(1));
    /// assert_eq!(arm.link_index("nope"), None);
    /// ```
    #[must_use]
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// The same chain with a tool centre point appended: a new tip link `tcp` at
    /// `old tip · tcp`. A link already called `tcp` is replaced.
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 0.5, 0.0, 0.0)]).unwrap();
    /// let tool = arm.with_tool(UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.1, 0.0, 0.0]));
    /// assert_eq!(tool.tip_link(), "tcp");
    /// assert!((tool.fk(&[0.0]).unwrap().translation()[0] - 0.6).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn with_tool(&self, tcp: UnitDualQuaternion) -> Chain {
        let tip_offset = self.tip_offset * tcp;
        let tip_offset_matrix = self.tip_offset_matrix * Iso::from_dual_quaternion(tcp);
        let mut links: Vec<Link> = self
            .links
            .iter()
            .filter(|l| l.name != "tcp")
            .cloned()
            .collect();
        links.push(Link::new(
            "tcp".to_owned(),
            self.dof(),
            tip_offset,
            tip_offset_matrix,
        ));
        Chain {
            fixed_joints: self.fixed_joints.clone(),
            locked: self.locked.clone(),
            ..Chain::assemble(
                self.base_link.clone(),
                "tcp".to_owned(),
                self.joints.clone(),
                links,
                tip_offset,
                tip_offset_matrix,
            )
        }
    }
}

/// Accumulates constants, joints and link frames while walking a chain from base to tip.
pub(crate) struct Builder {
    acc: UnitDualQuaternion,
    acc_matrix: Iso,
    joints: Vec<Joint>,
    links: Vec<Link>,
    fixed_joints: Vec<String>,
}

/// A moving joint as the builders describe it.
pub(crate) struct JointSpec {
    pub(crate) name: String,
    pub(crate) child_link: String,
    pub(crate) kind: JointKind,
    /// Unit axis.
    pub(crate) axis: [f64; 3],
    pub(crate) limits: Option<JointLimits>,
}

impl JointSpec {
    /// The description of an existing joint, to rebuild a chain from it.
    pub(crate) fn of(joint: &Joint) -> Self {
        Self {
            name: joint.name.clone(),
            child_link: joint.child_link.clone(),
            kind: joint.kind,
            axis: joint.axis,
            limits: joint.limits,
        }
    }
}

impl Builder {
    pub(crate) fn new() -> Self {
        Self {
            acc: UnitDualQuaternion::IDENTITY,
            acc_matrix: Iso::IDENTITY,
            joints: Vec::new(),
            links: Vec::new(),
            fixed_joints: Vec::new(),
        }
    }

    /// Notes the name of a fixed joint that was folded into the constants.
    pub(crate) fn fixed_joint(&mut self, name: &str) {
        self.fixed_joints.push(name.to_owned());
    }

    /// Appends a constant transform (given twice, built independently).
    pub(crate) fn constant(&mut self, dq: UnitDualQuaternion, matrix: Iso) {
        self.acc *= dq;
        self.acc_matrix = self.acc_matrix * matrix;
    }

    /// Appends a moving joint: the accumulated constant becomes its origin.
    pub(crate) fn joint(&mut self, spec: JointSpec, reversed: bool) {
        self.joints.push(Joint {
            name: spec.name,
            child_link: spec.child_link,
            kind: spec.kind,
            axis: spec.axis,
            origin: self.acc,
            origin_matrix: self.acc_matrix,
            limits: spec.limits,
            reversed,
        });
        self.acc = UnitDualQuaternion::IDENTITY;
        self.acc_matrix = Iso::IDENTITY;
    }

    /// Records the current frame as the link `name`; returns its place (joints before, and
    /// the offset as dual quaternion and matrix).
    pub(crate) fn link(&mut self, name: &str) -> (usize, UnitDualQuaternion, Iso) {
        let at = (self.joints.len(), self.acc, self.acc_matrix);
        self.links
            .push(Link::new(name.to_owned(), at.0, at.1, at.2));
        at
    }

    /// Records the link `name` at `offset` from the current frame.
    pub(crate) fn link_at(&mut self, name: &str, offset: UnitDualQuaternion, matrix: Iso) {
        self.links.push(Link::new(
            name.to_owned(),
            self.joints.len(),
            self.acc * offset,
            self.acc_matrix * matrix,
        ));
    }

    /// Adds a link off the chain at a known place.
    pub(crate) fn side_link(
        &mut self,
        name: &str,
        joints_before: usize,
        offset: UnitDualQuaternion,
        matrix: Iso,
    ) {
        self.links
            .push(Link::new(name.to_owned(), joints_before, offset, matrix));
    }

    /// Finishes the chain at the current frame, the tip link `tip`.
    pub(crate) fn finish(mut self, base: &str, tip: &str) -> Chain {
        self.links.sort_by_key(|l| l.joints_before);
        Chain {
            fixed_joints: self.fixed_joints,
            ..Chain::assemble(
                base.to_owned(),
                tip.to_owned(),
                self.joints,
                self.links,
                self.acc,
                self.acc_matrix,
            )
        }
    }
}
