//! Fuzz-style robustness: random bytes, malformed JSON Lines, random arguments and garbage URDFs through every subcommand — exit code 0/1/2, never a panic, one JSON output line per input line.

mod common;
use common::*;

use rand::{Rng as _, RngExt as _, SeedableRng as _};

/// The inputs' generator: seeded PCG, so every run tests the same inputs.
struct Rng(rand_pcg::Pcg64);

impl Rng {
    fn seeded(seed: u64) -> Self {
        Self(rand_pcg::Pcg64::seed_from_u64(seed))
    }
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }
    fn below(&mut self, n: usize) -> usize {
        self.0.random_range(0..n.max(1))
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
    fn number(&mut self) -> String {
        let specials = [
            "0",
            "-0",
            "1e999",
            "-1e999",
            "1e-320",
            "NaN",
            "nan",
            "inf",
            "1.5.2",
            "",
            "0x10",
            "3.141592653589793",
            "-6.3",
            "1e308",
            "9007199254740993",
            "+1",
            ".5",
            "5.",
        ];
        if self.below(3) == 0 {
            (*self.pick(&specials)).to_owned()
        } else {
            let v: f64 = self.0.random_range(-2.0..2.0);
            format!("{v}")
        }
    }
    fn numbers(&mut self, max: usize) -> String {
        let n = self.below(max + 1);
        (0..n).map(|_| self.number()).collect::<Vec<_>>().join(",")
    }
}

/// Valid lines of every input form, which the generator mutates.
const TEMPLATES: [&str; 6] = [
    r#"{"joints":[0.1,-1.2,1.3,-0.4,0.5,0.6]}"#,
    r#"{"translation":[-0.5888,-0.2414,0.3674],"rotation":[0.7553,0.6136,-0.2295,-0.0174]}"#,
    r#"{"pose_ur":[0.3,0.2,0.4,3.14,0,0]}"#,
    r#"{"dual_quaternion":[1,0,0,0,0,0.1,0.1,0.2]}"#,
    r#"{"translation":[0.3,0.2,0.4],"rotation":[0,1,0,0],"joints":[0,0,0,0,0,0]}"#,
    r#"{"dual_quaternion":[0.7553,0.6136,-0.2295,-0.0174,0.1561,-0.1781,0.0164,0.2804]}"#,
];

/// One input line (without its line break): valid, mutated, or noise.
fn random_line(rng: &mut Rng) -> Vec<u8> {
    let template = rng.pick(&TEMPLATES).as_bytes().to_vec();
    match rng.below(10) {
        0 => template,
        1 => {
            // Truncated.
            let cut = rng.below(template.len());
            template[..cut].to_vec()
        }
        2 => {
            // Random byte flips (may break UTF-8).
            let mut line = template;
            for _ in 0..=rng.below(4) {
                let i = rng.below(line.len());
                line[i] = (rng.next() & 0xFF) as u8;
            }
            line.retain(|b| *b != b'\n');
            line
        }
        3 => (0..rng.below(80))
            .map(|_| (rng.next() & 0xFF) as u8)
            .filter(|b| *b != b'\n')
            .collect(),
        4 => {
            // A key with a wrong-length or wrong-type array.
            let key = rng.pick(&[
                "joints",
                "translation",
                "rotation",
                "pose_ur",
                "dual_quaternion",
            ]);
            let value = match rng.below(5) {
                0 => format!("[{}]", rng.numbers(10)),
                1 => "null".to_owned(),
                2 => "\"text\"".to_owned(),
                3 => "{}".to_owned(),
                _ => format!("[[{}]]", rng.numbers(3)),
            };
            format!("{{\"{key}\":{value}}}").into_bytes()
        }
        5 => {
            // Deep nesting (serde_json's recursion limit must answer, not overflow).
            let depth = 1 + rng.below(400);
            let mut s = "[".repeat(depth);
            s += &"]".repeat(rng.below(depth + 1));
            s.into_bytes()
        }
        6 => b" \t ".to_vec(),
        7 => {
            // A number that is not one, or out of range.
            let n = rng.number();
            format!(
                r#"{{"joints":[{n},0,0,0,0,0],"translation":[{n},0,0],"rotation":[1,0,0,{n}],"pose_ur":[0,0,0,{n},0,0],"dual_quaternion":[1,0,0,0,{n},0,0,0]}}"#
            )
            .into_bytes()
        }
        8 => {
            // Duplicate keys and extra content.
            let mut line = template.clone();
            line.extend_from_slice(b" trailing");
            line
        }
        _ => {
            // A very long line.
            let mut line = b"{\"joints\":[".to_vec();
            for i in 0..(1000 + rng.below(5000)) {
                if i > 0 {
                    line.push(b',');
                }
                line.extend_from_slice(b"0.5");
            }
            line.extend_from_slice(b"]}");
            line
        }
    }
}

