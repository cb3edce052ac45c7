//! The nine UR URDFs of `robots/` against UR's published DH tables.

mod common;

use chain::{Chain, JointKind};
use common::*;
use proptest::prelude::*;
use std::f64::consts::PI;

const FILES: [(&str, &str); 9] = [
    (
        "ur3",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur3.urdf"
        )),
    ),
    (
        "ur5",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur5.urdf"
        )),
    ),
    (
        "ur10",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur10.urdf"
        )),
    ),
    (
        "ur3e",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur3e.urdf"
        )),
    ),
    (
        "ur5e",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur5e.urdf"
        )),
    ),
    (
        "ur10e",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur10e.urdf"
        )),
    ),
    (
        "ur16e",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur16e.urdf"
        )),
    ),
    (
        "ur20",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur20.urdf"
        )),
    ),
    (
        "ur30",
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../robots/ur30.urdf"
        )),
    ),
];

fn chains() -> Vec<(&'static str, Chain, Chain)> {
    FILES
        .iter()
        .zip(UR_MODELS)
        .map(|(&(name, xml), (model, dh))| {
            assert_eq!(name, model);
            let urdf =
                Chain::from_urdf_str(xml, None, None).unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, urdf, ur_dh(dh))
        })
        .collect()
}

#[test]
fn all_nine_load_base_to_tool0() {
    for (name, arm, _) in chains() {
        assert_eq!(
            (arm.base_link(), arm.tip_link(), arm.dof()),
            ("base", "tool0", 6),
            "{name}"
        );
        for link in ["base_link", "flange", "tool0", "wrist_3_link"] {
            assert!(arm.link_index(link).is_some(), "{name}: {link}");
        }
        // As in the official descriptions, UR3 and UR3e declare wrist_3 continuous.
        let wrist_3 = arm.joints()[5].kind();
        let continuous = name == "ur3" || name == "ur3e";
        assert_eq!(wrist_3 == JointKind::Continuous, continuous, "{name}");
        assert_eq!(arm.joints()[5].limits().is_none(), continuous, "{name}");
    }
}

#[test]
fn ur5_file_known_value() {
    let arm = Chain::from_urdf_file(
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf"),
        None,
        None,
    )
    .unwrap();
    let t = arm
        .fk(&[0.1, -1.2, 1.3, -0.4, 0.5, 0.6])
        .unwrap()
        .translation();
    let expected = [-0.588803324, -0.241363103, 0.367353614];
    assert!(
        t.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-9),
        "{t:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn urdf_files_equal_dh_tables(q in prop::array::uniform6(-2.0 * PI..2.0 * PI)) {
        for (name, urdf, dh) in chains() {
            let pose = urdf.fk(&q).unwrap();
            let gap = dq_gap(pose, dh.fk(&q).unwrap());
            prop_assert!(gap < 1e-12, "{}: gap {:e}", name, gap);
            prop_assert!(dq_matrix_gap(pose, &urdf.fk_matrix(&q).unwrap()) < 1e-12, "{}", name);
        }
    }
}
