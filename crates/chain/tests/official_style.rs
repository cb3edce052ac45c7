//! An official-style (xacro-expanded) UR5 URDF: rounded angles, 1e-11 offsets, meshes.

mod common;

use chain::Chain;
use common::*;
use proptest::prelude::*;
use std::f64::consts::PI;

const PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/ur5_official_style.urdf"
);

#[test]
fn loads_with_meshes_and_inertials() {
    let arm = Chain::from_urdf_file(PATH, None, None).unwrap();
    assert_eq!(
        (arm.base_link(), arm.tip_link(), arm.dof()),
        ("base", "tool0", 6)
    );
    let elbow = arm.joints()[2].limits().unwrap();
    assert_eq!((elbow.lower, elbow.upper), (-PI, PI));
    // ft_frame hangs off wrist_3_link here, not off tool0: still reachable by name.
    assert!(arm.link_index("ft_frame").is_some());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn within_1e_8_of_ideal_dh(q in prop::array::uniform6(-2.0 * PI..2.0 * PI)) {
        let arm = Chain::from_urdf_file(PATH, None, None).unwrap();
        let pose = arm.fk(&q).unwrap();
        let ideal = ur_dh(UR5).fk(&q).unwrap();
        let gap = dq_gap(pose, ideal);
        prop_assert!(gap < 1e-8, "gap {gap:e}");
        // Not exactly ideal: the rounding is really there.
        prop_assert!(gap > 1e-13, "gap {gap:e}");
        prop_assert!(dq_matrix_gap(pose, &arm.fk_matrix(&q).unwrap()) < 1e-12);
    }
}