/// How many lines `run_lines` sees in `input`: pieces between `\n`, the last one counted
/// when it is not empty.
fn line_count(input: &[u8]) -> usize {
    let breaks = input.iter().filter(|b| **b == b'\n').count();
    breaks + usize::from(!input.is_empty() && input.last() != Some(&b'\n'))
}

fn run_bytes(args: &[&str], stdin: Vec<u8>) -> Run {
    let output = assert_cmd::Command::cargo_bin("dqk")
        .unwrap_or_else(|e| panic!("dqk binary: {e}"))
        .args(args)
        .write_stdin(stdin)
        .output()
        .unwrap_or_else(|e| panic!("dqk runs: {e}"));
    Run {
        code: output.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&output.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
    }
}

fn assert_sane(run: &Run, what: &str) {
    assert!(
        [0, 1, 2].contains(&run.code),
        "{what}: exit {} ({})",
        run.code,
        run.stderr
    );
    assert!(
        !run.stderr.contains("panicked") && !run.stderr.contains("RUST_BACKTRACE"),
        "{what}: {}",
        run.stderr
    );
}

/// Every `--input` mode in JSON: exit 0/1, one JSON line per input line.
const INPUT_MODES: [&[&str]; 7] = [
    &["fk", "--robot", "ur5", "--input", "-"],
    &["fk", "--robot", "ur3", "--input", "-", "--ur", "--dq"],
    &["ik", "--robot", "ur5", "--input", "-"],
    &["ik", "--robot", "ur10e", "--input", "-", "--ur"],
    &[
        "ik",
        "--robot",
        "ur5",
        "--input",
        "-",
        "--nearest",
        "--seed",
        "0,-1,1,0,1,0",
    ],
    &["ik", "--robot", "ur3", "--input", "-", "--all-turns"],
    &[
        "ik",
        "--robot",
        "ur5",
        "--base",
        "base_link",
        "--tip",
        "flange",
        "--input",
        "-",
    ],
];

#[test]
fn random_and_malformed_json_lines_answer_one_json_line_each() {
    let mut rng = Rng::seeded(0x5EED_0001);
    let (mut answered, mut errors) = (0, 0);
    for round in 0..6 {
        for mode in INPUT_MODES {
            let count = 1 + rng.below(300);
            let mut input = Vec::new();
            for i in 0..count {
                input.extend(random_line(&mut rng));
                if i + 1 < count || rng.below(2) == 0 {
                    input.extend_from_slice(if rng.below(5) == 0 { b"\r\n" } else { b"\n" });
                }
            }
            let what = format!("round {round} {mode:?}");
            let run = run_bytes(mode, input.clone());
            assert_sane(&run, &what);
            assert!(run.code == 0 || run.code == 1, "{what}: {}", run.stderr);
            let lines: Vec<&str> = run.stdout.lines().collect();
            assert_eq!(lines.len(), line_count(&input), "{what}");
            for (i, line) in lines.iter().enumerate() {
                let v: serde_json::Value = serde_json::from_str(line).unwrap_or_else(|e| {
                    panic!("{what}: output line {} not JSON ({e}): {line}", i + 1)
                });
                if let Some(e) = v.get("error") {
                    let prefix = format!("line {}: ", i + 1);
                    assert!(
                        e.as_str().is_some_and(|s| s.starts_with(&prefix)),
                        "{what}: {e}"
                    );
                    errors += 1;
                } else {
                    answered += 1;
                }
            }
        }
    }
    // The generator reaches both the answers and the error paths (mutated templates mostly
    // fail; about one line in twelve is answered).
    assert!(
        answered > 300 && errors > 2000,
        "{answered} answered, {errors} errors"
    );
}

#[test]
fn pure_random_bytes_on_every_input_mode_and_in_text_form() {
    let mut rng = Rng::seeded(0x5EED_0002);
    for mode in INPUT_MODES {
        for _ in 0..3 {
            let input: Vec<u8> = (0..rng.below(4000))
                .map(|_| (rng.next() & 0xFF) as u8)
                .collect();
            let run = run_bytes(mode, input.clone());
            assert_sane(&run, &format!("{mode:?}"));
            assert_eq!(run.stdout.lines().count(), line_count(&input), "{mode:?}");
            let mut text_mode = mode.to_vec();
            text_mode.push("--text");
            assert_sane(&run_bytes(&text_mode, input), &format!("{text_mode:?}"));
        }
    }
}

#[test]
fn a_numeric_arm_takes_malformed_lines_too() {
    let mut rng = Rng::seeded(0x5EED_0003);
    let mut input = Vec::new();
    let count = 40;
    for _ in 0..count {
        input.extend(random_line(&mut rng));
        input.push(b'\n');
    }
    let run = run_bytes(
        &[
            "ik",
            "--robot",
            "ur5",
            "--tip",
            "wrist_2_link",
            "--input",
            "-",
        ],
        input.clone(),
    );
    assert_sane(&run, "numeric ik");
    assert_eq!(run.stdout.lines().count(), count);
}

