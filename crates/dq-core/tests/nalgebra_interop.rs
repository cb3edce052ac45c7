//! Conversions to and from nalgebra agree with nalgebra's own operations.

mod common;

use common::*;
use dq_core::{Quaternion, UnitDualQuaternion};
use nalgebra as na;
use proptest::prelude::*;

proptest! {
    /// Round trips through every nalgebra type are exact (coefficient copies) or within one
    /// normalisation/conversion (bound 4e-15); nalgebra's point map and composition agree
    /// with ours (bound 1e-14, as for our own products).
    #[test]
    fn nalgebra_round_trips_and_agreement(a in pose(), b in pose(), p in translation()) {
        let iso: na::Isometry3<f64> = a.into();
        prop_assert!(pose_diff(UnitDualQuaternion::from(iso), a) < 4e-15);
        let n: na::UnitDualQuaternion<f64> = a.into();
        prop_assert_eq!(UnitDualQuaternion::from(n), a);
        let m: na::Matrix4<f64> = a.into();
        prop_assert!(pose_diff(UnitDualQuaternion::try_from(m).unwrap(), a) < 4e-15);
        let uq = na::UnitQuaternion::try_from(a.rotation()).unwrap();
        let e = rotation_diff(Quaternion::from(uq), a.rotation());
        // The checked conversion divides by the norm (itself ~2 ulp from 1): a few ulp of
        // the largest coefficient, bound 8e-16.
        prop_assert!(e < 8e-16, "error {e:e}");

        let ours = a.transform_point(p);
        let theirs = iso * na::Point3::new(p[0], p[1], p[2]);
        prop_assert!(max_diff3(ours, [theirs.x, theirs.y, theirs.z]) < 1e-14);
        let nb: na::UnitDualQuaternion<f64> = b.into();
        prop_assert!(pose_diff(UnitDualQuaternion::from(n * nb), a * b) < 1e-14);
        // nalgebra's homogeneous matrix equals ours.
        let theirs = iso.to_homogeneous();
        let ours = a.to_homogeneous();
        prop_assert!((0..4).all(|i| (0..4).all(|j| (theirs[(i, j)] - ours[i][j]).abs() < 4e-15)));
        // nalgebra's rotation-matrix → quaternion agrees with our four-branch conversion.
        let r = a.rotation().to_rotation_matrix();
        let rot = na::Rotation3::from_matrix_unchecked(na::Matrix3::from_fn(|i, j| r[i][j]));
        let theirs: Quaternion = na::UnitQuaternion::from_rotation_matrix(&rot).into();
        prop_assert!(rotation_diff(theirs, Quaternion::from_rotation_matrix(r)) < 4e-15);
    }
}
