//! Robots with arbitrary axes, prismatic joints and rpy origins: the dual-quaternion FK
//! against the matrix reference, and both against a direct nalgebra `Isometry3` product
//! over the URDF data (a third, independent path). Axis-aligned robots (coordinate axes,
//! quarter-turn origins: the shape of DH tables and UR URDFs, whose tip FK runs as plain
//! lane arithmetic) get a test of their own, at every joint count.

mod common;

use chain::{Chain, JointKind};
use common::random_urdf::*;
use common::*;
use dq_core::UnitDualQuaternion;
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// Direct evaluation with nalgebra's own types: origin, then motion, per joint.
fn isometry_fk(specs: &[Spec], q: &[f64]) -> Isometry3<f64> {
    let mut t = Isometry3::identity();
    let mut values = q.iter();
    for j in specs {
        let rot = UnitQuaternion::from_euler_angles(j.rpy[0], j.rpy[1], j.rpy[2]);
        t *= Isometry3::from_parts(Translation3::new(j.xyz[0], j.xyz[1], j.xyz[2]), rot);
        let axis = Unit::new_normalize(Vector3::new(j.axis[0], j.axis[1], j.axis[2]));
        match j.kind {
            "fixed" => {}
            "prismatic" => {
                let v = axis.into_inner() * *values.next().unwrap();
                t *= Isometry3::translation(v.x, v.y, v.z);
            }
            _ => t *= UnitQuaternion::from_axis_angle(&axis, *values.next().unwrap()),
        }
    }
    t
}

fn isometry_gap(t: UnitDualQuaternion, iso: &Isometry3<f64>) -> f64 {
    dq_matrix_gap(t, &iso.to_homogeneous())
}

fn robot_and_joints() -> impl Strategy<Value = (Vec<Spec>, Vec<f64>)> {
    prop::collection::vec(spec(), 1..9).prop_flat_map(|specs| {
        let n = specs.iter().filter(|s| s.kind != "fixed").count();
        (Just(specs), prop::collection::vec(-4.0..4.0f64, n))
    })
}

/// Axis-aligned robots of 1 to 9 joints (so 6 and 7, which run unrolled, and the others),
/// their joint values, and a tool to append or not (a general rotation: the tip constant is
/// then not a coordinate-axis product).
fn axis_aligned_robot() -> impl Strategy<Value = (Vec<Spec>, Vec<f64>, Option<[f64; 6]>)> {
    prop::collection::vec(axis_aligned_spec(), 1..12).prop_flat_map(|specs| {
        let n = specs.iter().filter(|s| s.kind != "fixed").count();
        let tool = prop::option::of(prop::array::uniform6(-1.0..1.0f64));
        (Just(specs), prop::collection::vec(-7.0..7.0f64, n), tool)
    })
}

/// A hand-written test robot covering every joint and origin kind.
const TEST_ROBOT: &str = r#"<robot name="mixed">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <link name="e"/><link name="f"/><link name="tip"/><link name="camera"/>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="a"/>
    <origin xyz="0.1 0.2 0.3" rpy="0 0 0"/><axis xyz="1 1 0"/>
    <limit lower="0" upper="0.4" effort="1" velocity="1"/></joint>
  <joint name="spin" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="0 0 0.5" rpy="0.3 -0.2 1.1"/><axis xyz="0.2 -0.5 0.9"/></joint>
  <joint name="pitch" type="revolute"><parent link="b"/><child link="c"/>
    <origin xyz="0.4 0 0" rpy="0 0.7 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="bracket" type="fixed"><parent link="c"/><child link="d"/>
    <origin xyz="0 0.05 0" rpy="1.5707963267948966 0 0"/></joint>
  <joint name="roll" type="revolute"><parent link="d"/><child link="e"/>
    <origin xyz="0 0 0.2" rpy="0 0 -1.1"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="lift" type="prismatic"><parent link="e"/><child link="f"/>
    <origin xyz="0.01 0.02 0.03" rpy="3.141592653589793 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="-0.1" upper="0.1" effort="1" velocity="1"/></joint>
  <joint name="flange" type="fixed"><parent link="f"/><child link="tip"/>
    <origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/></joint>
  <joint name="camera_mount" type="fixed"><parent link="c"/><child link="camera"/>
    <origin xyz="0.1 0 0.1" rpy="0 -0.5 0"/></joint>
</robot>"#;

