//! The JSON Lines contract of `--input`: one output line per input line, in order; error
//! lines for bad input; exit 1 at the end when any line failed; streaming large inputs.

mod common;
use common::*;

#[test]
fn fk_lines_answer_in_order_with_error_lines_and_exit_1() {
    let input = [
        r#"{"joints":[0.1,-1.2,1.3,-0.4,0.5,0.6],"expect":"ignored"}"#, // 1 ok
        r#"{"joints":[0.1,-1.2,1.3"#,                                   // 2 malformed JSON
        r#"{"q":[0,0,0,0,0,0]}"#,                                       // 3 missing key
        r#"{"joints":[0,0,0,0,0]}"#,                                    // 4 wrong count
        "",                                                             // 5 blank
        r#"{"joints":[0,0,0,0,0,"x"]}"#,                                // 6 not a number
        r#"{"joints":[0,0,0,0,0,1e999]}"#,                              // 7 overflow
        r#"{"joints":[0,0,0,0,0,0]}"#,                                  // 8 ok
    ]
    .join("\n");
    let run = dqk(&["fk", "--robot", "ur5", "--input", "-"], &input);
    assert_eq!(run.code, 1);
    let lines = run.json_lines();
    assert_eq!(lines.len(), 8, "{}", run.stdout);
    assert!(max_diff(&numbers(&lines[0]["translation"]), &UR5_T) < 1e-9);
    let error = |i: usize| lines[i]["error"].as_str().unwrap_or("").to_owned();
    for (i, line) in lines.iter().enumerate().take(7).skip(1) {
        assert!(
            error(i).starts_with(&format!("line {}: ", i + 1)),
            "{}",
            error(i)
        );
        assert!(line.get("translation").is_none());
    }
    assert!(error(2).contains("joints"), "{}", error(2));
    assert!(
        error(3).contains("expected 6 values, got 5"),
        "{}",
        error(3)
    );
    assert!(error(4).contains("empty line"), "{}", error(4));
    assert!(lines[7]["translation"].is_array());
    assert!(
        run.stderr
            .contains("6 of 8 input lines failed (first: line 2)"),
        "{}",
        run.stderr
    );
}

#[test]
fn ik_lines_answer_in_order_with_error_lines_and_exit_1() {
    let fk = dqk(&["fk", "--robot", "ur5", "--joints", &csv(&UR5_JOINTS)], "");
    let good = fk.stdout.trim();
    let input = [
        good.to_owned(),                                                               // 1 ok
        r#"{"translation":[0.3,0.2,0.4],"rotation":[2,0,0,0]}"#.to_owned(),            // 2 non-unit
        r#"{"translation":[0.3,0.2],"rotation":[1,0,0,0]}"#.to_owned(),                // 3 short
        r#"{"rotation":[1,0,0,0]}"#.to_owned(), // 4 missing key
        "not json".to_owned(),                  // 5 malformed
        r#"{"translation":[3,0,0],"rotation":[1,0,0,0]}"#.to_owned(), // 6 unreachable
        r#"{"translation":[0.3,0.2,0.4],"rotation":[0.0005,1,0,0],"x":1}"#.to_owned(), // 7 ok
    ]
    .join("\r\n");
    let run = dqk(&["ik", "--robot", "ur5", "--input", "-"], &input);
    assert_eq!(run.code, 1);
    let lines = run.json_lines();
    assert_eq!(lines.len(), 7, "{}", run.stdout);
    let error = |i: usize| lines[i]["error"].as_str().unwrap_or("").to_owned();
    assert_eq!(lines[0]["solutions"].as_array().map(Vec::len), Some(8));
    assert!(
        error(1).starts_with("line 2: ") && error(1).contains("norm"),
        "{}",
        error(1)
    );
    assert!(
        error(2).contains("`translation`: expected 3 numbers, got 2"),
        "{}",
        error(2)
    );
    assert!(error(3).contains("translation"), "{}", error(3));
    assert!(error(4).starts_with("line 5: "), "{}", error(4));
    // An unreachable pose is an answer, not an error.
    assert_eq!(lines[5]["solutions"].as_array().map(Vec::len), Some(0));
    assert!(lines[5]["reason"].is_string());
    assert!(
        lines[6]["solutions"]
            .as_array()
            .is_some_and(|s| !s.is_empty())
    );
    assert!(
        run.stderr.contains("4 of 7 input lines failed"),
        "{}",
        run.stderr
    );
}

#[test]
fn all_good_lines_exit_0_and_a_file_works_like_stdin() {
    let input = "{\"joints\":[0,0,0,0,0,0]}\n{\"joints\":[1,1,1,1,1,1]}\n";
    let path = std::env::temp_dir().join(format!("dqk-joints-{}.jsonl", std::process::id()));
    std::fs::write(&path, input).expect("temp file");
    let from_file = dqk(
        &["fk", "--robot", "ur5", "--input", &path.to_string_lossy()],
        "",
    );
    let from_stdin = dqk(&["fk", "--robot", "ur5", "--input", "-"], input);
    assert_eq!((from_file.code, from_stdin.code), (0, 0));
    assert_eq!(from_file.stdout, from_stdin.stdout);
    assert_eq!(from_file.json_lines().len(), 2);
    let _ = std::fs::remove_file(path);
}

