//! The fast representation of a chain: each constant as a unit dual quaternion classified
//! into the cheapest product that reproduces it (a pure translation, a rotation about a
//! coordinate axis by a known angle, a quarter turn, or a general rotation), and the joint
//! steps of the dual-quaternion forward kinematics built from them.

use dq_core::{Quaternion, SinCos, UnitDualQuaternion, fast::sin_cos};

use crate::axes::{Axis, AxisKind, JointStep, SNAP, snap_translation, unit_sin_cos};

/// A URDF origin as a unit dual quaternion: `Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll)`.
pub(crate) fn dq_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> UnitDualQuaternion {
    let r = Quaternion::rot_z(rpy[2]) * Quaternion::rot_y(rpy[1]) * Quaternion::rot_x(rpy[0]);
    UnitDualQuaternion::from_rotation_translation(r, xyz)
}

/// The rotation part of a constant, as a dual-quaternion product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum DqRotation {
    Identity,
    /// A quarter turn about a coordinate axis (half-angle cosine = |sine| = √½): the
    /// product needs no multiplies but the final scaling by √½.
    Quarter(Axis, bool),
    /// Rotation about x, by the half angle's sine and cosine.
    X(SinCos),
    Y(SinCos),
    Z(SinCos),
    General(Quaternion),
}

/// The translation part of a constant, stored as half the translation (the dual part of
/// `Trans(v)` is `½ v`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum DqTranslation {
    None,
    X(f64),
    Y(f64),
    Z(f64),
    General(Quaternion),
}

impl DqTranslation {
    fn of(v: [f64; 3]) -> Self {
        match snap_translation(v) {
            [0.0, 0.0, 0.0] => Self::None,
            [x, 0.0, 0.0] => Self::X(0.5 * x),
            [0.0, y, 0.0] => Self::Y(0.5 * y),
            [0.0, 0.0, z] => Self::Z(0.5 * z),
            [x, y, z] => Self::General(Quaternion::pure([0.5 * x, 0.5 * y, 0.5 * z])),
        }
    }

    /// `t · Trans(v)`: the dual part gains `real · ½v`; along a coordinate axis that
    /// product is a signed permutation of `real` (4 multiplies instead of 16).
    #[inline(always)]
    fn apply(&self, t: UnitDualQuaternion) -> UnitDualQuaternion {
        let r = t.real();
        let d = t.dual();
        let add = match *self {
            Self::None => return t,
            // r · (h i), r · (h j), r · (h k), written out.
            Self::X(h) => Quaternion::new(-r.x * h, r.w * h, r.z * h, -r.y * h),
            Self::Y(h) => Quaternion::new(-r.y * h, -r.z * h, r.w * h, r.x * h),
            Self::Z(h) => Quaternion::new(-r.z * h, r.y * h, -r.x * h, r.w * h),
            Self::General(half) => r * half,
        };
        UnitDualQuaternion::from_parts_unchecked(r, d + add)
    }
}

impl DqTranslation {
    /// Half the translation, as a vector.
    pub(crate) fn half_vector(&self) -> [f64; 3] {
        match *self {
            Self::None => [0.0; 3],
            Self::X(h) => [h, 0.0, 0.0],
            Self::Y(h) => [0.0, h, 0.0],
            Self::Z(h) => [0.0, 0.0, h],
            Self::General(half) => [half.x, half.y, half.z],
        }
    }
}

/// A constant transform `Trans(t) · Rot` as the cheapest dual-quaternion product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DqConstant {
    pub(crate) translation: DqTranslation,
    pub(crate) rotation: DqRotation,
}

/// `q · √½ (1 ± e)` for the unit quaternion `e` of `axis` (`negative` picks −): a quarter
/// turn, as sums and differences of coefficients scaled once.
#[inline(always)]
fn quarter_turn(q: Quaternion, axis: Axis, negative: bool) -> Quaternion {
    const H: f64 = core::f64::consts::FRAC_1_SQRT_2;
    let Quaternion { w, x, y, z } = q;
    let (w, x, y, z) = match (axis, negative) {
        (Axis::X, false) => (w - x, x + w, y + z, z - y),
        (Axis::X, true) => (w + x, x - w, y - z, z + y),
        (Axis::Y, false) => (w - y, x - z, y + w, z + x),
        (Axis::Y, true) => (w + y, x + z, y - w, z - x),
        (Axis::Z, false) => (w - z, x + y, y - x, z + w),
        (Axis::Z, true) => (w + z, x - y, y + x, z - w),
    };
    Quaternion::new(H * w, H * x, H * y, H * z)
}

