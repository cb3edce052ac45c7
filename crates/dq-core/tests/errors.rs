//! Every fallible constructor rejects bad input with the error that names the problem.

use dq_core::{DqError, DualQuaternion, Quaternion, UnitDualQuaternion};

const I3: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
const I4: [[f64; 4]; 4] = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

#[test]
fn quaternion_to_unit() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = Quaternion::new(1.0, bad, 0.0, 0.0)
            .to_unit(1e-3)
            .unwrap_err();
        assert_eq!(e, DqError::NonFinite { what: "quaternion" });
    }
    let e = Quaternion::new(1.01, 0.0, 0.0, 0.0)
        .to_unit(1e-3)
        .unwrap_err();
    assert!(matches!(e, DqError::NotUnit { norm, tolerance } if norm == 1.01 && tolerance == 1e-3));
    assert!(
        matches!(Quaternion::ZERO.to_unit(1e-3), Err(DqError::NotUnit { norm, .. }) if norm == 0.0)
    );
    assert!(e.to_string().contains("1.01"));
    // A NaN tolerance rejects rather than accepts.
    assert!(Quaternion::IDENTITY.to_unit(f64::NAN).is_err());
    let id = UnitDualQuaternion::IDENTITY.to_dual_quaternion();
    assert!(UnitDualQuaternion::try_from_dual(id, f64::NAN).is_err());
    assert!(UnitDualQuaternion::try_from_homogeneous(I4, f64::NAN).is_err());
    assert!(
        UnitDualQuaternion::try_from_axis_angle_translation(
            [0.0, 0.0, 1.0],
            0.0,
            [0.0; 3],
            f64::NAN
        )
        .is_err()
    );
}

#[test]
fn rotation_translation() {
    let e = UnitDualQuaternion::try_from_rotation_translation(
        Quaternion::IDENTITY,
        [0.0, f64::INFINITY, 0.0],
        1e-6,
    );
    assert_eq!(
        e,
        Err(DqError::NonFinite {
            what: "translation"
        })
    );
    let e = UnitDualQuaternion::try_from_rotation_translation(
        Quaternion::new(0.5, 0.0, 0.0, 0.0),
        [0.0; 3],
        1e-6,
    );
    assert!(matches!(e, Err(DqError::NotUnit { norm, .. }) if norm == 0.5));
    let e = UnitDualQuaternion::try_from_rotation_translation(
        Quaternion::new(f64::NAN, 0.0, 0.0, 0.0),
        [0.0; 3],
        1e-6,
    );
    assert_eq!(e, Err(DqError::NonFinite { what: "quaternion" }));
}

