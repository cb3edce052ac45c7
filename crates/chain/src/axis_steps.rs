//! The tip product of chains whose carried steps ([`crate::carried::carried_rotation_steps`])
//! are all coordinate-axis translations followed by coordinate-axis revolute joints — every
//! DH table and every UR URDF.
//!
//! The steps are plain data, each product is written out once per axis on two-lane vectors
//! (a quaternion as its `(w, x)` and `(y, z)` halves: SSE2 on every x86-64, NEON on
//! aarch64), and the common joint counts get the product unrolled, so a pose is one
//! straight run of multiplies, adds and lane swaps. `wide` supplies the lanes; the compiler
//! does not find this layout by itself.

use dq_core::fast::{SIN_COS_BATCH, sin_cos_array, sin_cos_batch};
use dq_core::{Quaternion, SinCos, UnitDualQuaternion};
use wide::f64x2;

use crate::axes::{Axis, AxisKind};
use crate::dq_steps::{DqConstant, DqJointStep, DqRotation};

/// One carried step: `Trans(v) · R(sign · axis, q)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct AxisStep {
    /// `½ v` (the dual part of `Trans(v)`); carried steps mostly translate along one axis,
    /// and the zero components cost nothing.
    pub(crate) shift: [f64; 3],
    pub(crate) turn: Axis,
    /// +1 or −1: the joint turns about `+turn` or `−turn`.
    pub(crate) sign: f64,
}

/// The constant after the last joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum AxisTip {
    /// `Trans(v) · R(axis, θ)` as lane data: `½ v`, and the axis with the sine and cosine
    /// of `θ/2` (`None` for no rotation).
    Lanes {
        shift: [f64; 3],
        turn: Option<(Axis, SinCos)>,
    },
    /// Any other constant, applied to the product.
    Constant(DqConstant),
}

impl AxisStep {
    /// A dual-quaternion joint step as plain coordinate-axis data, if it is one: a revolute
    /// joint about a coordinate axis behind an origin that only translates (or is the
    /// identity).
    pub(crate) fn of(step: &DqJointStep) -> Option<Self> {
        let (turn, sign) = match step.axis {
            _ if step.prismatic => return None,
            AxisKind::X(sign) => (Axis::X, sign),
            AxisKind::Y(sign) => (Axis::Y, sign),
            AxisKind::Z(sign) => (Axis::Z, sign),
            AxisKind::General(_) => return None,
        };
        if step.origin.rotation != DqRotation::Identity {
            return None;
        }
        Some(Self {
            shift: step.origin.translation.half_vector(),
            turn,
            sign,
        })
    }
}

impl AxisTip {
    /// The constant after the last joint: as lane data when it rotates about a coordinate
    /// axis (or not at all), else as itself.
    pub(crate) fn of(constant: &DqConstant) -> Self {
        let h = core::f64::consts::FRAC_1_SQRT_2;
        let turn = match constant.rotation {
            DqRotation::Identity => None,
            DqRotation::Quarter(axis, negative) => Some((
                axis,
                SinCos {
                    sin: if negative { -h } else { h },
                    cos: h,
                },
            )),
            DqRotation::X(half) => Some((Axis::X, half)),
            DqRotation::Y(half) => Some((Axis::Y, half)),
            DqRotation::Z(half) => Some((Axis::Z, half)),
            DqRotation::General(_) => return Self::Constant(*constant),
        };
        Self::Lanes {
            shift: constant.translation.half_vector(),
            turn,
        }
    }
}

/// A dual quaternion as four two-lane vectors: `(w, x)` and `(y, z)` of its real part, then
/// of its dual part. A joint rotation or an axis translation is then a few vector multiplies
/// and adds, with one lane swap where the axis couples components across the halves.
#[derive(Clone, Copy)]
struct DualLanes {
    rwx: f64x2,
    ryz: f64x2,
    dwx: f64x2,
    dyz: f64x2,
}

/// `(b, a)` from `(a, b)`.
#[inline(always)]
fn swap(v: f64x2) -> f64x2 {
    let [a, b] = v.to_array();
    f64x2::new([b, a])
}

