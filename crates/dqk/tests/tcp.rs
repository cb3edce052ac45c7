//! `--tcp x,y,z,rx,ry,rz`: poses in and out are the tool centre point's, on every
//! subcommand, and the closed form keeps answering.

mod common;
use common::*;

const Q: [f64; 6] = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
const TCP: &str = "0.01,-0.02,0.15,0.1,-0.2,0.3";

fn fk_pose(extra: &[&str]) -> (Vec<f64>, Vec<f64>) {
    let q = csv(&Q);
    let mut args = vec!["fk", "--robot", "ur5", "--joints", &q];
    args.extend_from_slice(extra);
    let run = dqk(&args, "");
    assert_eq!(run.code, 0, "{}", run.stderr);
    let v = run.json();
    (numbers(&v["translation"]), numbers(&v["rotation"]))
}

#[test]
fn ik_of_fk_with_a_tcp_round_trips_on_the_closed_form() {
    let (t, r) = fk_pose(&["--tcp", TCP]);
    let (bare, _) = fk_pose(&[]);
    assert!(
        max_diff(&t, &bare) > 0.1,
        "the TCP moves the pose: {t:?} vs {bare:?}"
    );
    let mut pose = t.clone();
    pose.extend_from_slice(&r);
    let pose = csv(&pose);
    let run = dqk(&["ik", "--robot", "ur5", "--tcp", TCP, "--pose", &pose], "");
    assert_eq!(run.code, 0, "{}", run.stderr);
    let v = run.json();
    assert_eq!(v["solver"], "closed-form");
    let solutions = v["solutions"].as_array().cloned().unwrap_or_default();
    assert_eq!(solutions.len(), 8, "{v}");
    assert!(
        solutions
            .iter()
            .any(|s| max_diff(&numbers(&s["joints"]), &Q) < 1e-9),
        "{v}"
    );
    // Without the TCP the same pose is another set of joints.
    let plain = dqk(&["ik", "--robot", "ur5", "--pose", &pose], "").json();
    assert!(
        !plain["solutions"]
            .as_array()
            .into_iter()
            .flatten()
            .any(|s| max_diff(&numbers(&s["joints"]), &Q) < 1e-6)
    );
}

#[test]
fn a_pure_offset_tcp_moves_the_pose_along_the_tool_axes() {
    let (b, r) = fk_pose(&[]);
    let (t, r_tool) = fk_pose(&["--tcp", "0,0,0.1,0,0,0"]);
    let tip = dqk::UnitDualQuaternion::from_rotation_translation(
        dqk::Quaternion::new(r[0], r[1], r[2], r[3]),
        [b[0], b[1], b[2]],
    );
    let expected = tip.transform_point([0.0, 0.0, 0.1]);
    assert!(max_diff(&t, &expected) < 1e-12, "{t:?} vs {expected:?}");
    assert!(max_diff(&r, &r_tool) < 1e-15);
}

#[test]
fn a_path_with_a_tcp_starts_and_ends_at_the_tcp_poses() {
    let (t, r) = fk_pose(&["--tcp", TCP]);
    let mut from = t.clone();
    from.extend_from_slice(&r);
    let mut to = from.clone();
    to[2] += 0.05;
    let (from, to, seed) = (csv(&from), csv(&to), csv(&Q));
    let run = dqk(
        &[
            "path", "--robot", "ur5", "--tcp", TCP, "--from", &from, "--to", &to, "--steps", "10",
            "--seed", &seed,
        ],
        "",
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let lines = run.json_lines();
    assert_eq!(lines.len(), 11);
    assert!(
        max_diff(&numbers(&lines[0]["joints"]), &Q) < 1e-9,
        "{}",
        lines[0]
    );
    let last = numbers(&lines[10]["translation"]);
    assert!(max_diff(&last, &[t[0], t[1], t[2] + 0.05]) < 1e-12);
}

#[test]
fn bad_tcp_values_are_usage_errors_on_every_subcommand() {
    let q = csv(&Q);
    for tcp in ["0,0,0.1", "0,0,x,0,0,0", "0,0,0,0,0,nan"] {
        for args in [
            vec!["fk", "--robot", "ur5", "--joints", &q, "--tcp", tcp],
            vec!["info", "--robot", "ur5", "--tcp", tcp],
            vec!["check", "--robot", "ur5", "--joints", &q, "--tcp", tcp],
        ] {
            let run = dqk(&args, "");
            assert_eq!(run.code, 2, "{args:?}: {}", run.stderr);
            assert!(run.stderr.contains("--tcp"), "{args:?}: {}", run.stderr);
        }
    }
}

#[test]
fn info_shows_the_tcp_it_was_given() {
    let run = dqk(&["info", "--robot", "ur5", "--tcp", TCP], "");
    assert_eq!(run.code, 0, "{}", run.stderr);
    let v = run.json();
    let given = [0.01, -0.02, 0.15, 0.1, -0.2, 0.3];
    assert!(max_diff(&numbers(&v["tcp"]), &given) < 1e-15, "{v}");
    assert_eq!(v["ik"]["solver"], "closed-form");
    let text = dqk(&["info", "--robot", "ur5", "--tcp", TCP, "--text"], "");
    assert!(text.stdout.contains("tcp (m, rad):"), "{}", text.stdout);
    let plain = dqk(&["info", "--robot", "ur5"], "").json();
    assert!(plain.get("tcp").is_none());
}
