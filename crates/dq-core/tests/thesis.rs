//! The thesis's worked examples (seed thesis §3.4–3.5, §4.5) and known UR poses.

mod common;

use common::*;
use dq_core::fast::sin_cos;
use dq_core::{DualQuaternion, Quaternion, UnitDualQuaternion, pair};
use proptest::prelude::*;
use std::f64::consts::FRAC_PI_2;

/// Eq. 3.37–3.40: p = 2i + j + k turned by q = cos 45° + sin 45° k gives −i + 2j + k.
/// Three ways (q p q⁻¹ as two Hamilton products, the optimised rotate_vector, the matrix);
/// the results are exact small integers up to a couple of ulp: bound 1e-15.
#[test]
fn rotating_2_1_1_by_90_degrees_about_z() {
    let q = Quaternion::from_axis_angle([0.0, 0.0, 1.0], FRAC_PI_2);
    // cos 45° and sin 45° from sin_cos are within an ulp (1.1e-16) of √½.
    assert!((q.w - 0.5f64.sqrt()).abs() < 1.2e-16 && (q.z - 0.5f64.sqrt()).abs() < 1.2e-16);
    let p = Quaternion::pure([2.0, 1.0, 1.0]);
    let expect = [-1.0, 2.0, 1.0];
    let by_products = q * p * q.inverse().unwrap();
    assert!(by_products.w.abs() < 1e-15);
    assert!(max_diff3(by_products.vector(), expect) < 1e-15);
    assert!(max_diff3(q.rotate_vector([2.0, 1.0, 1.0]), expect) < 1e-15);
    let r = q.to_rotation_matrix();
    let by_matrix: [f64; 3] = core::array::from_fn(|i| 2.0 * r[i][0] + r[i][1] + r[i][2]);
    assert!(max_diff3(by_matrix, expect) < 1e-15);
}

proptest! {
    /// Eq. 3.51–3.52: the pair inverse (q⁻¹, −q⁻¹ p q) is the 8-number inverse, both the unit
    /// one (conjugate) and the general one (Q* / Q Q*). Bound 5e-15 (|p| ≤ 3.5).
    #[test]
    fn pair_inverse_agrees_with_dual_quaternion_inverse(q in rotation(), p in translation()) {
        let (qi, pi) = pair::inverse(q, p);
        let t = UnitDualQuaternion::from_rotation_translation(q, p);
        let via_pair = UnitDualQuaternion::from_rotation_translation(qi, pi);
        prop_assert!(pose_diff(via_pair, t.inverse()) < 5e-15);
        let general = t.to_dual_quaternion().inverse().unwrap();
        let g = UnitDualQuaternion::try_from_dual(general, 1e-12).unwrap();
        prop_assert!(pose_diff(via_pair, g) < 5e-15);
        let (gq, gp) = g.to_rotation_translation();
        prop_assert!(rotation_diff(gq, qi) < 1e-15 && max_diff3(gp, pi) < 5e-15);
    }

    /// Eq. 3.53–3.54: the pair product (q₁q₂, q₁p₂q₁⁻¹ + p₁) is the dual-quaternion product,
    /// of the unit type and of the plain 8-number algebra ac + ε(ad + bc). Bound 1e-14.
    #[test]
    fn pair_product_agrees_with_dual_quaternion_product(
        q1 in rotation(), p1 in translation(), q2 in rotation(), p2 in translation()
    ) {
        let (q12, p12) = pair::compose((q1, p1), (q2, p2));
        let a = UnitDualQuaternion::from_rotation_translation(q1, p1);
        let b = UnitDualQuaternion::from_rotation_translation(q2, p2);
        let via_pair = UnitDualQuaternion::from_rotation_translation(q12, p12);
        prop_assert!(pose_diff(via_pair, a * b) < 1e-14);
        let eight: DualQuaternion = a.to_dual_quaternion() * b.to_dual_quaternion();
        let x = eight.to_array();
        let y = via_pair.to_dual_quaternion().to_array();
        prop_assert!((0..8).all(|i| (x[i] - y[i]).abs() < 1e-14));
        let (q, p) = (a * b).to_rotation_translation();
        prop_assert!(rotation_diff(q, q12) < 1e-15 && max_diff3(p, p12) < 1e-14);
    }
}

