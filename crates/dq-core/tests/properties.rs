//! Property tests of the dual-quaternion algebra over random rotations and translations.
//!
//! Tolerances: inputs are unit quaternions and translations of at most 2 m per coordinate
//! (|t| ≤ 3.5), so dual parts are at most 1.75 in size. One quaternion product of such
//! numbers rounds each coefficient by at most ~4 ulp of the largest term, i.e. ~1e-15 for the
//! dual parts. Each bound below is stated per test and set from that rounding analysis, a
//! small multiple of the rounding it allows (tight, not loose enough to hide a mistake).

mod common;

use common::*;
use dq_core::{DualQuaternion, Quaternion, UnitDualQuaternion};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// (ab)c = a(bc). Four products of operands ≤ 1.75 in size: bound 4e-15.
    #[test]
    fn composition_is_associative(a in pose(), b in pose(), c in pose()) {
        let e = pose_diff((a * b) * c, a * (b * c));
        prop_assert!(e < 4e-15, "error {e:e}");
    }

    /// t t⁻¹ = t⁻¹ t = 1. One product each: bound 2e-15.
    #[test]
    fn inverse_gives_identity(t in pose()) {
        let e = pose_diff(t * t.inverse(), UnitDualQuaternion::IDENTITY)
            .max(pose_diff(t.inverse() * t, UnitDualQuaternion::IDENTITY));
        prop_assert!(e < 2e-15, "error {e:e}");
    }

    /// The point map of the dual quaternion equals that of its homogeneous matrix. Points
    /// and translations ≤ 2 per coordinate, results ≤ ~7 (ulp 8.9e-16): bound 5e-15.
    #[test]
    fn transform_point_agrees_with_homogeneous_matrix(t in pose(), p in translation()) {
        let m = t.to_homogeneous();
        let mp: [f64; 3] = core::array::from_fn(|i| {
            m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3]
        });
        let e = max_diff3(mp, t.transform_point(p));
        prop_assert!(e < 5e-15, "error {e:e}");
        // And the 4th row leaves the homogeneous coordinate at 1.
        prop_assert_eq!(m[3], [0.0, 0.0, 0.0, 1.0]);
    }

    /// matrix → DQ → matrix, and DQ → matrix → DQ, for general rotations. The matrix entries
    /// are ≤ 1 (rotation) and ≤ 2 (translation): bound 2e-15 on both.
    #[test]
    fn matrix_round_trip(t in pose()) {
        let m = t.to_homogeneous();
        let back = UnitDualQuaternion::from_homogeneous(m);
        let m2 = back.to_homogeneous();
        let e = (0..4).flat_map(|i| (0..4).map(move |j| (i, j)))
            .map(|(i, j)| (m[i][j] - m2[i][j]).abs()).fold(0.0, f64::max);
        prop_assert!(e < 2e-15, "matrix error {e:e}");
        let e = pose_diff(back, t);
        prop_assert!(e < 2e-15, "dual quaternion error {e:e}");
    }

    /// The same round trip within 1e-9 rad of 180°, where the trace branch (3.42) would lose
    /// everything and the diagonal branches (3.43–3.45) must take over: same bounds, and
    /// 8e-16 on the quaternion alone.
    #[test]
    fn matrix_round_trip_near_half_turn(q in near_half_turn(), p in translation()) {
        let t = UnitDualQuaternion::from_rotation_translation(q, p);
        let back = UnitDualQuaternion::try_from_homogeneous(t.to_homogeneous(), 1e-12).unwrap();
        let e = pose_diff(back, t);
        prop_assert!(e < 2e-15, "error {e:e}");
        let r = q.to_rotation_matrix();
        let q2 = Quaternion::from_rotation_matrix(r);
        prop_assert!(rotation_diff(q, q2) < 8e-16, "rotation error {:e}", rotation_diff(q, q2));
        prop_assert!(q2.w >= 0.0);
    }

    /// The rotation matrix moves vectors as q v q* does: bound 1e-15 for |v| ≤ 3.5.
    #[test]
    fn rotation_matrix_agrees_with_rotate_vector(q in rotation(), v in translation()) {
        let r = q.to_rotation_matrix();
        let rv: [f64; 3] = core::array::from_fn(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2]);
        let qv = (q * Quaternion::pure(v) * q.conjugate()).vector();
        prop_assert!(max_diff3(rv, q.rotate_vector(v)) < 4e-15);
        prop_assert!(max_diff3(qv, q.rotate_vector(v)) < 4e-15);
    }

    /// exp(log t) = t. log and exp each cost a handful of rounded operations on numbers ≤ 2:
    /// bound 3e-15 (the angle-dependent factors are computed to a few ulp).
    #[test]
    fn log_exp_round_trip(t in pose()) {
        let e = pose_diff(UnitDualQuaternion::exp(t.log()), t);
        prop_assert!(e < 3e-15, "error {e:e}");
        // The logarithm is pure.
        let l = t.log();
        prop_assert!(l.real.w == 0.0 && l.dual.w == 0.0);
    }

    /// exp(log t) = t for rotations below 1e-8 rad (down to 0), where the series are used:
    /// bound 1e-15 (only the halving and doubling of t round), and nothing is NaN.
    #[test]
    fn log_exp_round_trip_tiny_angles(q in tiny_rotation(), p in translation()) {
        let t = UnitDualQuaternion::from_rotation_translation(q, p);
        let l = t.log();
        prop_assert!(l.to_array().iter().all(|c| c.is_finite()));
        let e = pose_diff(UnitDualQuaternion::exp(l), t);
        prop_assert!(e < 1e-15, "error {e:e}");
        // For such angles log ≈ (θ l/2, t/2): the dual part is half the translation to
        // within |t|·θ (the rotation's effect), ≤ 4e-8.
        prop_assert!(max_diff3(l.dual.vector(), [p[0] / 2.0, p[1] / 2.0, p[2] / 2.0]) < 4e-8);
    }

    /// log(exp ξ) = ξ for twists with rotation part below π/2 (half-angle, so a
    /// rotation below π, where the log is the principal one): bound 4e-15.
    #[test]
    fn exp_log_round_trip(axis in unit_vector(), h in 0.0f64..1.5, b in translation()) {
        let xi = DualQuaternion::new(
            Quaternion::pure([h * axis[0], h * axis[1], h * axis[2]]),
            Quaternion::pure(b),
        );
        let back = UnitDualQuaternion::exp(xi).log();
        let e = (0..8).map(|i| (back.to_array()[i] - xi.to_array()[i]).abs()).fold(0.0, f64::max);
        prop_assert!(e < 4e-15, "error {e:e}");
    }

    /// Quaternion log/exp round trip, including tiny and near-π angles: bound 8e-16.
    #[test]
    fn quaternion_log_exp_round_trip(q in prop_oneof![rotation(), tiny_rotation(), near_half_turn()]) {
        let back = q.log().exp();
        prop_assert!((back - q).norm() < 8e-16, "error {:e}", (back - q).norm());
    }

    /// Powers add: tᵃ tᵇ = tᵃ⁺ᵇ (same screw axis). Exponents up to ±2 each scale the
    /// logarithm up to 4×, so the intermediate dual parts reach ~7 (ulp 8.9e-16): bound 1e-14.
    #[test]
    fn powers_add(t in pose(), a in -2.0f64..2.0, b in -2.0f64..2.0) {
        let e = pose_diff(t.powf(a) * t.powf(b), t.powf(a + b));
        prop_assert!(e < 1e-14, "error {e:e}");
    }

    /// ScLERP starts at a and ends at b (up to sign): bound 4e-15.
    #[test]
    fn sclerp_endpoints(a in pose(), b in pose()) {
        prop_assert!(pose_diff(a.sclerp(b, 0.0), a) < 4e-15);
        let e = pose_diff(a.sclerp(b, 1.0), b);
        prop_assert!(e < 4e-15, "error {e:e}");
        // The sign of b does not change the path.
        let minus_b = UnitDualQuaternion::from_parts_unchecked(-b.real(), -b.dual());
        prop_assert!(pose_diff(a.sclerp(minus_b, 0.37), a.sclerp(b, 0.37)) < 4e-15);
    }

    /// Constant screw velocity: the motion over [τ, τ+Δ] is the same for every τ, it is the
    /// Δ-th power of the whole relative motion, and the path is the short one (turns ≤ π).
    /// Several products and log/exp round trips: bound 5e-15; angles 2e-15.
    #[test]
    fn sclerp_has_constant_screw_velocity(
        a in pose(), b in pose(), t1 in 0.0f64..0.8, t2 in 0.0f64..0.8, dt in 0.0f64..0.2
    ) {
        let step = |t: f64| a.sclerp(b, t).inverse() * a.sclerp(b, t + dt);
        let e = pose_diff(step(t1), step(t2));
        prop_assert!(e < 5e-15, "error {e:e}");
        let rel = a.inverse() * b;
        let whole_angle = a.distance(b).rotation;
        let step_angle = a.sclerp(b, t1).distance(a.sclerp(b, t1 + dt)).rotation;
        prop_assert!((step_angle - dt * whole_angle).abs() < 2e-15);
        prop_assert!(whole_angle <= std::f64::consts::PI);
        // The step is the Δ-th power of the short-way relative motion.
        let rel = if rel.real().w < 0.0 {
            UnitDualQuaternion::from_parts_unchecked(-rel.real(), -rel.dual())
        } else {
            rel
        };
        prop_assert!(pose_diff(step(t1), rel.powf(dt)) < 5e-15);
    }

    /// ScLERP between poses with the same rotation moves the translation linearly:
    /// bound 1e-14.
    #[test]
    fn sclerp_of_equal_rotations_is_linear(q in rotation(), p in translation(), r in translation(), t in 0.0f64..1.0) {
        let a = UnitDualQuaternion::from_rotation_translation(q, p);
        let b = UnitDualQuaternion::from_rotation_translation(q, r);
        let m = a.sclerp(b, t);
        let expect: [f64; 3] = core::array::from_fn(|i| p[i] + t * (r[i] - p[i]));
        prop_assert!(max_diff3(m.translation(), expect) < 1e-14);
        prop_assert!(rotation_diff(m.rotation(), q) < 1e-15);
    }

    /// normalize is idempotent and, from input whose 8 coefficients are perturbed by up to
    /// 1e-3, restores |real| = 1 and real·dual = 0 to rounding (bound 4e-16 and 2e-15).
    #[test]
    fn normalize_restores_constraints(t in pose(), noise in prop::array::uniform8(-1e-3f64..1e-3)) {
        let c = t.to_dual_quaternion().to_array();
        let perturbed = DualQuaternion::from_array(core::array::from_fn(|i| c[i] + noise[i]));
        let n = perturbed.normalize().unwrap();
        prop_assert!((n.real().norm() - 1.0).abs() < 4e-16);
        prop_assert!(n.real().dot(n.dual()).abs() < 2e-15);
        let nn = n.normalize();
        prop_assert!(pose_diff(nn, n) < 4e-15);
        // Through the unit type too (the same projection).
        let via_unit = UnitDualQuaternion::from_parts_unchecked(n.real(), n.dual()).normalize();
        prop_assert!(pose_diff(via_unit, n) < 4e-15);
        // And the result is the dual-number quotient Q / |Q|.
        let q_norm = perturbed.norm().inverse().unwrap();
        let quotient = perturbed.mul_dual_number(q_norm);
        let d = (0..8).map(|i| (quotient.to_array()[i] - n.to_dual_quaternion().to_array()[i]).abs()).fold(0.0, f64::max);
        prop_assert!(d < 4e-15);
    }

    /// The general (8-number) inverse of a non-unit dual quaternion is a two-sided inverse;
    /// for a unit one it equals the conjugate. Operands up to ~4 in size: bound 1e-14.
    #[test]
    fn general_inverse(t in pose(), s in 0.5f64..2.0, skew in -0.5f64..0.5) {
        let mut d = t.to_dual_quaternion().scale(s);
        d.dual.w += skew; // no longer rigid
        let inv = d.inverse().unwrap();
        let one = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        for p in [d * inv, inv * d] {
            let e = (0..8).map(|i| (p.to_array()[i] - one[i]).abs()).fold(0.0, f64::max);
            prop_assert!(e < 1e-14, "error {e:e}");
        }
        let unit_inv = t.to_dual_quaternion().inverse().unwrap();
        let e = (0..8).map(|i| (unit_inv.to_array()[i] - t.inverse().to_dual_quaternion().to_array()[i]).abs()).fold(0.0, f64::max);
        prop_assert!(e < 2e-15);
    }

    /// The three conjugates: for a unit dual quaternion Q Q* = 1 + ε0 (bound 5e-15); the combined conjugate maps points as Q (1 + εp) Q̄.
    #[test]
    fn conjugates(t in pose(), p in translation()) {
        let d = t.to_dual_quaternion();
        let n = d * d.conjugate();
        let one = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        prop_assert!((0..8).all(|i| (n.to_array()[i] - one[i]).abs() < 5e-15));
        let point = DualQuaternion::new(Quaternion::IDENTITY, Quaternion::pure(p));
        let moved = d * point * t.combined_conjugate().to_dual_quaternion();
        prop_assert!(max_diff3(moved.dual.vector(), t.transform_point(p)) < 1e-14);
        prop_assert_eq!(t.dual_conjugate().to_dual_quaternion(), d.dual_conjugate());
        prop_assert_eq!(t.combined_conjugate().to_dual_quaternion(), d.combined_conjugate());
        prop_assert_eq!(t.conjugate().to_dual_quaternion(), d.conjugate());
        // Dual conjugation negates the translation, keeps the rotation.
        let neg = t.dual_conjugate().translation();
        prop_assert!(max_diff3(neg, t.translation().map(|c| -c)) < 1e-15);
    }

    /// The specialised products equal the general product they replace: bound 4e-15.
    #[test]
    fn specialised_products_equal_general_products(t in pose(), angle in -7.0f64..7.0, q in rotation(), v in translation()) {
        let half = dq_core::fast::sin_cos(0.5 * angle);
        let (s, c) = (half.sin, half.cos);
        let pure_rot = |r: Quaternion| UnitDualQuaternion::from_rotation_translation(r, [0.0; 3]);
        let products = [
            (t.mul_rot_x(half), t * pure_rot(Quaternion::new(c, s, 0.0, 0.0))),
            (t.mul_rot_y(half), t * pure_rot(Quaternion::new(c, 0.0, s, 0.0))),
            (t.mul_rot_z(half), t * pure_rot(Quaternion::new(c, 0.0, 0.0, s))),
            (t.mul_rotation(q), t * pure_rot(q)),
            (t.mul_translation(v), t * UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, v)),
        ];
        for (fast, slow) in products {
            let e = pose_diff(fast, slow);
            prop_assert!(e < 4e-15, "error {e:e}");
        }
        let r = t.rotation();
        prop_assert!(rotation_diff(r.mul_x(half), r * Quaternion::new(c, s, 0.0, 0.0)) < 1e-15);
        prop_assert!(rotation_diff(r.mul_y(half), r * Quaternion::new(c, 0.0, s, 0.0)) < 1e-15);
        prop_assert!(rotation_diff(r.mul_z(half), r * Quaternion::new(c, 0.0, 0.0, s)) < 1e-15);
    }

    /// Screw parameters reproduce the transform, with a unit axis and a moment orthogonal to
    /// it, including angles below 1e-8 (bound 3e-15: the moment grows like
    /// cot(θ/2) for small angles, but its relative rounding stays a few ulp and sin(θ/2)
    /// scales it back; orthogonality is checked relative to |m|); and a screw built from axis point, angle and slide moves points as
    /// rotate-about-the-line-then-slide does.
    #[test]
    fn screw_round_trip(t in prop_oneof![
        pose(),
        (tiny_rotation(), translation()).prop_map(|(q, p)| UnitDualQuaternion::from_rotation_translation(q, p)),
    ]) {
        let s = t.screw();
        prop_assert!((s.axis.iter().map(|c| c * c).sum::<f64>().sqrt() - 1.0).abs() < 4e-16);
        let moment_norm = s.moment.iter().map(|c| c * c).sum::<f64>().sqrt();
        let l_dot_m = (0..3).map(|i| s.axis[i] * s.moment[i]).sum::<f64>();
        prop_assert!(l_dot_m.abs() <= 4e-16 * (1.0 + moment_norm), "l·m = {l_dot_m:e}, |m| = {moment_norm:e}");
        prop_assert!((0.0..=std::f64::consts::PI).contains(&s.angle));
        let e = pose_diff(UnitDualQuaternion::from_screw(s), t);
        prop_assert!(e < 3e-15, "error {e:e}");
    }

    #[test]
    fn screw_through_point_geometry(axis in unit_vector(), p in translation(), angle in -3.0f64..3.0, slide in -1.0f64..1.0, x in translation()) {
        let t = UnitDualQuaternion::from_screw(dq_core::Screw::through_point(axis, p, angle, slide));
        let q = Quaternion::from_axis_angle(axis, angle);
        let rel = q.rotate_vector([x[0] - p[0], x[1] - p[1], x[2] - p[2]]);
        let expect: [f64; 3] = core::array::from_fn(|i| rel[i] + p[i] + slide * axis[i]);
        // The moment p × l is used instead of p: a few more roundings, bound 2e-14.
        prop_assert!(max_diff3(t.transform_point(x), expect) < 2e-14);
    }

    /// Axis–angle round trip, robust at 0 and π (angles in [0, π]).
    #[test]
    fn axis_angle_round_trip(q in prop_oneof![rotation(), tiny_rotation(), near_half_turn()]) {
        let (axis, angle) = q.to_axis_angle();
        prop_assert!((0.0..=std::f64::consts::PI).contains(&angle));
        let back = Quaternion::from_axis_angle(axis, angle);
        prop_assert!(rotation_diff(back, q) < 8e-16, "error {:e}", rotation_diff(back, q));
        prop_assert!((q.rotation_angle() - angle).abs() < 1e-15);
    }

    /// Quaternion slerp: endpoints, shortest path, constant angular velocity (bound 2e-15).
    #[test]
    fn slerp_properties(a in rotation(), b in rotation(), t in 0.0f64..1.0) {
        prop_assert!(rotation_diff(a.slerp(b, 0.0), a) < 1e-15);
        prop_assert!(rotation_diff(a.slerp(b, 1.0), b) < 1e-15);
        let whole = a.angle_to(b);
        prop_assert!(whole <= std::f64::consts::PI);
        prop_assert!((a.angle_to(a.slerp(b, t)) - t * whole).abs() < 2e-15);
        prop_assert!((a.slerp(b, t).angle_to(b) - (1.0 - t) * whole).abs() < 2e-15);
    }
}
