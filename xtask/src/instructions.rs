//! Instruction counts of the speed table's kernels under callgrind: the same kernels on the
//! same inputs as the timings, counted instead of timed, so the figures are the same on any
//! machine.
//!
//! The report re-runs itself (`xtask instructions`, an internal task) under
//! `valgrind --tool=callgrind`, collecting only inside [`speed::counted_calls`] and writing
//! one dump per call of it. Each kernel runs `calls` and then `2 · calls` times; the
//! difference of the two dumps over `calls` is the count per call, with the fixed cost of
//! entering the loop cancelled. An empty kernel counted first gives the loop's own cost per
//! call (the indirect call, the input's `black_box`), which is subtracted.

use std::cell::Cell;
use std::path::Path;
use std::process::Command;

use indicatif::{ProgressBar, ProgressDrawTarget};

use crate::ReportError;
use crate::speed::{self, Meter};

/// Calls of the shorter run per kernel (the mean is over these inputs).
pub const CALLS: u64 = 64;

/// The task argument of the internal child run.
pub const TASK: &str = "instructions";

/// The child's name for the empty kernel.
const LOOP: &str = "(loop)";

/// What the report can say about instruction counts.
#[derive(Clone, Debug, PartialEq)]
pub enum Instructions {
    /// `valgrind` is not on the `PATH`.
    NotFound,
    /// valgrind ran but gave no usable counts (the reason).
    Failed(String),
    /// Instructions per call by bench ID (`None`: the kernel is not counted).
    Counted(Vec<(String, Option<f64>)>),
}

impl Instructions {
    /// The instructions per call of a bench ID, if counted.
    pub fn per_call(&self, id: &str) -> Option<f64> {
        match self {
            Instructions::Counted(rows) => rows.iter().find(|(i, _)| i == id).and_then(|r| r.1),
            _ => None,
        }
    }
}

/// The child side: runs every kernel for callgrind and prints `ID PAIRS` after each bench ID
/// (`PAIRS`: kernels counted so far, so the parent can tell which dumps belong to which ID).
pub fn child(robots: &Path, calls: u64) -> Result<(), ReportError> {
    // The empty kernel is the first counted pair.
    let meter = Meter::Count {
        calls,
        pairs: Cell::new(1),
    };
    let mut empty = |i: usize| {
        std::hint::black_box(i);
    };
    speed::counted_calls(calls, 1, &mut empty);
    speed::counted_calls(2 * calls, 1, &mut empty);
    println!("{LOOP} 1");
    let hidden = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    speed::run_once(&meter, robots, &hidden, |id, meter| {
        if let Meter::Count { pairs, .. } = meter {
            println!("{id} {}", pairs.get());
        }
    })?;
    Ok(())
}

/// The total instruction count (`Ir`) of one callgrind dump.
fn dump_total(text: &str) -> Option<u64> {
    text.lines()
        .find_map(|l| {
            l.strip_prefix("totals:")
                .or_else(|| l.strip_prefix("summary:"))
        })
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|n| n.parse().ok())
}

/// Instructions per call by bench ID, from the child's `ID PAIRS` lines and the dump totals
/// in order (two per counted kernel).
fn per_call(lines: &str, totals: &[u64], calls: u64) -> Result<Vec<(String, Option<f64>)>, String> {
    let mut out = Vec::new();
    let mut seen = 0usize;
    for line in lines.lines() {
        let Some((id, pairs)) = line.split_once(' ') else {
            continue;
        };
        let pairs: usize = pairs
            .parse()
            .map_err(|_| format!("bad child line `{line}`"))?;
        let count = if pairs == seen + 1 {
            let (short, long) = match (totals.get(2 * seen), totals.get(2 * seen + 1)) {
                (Some(a), Some(b)) => (*a, *b),
                _ => return Err(format!("no callgrind dumps for {id}")),
            };
            Some(long.saturating_sub(short) as f64 / calls as f64)
        } else if pairs == seen {
            None
        } else {
            return Err(format!("dumps out of step at {id}"));
        };
        seen = pairs;
        out.push((id.to_owned(), count));
    }
    if 2 * seen != totals.len() {
        return Err(format!("{} dumps for {seen} kernels", totals.len()));
    }
    Ok(out)
}

