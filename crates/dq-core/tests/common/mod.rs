//! Shared strategies and helpers of the dq-core integration tests.
#![allow(dead_code)] // each test binary uses a different subset

use dq_core::{Quaternion, UnitDualQuaternion};
use proptest::prelude::*;

/// A random unit vector (uniform enough for testing: a normalised cube sample, away from 0).
pub fn unit_vector() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-1.0f64..1.0)
        .prop_filter("not too short", |v| {
            v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 0.01
        })
        .prop_map(|v| {
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            [v[0] / n, v[1] / n, v[2] / n]
        })
}

/// A random rotation: random axis, angle in [−π, π].
pub fn rotation() -> impl Strategy<Value = Quaternion> {
    (unit_vector(), -std::f64::consts::PI..std::f64::consts::PI)
        .prop_map(|(axis, angle)| Quaternion::from_axis_angle(axis, angle))
}

/// A rotation within 1e-9 rad of 180° (either side) about a random axis.
pub fn near_half_turn() -> impl Strategy<Value = Quaternion> {
    (unit_vector(), -1e-9f64..1e-9)
        .prop_map(|(axis, off)| Quaternion::from_axis_angle(axis, std::f64::consts::PI + off))
}

/// A rotation by less than 1e-8 rad (down to 1e-300 and exactly 0) about a random axis.
pub fn tiny_rotation() -> impl Strategy<Value = Quaternion> {
    (unit_vector(), prop_oneof![Just(0.0), -300.0f64..-8.0]).prop_map(|(axis, e)| {
        let angle = if e == 0.0 { 0.0 } else { 10f64.powf(e) };
        Quaternion::from_axis_angle(axis, angle)
    })
}

/// A translation with coordinates in [−2, 2] m (the reach of the largest UR arms).
pub fn translation() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-2.0f64..2.0)
}

/// A random rigid transform.
pub fn pose() -> impl Strategy<Value = UnitDualQuaternion> {
    (rotation(), translation())
        .prop_map(|(q, t)| UnitDualQuaternion::from_rotation_translation(q, t))
}

/// Largest absolute coefficient difference of two 3-vectors.
pub fn max_diff3(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

/// Largest absolute coefficient difference of two poses, up to the q / −q sign.
pub fn pose_diff(a: UnitDualQuaternion, b: UnitDualQuaternion) -> f64 {
    let (x, y) = (
        a.to_dual_quaternion().to_array(),
        b.to_dual_quaternion().to_array(),
    );
    let diff = |s: f64| (0..8).map(|i| (x[i] - s * y[i]).abs()).fold(0.0, f64::max);
    diff(1.0).min(diff(-1.0))
}

/// Largest absolute coefficient difference of two quaternions, up to sign.
pub fn rotation_diff(a: Quaternion, b: Quaternion) -> f64 {
    max4(a - b).min(max4(a + b))
}

fn max4(q: Quaternion) -> f64 {
    q.to_array().iter().fold(0.0, |m, c| m.max(c.abs()))
}

/// The UR3 DH table (Universal Robots' published parameters): (d, a, α) per joint, metres and radians.
pub const UR3_DH: [(f64, f64, f64); 6] = [
    (0.1519, 0.0, std::f64::consts::FRAC_PI_2),
    (0.0, -0.24365, 0.0),
    (0.0, -0.21325, 0.0),
    (0.11235, 0.0, std::f64::consts::FRAC_PI_2),
    (0.08535, 0.0, -std::f64::consts::FRAC_PI_2),
    (0.0819, 0.0, 0.0),
];

/// Standard-DH forward kinematics `base → tool0` as the product of
/// `Rz(θ)·Tz(d)·Tx(a)·Rx(α)` per joint, with general products only.
pub fn ur3_fk(q: [f64; 6]) -> UnitDualQuaternion {
    let mut pose = UnitDualQuaternion::IDENTITY;
    for (theta, (d, a, alpha)) in q.iter().zip(UR3_DH) {
        let rz = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(*theta), [0.0; 3]);
        let tz = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.0, 0.0, d]);
        let tx = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [a, 0.0, 0.0]);
        let rx = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(alpha), [0.0; 3]);
        pose = pose * rz * tz * tx * rx;
    }
    pose
}
