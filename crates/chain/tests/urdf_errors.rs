//! Every URDF problem gives its own error naming the element, never a panic.

mod common;

use chain::{Chain, ChainError};
use common::*;
use proptest::prelude::*;

fn robot(body: &str) -> String {
    format!("<robot name=\"r\">{body}</robot>")
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        "<joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/>{extra}</joint>"
    )
}

const AXIS_Z: &str = r#"<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#;

fn links(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("<link name=\"{n}\"/>"))
        .collect()
}

fn build(xml: &str) -> Result<Chain, ChainError> {
    Chain::from_urdf_str(xml, None, None)
}

#[test]
fn malformed_xml() {
    for xml in [
        "<robot name='r'><link name='a'/>",
        "not xml at all",
        "<robot><link name='a'></robot>",
        "",
    ] {
        assert!(
            matches!(build(xml), Err(ChainError::Urdf { .. })),
            "{xml:?}: {:?}",
            build(xml)
        );
    }
}

#[test]
fn unknown_base_and_tip() {
    let xml = robot(&(links(&["a", "b"]) + &joint("j", "revolute", "a", "b", AXIS_Z)));
    let e = Chain::from_urdf_str(&xml, Some("nope"), None).unwrap_err();
    assert_eq!(
        e,
        ChainError::UnknownLink {
            link: "nope".into(),
            role: "base"
        }
    );
    assert!(e.to_string().contains("nope"));
    let e = Chain::from_urdf_str(&xml, Some("a"), Some("gone")).unwrap_err();
    assert_eq!(
        e,
        ChainError::UnknownLink {
            link: "gone".into(),
            role: "tip"
        }
    );
}

#[test]
fn several_leaves_are_listed() {
    let xml = robot(
        &(links(&["root", "left", "right"])
            + &joint("jl", "revolute", "root", "left", AXIS_Z)
            + &joint("jr", "revolute", "root", "right", AXIS_Z)),
    );
    let e = build(&xml).unwrap_err();
    assert_eq!(
        e,
        ChainError::SeveralLeaves {
            root: "root".into(),
            leaves: vec!["left".into(), "right".into()]
        }
    );
    assert!(e.to_string().contains("left") && e.to_string().contains("right"));
    // Naming the tip resolves it.
    assert_eq!(
        Chain::from_urdf_str(&xml, None, Some("right"))
            .unwrap()
            .joints()[0]
            .name(),
        "jr"
    );
}

#[test]
fn several_roots_and_unreachable_tip() {
    let xml = robot(&links(&["a", "b"]));
    assert_eq!(
        build(&xml).unwrap_err(),
        ChainError::SeveralRoots {
            roots: vec!["a".into(), "b".into()]
        }
    );
    assert_eq!(
        Chain::from_urdf_str(&xml, Some("a"), Some("b")).unwrap_err(),
        ChainError::Unreachable {
            base: "a".into(),
            tip: "b".into()
        }
    );
}

