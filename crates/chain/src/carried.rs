//! Carrying the constant rotations that permute the coordinate axes (the quarter and half
//! turns of DH tables and UR URDFs) from the joint origins to the tip, so that the tip
//! product is made of translations and coordinate-axis joint motions alone.

use dq_core::{Quaternion, UnitDualQuaternion};

use crate::axes::{AxisKind, snap_translation};
use crate::dq_steps::{DqConstant, DqJointStep};

/// Components a unit quaternion of the octahedral group (the 24 rotations that permute the
/// coordinate axes, with signs) can have.
const OCTAHEDRAL_COMPONENTS: [f64; 4] = [0.0, 0.5, core::f64::consts::FRAC_1_SQRT_2, 1.0];

/// `q` with every component snapped to ±{0, ½, √½, 1} when each is within rounding of one —
/// that is, when `q` turns coordinate axes into coordinate axes; `None` otherwise.
fn octahedral(q: Quaternion) -> Option<Quaternion> {
    let snap = |c: f64| {
        OCTAHEDRAL_COMPONENTS
            .iter()
            .find(|v| (c.abs() - **v).abs() <= 1e-12)
            .map(|v| v.copysign(c))
    };
    let [w, x, y, z] = q.to_array().map(snap);
    let snapped = Quaternion::new(w?, x?, y?, z?);
    ((snapped.norm_squared() - 1.0).abs() <= 1e-12).then_some(snapped)
}

/// `v` with components within rounding of 0 or ±1 set to exactly that (a coordinate axis
/// turned by an octahedral rotation), and tiny leftovers of larger vectors removed.
fn snap_axis(v: [f64; 3]) -> [f64; 3] {
    v.map(|c| {
        if c.abs() <= 1e-12 {
            0.0
        } else if (c.abs() - 1.0).abs() <= 1e-12 {
            1.0f64.copysign(c)
        } else {
            c
        }
    })
}

/// The joint steps of the tip pose with every constant rotation that permutes the coordinate
/// axes (the quarter and half turns of DH tables and UR URDFs) moved to the tip.
///
/// A dual-quaternion product with a quarter turn costs 8 multiplies and 16 additions, where
/// a matrix only swaps two columns; but such a rotation `A` can be carried to the right
/// instead: `A · Trans(t) = Trans(A t) · A` and `A · M(θ, a) = M(θ, A a) · A` for a joint
/// motion `M` about (or along) the axis `a`, and `A t`, `A a` stay single-axis vectors and
/// coordinate axes. So the tip pose is the product of translations and coordinate-axis joint
/// motions alone, times one constant at the end. A constant rotation outside that group
/// stops the carrying: it is applied there, with whatever was carried so far.
///
/// Returns the steps and the final constant (`carried · tip_offset`). Used for
/// [`crate::Chain::fk`] only; link frames and Jacobians need the true intermediate frames.
pub(crate) fn carried_rotation_steps(
    joints: &[(UnitDualQuaternion, [f64; 3], bool)],
    tip_offset: UnitDualQuaternion,
) -> (Vec<DqJointStep>, UnitDualQuaternion) {
    let mut carried = Quaternion::IDENTITY;
    let mut steps = Vec::with_capacity(joints.len());
    for &(origin, axis, prismatic) in joints {
        let t = snap_translation(carried.rotate_vector(origin.translation()));
        let r = carried * origin.real();
        let (origin, axis) = match octahedral(r) {
            Some(turn) => {
                carried = turn;
                (
                    UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, t),
                    snap_axis(turn.rotate_vector(axis)),
                )
            }
            None => {
                carried = Quaternion::IDENTITY;
                (UnitDualQuaternion::from_rotation_translation(r, t), axis)
            }
        };
        steps.push(DqJointStep {
            origin: DqConstant::of(origin),
            axis: AxisKind::of(axis),
            prismatic,
        });
    }
    let tip = UnitDualQuaternion::from_rotation_translation(
        carried * tip_offset.real(),
        carried.rotate_vector(tip_offset.translation()),
    );
    (steps, tip)
}