#[test]
fn test_robot_model() {
    let arm = Chain::from_urdf_str(TEST_ROBOT, Some("base"), Some("tip")).unwrap();
    assert_eq!(arm.dof(), 5);
    let kinds: Vec<_> = arm.joints().iter().map(|j| j.kind()).collect();
    use JointKind::*;
    assert_eq!(
        kinds,
        [Prismatic, Continuous, Revolute, Revolute, Prismatic]
    );
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let a = arm.joints()[0].axis();
    assert!((a[0] - h).abs() <= f64::EPSILON && (a[1] - h).abs() <= f64::EPSILON && a[2] == 0.0);
    assert_eq!(arm.joints()[1].limits(), None);
    assert_eq!(arm.joints()[3].child_link(), "e");
    let camera = &arm.links()[arm.link_index("camera").unwrap()];
    assert_eq!(camera.joints_before(), 3);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn test_robot_dq_equals_matrix(q in prop::array::uniform5(-3.0..3.0f64)) {
        let arm = Chain::from_urdf_str(TEST_ROBOT, Some("base"), Some("tip")).unwrap();
        let pose = arm.fk(&q).unwrap();
        prop_assert!(dq_matrix_gap(pose, &arm.fk_matrix(&q).unwrap()) < 1e-12);
        let mut poses = vec![UnitDualQuaternion::IDENTITY; arm.links().len()];
        let mut matrices = vec![nalgebra::Matrix4::zeros(); arm.links().len()];
        arm.fk_all(&q, &mut poses).unwrap();
        arm.fk_all_matrix(&q, &mut matrices).unwrap();
        for (p, m) in poses.iter().zip(&matrices) {
            prop_assert!(dq_matrix_gap(*p, m) < 1e-12);
        }
        // Reverse direction: tip → base is the inverse.
        let back = Chain::from_urdf_str(TEST_ROBOT, Some("tip"), Some("base")).unwrap();
        let rq: Vec<f64> = q.iter().rev().copied().collect();
        prop_assert!(dq_gap(back.fk(&rq).unwrap(), pose.inverse()) < 1e-12);
        // Base to a side link: camera hangs off c.
        let cam = Chain::from_urdf_str(TEST_ROBOT, Some("base"), Some("camera")).unwrap();
        prop_assert!(dq_gap(cam.fk(&q[..3]).unwrap(), arm.link_pose(&q, "camera").unwrap()) < 1e-12);
    }

    #[test]
    fn random_urdf_three_ways((specs, q) in robot_and_joints()) {
        let arm = Chain::from_urdf_str(&urdf_of(&specs), Some("l0"), None).unwrap();
        prop_assert_eq!(arm.dof(), q.len());
        let pose = arm.fk(&q).unwrap();
        let direct = isometry_fk(&specs, &q);
        prop_assert!(isometry_gap(pose, &direct) < 1e-12, "dq vs nalgebra: {:e}", isometry_gap(pose, &direct));
        let m = arm.fk_matrix(&q).unwrap();
        prop_assert!((m - direct.to_homogeneous()).abs().max() < 1e-12);
        // Every intermediate link against the direct product over a prefix of the specs.
        let mut used = 0;
        for (i, s) in specs.iter().enumerate() {
            if s.kind != "fixed" { used += 1; }
            let link = format!("l{}", i + 1);
            let want = isometry_fk(&specs[..=i], &q[..used]);
            prop_assert!(isometry_gap(arm.link_pose(&q, &link).unwrap(), &want) < 1e-12, "{}", link);
        }
    }

    #[test]
    fn axis_aligned_robots_match_the_direct_product((specs, q, tool) in axis_aligned_robot()) {
        prop_assume!(!q.is_empty());
        let arm = Chain::from_urdf_str(&urdf_of(&specs), Some("l0"), None).unwrap();
        let mut want = isometry_fk(&specs, &q);
        let arm = match tool {
            Some([x, y, z, r, p, w]) => {
                let rotation = UnitQuaternion::from_euler_angles(r, p, w);
                let offset = Isometry3::from_parts(Translation3::new(x, y, z), rotation);
                want *= offset;
                let qr = rotation.into_inner();
                arm.with_tool(UnitDualQuaternion::from_rotation_translation(
                    dq_core::Quaternion::new(qr.w, qr.i, qr.j, qr.k),
                    [x, y, z],
                ))
            }
            None => arm,
        };
        let pose = arm.fk(&q).unwrap();
        prop_assert!(isometry_gap(pose, &want) < 1e-12, "dq vs nalgebra: {:e}", isometry_gap(pose, &want));
        prop_assert!(dq_matrix_gap(pose, &arm.fk_matrix(&q).unwrap()) < 1e-12);
    }
}