/// Runs this program's kernels under callgrind (when valgrind is present) and returns the
/// instruction counts per call. `scratch` holds the dump files.
pub fn count(scratch: &Path, calls: u64) -> Instructions {
    if Command::new("valgrind").arg("--version").output().is_err() {
        return Instructions::NotFound;
    }
    match run_callgrind(scratch, calls) {
        Ok(rows) => Instructions::Counted(rows),
        Err(reason) => Instructions::Failed(reason),
    }
}

fn run_callgrind(scratch: &Path, calls: u64) -> Result<Vec<(String, Option<f64>)>, String> {
    let exe = std::env::current_exe().map_err(|e| format!("own executable: {e}"))?;
    let dir = scratch.join("callgrind");
    // Dumps of an earlier run would be read as this one's.
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let base = dir.join("out");
    let kernel = std::any::type_name_of_val(&speed::counted_calls);
    let output = Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg("--collect-atstart=no")
        // callgrind's wildcards match only some of its options: name the function in full.
        .arg(format!("--toggle-collect={kernel}"))
        .arg(format!("--dump-after={kernel}"))
        .arg(format!("--callgrind-out-file={}", base.display()))
        .arg(&exe)
        .args([TASK, "--calls", &calls.to_string()])
        .env("XTASK_NO_RELEASE", "1")
        .output()
        .map_err(|e| format!("valgrind: {e}"))?;
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let last = stderr.lines().last().unwrap_or("").to_owned();
        return Err(format!("valgrind exited with {}: {last}", output.status));
    }
    let mut dumps: Vec<(u64, u64)> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(Result::ok)
        .filter_map(|entry| {
            let name = entry.file_name().into_string().ok()?;
            let number: u64 = name.strip_prefix("out.")?.parse().ok()?;
            let text = std::fs::read_to_string(entry.path()).ok()?;
            Some((number, dump_total(&text)?))
        })
        .collect();
    dumps.sort_unstable();
    let totals: Vec<u64> = dumps.into_iter().map(|(_, total)| total).collect();
    let rows = per_call(&String::from_utf8_lossy(&output.stdout), &totals, calls)?;
    net_of_loop(rows)
}

/// The counts less the empty kernel's (the first row, which goes).
fn net_of_loop(mut rows: Vec<(String, Option<f64>)>) -> Result<Vec<(String, Option<f64>)>, String> {
    let overhead = match rows.first() {
        Some((id, Some(c))) if id == LOOP => *c,
        _ => return Err("the child did not count the empty kernel first".into()),
    };
    rows.remove(0);
    for (_, count) in &mut rows {
        *count = count.map(|c| c - overhead);
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dump_totals_are_read() {
        assert_eq!(dump_total("events: Ir\nsummary: 1234\n"), Some(1234));
        assert_eq!(dump_total("events: Ir\ntotals: 99 7\n"), Some(99));
        assert_eq!(dump_total("events: Ir\n"), None);
    }

    #[test]
    fn dumps_are_matched_to_ids_in_order() {
        let lines = "a/x 1\nb/all_cores 1\nc/y 2\n";
        let rows = per_call(lines, &[100, 164, 1000, 1640], 64).unwrap();
        assert_eq!(
            rows,
            [
                ("a/x".to_owned(), Some(1.0)),
                ("b/all_cores".to_owned(), None),
                ("c/y".to_owned(), Some(10.0)),
            ]
        );
        assert!(per_call(lines, &[100, 164], 64).is_err());
        assert!(per_call("a/x 2\n", &[1, 2, 3, 4], 64).is_err());
    }

    #[test]
    fn the_loop_cost_is_subtracted() {
        let rows = vec![
            (LOOP.to_owned(), Some(5.0)),
            ("a/x".to_owned(), Some(12.0)),
            ("b/y".to_owned(), None),
        ];
        assert_eq!(
            net_of_loop(rows).unwrap(),
            [("a/x".to_owned(), Some(7.0)), ("b/y".to_owned(), None)]
        );
        assert!(net_of_loop(vec![("a/x".to_owned(), Some(1.0))]).is_err());
    }
}
