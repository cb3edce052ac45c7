//! Geometry facts: two shapes at known distances and overlaps give the exact verdicts and
//! distances, for primitives and for meshes written by the test.

mod common;

use collide::{
    CollideError, CollisionModel, Geometry, GeometryError, MeshError, MeshMode, MeshPlace,
    PackageMap, TriangleMesh,
};
use common::{ascii_stl, binary_stl, box_mesh, grooved_cylinder, temp_dir};
use dq_core::{Quaternion, UnitDualQuaternion};

/// A URDF with link `a` (geometry `ga`) and link `b` (geometry `gb`) on a prismatic joint
/// along `axis`: the joint value is `b`'s offset from `a`.
fn slider(ga: &str, gb: &str, axis: &str) -> String {
    format!(
        r#"<robot name="slider">
  <link name="a"><collision><geometry>{ga}</geometry></collision></link>
  <link name="b"><collision><geometry>{gb}</geometry></collision></link>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
    <axis xyz="{axis}"/><limit lower="-10" upper="10" effort="1" velocity="1"/></joint>
</robot>"#
    )
}

fn model(urdf: &str, dir: Option<&std::path::Path>, mode: MeshMode) -> CollisionModel {
    let chain = chain::Chain::from_urdf_str(urdf, None, None).unwrap();
    let mut m = CollisionModel::from_urdf_str(urdf, dir, &chain, &PackageMap::new(), mode).unwrap();
    // Adjacent links are allowed by default; here the pair is the point.
    m.set_allowed_collisions(collide::AllowedCollisionMatrix::new())
        .unwrap();
    m
}

/// Distance and verdicts at joint value `x`, cross-checked between the four queries.
fn measure(m: &CollisionModel, x: f64) -> (f64, bool) {
    let mut s = m.scratch();
    let d = m.distance(&[x], &mut s).unwrap().min_distance;
    let first = m.first_collision(&[x], &mut s).unwrap().is_some();
    let all = m.colliding_pairs(&[x], &mut s).unwrap().len();
    let r = m.check(&[x], &mut s).unwrap();
    assert_eq!(r.min_distance, d, "check and distance disagree at {x}");
    assert_eq!(
        r.collides, first,
        "check and collides disagree at {x} (d = {d})"
    );
    assert_eq!(all, usize::from(first));
    (d, first)
}

fn assert_distance(m: &CollisionModel, x: f64, expected: f64, tol: f64) {
    let (d, hit) = measure(m, x);
    assert!(
        (d - expected).abs() <= tol,
        "at {x}: distance {d}, expected {expected}"
    );
    assert_eq!(hit, expected <= 0.0, "at {x}: verdict {hit}, distance {d}");
}

#[test]
fn spheres_at_known_distances() {
    let m = model(
        &slider(
            r#"<sphere radius="0.1"/>"#,
            r#"<sphere radius="0.2"/>"#,
            "1 0 0",
        ),
        None,
        MeshMode::Exact,
    );
    assert_distance(&m, 0.5, 0.2, 1e-15);
    assert_distance(&m, -0.75, 0.45, 1e-15);
    assert_distance(&m, 0.29, 0.0, 0.0);
    // Touching counts as colliding.
    let (_, hit) = measure(&m, 0.3);
    assert!(hit);
}

#[test]
fn boxes_at_known_distances() {
    let m = model(
        &slider(
            r#"<box size="0.2 0.2 0.2"/>"#,
            r#"<box size="0.4 0.4 0.4"/>"#,
            "0 1 0",
        ),
        None,
        MeshMode::Exact,
    );
    assert_distance(&m, 0.8, 0.5, 1e-15);
    assert_distance(&m, -0.31, 0.01, 1e-15);
    assert_distance(&m, 0.2, 0.0, 0.0);
}

