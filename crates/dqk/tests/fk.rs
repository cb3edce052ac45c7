//! `dqk fk`: known values, every built-in robot, URDF paths, frames, the UR form and text.

mod common;
use common::*;

#[test]
fn ur5_known_value_to_1e_9() {
    let run = dqk(&["fk", "--robot", "ur5", "--joints", &csv(&UR5_JOINTS)], "");
    assert_eq!(run.code, 0, "{}", run.stderr);
    let v = run.json();
    assert!(max_diff(&numbers(&v["translation"]), &UR5_T) < 1e-9, "{v}");
    assert!(max_diff(&numbers(&v["rotation"]), &UR5_Q) < 1e-9, "{v}");
    assert!(v.get("pose_ur").is_none());
}

#[test]
fn every_built_in_and_the_file_give_the_same_pose_as_the_file() {
    for name in BUILT_IN {
        let by_name = dqk(&["fk", "--robot", name, "--joints", &csv(&UR5_JOINTS)], "");
        let path = robot_file(&format!("{name}.urdf"));
        let by_path = dqk(&["fk", "--robot", &path, "--joints", &csv(&UR5_JOINTS)], "");
        assert_eq!(
            (by_name.code, by_path.code),
            (0, 0),
            "{name}: {}",
            by_name.stderr
        );
        assert_eq!(by_name.stdout, by_path.stdout, "{name}");
        let v = by_name.json();
        let q = numbers(&v["rotation"]);
        let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-14 && q[0] >= 0.0, "{name}: {v}");
    }
}

#[test]
fn ur5_file_path_matches_known_value() {
    let path = robot_file("ur5.urdf");
    let v = dqk(&["fk", "--robot", &path, "--joints", &csv(&UR5_JOINTS)], "").json();
    assert!(max_diff(&numbers(&v["translation"]), &UR5_T) < 1e-9, "{v}");
}

#[test]
fn base_link_negates_x_and_y() {
    let joints = csv(&UR5_JOINTS);
    let base = dqk(&["fk", "--robot", "ur5", "--joints", &joints], "").json();
    let base_link = dqk(
        &[
            "fk",
            "--robot",
            "ur5",
            "--base",
            "base_link",
            "--joints",
            &joints,
        ],
        "",
    )
    .json();
    let t = numbers(&base["translation"]);
    let t_link = numbers(&base_link["translation"]);
    assert!(
        max_diff(&t_link, &[-t[0], -t[1], t[2]]) < 1e-15,
        "{t:?} {t_link:?}"
    );
    // Rz(π) · q: [w,x,y,z] → [−z, −y, x, w], then sign-canonical.
    let q = numbers(&base["rotation"]);
    let mut expected = [-q[3], -q[2], q[1], q[0]];
    if expected[0] < 0.0 {
        expected = expected.map(|c| -c);
    }
    assert!(max_diff(&numbers(&base_link["rotation"]), &expected) < 1e-15);
}

#[test]
fn tip_flange_differs_from_tool0_by_the_fixed_rotation_only() {
    let joints = csv(&UR5_JOINTS);
    let flange = dqk(
        &[
            "fk", "--robot", "ur5", "--tip", "flange", "--joints", &joints,
        ],
        "",
    );
    assert_eq!(flange.code, 0, "{}", flange.stderr);
    let t = numbers(&flange.json()["translation"]);
    assert!(
        max_diff(&t, &UR5_T) < 1e-9,
        "flange and tool0 share the origin: {t:?}"
    );
}

#[test]
fn ur_form_is_translation_and_rotation_vector() {
    let run = dqk(
        &[
            "fk",
            "--robot",
            "ur5",
            "--joints",
            &csv(&UR5_JOINTS),
            "--ur",
        ],
        "",
    );
    let v = run.json();
    let ur = numbers(&v["pose_ur"]);
    assert_eq!(&ur[..3], numbers(&v["translation"]).as_slice());
    // The rotation vector is angle × axis of the quaternion.
    let q = numbers(&v["rotation"]);
    let s = (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let angle = 2.0 * s.atan2(q[0]);
    let expected = [q[1] / s * angle, q[2] / s * angle, q[3] / s * angle];
    assert!(max_diff(&ur[3..], &expected) < 1e-15, "{ur:?} {expected:?}");
}

#[test]
fn text_table_shows_the_values() {
    let run = dqk(
        &[
            "fk",
            "--robot",
            "ur5",
            "--joints",
            &csv(&UR5_JOINTS),
            "--text",
        ],
        "",
    );
    assert_eq!(run.code, 0);
    let lines: Vec<&str> = run.stdout.lines().collect();
    assert_eq!(lines.len(), 3, "{}", run.stdout);
    assert!(lines[0].contains("base -> tool0"));
    let row: Vec<f64> = lines[2]
        .split_whitespace()
        .map(|c| c.parse().expect("a number"))
        .collect();
    assert!(max_diff(&row[..3], &UR5_T) < 1e-9 && max_diff(&row[3..], &UR5_Q) < 1e-9);
}

#[test]
fn wrong_joint_count_is_a_usage_error_naming_both_counts() {
    let run = dqk(&["fk", "--robot", "ur5", "--joints", "0.1,0.2"], "");
    assert_eq!(run.code, 2);
    assert!(
        run.stderr.contains("expected 6 values, got 2"),
        "{}",
        run.stderr
    );
    assert!(run.stdout.is_empty());
}