#[test]
fn dual_quaternion() {
    let nan = DualQuaternion::from_array([1.0, 0.0, 0.0, 0.0, 0.0, f64::NAN, 0.0, 0.0]);
    assert_eq!(
        UnitDualQuaternion::try_from_dual(nan, 1e-9),
        Err(DqError::NonFinite {
            what: "dual quaternion"
        })
    );
    let long = DualQuaternion::from_array([2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!(matches!(
        UnitDualQuaternion::try_from_dual(long, 1e-9),
        Err(DqError::NotRigidDual { real_norm_error, real_dot_dual, .. }) if real_norm_error == 1.0 && real_dot_dual == 0.0
    ));
    let skew = DualQuaternion::from_array([1.0, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0, 0.0]);
    assert!(matches!(
        UnitDualQuaternion::try_from_dual(skew, 1e-9),
        Err(DqError::NotRigidDual { real_dot_dual, .. }) if real_dot_dual == 0.25
    ));
    // The Option-returning general operations answer None instead of NaN.
    let zero_real = DualQuaternion::from_array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    assert!(zero_real.inverse().is_none() && zero_real.normalize().is_none());
    assert!(nan.normalize().is_none());
    assert!(Quaternion::ZERO.inverse().is_none() && Quaternion::ZERO.normalize().is_none());
}

#[test]
fn rotation_matrix() {
    let mut nan = I3;
    nan[1][2] = f64::NAN;
    assert_eq!(
        Quaternion::try_from_rotation_matrix(nan, 1e-9),
        Err(DqError::NonFinite {
            what: "rotation matrix"
        })
    );
    // Non-orthonormal: a scaled identity and a shear.
    let scaled = [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]];
    assert!(matches!(
        Quaternion::try_from_rotation_matrix(scaled, 1e-9),
        Err(DqError::NotRotation { orthogonality_error, determinant, .. }) if orthogonality_error == 3.0 && determinant == 8.0
    ));
    let shear = [[1.0, 1e-6, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        Quaternion::try_from_rotation_matrix(shear, 1e-9),
        Err(DqError::NotRotation { .. })
    ));
    // …but accepted within a looser tolerance.
    assert!(Quaternion::try_from_rotation_matrix(shear, 1e-5).is_ok());
    // Determinant −1 (a reflection, orthonormal otherwise).
    let mirror = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let e = Quaternion::try_from_rotation_matrix(mirror, 1e-9).unwrap_err();
    assert!(
        matches!(e, DqError::NotRotation { orthogonality_error, determinant, .. } if orthogonality_error == 0.0 && determinant == -1.0)
    );
    assert!(e.to_string().contains("det = -1"));
    // A NaN tolerance rejects everything rather than accepting everything.
    assert!(Quaternion::try_from_rotation_matrix(I3, f64::NAN).is_err());
}

#[test]
fn matrix3x4() {
    let mut m = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ];
    m[0][3] = f64::INFINITY;
    assert_eq!(
        UnitDualQuaternion::try_from_matrix3x4(m, 1e-9),
        Err(DqError::NonFinite { what: "matrix" })
    );
    let mirror = [
        [-1.0, 0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 2.0],
        [0.0, 0.0, 1.0, 3.0],
    ];
    assert!(matches!(
        UnitDualQuaternion::try_from_matrix3x4(mirror, 1e-9),
        Err(DqError::NotRotation { determinant, .. }) if determinant == -1.0
    ));
}

#[test]
fn homogeneous() {
    let mut bad_row = I4;
    bad_row[3] = [0.0, 0.0, 0.0, 2.0];
    assert_eq!(
        UnitDualQuaternion::try_from_homogeneous(bad_row, 1e-9),
        Err(DqError::NotHomogeneous {
            row: [0.0, 0.0, 0.0, 2.0]
        })
    );
    let mut projective = I4;
    projective[3][0] = 0.5;
    assert!(matches!(
        UnitDualQuaternion::try_from_homogeneous(projective, 1e-9),
        Err(DqError::NotHomogeneous { .. })
    ));
    let mut nan = I4;
    nan[3][3] = f64::NAN;
    assert_eq!(
        UnitDualQuaternion::try_from_homogeneous(nan, 1e-9),
        Err(DqError::NonFinite { what: "matrix" })
    );
    let mut mirror = I4;
    mirror[2][2] = -1.0;
    assert!(matches!(
        UnitDualQuaternion::try_from_homogeneous(mirror, 1e-9),
        Err(DqError::NotRotation { determinant, .. }) if determinant == -1.0
    ));
    let mut sheared = I4;
    sheared[0][1] = 0.01;
    assert!(matches!(
        UnitDualQuaternion::try_from_homogeneous(sheared, 1e-9),
        Err(DqError::NotRotation { .. })
    ));
}