#[test]
fn cylinders_and_capsules_at_known_distances() {
    // Parallel cylinders along z, side by side along x.
    let m = model(
        &slider(
            r#"<cylinder radius="0.1" length="1"/>"#,
            r#"<cylinder radius="0.05" length="0.2"/>"#,
            "1 0 0",
        ),
        None,
        MeshMode::Exact,
    );
    assert_distance(&m, 0.4, 0.25, 1e-9);
    assert_distance(&m, 0.16, 0.01, 1e-9);
    assert_distance(&m, 0.14, 0.0, 0.0);
    // Cylinders end to end along z: the cap faces are 0.5 + 0.1 from the centres.
    let m = model(
        &slider(
            r#"<cylinder radius="0.1" length="1"/>"#,
            r#"<cylinder radius="0.05" length="0.2"/>"#,
            "0 0 1",
        ),
        None,
        MeshMode::Exact,
    );
    assert_distance(&m, 0.7, 0.1, 1e-9);
    assert_distance(&m, -0.59, 0.0, 0.0);
    // Capsule along z (caps reach 0.2 + 0.1) against a sphere above it.
    let m = model(
        &slider(
            r#"<capsule radius="0.1" length="0.4"/>"#,
            r#"<sphere radius="0.05"/>"#,
            "0 0 1",
        ),
        None,
        MeshMode::Exact,
    );
    assert_distance(&m, 0.45, 0.1, 1e-12);
    assert_distance(&m, 0.34, 0.0, 0.0);
    // And beside it: the cylindrical part.
    let m = model(
        &slider(
            r#"<capsule radius="0.1" length="0.4"/>"#,
            r#"<sphere radius="0.05"/>"#,
            "0 1 0",
        ),
        None,
        MeshMode::Exact,
    );
    assert_distance(&m, -0.35, 0.2, 1e-12);
}

#[test]
fn padding_turns_near_misses_into_collisions() {
    let mut m = model(
        &slider(
            r#"<sphere radius="0.1"/>"#,
            r#"<sphere radius="0.1"/>"#,
            "1 0 0",
        ),
        None,
        MeshMode::Exact,
    );
    m.set_padding(0.05).unwrap();
    let (d, hit) = measure(&m, 0.24);
    assert!((d - 0.04).abs() < 1e-15 && hit);
    let (d, hit) = measure(&m, 0.26);
    assert!((d - 0.06).abs() < 1e-15 && !hit);
    assert!(matches!(
        m.set_padding(f64::NAN),
        Err(CollideError::InvalidValue { .. })
    ));
}

#[test]
fn half_space_obstacle_and_attached_tool() {
    // One prismatic joint lifts link `b` (no geometry of its own) along z.
    let urdf = r#"<robot name="lift">
  <link name="a"/><link name="b"/>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="1" velocity="1"/></joint>
</robot>"#;
    let mut m = model(urdf, None, MeshMode::Exact);
    m.add_obstacle(
        "table",
        Geometry::HalfSpace {
            normal: [0.0, 0.0, 1.0],
        },
        UnitDualQuaternion::IDENTITY,
    )
    .unwrap();
    let offset =
        UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.3, 0.0, 0.0]);
    m.attach("ball", "b", Geometry::Sphere { radius: 0.1 }, offset)
        .unwrap();
    assert_distance(&m, 0.35, 0.25, 1e-15);
    assert_distance(&m, 0.05, 0.0, 0.0);
    // A wall tilted 45° about y through (1, 0, 0): normal (−1, 0, 1)/√2 … as a box.
    let wall_pose =
        UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.3, 0.0, 1.0]);
    m.add_obstacle(
        "slab",
        Geometry::Box {
            size: [1.0, 1.0, 0.2],
        },
        wall_pose,
    )
    .unwrap();
    // The slab's underside is at z = 0.9: the ball top reaches it at z = 0.8.
    let mut s = m.scratch();
    let r = m.check(&[0.85], &mut s).unwrap();
    assert!(r.collides);
    assert_eq!(m.pair_names(r.pairs[0]), ("ball", "slab"));
    let d = m.distance(&[0.6], &mut s).unwrap();
    assert!((d.min_distance - 0.2).abs() < 1e-12);
    assert_eq!(m.pair_names(d.closest.unwrap()), ("ball", "slab"));
}