/// `q · (c + s e)` for one quaternion as two-lane vectors `(wx, yz)`, with `c = (c, c)`,
/// `s = (s, s)` and `mp = (−s, s)`; `q i = (−x, w, z, −y)`, `q j = (−y, −z, w, x)`,
/// `q k = (−z, y, −x, w)`.
#[inline(always)]
fn turn_quaternion_lanes(
    wx: f64x2,
    yz: f64x2,
    axis: Axis,
    c: f64x2,
    s: f64x2,
    mp: f64x2,
) -> (f64x2, f64x2) {
    match axis {
        Axis::X => (wx * c + swap(wx) * mp, yz * c - swap(yz) * mp),
        Axis::Y => (wx * c - yz * s, yz * c + wx * s),
        Axis::Z => (wx * c + swap(yz) * mp, yz * c + swap(wx) * mp),
    }
}

impl DualLanes {
    #[inline(always)]
    fn identity() -> Self {
        let zero = f64x2::splat(0.0);
        Self {
            rwx: f64x2::new([1.0, 0.0]),
            ryz: zero,
            dwx: zero,
            dyz: zero,
        }
    }

    #[inline(always)]
    fn pose(self) -> UnitDualQuaternion {
        let [w, x] = self.rwx.to_array();
        let [y, z] = self.ryz.to_array();
        let [dw, dx] = self.dwx.to_array();
        let [dy, dz] = self.dyz.to_array();
        UnitDualQuaternion::from_parts_unchecked(
            Quaternion::new(w, x, y, z),
            Quaternion::new(dw, dx, dy, dz),
        )
    }

    /// `self · (c + s e)` for the unit quaternion `e` of `axis`, with `half` the sine `s`
    /// and cosine `c` of the half angle.
    #[inline(always)]
    fn turn(self, axis: Axis, half: SinCos) -> Self {
        let SinCos { sin: s, cos: c } = half;
        let (cv, sv, mp) = (f64x2::splat(c), f64x2::splat(s), f64x2::new([-s, s]));
        let (rwx, ryz) = turn_quaternion_lanes(self.rwx, self.ryz, axis, cv, sv, mp);
        let (dwx, dyz) = turn_quaternion_lanes(self.dwx, self.dyz, axis, cv, sv, mp);
        Self { rwx, ryz, dwx, dyz }
    }

    /// `self · Trans(v)` with `half = ½ v`, one coordinate axis at a time.
    #[inline(always)]
    fn shift(self, half: [f64; 3]) -> Self {
        let mut t = self;
        for (axis, h) in [Axis::X, Axis::Y, Axis::Z].into_iter().zip(half) {
            if h != 0.0 {
                t = t.shift_along(axis, h);
            }
        }
        t
    }

    /// `self · Trans(2h e)`: the dual part gains `real · (h e)`.
    #[inline(always)]
    fn shift_along(self, axis: Axis, h: f64) -> Self {
        let (hv, mp) = (f64x2::splat(h), f64x2::new([-h, h]));
        let (wx, yz) = (self.rwx, self.ryz);
        let (add_wx, add_yz) = match axis {
            Axis::X => (swap(wx) * mp, -(swap(yz) * mp)),
            Axis::Y => (-(yz * hv), wx * hv),
            Axis::Z => (swap(yz) * mp, swap(wx) * mp),
        };
        Self {
            dwx: self.dwx + add_wx,
            dyz: self.dyz + add_yz,
            ..self
        }
    }
}

impl AxisTip {
    #[inline(always)]
    fn apply(&self, t: DualLanes) -> UnitDualQuaternion {
        match *self {
            Self::Lanes { shift, turn } => {
                let t = t.shift(shift);
                match turn {
                    None => t,
                    Some((axis, half)) => t.turn(axis, half),
                }
                .pose()
            }
            Self::Constant(constant) => constant.apply(t.pose()),
        }
    }
}

impl AxisStep {
    /// The step applied to the identity: when it does not translate, just the rotation's
    /// `c + s e` (the products with the identity's zeros left out).
    #[inline(always)]
    fn first(&self, half: SinCos) -> DualLanes {
        if self.shift != [0.0; 3] {
            return self.apply(DualLanes::identity(), half);
        }
        let (zero, s, c) = (f64x2::splat(0.0), self.sign * half.sin, half.cos);
        let (rwx, ryz) = match self.turn {
            Axis::X => (f64x2::new([c, s]), zero),
            Axis::Y => (f64x2::new([c, 0.0]), f64x2::new([s, 0.0])),
            Axis::Z => (f64x2::new([c, 0.0]), f64x2::new([0.0, s])),
        };
        DualLanes {
            rwx,
            ryz,
            dwx: zero,
            dyz: zero,
        }
    }

