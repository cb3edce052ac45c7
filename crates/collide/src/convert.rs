//! Every conversion between our types (dual quaternions, `[f64; 3]`, URDF origins) and
//! parry's glam-based math types lives here.

use dq_core::{Quaternion, UnitDualQuaternion};
use parry3d_f64::math::{Pose, Rotation, Vector};

/// A parry vector from an array.
#[inline]
pub(crate) fn vector(p: [f64; 3]) -> Vector {
    Vector::new(p[0], p[1], p[2])
}

/// An array from a parry vector.
#[cfg(test)]
#[inline]
pub(crate) fn array(v: Vector) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// A parry pose from a unit dual quaternion (same rigid transform).
#[inline]
pub(crate) fn pose(dq: UnitDualQuaternion) -> Pose {
    let (r, t) = dq.to_rotation_translation();
    Pose::from_parts(vector(t), Rotation::from_xyzw(r.x, r.y, r.z, r.w))
}

/// A unit dual quaternion from a parry pose.
#[cfg(test)]
#[inline]
pub(crate) fn dual_quaternion(p: &Pose) -> UnitDualQuaternion {
    let r = p.rotation;
    UnitDualQuaternion::from_rotation_translation(
        Quaternion::new(r.w, r.x, r.y, r.z),
        array(p.translation),
    )
}

/// The URDF origin `xyz`/`rpy` as a pose: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
pub(crate) fn urdf_origin(xyz: [f64; 3], rpy: [f64; 3]) -> UnitDualQuaternion {
    let rotation =
        Quaternion::rot_z(rpy[2]) * Quaternion::rot_y(rpy[1]) * Quaternion::rot_x(rpy[0]);
    UnitDualQuaternion::from_rotation_translation(rotation, xyz)
}

/// Rotation taking parry's cylinder axis (y) to the URDF's cylinder axis (z): `Rx(π/2)`.
pub(crate) fn y_to_z() -> Pose {
    Pose::from_rotation(Rotation::from_rotation_x(std::f64::consts::FRAC_PI_2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_round_trip_and_action_agree() {
        let dq = urdf_origin([0.1, -0.2, 0.3], [0.4, -1.1, 2.5]);
        let p = pose(dq);
        let x = [0.7, -0.3, 1.9];
        let a = dq.transform_point(x);
        let b = array(p.transform_point(vector(x)));
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-15, "{a:?} vs {b:?}");
        }
        assert!(dual_quaternion(&p).approx_eq(dq, 1e-15));
    }

    #[test]
    fn y_to_z_maps_y_onto_z() {
        let v = array(y_to_z().transform_vector(vector([0.0, 1.0, 0.0])));
        // cos(π/2) rounds to 6.1e-17; the rotation doubles it.
        assert!(
            v[0].abs() < 1e-16 && v[1].abs() < 2.5e-16 && (v[2] - 1.0).abs() < 1e-16,
            "{v:?}"
        );
    }
}