fn mesh_urdf(dir: &std::path::Path, file: &str, other: &str, axis: &str) -> String {
    slider(&format!(r#"<mesh filename="{file}"/>"#), other, axis)
        .replace("<robot", &format!("<!-- {} --><robot", dir.display()))
}

#[test]
fn mesh_box_distances_match_the_primitive_box() {
    let dir = temp_dir("geom-box");
    let cube = box_mesh([0.0; 3], [0.1; 3]);
    assert!(cube.is_closed() && cube.signed_volume_6() > 0.0);
    std::fs::write(dir.join("cube.stl"), binary_stl(&cube)).unwrap();
    for mode in [MeshMode::Exact, MeshMode::Hull] {
        let m = model(
            &mesh_urdf(&dir, "cube.stl", r#"<sphere radius="0.1"/>"#, "1 0 0"),
            Some(&dir),
            mode,
        );
        assert_distance(&m, 0.5, 0.3, 1e-7);
        assert_distance(&m, 0.19, 0.0, 0.0);
    }
}

#[test]
fn exact_mode_sees_one_solid_inside_another() {
    let dir = temp_dir("geom-inside");
    std::fs::write(
        dir.join("big.stl"),
        binary_stl(&box_mesh([0.0; 3], [0.5; 3])),
    )
    .unwrap();
    std::fs::write(
        dir.join("small.stl"),
        ascii_stl(&box_mesh([0.0; 3], [0.05; 3])),
    )
    .unwrap();
    for (other, what) in [
        (r#"<sphere radius="0.1"/>"#, "sphere"),
        (r#"<mesh filename="small.stl"/>"#, "mesh"),
    ] {
        for mode in [MeshMode::Exact, MeshMode::Hull] {
            let m = model(
                &mesh_urdf(&dir, "big.stl", other, "1 0 0"),
                Some(&dir),
                mode,
            );
            let (d, hit) = measure(&m, 0.1);
            assert!(
                hit && d == 0.0,
                "{what} inside the big box ({mode:?}): {d} {hit}"
            );
            let (d, hit) = measure(&m, 2.0);
            assert!(!hit && d > 1.0, "{what} outside ({mode:?})");
        }
    }
}

#[test]
fn concave_mesh_differs_between_exact_and_hull() {
    let dir = temp_dir("geom-groove");
    // Radius 0.1, length 0.6; over z ∈ [−0.1, 0.1] the radius is 0.05.
    let groove = grooved_cylinder(0.1, 0.6, 0.5, 32);
    assert!(groove.is_closed() && groove.signed_volume_6() > 0.0);
    std::fs::write(dir.join("groove.stl"), binary_stl(&groove)).unwrap();
    let ball = r#"<sphere radius="0.02"/>"#;
    let exact = model(
        &mesh_urdf(&dir, "groove.stl", ball, "1 0 0"),
        Some(&dir),
        MeshMode::Exact,
    );
    let hull = model(
        &mesh_urdf(&dir, "groove.stl", ball, "1 0 0"),
        Some(&dir),
        MeshMode::Hull,
    );
    // The ball sits in the groove, 1 cm from the groove's vertex at (0.05, 0, 0).
    let (d, hit) = measure(&exact, 0.08);
    assert!(!hit && (d - 0.01).abs() < 1e-7, "exact: {d}");
    let (d, hit) = measure(&hull, 0.08);
    assert!(hit && d == 0.0, "hull: {d}");
    // Outside: the hull's nearest point is the vertex (0.1, 0, 0) level with the ball; the
    // exact mesh's are the groove rims at (0.1, 0, ±0.1).
    let (de, _) = measure(&exact, 0.2);
    let (dh, _) = measure(&hull, 0.2);
    assert!((de - (0.02f64.sqrt() - 0.02)).abs() < 1e-7, "exact {de}");
    assert!((dh - 0.08).abs() < 1e-7, "hull {dh}");
}

#[test]
fn mesh_readers_agree_and_scale() {
    let cube = box_mesh([0.1, 0.2, 0.3], [0.25, 0.5, 1.0]);
    let binary = TriangleMesh::from_stl_bytes(&binary_stl(&cube)).unwrap();
    let ascii = TriangleMesh::from_stl_bytes(ascii_stl(&cube).as_bytes()).unwrap();
    assert_eq!(binary.triangles, ascii.triangles);
    for (a, b) in binary.vertices.iter().zip(&ascii.vertices) {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-7);
        }
    }
    assert!(binary.is_closed());
    let mut obj = String::new();
    for v in &cube.vertices {
        obj.push_str(&format!("v {} {} {}\n", v[0], v[1], v[2]));
    }
    for t in &cube.triangles {
        obj.push_str(&format!(
            "f {}/1/1 {}//2 {}\n",
            t[0] + 1,
            t[1] + 1,
            t[2] as i64 - 8
        ));
    }
    let from_obj = TriangleMesh::from_obj_str(&obj).unwrap();
    let corners = |m: &TriangleMesh| -> Vec<[[f64; 3]; 3]> {
        m.triangles
            .iter()
            .map(|t| t.map(|i| m.vertices[i as usize]))
            .collect()
    };
    assert_eq!(corners(&from_obj), corners(&cube));
    // Volume of a box 0.5 × 1 × 2 = 1; scaled by (2, 1, −1): 2, and still outward.
    assert!((cube.signed_volume_6() / 6.0 - 1.0).abs() < 1e-14);
    let scaled = cube.clone().scaled([2.0, 1.0, -1.0]);
    assert!((scaled.signed_volume_6() / 6.0 - 2.0).abs() < 1e-14);
    // Malformed inputs are errors that say where.
    let err = TriangleMesh::from_stl_bytes(b"solid x\nfacet\nouter loop\nvertex 0 0\nendloop\n")
        .unwrap_err();
    assert_eq!(err, MeshError::MissingCoordinate { line: 4 });
    assert!(err.to_string().contains("line 4"), "{err}");
    let err = TriangleMesh::from_obj_str("v 0 0 0\nf 1 2 3\n").unwrap_err();
    assert_eq!(
        err,
        MeshError::FaceIndexOutOfRange {
            line: 2,
            index: 2,
            vertices: 1
        }
    );
    assert!(err.to_string().contains("line 2"), "{err}");
    let err = TriangleMesh::from_obj_str("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 -1\n").unwrap_err();
    assert_eq!(err, MeshError::FaceTooSmall { line: 4, count: 2 });
    let err = TriangleMesh::from_obj_str("v 0 0 x\n").unwrap_err();
    assert_eq!(
        err,
        MeshError::BadCoordinate {
            line: 1,
            word: "x".to_owned()
        }
    );
    let err = TriangleMesh::from_obj_str("v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n").unwrap_err();
    assert_eq!(err, MeshError::NoTriangles);
    let mut nan_stl = binary_stl(&cube);
    nan_stl[84 + 50 + 12..84 + 50 + 16].copy_from_slice(&f32::NAN.to_le_bytes());
    assert!(matches!(
        TriangleMesh::from_stl_bytes(&nan_stl),
        Err(MeshError::NonFiniteVertex {
            at: MeshPlace::Triangle {
                index: 1,
                byte: 134
            },
            ..
        })
    ));
    let mut short = binary_stl(&cube);
    short.pop();
    assert!(matches!(
        TriangleMesh::from_stl_bytes(&short),
        Err(MeshError::NotStl { .. })
    ));
}

#[test]
fn urdf_mesh_scale_is_applied() {
    let dir = temp_dir("geom-scale");
    std::fs::write(dir.join("unit.obj"), {
        let cube = box_mesh([0.0; 3], [1.0; 3]);
        let mut s = String::new();
        for v in &cube.vertices {
            s.push_str(&format!("v {} {} {}\n", v[0], v[1], v[2]));
        }
        for t in &cube.triangles {
            s.push_str(&format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1));
        }
        s
    })
    .unwrap();
    let urdf = slider(
        r#"<mesh filename="unit.obj" scale="0.1 0.1 0.1"/>"#,
        r#"<sphere radius="0.1"/>"#,
        "1 0 0",
    );
    let m = model(&urdf, Some(&dir), MeshMode::Exact);
    assert_distance(&m, 0.5, 0.3, 1e-12);
}

#[test]
fn unusable_geometry_says_which_number() {
    let cases = [
        (
            Geometry::Capsule {
                radius: 0.0,
                length: 1.0,
            },
            GeometryError::NotPositive {
                what: "capsule radius",
                value: 0.0,
            },
        ),
        (
            Geometry::Cylinder {
                radius: 1.0,
                length: -2.0,
            },
            GeometryError::Negative {
                what: "cylinder length",
                value: -2.0,
            },
        ),
        (
            Geometry::HalfSpace { normal: [0.0; 3] },
            GeometryError::BadNormal { normal: [0.0; 3] },
        ),
        (
            Geometry::Mesh(TriangleMesh::default()),
            GeometryError::EmptyMesh,
        ),
        (
            Geometry::Mesh(TriangleMesh {
                vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
                triangles: vec![[0, 1, 2], [0, 2, 3]],
            }),
            GeometryError::VertexOutOfRange {
                triangle: 1,
                vertex: 3,
                vertices: 3,
            },
        ),
        (
            Geometry::Mesh(TriangleMesh {
                vertices: vec![[0.0; 3], [1.0, f64::INFINITY, 0.0], [0.0, 1.0, 0.0]],
                triangles: vec![[0, 1, 2]],
            }),
            GeometryError::NonFiniteVertex { vertex: 1 },
        ),
    ];
    for (geometry, expected) in cases {
        assert_eq!(geometry.validate(), Err(expected));
    }
    assert!(
        Geometry::Box {
            size: [0.0, 1.0, 2.0]
        }
        .validate()
        .is_ok()
    );
}