/// Thesis Table 4.2 / §4.5: the UR3 at q = (0, −π/2, 0, −π/2, 0, 0) has its
/// flange at (0, −0.19425, 0.69415) with tool0 orientation (0, 0, 0.707107, −0.707107); the
/// printed values are rounded to 5 and 6 digits, the computed ones are sums and products of
/// the DH numbers (exact to ~1e-16), so the bounds are 1e-15 on the position and the
/// rounding of the printed quaternion (5e-7) on the orientation, which is also checked
/// exactly against ±√½.
#[test]
#[allow(clippy::approx_constant)] // 0.707107 is the thesis's printed, rounded value
fn ur3_home_pose_flange() {
    let t = ur3_fk([0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0]);
    let p = t.translation();
    assert!(max_diff3(p, [0.0, -0.19425, 0.69415]) < 1e-15, "{p:?}");
    let q = t.rotation();
    let h = 0.5f64.sqrt();
    assert!(rotation_diff(q, Quaternion::new(0.0, 0.0, 0.707107, -0.707107)) < 5e-7);
    assert!(
        rotation_diff(q, Quaternion::new(0.0, 0.0, h, -h)) < 1e-15,
        "{q:?}"
    );
    // Upright arm: d1 − a2 − a3 + d5 = 0.69415 high, −(d4 + d6) = −0.19425 across.
    assert!((p[2] - (0.1519 + 0.24365 + 0.21325 + 0.08535)).abs() < 1e-15);
    assert!((p[1] + (0.11235 + 0.0819)).abs() < 1e-15);
}

/// Thesis §4.5: the TCP offset (0, −0.2, 0), written in base axes at the zero pose, lands at
/// (0, −0.39425, 0.69415). In tool0 coordinates that offset is R₀ᵀ(0, −0.2, 0) = (0, 0, 0.2)
/// (the thesis's "end-frame" TCP, its TM variant), where R₀ is the tool0 rotation at q = 0.
/// Bound 1e-15.
#[test]
fn ur3_home_pose_tcp_point() {
    let home = ur3_fk([0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0]);
    let zero = ur3_fk([0.0; 6]);
    let offset_in_tool0 = zero.inverse().transform_vector([0.0, -0.2, 0.0]);
    assert!(
        max_diff3(offset_in_tool0, [0.0, 0.0, 0.2]) < 1e-15,
        "{offset_in_tool0:?}"
    );
    let tcp = home.transform_point(offset_in_tool0);
    assert!(max_diff3(tcp, [0.0, -0.39425, 0.69415]) < 1e-15, "{tcp:?}");
    // The same through the thesis's axis–angle form: (home · zero⁻¹) rotates base-axes
    // offsets; its translation part is still the flange position.
    let aa = home * zero.inverse();
    let moved = aa.transform_vector([0.0, -0.2, 0.0]);
    let p = home.translation();
    let tcp2 = [moved[0] + p[0], moved[1] + p[1], moved[2] + p[2]];
    assert!(max_diff3(tcp2, tcp) < 1e-15);
    // Its rotation is the thesis's printed (−0, 0, 1, −0): a half turn about base y.
    assert!(rotation_diff(aa.rotation(), Quaternion::new(0.0, 0.0, 1.0, 0.0)) < 1e-15);
}

/// The FK written with the specialised joint product (mul_rot_z, mul_translation,
/// mul_rot_x) equals the general-product FK (bound 1e-15) — and a known UR5 pose,
/// which is given to 9 digits (bound 1e-9).
#[test]
fn ur5_known_pose_with_specialised_products() {
    let dh = [
        (0.089159, 0.0, FRAC_PI_2),
        (0.0, -0.425, 0.0),
        (0.0, -0.39225, 0.0),
        (0.10915, 0.0, FRAC_PI_2),
        (0.09465, 0.0, -FRAC_PI_2),
        (0.0823, 0.0, 0.0),
    ];
    let q = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
    let mut t = UnitDualQuaternion::IDENTITY;
    let mut general = UnitDualQuaternion::IDENTITY;
    let rotation = |r: Quaternion| UnitDualQuaternion::from_rotation_translation(r, [0.0; 3]);
    for (&theta, (d, a, alpha)) in q.iter().zip(dh) {
        t = t
            .mul_rot_z(sin_cos(0.5 * theta))
            .mul_translation([a, 0.0, d])
            .mul_rot_x(sin_cos(0.5 * alpha));
        // Rz(θ) · Trans(a, 0, d) · Rx(α) as three general 48-multiply products.
        general = general
            * rotation(Quaternion::rot_z(theta))
            * UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [a, 0.0, d])
            * rotation(Quaternion::rot_x(alpha));
    }
    assert!(pose_diff(t, general) < 1e-15, "{t:?} vs {general:?}");
    let p = t.translation();
    assert!(
        max_diff3(p, [-0.588803324, -0.241363103, 0.367353614]) < 1e-9,
        "{p:?}"
    );
    let expect = Quaternion::new(0.755338858, 0.613576534, -0.229529671, -0.017411952);
    assert!(rotation_diff(t.rotation(), expect) < 1e-9);
}
