//! SRDF in/out, the ACM generator, and the errors for bad inputs.

mod common;

use collide::{
    AllowedCollisionMatrix, CollideError, CollisionModel, DisableReason, MeshMode, PackageMap,
};
use common::{robot_path, temp_dir, ur_chain, ur_model};

#[test]
fn srdf_round_trip_and_honoured() {
    let m = ur_model("ur5");
    let report = m.generate_acm(2000, 11).unwrap();
    let text = report.acm.to_srdf_string(m.robot_name());
    let back = AllowedCollisionMatrix::from_srdf_str(&text).unwrap();
    assert_eq!(back, report.acm);
    assert_eq!(back.to_srdf_string("ur5"), text);
    // Written to a file, read into a fresh model: exactly the pairs left are tested.
    let dir = temp_dir("srdf");
    let path = dir.join("ur5.srdf");
    std::fs::write(&path, &text).unwrap();
    let mut fresh = ur_model("ur5");
    assert_eq!(
        fresh.disable_from_srdf_file(&path).unwrap(),
        report.acm.len()
    );
    for p in fresh.tested_pairs() {
        let (a, b) = fresh.pair_names(*p);
        assert!(!report.acm.is_allowed(a, b));
        let count = report
            .collision_counts
            .iter()
            .find(|((x, y), _)| x == a && y == b)
            .unwrap()
            .1;
        assert!(count > 0 && count < report.samples, "{a}/{b}: {count}");
    }
    // Adjacent pairs carry their reason; the generator is deterministic.
    assert_eq!(
        report.acm.reason("shoulder_link", "upper_arm_link"),
        Some(&DisableReason::Adjacent)
    );
    assert_eq!(m.generate_acm(2000, 11).unwrap(), report);
}

#[test]
fn generator_finds_never_colliding_pairs() {
    let m = ur_model("ur5");
    let report = m.generate_acm(3000, 2).unwrap();
    // The base cannot reach the wrist-1 / shoulder pair's distance… but the base and the
    // shoulder's neighbour (the upper arm) do collide sometimes: not disabled.
    assert!(!report.acm.is_allowed("base_link_inertia", "forearm_link"));
    let never = report
        .acm
        .iter()
        .filter(|(_, r)| **r == DisableReason::Never)
        .count();
    let counted = report.collision_counts.len();
    assert_eq!(counted, 15);
    assert!(never < counted);
    for ((a, b), count) in &report.collision_counts {
        assert_eq!(
            report.acm.is_allowed(a, b),
            *count == 0 || *count == report.samples,
            "{a}/{b}"
        );
    }
}

