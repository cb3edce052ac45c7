//! Solve rate and time of the generic numerical IK ([`chain::NumericIk`]) on the UR5.
//!
//! Targets are `fk(q)` for 10,000 joint vectors drawn uniformly from `[−π, π]⁶`
//! (`rand_pcg::Pcg64`, seed 1); every solve starts from the zero vector with the
//! default settings (tolerance 1e-10 m / 1e-10 rad, restart seed 0), and every answer the
//! solver calls converged is re-checked with a fresh FK. Run in release:
//!
//! ```text
//! cargo run --release -p dqk-chain --example numeric_ik_rate [COUNT [MAX_ITERATIONS [MAX_RESTARTS [DAMPING]]]]
//! ```

use std::f64::consts::{FRAC_PI_2, PI};
use std::time::Instant;

use chain::{Chain, DhConvention, DhJoint, NumericIk};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let count: usize = match std::env::args().nth(1) {
        Some(arg) => arg.parse()?,
        None => 10_000,
    };
    let ur5 = Chain::from_dh(
        DhConvention::Standard,
        &[
            DhJoint::revolute(0.089159, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(0.0, -0.425, 0.0, 0.0),
            DhJoint::revolute(0.0, -0.39225, 0.0, 0.0),
            DhJoint::revolute(0.10915, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(0.09465, 0.0, -FRAC_PI_2, 0.0),
            DhJoint::revolute(0.0823, 0.0, 0.0, 0.0),
        ],
    )?;
    let mut rng = Pcg64::seed_from_u64(1);
    let targets = (0..count)
        .map(|_| {
            let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-PI..PI));
            ur5.fk(&q)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut ik = NumericIk::default();
    if let Some(arg) = std::env::args().nth(2) {
        ik.max_iterations = arg.parse()?;
    }
    if let Some(arg) = std::env::args().nth(3) {
        ik.max_restarts = arg.parse()?;
    }
    if let Some(arg) = std::env::args().nth(4) {
        ik.damping = arg.parse()?;
    }
    let mut out = [0.0; 6];
    let (mut solved, mut iterations, mut restarts, mut max_restarts) = (0usize, 0usize, 0usize, 0);
    let mut slowest = 0.0f64;
    let start = Instant::now();
    for target in &targets {
        let one = Instant::now();
        let report = ik.solve(&ur5, target, &[0.0; 6], &mut out)?;
        slowest = slowest.max(one.elapsed().as_secs_f64());
        if report.converged {
            let dq_core::PoseDistance {
                rotation: angle,
                translation: distance,
            } = ur5.fk(&out)?.distance(*target);
            if angle > ik.tolerance_rotation || distance > ik.tolerance_position {
                return Err(format!(
                    "converged answer misses the target: {angle} rad, {distance} m"
                )
                .into());
            }
            solved += 1;
        }
        iterations += report.iterations;
        restarts += report.restarts;
        max_restarts = max_restarts.max(report.restarts);
    }
    let elapsed = start.elapsed().as_secs_f64();
    let n = count as f64;
    println!(
        "UR5 numeric IK: {solved}/{count} solved ({:.3} %), mean {:.2} µs/solve, slowest {:.1} µs, \
         mean {:.1} iterations, mean {:.3} restarts (max {max_restarts})",
        100.0 * solved as f64 / n,
        1e6 * elapsed / n,
        1e6 * slowest,
        iterations as f64 / n,
        restarts as f64 / n,
    );
    first_attempt_statistics(&ur5, &targets, &ik)?;
    Ok(())
}

/// How the first attempt alone (from the zero vector, no restarts, up to 200 iterations)
/// fares on the same targets: failures, and successes by iterations needed.
fn first_attempt_statistics(
    ur5: &Chain,
    targets: &[dq_core::UnitDualQuaternion],
    ik: &NumericIk,
) -> Result<(), chain::ChainError> {
    let mut by_five = [0usize; 12];
    let mut failed = 0;
    let mut out = [0.0; 6];
    let single = NumericIk {
        max_restarts: 0,
        max_iterations: 200,
        ..*ik
    };
    for target in targets {
        let report = single.solve(ur5, target, &[0.0; 6], &mut out)?;
        if report.converged {
            by_five[(report.iterations / 5).min(11)] += 1;
        } else {
            failed += 1;
        }
    }
    println!(
        "first attempt alone: {failed} failed (local minimum or stall); successes by \
         iterations 0-4, 5-9, …, ≥55: {by_five:?}"
    );
    Ok(())
}