    /// `t · step`, given the sine and cosine of half the joint angle.
    #[inline(always)]
    fn apply(&self, t: DualLanes, half: SinCos) -> DualLanes {
        t.shift(self.shift)
            .turn(self.turn, half.with_sin_scaled(self.sign))
    }
}

/// The product of `N` steps at `q`, then `tip`, written out step by step.
macro_rules! fixed_product {
    ($name:ident, $n:literal, [$($k:literal)*]) => {
        #[inline(always)]
        fn $name(steps: &[AxisStep; $n], q: &[f64; $n], tip: &AxisTip) -> UnitDualQuaternion {
            let half = sin_cos_array(q, 0.5);
            let t = steps[0].first(half.at(0));
            $(let t = steps[$k].apply(t, half.at($k));)*
            tip.apply(t)
        }
    };
}

// Six joints (UR and most industrial arms) and seven (redundant arms) run unrolled.
fixed_product!(product_6, 6, [1 2 3 4 5]);
fixed_product!(product_7, 7, [1 2 3 4 5 6]);

/// The product of `steps` at `q` (same length, checked by the caller), then `tip`.
#[inline]
pub(crate) fn axis_product(steps: &[AxisStep], q: &[f64], tip: &AxisTip) -> UnitDualQuaternion {
    if let (Ok(steps), Ok(q)) = (<&[_; 6]>::try_from(steps), <&[_; 6]>::try_from(q)) {
        return product_6(steps, q, tip);
    }
    if let (Ok(steps), Ok(q)) = (<&[_; 7]>::try_from(steps), <&[_; 7]>::try_from(q)) {
        return product_7(steps, q, tip);
    }
    any_product(steps, q, tip)
}

/// [`axis_product`] for any number of steps.
#[inline(never)]
fn any_product(steps: &[AxisStep], q: &[f64], tip: &AxisTip) -> UnitDualQuaternion {
    let mut t = DualLanes::identity();
    for (steps, q) in steps.chunks(SIN_COS_BATCH).zip(q.chunks(SIN_COS_BATCH)) {
        let half = sin_cos_batch(q, 0.5);
        for (k, step) in steps.iter().enumerate() {
            t = step.apply(t, half.at(k));
        }
    }
    tip.apply(t)
}

#[cfg(test)]
mod tests {
    use super::AxisTip;
    use crate::test_arms::ur5_dh;
    use crate::{Chain, DhConvention, DhJoint};
    use dq_core::{Quaternion, UnitDualQuaternion};

    const UR5_URDF: &str = include_str!("../../../robots/ur5.urdf");

    #[test]
    fn ur_tables_and_urdfs_take_the_lane_product() {
        let urdf = Chain::from_urdf_str(UR5_URDF, None, None).unwrap();
        for arm in [ur5_dh(), urdf] {
            let (steps, tip) = arm.dq_tip_axis_steps.clone().expect("axis-aligned");
            assert_eq!(steps.len(), 6);
            assert!(matches!(tip, AxisTip::Lanes { .. }));
            // A tool with a general rotation keeps the lanes, and applies the tool after.
            let tool = UnitDualQuaternion::from_rotation_translation(
                Quaternion::from_axis_angle([0.6, 0.0, 0.8], 0.3),
                [0.0, 0.0, 0.1],
            );
            let tooled = arm.with_tool(tool);
            let (_, tip) = tooled.dq_tip_axis_steps.clone().expect("axis-aligned");
            assert!(matches!(tip, AxisTip::Constant(_)));
            let q = [0.3, -1.2, 2.0, 0.4, -0.7, 2.9];
            assert!(
                tooled
                    .fk(&q)
                    .unwrap()
                    .approx_eq(arm.fk(&q).unwrap() * tool, 1e-15)
            );
        }
    }

    #[test]
    fn a_general_origin_rotation_takes_the_general_product() {
        let arm = Chain::from_dh(
            DhConvention::Standard,
            &[
                DhJoint::revolute(0.1, 0.2, 0.3, 0.0),
                DhJoint::revolute(0.0, 0.4, 0.0, 0.0),
            ],
        )
        .unwrap();
        assert!(arm.dq_tip_axis_steps.is_none());
    }
}
