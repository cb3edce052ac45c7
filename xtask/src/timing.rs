//! The report's own timing loop: calibrate a batch size, warm up, time several batches and
//! take the median (criterion's output is not needed).

use std::hint::black_box;
use std::time::{Duration, Instant};

/// How long to measure each operation.
#[derive(Clone, Copy, Debug)]
pub struct Budget {
    /// Target duration of one timed batch.
    pub batch: Duration,
    /// Number of timed batches (the median is reported).
    pub batches: usize,
    /// Warm-up time before the first timed batch.
    pub warm_up: Duration,
    /// Rounds of the whole speed table; each ID reports its fastest round's median, since
    /// other processes on a shared machine only ever add time.
    pub rounds: usize,
}

impl Budget {
    /// For `--quick`: a few milliseconds per operation.
    pub const QUICK: Self = Self {
        batch: Duration::from_millis(2),
        batches: 9,
        warm_up: Duration::from_millis(10),
        rounds: 1,
    };
    /// The full run.
    pub const FULL: Self = Self {
        batch: Duration::from_millis(10),
        batches: 31,
        warm_up: Duration::from_millis(100),
        rounds: 3,
    };
}

/// One timed operation: median nanoseconds per call and the interquartile range of the
/// batches relative to the median (a noise indicator).
#[derive(Clone, Copy, Debug)]
pub struct Timing {
    /// Median over the batches of the time per call, nanoseconds.
    pub ns: f64,
    /// (75th − 25th percentile) / median of the per-batch times.
    pub spread: f64,
}

/// Times `op(i)`, with `i` cycling over `0..inputs`, as the criterion benches do: every
/// result goes through [`black_box`].
pub fn measure<T>(budget: &Budget, inputs: usize, mut op: impl FnMut(usize) -> T) -> Timing {
    let inputs = inputs.max(1);
    let mut i = 0usize;
    let mut run = |calls: u64| {
        let start = Instant::now();
        for _ in 0..calls {
            i += 1;
            if i == inputs {
                i = 0;
            }
            black_box(op(black_box(i)));
        }
        start.elapsed()
    };
    // Calibrate: double the batch until it takes at least the target time.
    let mut calls = 1u64;
    loop {
        let t = run(calls);
        if t >= budget.batch || calls >= 1 << 40 {
            break;
        }
        let grow = if t.as_nanos() == 0 {
            16.0
        } else {
            (budget.batch.as_secs_f64() / t.as_secs_f64()).clamp(1.5, 16.0)
        };
        calls = ((calls as f64) * grow).ceil() as u64;
    }
    let warm = Instant::now();
    while warm.elapsed() < budget.warm_up {
        run(calls);
    }
    let per_call: Vec<f64> = (0..budget.batches.max(1))
        .map(|_| run(calls).as_secs_f64() * 1e9 / calls as f64)
        .collect();
    summarise(per_call)
}

/// The median of per-call times and their interquartile range relative to it. An empty
/// list (no batch was timed) summarises as zero.
fn summarise(mut per_call: Vec<f64>) -> Timing {
    if per_call.is_empty() {
        return Timing {
            ns: 0.0,
            spread: 0.0,
        };
    }
    per_call.sort_by(f64::total_cmp);
    let at = |f: f64| per_call[((per_call.len() - 1) as f64 * f).round() as usize];
    let median = at(0.5);
    Timing {
        ns: median,
        spread: if median > 0.0 {
            (at(0.75) - at(0.25)) / median
        } else {
            0.0
        },
    }
}

// No test times anything here: a wall-clock assertion depends on the machine's load. The
// statistics are tested on given numbers; the loop itself is exercised by the report.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_and_spread_of_given_batches() {
        // Unsorted on purpose; quartiles at indices 1 and 3 of the sorted five.
        let t = summarise(vec![14.0, 10.0, 12.0, 11.0, 20.0]);
        assert_eq!(t.ns, 12.0);
        assert_eq!(t.spread, (14.0 - 11.0) / 12.0);
        let one = summarise(vec![3.0]);
        assert_eq!((one.ns, one.spread), (3.0, 0.0));
        let none = summarise(Vec::new());
        assert_eq!((none.ns, none.spread), (0.0, 0.0));
        let zero = summarise(vec![0.0, 0.0, 0.0]);
        assert_eq!((zero.ns, zero.spread), (0.0, 0.0));
    }
}