#[test]
fn axis_angle_translation() {
    let f = UnitDualQuaternion::try_from_axis_angle_translation;
    assert_eq!(
        f([f64::NAN, 0.0, 1.0], 1.0, [0.0; 3], 1e-6),
        Err(DqError::NonFinite { what: "axis" })
    );
    assert_eq!(
        f([0.0, 0.0, 1.0], f64::INFINITY, [0.0; 3], 1e-6),
        Err(DqError::NonFinite { what: "angle" })
    );
    assert_eq!(
        f([0.0, 0.0, 1.0], 1.0, [f64::NAN; 3], 1e-6),
        Err(DqError::NonFinite {
            what: "translation"
        })
    );
    assert_eq!(
        f([0.0, 0.0, 0.0], 1.0, [0.0; 3], 1e-6),
        Err(DqError::NotUnitAxis {
            norm: 0.0,
            tolerance: 1e-6
        })
    );
    assert_eq!(
        f([0.0, 3.0, 4.0], 1.0, [0.0; 3], 1e-6),
        Err(DqError::NotUnitAxis {
            norm: 5.0,
            tolerance: 1e-6
        })
    );
    let ok = f([0.0, 0.0, 1.000_000_1], 1.0, [1.0, 2.0, 3.0], 1e-6).unwrap();
    assert!((ok.rotation().norm() - 1.0).abs() < 1e-15);
}

#[test]
fn nalgebra_conversions() {
    let e = nalgebra::UnitQuaternion::try_from(Quaternion::new(f64::NAN, 0.0, 0.0, 0.0));
    assert_eq!(e, Err(DqError::NonFinite { what: "quaternion" }));
    let e = nalgebra::UnitQuaternion::try_from(Quaternion::new(1.0, 0.01, 0.0, 0.0));
    assert!(matches!(e, Err(DqError::NotUnit { .. })));
    let mut m = nalgebra::Matrix4::<f64>::identity();
    m[(0, 0)] = -1.0;
    assert!(
        matches!(UnitDualQuaternion::try_from(m), Err(DqError::NotRotation { determinant, .. }) if determinant == -1.0)
    );
    m[(0, 0)] = f64::NAN;
    assert_eq!(
        UnitDualQuaternion::try_from(m),
        Err(DqError::NonFinite { what: "matrix" })
    );
}

/// No NaN from the analytic functions at their special points.
#[test]
fn special_points_are_finite() {
    let finite8 = |d: DualQuaternion| d.to_array().iter().all(|c| c.is_finite());
    let full_turn =
        UnitDualQuaternion::from_parts_unchecked(-Quaternion::IDENTITY, Quaternion::ZERO);
    let full_turn_shift =
        UnitDualQuaternion::from_rotation_translation(-Quaternion::IDENTITY, [1.0, 0.0, 0.0]);
    let shift =
        UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.0, 0.0, 2.0]);
    for t in [
        UnitDualQuaternion::IDENTITY,
        full_turn,
        full_turn_shift,
        shift,
    ] {
        let l = t.log();
        assert!(finite8(l), "{t:?}");
        assert!(UnitDualQuaternion::exp(l).approx_eq(t, 1e-15), "{t:?}");
        assert!(finite8(t.powf(0.5).to_dual_quaternion()));
        assert!(finite8(t.sclerp(t, 0.5).to_dual_quaternion()));
        let s = t.screw();
        assert!(
            s.axis
                .iter()
                .chain(&s.moment)
                .chain([&s.angle, &s.pitch])
                .all(|c| c.is_finite())
        );
        assert!(UnitDualQuaternion::from_screw(s).approx_eq(t, 1e-15));
    }
    for q in [
        Quaternion::IDENTITY,
        -Quaternion::IDENTITY,
        Quaternion::new(0.0, 1.0, 0.0, 0.0),
    ] {
        assert!(q.log().to_array().iter().all(|c| c.is_finite()));
        assert!((q.log().exp() - q).norm() < 1e-15);
        let (axis, angle) = q.to_axis_angle();
        assert!(axis.iter().all(|c| c.is_finite()) && angle.is_finite());
        assert!(q.slerp(q, 0.5).to_array().iter().all(|c| c.is_finite()));
        assert!(q.slerp(-q, 0.5).to_array().iter().all(|c| c.is_finite()));
    }
    assert_eq!(Quaternion::ZERO.exp(), Quaternion::IDENTITY);
    assert!(UnitDualQuaternion::exp(DualQuaternion::default()) == UnitDualQuaternion::IDENTITY);
}