/// A random argument vector for `sub` from flags of every subcommand and random values.
fn random_args(rng: &mut Rng, sub: &str, garbage_urdf: &str) -> Vec<String> {
    let mut args = vec![sub.to_owned()];
    let robots = [
        "ur5",
        "ur3e",
        "UR5",
        "ur7",
        "",
        "/",
        "/nonexistent.urdf",
        garbage_urdf,
        "-",
    ];
    let flags = [
        "--robot",
        "--base",
        "--tip",
        "--joints",
        "--input",
        "--pose",
        "--pose-ur",
        "--seed",
        "--nearest",
        "--all-turns",
        "--ur",
        "--dq",
        "--text",
        "--from",
        "--to",
        "--steps",
        "--max-step",
        "--urscript",
        "--acceleration",
        "--velocity",
        "--blend",
        "--package",
        "--mesh",
        "--srdf",
        "--collision-free",
        "--bogus",
    ];
    if rng.below(6) > 0 {
        args.push("--robot".to_owned());
        args.push((*rng.pick(&robots)).to_owned());
    }
    for _ in 0..rng.below(7) {
        let flag = *rng.pick(&flags);
        args.push(flag.to_owned());
        let value = match flag {
            "--robot" => (*rng.pick(&robots)).to_owned(),
            "--base" | "--tip" => {
                (*rng.pick(&["base", "tool0", "flange", "nowhere", ""])).to_owned()
            }
            "--input" => (*rng.pick(&["-", "/nonexistent", "/"])).to_owned(),
            "--steps" => (*rng.pick(&["0", "1", "3", "-1", "x", "1000001"])).to_owned(),
            "--package" => (*rng.pick(&["a=/tmp", "nodir", "=", "x="])).to_owned(),
            "--mesh" => (*rng.pick(&["exact", "hull", "other"])).to_owned(),
            "--nearest" | "--all-turns" | "--ur" | "--dq" | "--text" | "--urscript"
            | "--collision-free" => continue,
            _ => rng.numbers(9),
        };
        args.push(value);
    }
    args
}

#[test]
fn random_arguments_on_every_subcommand_exit_0_1_or_2_without_panic() {
    let garbage = std::env::temp_dir().join(format!("dqk-fuzz-{}.urdf", std::process::id()));
    let mut rng = Rng::seeded(0x5EED_0004);
    let bytes: Vec<u8> = (0..2000).map(|_| (rng.next() & 0xFF) as u8).collect();
    std::fs::write(&garbage, bytes).unwrap_or_default();
    let garbage = garbage.to_string_lossy().into_owned();
    for sub in ["fk", "ik", "info", "path", "check", "nonsense", ""] {
        for _ in 0..25 {
            let args = random_args(&mut rng, sub, &garbage);
            let refs: Vec<&str> = args.iter().map(String::as_str).collect();
            let stdin: Vec<u8> = (0..rng.below(300))
                .map(|_| (rng.next() & 0xFF) as u8)
                .collect();
            let run = run_bytes(&refs, stdin);
            assert_sane(&run, &format!("{args:?}"));
            if run.code == 2 {
                // A usage error is one line that says what was expected.
                assert_eq!(run.stderr.lines().count(), 1, "{args:?}: {}", run.stderr);
                assert!(
                    run.stderr.starts_with("dqk: error: "),
                    "{args:?}: {}",
                    run.stderr
                );
            }
        }
    }
}

#[test]
fn malformed_urdf_files_are_usage_errors() {
    let cases = [
        "",
        "<robot",
        "<robot name='r'></robot>",
        "<robot name='r'><link name='a'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/></joint></robot>",
        "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 0'/><limit lower='1' upper='-1' effort='1' velocity='1'/></joint></robot>",
        "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><origin xyz='nan 0 0'/><axis xyz='0 0 1'/></joint></robot>",
    ];
    for (i, urdf) in cases.iter().enumerate() {
        let path = std::env::temp_dir().join(format!("dqk-bad-{}-{i}.urdf", std::process::id()));
        std::fs::write(&path, urdf).unwrap_or_default();
        let file = path.to_string_lossy();
        for args in [
            vec!["info", "--robot", &file],
            vec!["fk", "--robot", &file, "--joints", "0"],
            vec!["ik", "--robot", &file, "--pose", "0,0,0,1,0,0,0"],
            vec![
                "path",
                "--robot",
                &file,
                "--from",
                "0,0,0,1,0,0,0",
                "--to",
                "0,0,0,1,0,0,0",
            ],
        ] {
            let run = dqk(&args, "");
            assert_sane(&run, &format!("{args:?} with {urdf}"));
            assert_eq!(run.code, 2, "{args:?} with {urdf}: {}", run.stdout);
            assert_eq!(run.stderr.lines().count(), 1, "{args:?}: {}", run.stderr);
        }
    }
}