#[test]
fn unknown_link_in_srdf_is_an_error_naming_it() {
    let mut m = ur_model("ur5");
    let err = m
        .disable_from_srdf_str(r#"<robot name="ur5"><disable_collisions link1="wrist_1_link" link2="gripper_finger" reason="Never"/></robot>"#)
        .unwrap_err();
    assert!(
        matches!(&err, CollideError::UnknownObject { name, .. } if name == "gripper_finger"),
        "{err}"
    );
    assert!(err.to_string().contains("gripper_finger"));
    // Nothing was applied.
    assert_eq!(m.tested_pairs().len(), 15);
    let err = AllowedCollisionMatrix::from_srdf_str(
        "<robot><disable_collisions link1='a' link2='b'></robot>",
    )
    .unwrap_err();
    assert!(matches!(err, CollideError::Srdf { .. }), "{err}");
}

fn one_mesh_urdf(filename: &str) -> String {
    format!(
        r#"<robot name="r"><link name="hand"><collision><geometry><mesh filename="{filename}"/></geometry></collision></link></robot>"#
    )
}

fn build(
    urdf: &str,
    dir: Option<&std::path::Path>,
    packages: &PackageMap,
) -> Result<CollisionModel, CollideError> {
    let chain = chain::Chain::from_urdf_str(urdf, None, None).unwrap();
    CollisionModel::from_urdf_str(urdf, dir, &chain, packages, MeshMode::Exact)
}

#[test]
fn missing_mesh_names_link_and_path() {
    let dir = temp_dir("missing");
    let mut packages = PackageMap::new();
    packages.insert("pkg", &dir);
    let err = build(
        &one_mesh_urdf("package://pkg/meshes/hand.stl"),
        None,
        &packages,
    )
    .unwrap_err();
    match &err {
        CollideError::MeshFile { link, path, .. } => {
            assert_eq!(link, "hand");
            assert_eq!(path, &dir.join("meshes/hand.stl"));
        }
        other => panic!("{other}"),
    }
    let text = err.to_string();
    assert!(
        text.contains("hand") && text.contains("meshes/hand.stl"),
        "{text}"
    );
    // Relative paths start from the URDF's folder.
    let err = build(&one_mesh_urdf("sub/x.obj"), Some(&dir), &packages).unwrap_err();
    assert!(
        matches!(&err, CollideError::MeshFile { path, .. } if path == &dir.join("sub/x.obj")),
        "{err}"
    );
    // A file that is not a mesh.
    std::fs::write(dir.join("bad.stl"), b"hello").unwrap();
    let err = build(&one_mesh_urdf("bad.stl"), Some(&dir), &packages).unwrap_err();
    assert!(matches!(err, CollideError::MeshFormat { .. }), "{err}");
    std::fs::write(dir.join("x.dae"), b"<COLLADA/>").unwrap();
    let err = build(&one_mesh_urdf("x.dae"), Some(&dir), &packages).unwrap_err();
    assert!(err.to_string().contains("unsupported mesh format"), "{err}");
}

#[test]
fn bad_package_uris_are_clear_errors() {
    let packages = PackageMap::new();
    for (uri, expect) in [
        ("package://ur_description/meshes/base.stl", "ur_description"),
        ("package:///meshes/base.stl", "no package name"),
        ("package://ur_description", "no file path"),
        ("https://example.com/base.stl", "unsupported URI scheme"),
        ("", "empty"),
    ] {
        let err = build(&one_mesh_urdf(uri), None, &packages).unwrap_err();
        assert!(
            matches!(
                err,
                CollideError::UnknownPackage { .. } | CollideError::BadUri { .. }
            ),
            "{uri}: {err}"
        );
        assert!(err.to_string().contains(expect), "{uri}: {err}");
    }
    let mut p = PackageMap::new();
    assert!(matches!(
        p.insert_spec("=dir"),
        Err(CollideError::BadPackageSpec { .. })
    ));
    // ROS_PACKAGE_PATH-style search: a directory containing the package folder.
    let root = temp_dir("rospath");
    std::fs::create_dir_all(root.join("my_robot/meshes")).unwrap();
    p.add_search_path(&format!("/nonexistent:{}", root.display()));
    assert_eq!(
        p.resolve("package://my_robot/meshes/a.stl", None).unwrap(),
        root.join("my_robot/meshes/a.stl")
    );
}

#[test]
fn bad_inputs_never_panic() {
    let m = ur_model("ur5");
    let mut s = m.scratch();
    assert!(matches!(
        m.first_collision(&[0.0; 7], &mut s),
        Err(CollideError::Chain(_))
    ));
    assert!(matches!(
        m.check(&[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0], &mut s),
        Err(CollideError::InvalidValue { .. })
    ));
    let chain = ur_chain("ur5");
    let bad_size = std::fs::read_to_string(robot_path("ur5"))
        .unwrap()
        .replace("radius=\"0.0745\"", "radius=\"-1\"");
    let err =
        CollisionModel::from_urdf_str(&bad_size, None, &chain, &PackageMap::new(), MeshMode::Exact)
            .unwrap_err();
    assert!(
        matches!(&err, CollideError::BadGeometry { link, .. } if link == "base_link_inertia"),
        "{err}"
    );
    assert!(
        CollisionModel::from_urdf_str("<robot", None, &chain, &PackageMap::new(), MeshMode::Hull)
            .is_err()
    );
    assert!(matches!(
        CollisionModel::from_urdf_file(
            "/no/such.urdf",
            &chain,
            &PackageMap::new(),
            MeshMode::Exact
        ),
        Err(CollideError::UrdfFile { .. })
    ));
}