#[cfg(test)]
mod carried_rotation_tests {
    use super::*;

    /// The 24 rotations that permute the coordinate axes, as products of quarter turns.
    fn octahedral_group() -> Vec<Quaternion> {
        let quarter = [
            Quaternion::rot_x(core::f64::consts::FRAC_PI_2),
            Quaternion::rot_y(core::f64::consts::FRAC_PI_2),
            Quaternion::rot_z(core::f64::consts::FRAC_PI_2),
        ];
        let mut group = vec![Quaternion::IDENTITY];
        let mut grew = true;
        while grew {
            grew = false;
            for g in group.clone() {
                for q in quarter {
                    let p = (g * q).canonical();
                    if !group.iter().any(|h| (h.dot(p).abs() - 1.0).abs() < 1e-12) {
                        group.push(p);
                        grew = true;
                    }
                }
            }
        }
        group
    }

    #[test]
    fn recognises_exactly_the_axis_permuting_rotations() {
        let group = octahedral_group();
        assert_eq!(group.len(), 24);
        for g in &group {
            let snapped = octahedral(*g).expect("an axis-permuting rotation");
            for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
                let turned = snap_axis(snapped.rotate_vector(axis));
                assert_eq!(turned.iter().filter(|c| c.abs() == 1.0).count(), 1);
                assert_eq!(turned.iter().filter(|c| **c == 0.0).count(), 2);
            }
        }
        for angle in [0.1, 1.0, core::f64::consts::FRAC_PI_3] {
            assert!(octahedral(Quaternion::rot_x(angle)).is_none());
        }
        assert!(octahedral(Quaternion::from_axis_angle([0.6, 0.8, 0.0], 1.0)).is_none());
    }

    #[test]
    fn carrying_the_turns_to_the_tip_keeps_the_pose() {
        // Joint origins with quarter/half turns and one general rotation in between.
        let h = core::f64::consts::FRAC_PI_2;
        let origins = [
            (Quaternion::rot_z(core::f64::consts::PI), [0.0, 0.0, 0.1]),
            (Quaternion::rot_x(h), [0.2, 0.0, 0.0]),
            (
                Quaternion::from_axis_angle([0.6, 0.0, 0.8], 0.4),
                [0.0, 0.3, 0.0],
            ),
            (Quaternion::rot_y(-h), [0.0, 0.0, 0.25]),
        ];
        let joints: Vec<_> = origins
            .iter()
            .enumerate()
            .map(|(i, (r, t))| {
                let axis = if i == 2 {
                    [0.0, 1.0, 0.0]
                } else {
                    [0.0, 0.0, 1.0]
                };
                (
                    UnitDualQuaternion::from_rotation_translation(*r, *t),
                    axis,
                    i == 3,
                )
            })
            .collect();
        let tip =
            UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(h), [0.0, 0.1, 0.0]);
        let (steps, carried_tip) = carried_rotation_steps(&joints, tip);
        let q = [0.3, -1.1, 0.7, 0.05];
        let mut direct = UnitDualQuaternion::IDENTITY;
        let mut carried = UnitDualQuaternion::IDENTITY;
        for (((origin, axis, prismatic), step), qk) in joints.iter().zip(&steps).zip(q) {
            let motion = if *prismatic {
                UnitDualQuaternion::from_rotation_translation(
                    Quaternion::IDENTITY,
                    axis.map(|a| a * qk),
                )
            } else {
                UnitDualQuaternion::from_rotation_translation(
                    Quaternion::from_axis_angle(*axis, qk),
                    [0.0; 3],
                )
            };
            direct = direct * *origin * motion;
            carried = step.apply(carried, qk);
        }
        assert!((direct * tip).approx_eq(carried * carried_tip, 1e-15));
    }
}