#[test]
fn zero_and_non_finite_axes() {
    for axis in ["0 0 0", "nan 0 1", "inf 0 0", "1e-300 0 0"] {
        let extra =
            format!(r#"<axis xyz="{axis}"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#);
        let xml = robot(&(links(&["a", "b"]) + &joint("bad_axis", "revolute", "a", "b", &extra)));
        let e = build(&xml).unwrap_err();
        assert!(
            matches!(e, ChainError::InvalidAxis { ref joint, .. } if joint == "bad_axis"),
            "{axis}: {e:?}"
        );
    }
}

#[test]
fn floating_planar_spherical_on_the_path() {
    for kind in ["floating", "planar", "spherical"] {
        let xml = robot(&(links(&["a", "b"]) + &joint("free", kind, "a", "b", "")));
        let e = build(&xml).unwrap_err();
        assert!(
            matches!(e, ChainError::UnsupportedJoint { ref joint, kind: k } if joint == "free" && k == kind),
            "{e:?}"
        );
    }
}

#[test]
fn floating_joint_off_the_path_is_fine() {
    let xml = robot(
        &(links(&["a", "b", "object"])
            + &joint("j", "revolute", "a", "b", AXIS_Z)
            + &joint("free", "floating", "a", "object", "")),
    );
    let arm = Chain::from_urdf_str(&xml, Some("a"), Some("b")).unwrap();
    assert_eq!(arm.dof(), 1);
    assert_eq!(arm.link_index("object"), None);
}

#[test]
fn nan_origin() {
    for (xyz, rpy) in [("nan 0 0", "0 0 0"), ("0 0 0", "0 inf 0")] {
        let extra = format!(r#"<origin xyz="{xyz}" rpy="{rpy}"/>{AXIS_Z}"#);
        let xml = robot(&(links(&["a", "b"]) + &joint("broken", "revolute", "a", "b", &extra)));
        let e = build(&xml).unwrap_err();
        assert!(
            matches!(e, ChainError::NonFiniteOrigin { ref joint, .. } if joint == "broken"),
            "{e:?}"
        );
    }
    // Also on a fixed link hanging off the chain.
    let xml = robot(
        &(links(&["a", "b", "cam"])
            + &joint("j", "revolute", "a", "b", AXIS_Z)
            + &joint(
                "cam_mount",
                "fixed",
                "b",
                "cam",
                r#"<origin xyz="0 nan 0"/>"#,
            )),
    );
    let e = Chain::from_urdf_str(&xml, Some("a"), Some("b")).unwrap_err();
    assert!(
        matches!(e, ChainError::NonFiniteOrigin { ref joint, .. } if joint == "cam_mount"),
        "{e:?}"
    );
}

#[test]
fn mimic_joint() {
    let extra = format!(r#"{AXIS_Z}<mimic joint="j1" multiplier="2"/>"#);
    let xml = robot(
        &(links(&["a", "b", "c"])
            + &joint("j1", "revolute", "a", "b", AXIS_Z)
            + &joint("j2", "revolute", "b", "c", &extra)),
    );
    let e = build(&xml).unwrap_err();
    assert_eq!(
        e,
        ChainError::MimicJoint {
            joint: "j2".into(),
            mimicked: "j1".into()
        }
    );
    assert!(e.to_string().contains("mimic joint `j2`"));
}

#[test]
fn kinematic_loops() {
    let two_parents = robot(
        &(links(&["a", "b", "c"])
            + &joint("j1", "revolute", "a", "b", AXIS_Z)
            + &joint("j2", "revolute", "a", "c", AXIS_Z)
            + &joint("j3", "revolute", "c", "b", AXIS_Z)),
    );
    let e = build(&two_parents).unwrap_err();
    assert_eq!(
        e,
        ChainError::KinematicLoop {
            link: "b".into(),
            joints: vec!["j1".into(), "j3".into()]
        }
    );
    let cycle = robot(
        &(links(&["a", "b", "c"])
            + &joint("j1", "revolute", "a", "b", AXIS_Z)
            + &joint("j2", "revolute", "b", "a", AXIS_Z)),
    );
    assert!(matches!(
        build(&cycle),
        Err(ChainError::KinematicLoop { .. })
    ));
}

#[test]
fn dangling_joint_and_bad_limits_and_no_links() {
    let xml = robot(&(links(&["a"]) + &joint("j", "revolute", "a", "ghost", AXIS_Z)));
    assert_eq!(
        build(&xml).unwrap_err(),
        ChainError::DanglingJoint {
            joint: "j".into(),
            link: "ghost".into()
        }
    );
    let limits = r#"<axis xyz="0 0 1"/><limit lower="2" upper="-2" effort="1" velocity="1"/>"#;
    let xml = robot(&(links(&["a", "b"]) + &joint("inverted", "revolute", "a", "b", limits)));
    assert!(
        matches!(build(&xml), Err(ChainError::InvalidLimits { ref joint, .. }) if joint == "inverted")
    );
    let empty = build("<robot name=\"r\"></robot>");
    assert!(
        matches!(empty, Err(ChainError::NoLinks | ChainError::Urdf { .. })),
        "{empty:?}"
    );
}

#[test]
fn missing_file() {
    let e = Chain::from_urdf_file("/definitely/not/here.urdf", None, None).unwrap_err();
    assert!(matches!(e, ChainError::File { ref path, .. } if path.ends_with("here.urdf")));
    assert!(e.to_string().contains("here.urdf"));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Truncated or corrupted URDF text: an error or a chain, never a panic.
    #[test]
    fn corrupted_text_never_panics(cut in 0usize..4000, flip in 0usize..4000, byte in 32u8..127) {
        let full = ur_urdf(UR5);
        let mut bytes: Vec<u8> = full.into_bytes();
        bytes.truncate(cut.max(1).min(bytes.len()));
        if let Some(b) = bytes.get_mut(flip) { *b = byte; }
        let text = String::from_utf8_lossy(&bytes);
        match Chain::from_urdf_str(&text, None, None) {
            // Whatever survived the corruption is a usable chain.
            Ok(arm) => {
                let pose = arm.fk(&vec![0.3; arm.dof()]).unwrap();
                prop_assert!(pose.translation().iter().all(|c| c.is_finite()));
            }
            // Anything else is refused with a message.
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}