#[test]
fn fk_output_feeds_ik_input() {
    let joints: Vec<[f64; 6]> = (0..50)
        .map(|k| {
            let k = f64::from(k);
            std::array::from_fn(|i| ((i as f64 + 1.0) * 0.9 + k * 0.37).sin() * 2.5)
        })
        .collect();
    let input: String = joints
        .iter()
        .map(|q| format!("{{\"joints\":[{}]}}\n", csv(q)))
        .collect();
    let fk = dqk(&["fk", "--robot", "ur10e", "--input", "-"], &input);
    let ik = dqk(&["ik", "--robot", "ur10e", "--input", "-"], &fk.stdout);
    assert_eq!((fk.code, ik.code), (0, 0), "{}", ik.stderr);
    for (q, answer) in joints.iter().zip(ik.json_lines()) {
        let found = answer["solutions"]
            .as_array()
            .into_iter()
            .flatten()
            .any(|s| max_diff(&numbers(&s["joints"]), q) < 1e-9);
        assert!(found, "{q:?}: {answer}");
    }
}

#[test]
fn text_mode_prints_a_header_and_one_row_per_line() {
    let input = "{\"joints\":[0,0,0,0,0,0]}\nbad\n{\"joints\":[1,1,1,1,1,1]}\n";
    let run = dqk(&["fk", "--robot", "ur5", "--input", "-", "--text"], input);
    assert_eq!(run.code, 1);
    let lines: Vec<&str> = run.stdout.lines().collect();
    assert_eq!(lines.len(), 2 + 3, "{}", run.stdout);
    assert!(lines[2].trim_start().starts_with('1'));
    assert!(lines[3].starts_with("line 2: "));
    assert!(lines[4].trim_start().starts_with('3'));
}

/// A deterministic joint vector away from singular configurations, inside (−π, π).
fn streaming_joints(k: u64) -> [f64; 6] {
    use rand::{RngExt, SeedableRng};
    let mut rng = rand_pcg::Pcg64::seed_from_u64(k);
    std::array::from_fn(|i| {
        let v: f64 = rng.random_range(-3.0..3.0);
        if (i == 2 || i == 4) && v.abs() < 0.2 {
            v + 0.4
        } else {
            v
        }
    })
}

#[test]
fn streams_100000_ik_lines_in_order() {
    const N: u64 = 100_000;
    let chain = dqk::Robot::new("ur5").expect("built-in");
    let mut input = String::with_capacity(160 * N as usize);
    let mut all = Vec::with_capacity(N as usize);
    for k in 0..N {
        let q = streaming_joints(k);
        let pose = chain.fk(&q).expect("six joints");
        let (t, r) = (pose.translation(), pose.rotation().to_array());
        input.push_str(&format!(
            "{{\"translation\":[{},{},{}],\"rotation\":[{},{},{},{}]}}\n",
            t[0], t[1], t[2], r[0], r[1], r[2], r[3]
        ));
        all.push(q);
    }
    let started = std::time::Instant::now();
    let run = dqk(&["ik", "--robot", "ur5", "--input", "-"], &input);
    let took = started.elapsed();
    assert_eq!(run.code, 0, "{}", run.stderr);
    let mut count = 0;
    for (line, q) in run.stdout.lines().zip(&all) {
        let v: serde_json::Value = serde_json::from_str(line).expect("a JSON line");
        let found = v["solutions"]
            .as_array()
            .into_iter()
            .flatten()
            .any(|s| max_diff(&numbers(&s["joints"]), q) < 1e-9);
        assert!(found, "line {}: {q:?} not among {line}", count + 1);
        count += 1;
    }
    assert_eq!(count, N as usize);
    assert_eq!(run.stdout.lines().count(), N as usize);
    eprintln!("100000 ik lines answered in {took:?}");
}

#[test]
fn order_is_kept_across_parallel_chunks_with_error_lines_at_the_seams() {
    // Several chunks (1024 lines each) with failing lines at and around the chunk seams.
    const N: u64 = 5000;
    let bad = [1_u64, 1023, 1024, 1025, 2048, 3073, 4999, 5000];
    let chain = dqk::Robot::new("ur5").expect("built-in");
    let mut input = String::new();
    for k in 1..=N {
        if bad.contains(&k) {
            input.push_str("{\"joints\":[1,2]}\n");
        } else {
            input.push_str(&format!("{{\"joints\":{:?}}}\n", streaming_joints(k)));
        }
    }
    let run = dqk(&["fk", "--robot", "ur5", "--input", "-"], &input);
    assert_eq!(run.code, 1);
    let lines = run.json_lines();
    assert_eq!(lines.len(), N as usize);
    for (k, line) in (1..=N).zip(&lines) {
        if bad.contains(&k) {
            let e = line["error"].as_str().unwrap_or("");
            assert!(e.starts_with(&format!("line {k}: ")), "{e}");
        } else {
            let want = chain.fk(&streaming_joints(k)).expect("six joints");
            assert!(max_diff(&numbers(&line["translation"]), &want.translation()) < 1e-15);
        }
    }
    assert!(
        run.stderr.contains(&format!(
            "{} of {N} input lines failed (first: line 1)",
            bad.len()
        )),
        "{}",
        run.stderr
    );
}