/// Whether the unit half-angle sine and cosine are a quarter turn, within rounding
/// (`Some(negative)`).
fn quarter(half: SinCos) -> Option<bool> {
    let h = core::f64::consts::FRAC_1_SQRT_2;
    let SinCos { sin, cos } = half;
    ((cos - h).abs() <= SNAP && (sin.abs() - h).abs() <= SNAP).then_some(sin < 0.0)
}

impl DqConstant {
    pub(crate) fn of(t: UnitDualQuaternion) -> Self {
        let r = t.real();
        let translation = DqTranslation::of(t.translation());
        let small = |x: f64| x.abs() <= SNAP;
        let rotation = if small(r.x) && small(r.y) && small(r.z) && r.w > 0.0 {
            DqRotation::Identity
        } else if small(r.y) && small(r.z) {
            let half = unit_sin_cos(r.x, r.w);
            quarter(half).map_or(DqRotation::X(half), |neg| DqRotation::Quarter(Axis::X, neg))
        } else if small(r.x) && small(r.z) {
            let half = unit_sin_cos(r.y, r.w);
            quarter(half).map_or(DqRotation::Y(half), |neg| DqRotation::Quarter(Axis::Y, neg))
        } else if small(r.x) && small(r.y) {
            let half = unit_sin_cos(r.z, r.w);
            quarter(half).map_or(DqRotation::Z(half), |neg| DqRotation::Quarter(Axis::Z, neg))
        } else {
            DqRotation::General(r)
        };
        Self {
            translation,
            rotation,
        }
    }

    /// `t · self`.
    #[inline(always)]
    pub(crate) fn apply(&self, t: UnitDualQuaternion) -> UnitDualQuaternion {
        let t = self.translation.apply(t);
        match self.rotation {
            DqRotation::Identity => t,
            DqRotation::Quarter(axis, neg) => UnitDualQuaternion::from_parts_unchecked(
                quarter_turn(t.real(), axis, neg),
                quarter_turn(t.dual(), axis, neg),
            ),
            DqRotation::X(half) => t.mul_rot_x(half),
            DqRotation::Y(half) => t.mul_rot_y(half),
            DqRotation::Z(half) => t.mul_rot_z(half),
            DqRotation::General(q) => t.mul_rotation(q),
        }
    }
}

/// One moving joint of the fast path: its constant origin, then its motion.
pub(crate) type DqJointStep = JointStep<DqConstant>;

impl DqJointStep {
    /// `t · origin · motion(q)`: one half-angle `sin_cos` for a revolute joint.
    #[inline(always)]
    pub(crate) fn apply(&self, t: UnitDualQuaternion, q: f64) -> UnitDualQuaternion {
        let half = if self.prismatic {
            SinCos::ZERO
        } else {
            sin_cos(0.5 * q)
        };
        self.apply_with(t, q, half)
    }

    /// `t · origin · motion(q)`, given `half`, the sine and cosine of `q/2` (unused when
    /// prismatic).
    #[inline(always)]
    pub(crate) fn apply_with(
        &self,
        t: UnitDualQuaternion,
        q: f64,
        half: SinCos,
    ) -> UnitDualQuaternion {
        self.motion_with(self.origin.apply(t), q, half)
    }

    /// `t · motion(q)` (no origin), given the half-angle sine and cosine.
    #[inline(always)]
    pub(crate) fn motion_with(
        &self,
        t: UnitDualQuaternion,
        q: f64,
        half: SinCos,
    ) -> UnitDualQuaternion {
        if self.prismatic {
            let a = self.axis.vector();
            return t.mul_translation([q * a[0], q * a[1], q * a[2]]);
        }
        match self.axis {
            AxisKind::X(sign) => t.mul_rot_x(half.with_sin_scaled(sign)),
            AxisKind::Y(sign) => t.mul_rot_y(half.with_sin_scaled(sign)),
            AxisKind::Z(sign) => t.mul_rot_z(half.with_sin_scaled(sign)),
            AxisKind::General(a) => {
                let SinCos { sin: s, cos: c } = half;
                t.mul_rotation(Quaternion::new(c, s * a[0], s * a[1], s * a[2]))
            }
        }
    }
}
