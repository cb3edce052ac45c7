//! Argument errors: exit code 2 with a one-line message saying what was expected.

mod common;
use common::*;

fn assert_usage(args: &[&str], needle: &str) {
    let run = dqk(args, "");
    assert_eq!(run.code, 2, "{args:?}: {}", run.stderr);
    assert!(run.stdout.is_empty(), "{args:?}: {}", run.stdout);
    assert!(run.stderr.contains(needle), "{args:?}: {}", run.stderr);
}

#[test]
fn unknown_robot_lists_the_built_ins() {
    assert_usage(
        &["fk", "--robot", "ur7", "--joints", "0,0,0,0,0,0"],
        "ur3 ur3e ur5 ur5e ur10 ur10e ur16e ur20 ur30",
    );
    assert_usage(
        &["ik", "--robot", "ur7", "--pose", "0,0,0,1,0,0,0"],
        "unknown robot `ur7`",
    );
}

#[test]
fn unknown_link_and_bad_urdf_are_usage_errors() {
    assert_usage(
        &[
            "fk",
            "--robot",
            "ur5",
            "--tip",
            "nowhere",
            "--joints",
            "0,0,0,0,0,0",
        ],
        "`nowhere`",
    );
    let path = std::env::temp_dir().join(format!("dqk-bad-{}.urdf", std::process::id()));
    std::fs::write(&path, "<robot name='x'><link name=").expect("temp file");
    assert_usage(
        &["fk", "--robot", &path.to_string_lossy(), "--joints", "0"],
        "malformed URDF",
    );
    let _ = std::fs::remove_file(path);
}

#[test]
fn numbers_that_do_not_parse() {
    assert_usage(
        &["fk", "--robot", "ur5", "--joints", "0,0,x,0,0,0"],
        "item 3 `x` is not a number",
    );
    assert_usage(
        &["fk", "--robot", "ur5", "--joints", "0,0,NaN,0,0,0"],
        "not finite",
    );
    assert_usage(
        &["fk", "--robot", "ur5", "--joints", "0,0,inf,0,0,0"],
        "not finite",
    );
    assert_usage(
        &["ik", "--robot", "ur5", "--pose", "0,0,0,1,0,0"],
        "expected 7 numbers",
    );
    assert_usage(
        &["ik", "--robot", "ur5", "--pose-ur", "0,0,0,1,0"],
        "expected 6 numbers",
    );
    assert_usage(
        &["ik", "--robot", "ur5", "--pose", "0,0,0,1.01,0,0,0"],
        "norm",
    );
    assert_usage(
        &[
            "ik",
            "--robot",
            "ur5",
            "--pose",
            "0,0,0,1,0,0,0",
            "--seed",
            "1,2",
        ],
        "--seed: expected 6 values, got 2",
    );
}

#[test]
fn slightly_off_unit_quaternions_are_normalised() {
    let run = dqk(
        &["ik", "--robot", "ur5", "--pose", "0.3,0.2,0.4,0,1.0009,0,0"],
        "",
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
}

#[test]
fn clap_usage_errors_exit_2() {
    assert_usage(&["fk", "--robot", "ur5"], "required");
    assert_usage(&["fk", "--joints", "0"], "--robot");
    assert_usage(
        &["fk", "--robot", "ur5", "--joints", "0", "--input", "-"],
        "cannot be used with",
    );
    assert_usage(
        &[
            "ik",
            "--robot",
            "ur5",
            "--pose",
            "0,0,0,1,0,0,0",
            "--pose-ur",
            "0,0,0,0,0,0",
        ],
        "cannot be used with",
    );
    assert_usage(
        &[
            "ik",
            "--robot",
            "ur5",
            "--pose",
            "0,0,0,1,0,0,0",
            "--nearest",
            "--all-turns",
        ],
        "cannot be used with",
    );
    assert_usage(&["frobnicate"], "unrecognized subcommand");
    assert_usage(
        &["fk", "--robot", "ur5", "--input", "/no/such/file.jsonl"],
        "cannot open",
    );
}

#[test]
fn usage_errors_are_one_line_saying_what_was_expected() {
    for (args, needle) in [
        (
            &["fk", "--robot", "ur5"][..],
            "required arguments were not provided",
        ),
        (
            &[
                "path", "--robot", "ur5", "--from", "1", "--to", "1", "--steps", "x",
            ][..],
            "--steps",
        ),
        (
            &["check", "--robot", "ur5", "--joints", "0", "--mesh", "fast"][..],
            "exact or hull",
        ),
        (
            &["ik", "--robot", "ur5", "--pose", "1,2"][..],
            "expected 7 numbers",
        ),
        (&["info", "--robot", "ur7"][..], "ur3 ur3e ur5"),
        (&["frobnicate"][..], "unrecognized subcommand"),
    ] {
        let run = dqk(args, "");
        assert_eq!(run.code, 2, "{args:?}");
        assert_eq!(run.stderr.lines().count(), 1, "{args:?}: {}", run.stderr);
        assert!(run.stderr.starts_with("dqk: error: "), "{}", run.stderr);
        assert!(run.stderr.contains(needle), "{args:?}: {}", run.stderr);
        assert!(run.stdout.is_empty());
    }
}

#[test]
fn every_subcommand_help_explains_its_flags_with_examples() {
    for (sub, flags) in [
        (
            "fk",
            &[
                "--robot",
                "--base",
                "--tip",
                "--package",
                "--joints",
                "--input",
                "--ur",
                "--dq",
                "--text",
            ][..],
        ),
        (
            "ik",
            &[
                "--pose",
                "--pose-ur",
                "--input",
                "--seed",
                "--nearest",
                "--all-turns",
                "--collision-free",
                "--mesh",
                "--srdf",
                "--floor",
            ][..],
        ),
        (
            "check",
            &[
                "--joints",
                "--input",
                "--mesh",
                "--srdf",
                "--floor",
                "--package",
            ][..],
        ),
        ("info", &["--robot", "--base", "--tip", "--text"][..]),
        (
            "path",
            &[
                "--from",
                "--to",
                "--steps",
                "--seed",
                "--max-step",
                "--urscript",
                "--acceleration",
                "--velocity",
                "--blend",
                "--ur",
                "--text",
            ][..],
        ),
    ] {
        let help = dqk(&[sub, "--help"], "");
        assert_eq!(help.code, 0);
        for flag in flags {
            assert!(help.stdout.contains(&format!("{flag} ")), "{sub} {flag}");
        }
        // Value flags carry an example.
        assert!(
            help.stdout.matches("e.g.").count() >= 4,
            "{sub}: {}",
            help.stdout
        );
    }
}

#[test]
fn help_and_version_exit_0() {
    let help = dqk(&["ik", "--help"], "");
    assert_eq!(help.code, 0);
    assert!(help.stdout.contains("--pose-ur"));
    let version = dqk(&["--version"], "");
    assert_eq!(version.code, 0);
    assert!(version.stdout.starts_with("dqk "));
}