#[test]
fn thesis_recipe_recorded_dual_quaternions_run_through_ik() {
    // Record: fk --dq writes the eight coefficients of each pose ...
    let recorded: Vec<[f64; 6]> = (0..20).map(streaming_joints).collect();
    let joints: String = recorded
        .iter()
        .map(|q| format!("{{\"joints\":{q:?}}}\n"))
        .collect();
    let fk = dqk(&["fk", "--robot", "ur3", "--input", "-", "--dq"], &joints);
    assert_eq!(fk.code, 0, "{}", fk.stderr);
    // ... keep only them (as a file of coefficients) ...
    let file: String = fk
        .json_lines()
        .iter()
        .map(|l| format!("{{\"dual_quaternion\":{}}}\n", l["dual_quaternion"]))
        .collect();
    // ... and run them: each pose's solutions contain the recorded joints.
    let ik = dqk(&["ik", "--robot", "ur3", "--input", "-"], &file);
    assert_eq!(ik.code, 0, "{}", ik.stderr);
    for (line, q) in ik.json_lines().iter().zip(&recorded) {
        let found = line["solutions"]
            .as_array()
            .into_iter()
            .flatten()
            .any(|s| max_diff(&numbers(&s["joints"]), q) < 1e-9);
        assert!(found, "{q:?} not in {line}");
    }
    // The one nearest the previous configuration is the recorded one.
    let seed = csv(&recorded[3]);
    let one_line: String = file.lines().nth(3).unwrap_or_default().to_owned();
    let nearest = dqk(
        &[
            "ik",
            "--robot",
            "ur3",
            "--input",
            "-",
            "--nearest",
            "--seed",
            &seed,
        ],
        &one_line,
    );
    let solutions = nearest.json_lines()[0]["solutions"].clone();
    assert!(max_diff(&numbers(&solutions[0]["joints"]), &recorded[3]) < 1e-9);
}

#[test]
fn dual_quaternion_lines_are_validated_as_rigid_transforms() {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let input = [
        // r = Rz(π/2), t = (0.2, 0, 0.3): d = ½ t r = ½ (−0.3h, 0.2h, −0.2h, 0.3h).
        format!(
            "{{\"dual_quaternion\":[{h},0,0,{h},{},{},{},{}]}}",
            -0.15 * h,
            0.1 * h,
            -0.1 * h,
            0.15 * h
        ),
        "{\"dual_quaternion\":[1,0,0,0,0.5,0,0,0]}".to_owned(), // real · dual = 0.5
        "{\"dual_quaternion\":[1.01,0,0,0,0,0,0,0]}".to_owned(), // |real| off by 1e-2
        "{\"dual_quaternion\":[1.0001,0,0,0,0,0,0,0.1]}".to_owned(), // within 1e-3: normalised
        "{\"dual_quaternion\":[1,0,0,0,0,0,0]}".to_owned(),     // seven numbers
        "{\"dual_quaternion\":[0,0,0,0,0,0,0,0]}".to_owned(),   // zero
    ]
    .join("\n");
    let run = dqk(&["ik", "--robot", "ur5", "--input", "-"], &input);
    assert_eq!(run.code, 1);
    let lines = run.json_lines();
    assert_eq!(lines.len(), 6);
    assert!(lines[0].get("solutions").is_some(), "{}", lines[0]);
    let error = |i: usize| lines[i]["error"].as_str().unwrap_or("").to_owned();
    assert!(error(1).contains("not a rigid transform"), "{}", error(1));
    assert!(error(1).contains("real · dual = 5.000e-1"), "{}", error(1));
    assert!(error(2).contains("|real| - 1 = 1.000e-2"), "{}", error(2));
    assert!(lines[3].get("solutions").is_some(), "{}", lines[3]);
    assert!(
        error(4).contains("expected 8 numbers, got 7"),
        "{}",
        error(4)
    );
    assert!(error(5).contains("not a rigid transform"), "{}", error(5));

    // The first pose: its solutions reproduce translation (0.2, 0, 0.3), rotation Rz(π/2).
    let chain = dqk::Robot::new("ur5").expect("built-in");
    for s in lines[0]["solutions"].as_array().into_iter().flatten() {
        let pose = chain.fk(&numbers(&s["joints"])).expect("six joints");
        assert!(max_diff(&pose.translation(), &[0.2, 0.0, 0.3]) < 1e-12);
        let q = pose.rotation().canonical().to_array();
        assert!(max_diff(&q, &[h, 0.0, 0.0, h]) < 1e-12, "{q:?}");
    }
}
