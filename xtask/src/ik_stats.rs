//! Section 5 of the report: the closed-form UR IK on random reachable poses of the nine
//! models (residuals, solution counts, recovery of the generating joints, an independent
//! residual through the matrix FK), and the generic numerical IK of `chain` on a subset of
//! the same poses.

use std::f64::consts::TAU;
use std::time::Instant;

use chain::NumericIk;
use dq_core::UnitDualQuaternion;
use indicatif::ProgressBar;
use ur_analytic::{MAX_SOLUTIONS, UrGeometry, UrSolver};

use crate::ReportError;

/// Residual histogram bins: `< 1e-16`, then decades `[1e-16, 1e-15)` … `[1e-10, 1e-9)`, then
/// `≥ 1e-9`.
pub const RESIDUAL_BINS: usize = 9;

/// Label of residual bin `b`.
pub fn residual_bin_label(b: usize) -> String {
    match b {
        0 => "<1e-16".to_owned(),
        b if b + 1 >= RESIDUAL_BINS => "≥1e-9".to_owned(),
        b => format!("1e{}", b as i32 - 17),
    }
}

fn residual_bin(r: f64) -> usize {
    if r.is_nan() || r >= 1e-9 {
        return RESIDUAL_BINS - 1;
    }
    if r < 1e-16 {
        return 0;
    }
    ((r.log10().floor() as i64 + 17).clamp(1, RESIDUAL_BINS as i64 - 2)) as usize
}

/// The deterministic statistics of one model.
#[derive(Clone, Debug, PartialEq)]
pub struct IkModelStats {
    /// Model name.
    pub model: &'static str,
    /// Poses solved by the closed form.
    pub poses: usize,
    /// `counts[k]`: poses with exactly `k` solutions.
    pub counts: [usize; MAX_SOLUTIONS + 1],
    /// Histogram of the solver's residuals over all solutions (see [`RESIDUAL_BINS`]).
    pub residuals: [usize; RESIDUAL_BINS],
    /// Largest residual the solver reported.
    pub max_residual: f64,
    /// Largest pose error of a solution re-checked with the matrix FK of the DH chain
    /// (translation metres or rotation-block Frobenius norm, whichever is larger).
    pub max_matrix_check: f64,
    /// Poses whose generating joint vector is among the solutions (up to 2π, 1e-6 rad).
    pub recovered: usize,
    /// Poses given to the numerical solver (the first of the same poses).
    pub numeric_poses: usize,
    /// Of those, how many it solved (1e-10 m / 1e-10 rad).
    pub numeric_solved: usize,
    /// Mean restarts it used per pose.
    pub numeric_mean_restarts: f64,
}

/// Wall-clock figures of one model (not reproducible, kept apart).
#[derive(Clone, Copy, Debug)]
pub struct IkModelTiming {
    /// Closed form (`UrSolver::solve`, checked answers), mean ns per pose, one thread.
    pub analytic_ns: f64,
    /// `NumericIk::solve` from the zero vector, mean ns per pose, one thread.
    pub numeric_ns: f64,
}

/// One model's results.
#[derive(Clone, Debug)]
pub struct IkModel {
    /// Deterministic part.
    pub stats: IkModelStats,
    /// Timing part.
    pub timing: IkModelTiming,
}

fn pose_error_matrix(m: &nalgebra::Matrix4<f64>, pose: &UnitDualQuaternion) -> f64 {
    let h = pose.to_homogeneous();
    let dt = (0..3)
        .map(|i| (m[(i, 3)] - h[i][3]).powi(2))
        .sum::<f64>()
        .sqrt();
    let dr = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| (m[(i, j)] - h[i][j]).powi(2))
        .sum::<f64>()
        .sqrt();
    dt.max(dr)
}

fn same_joints(a: &[f64; 6], b: &[f64; 6]) -> bool {
    a.iter().zip(b).all(|(x, y)| {
        let d = (x - y).rem_euclid(TAU);
        d.min(TAU - d) < 1e-6
    })
}

fn model(
    name: &'static str,
    geometry: UrGeometry,
    poses: usize,
    numeric_poses: usize,
    seed: u64,
) -> Result<IkModel, ReportError> {
    let solver = UrSolver::new(geometry)?;
    let arm = dqk_benches::ur_dh_chain(&geometry)?;
    let joints = dqk_benches::joint_vectors(poses, seed);
    let targets: Vec<UnitDualQuaternion> = joints.iter().map(|q| solver.fk(q)).collect();

    // Timing pass (results only through black_box, nothing stored), then the stats pass.
    let start = Instant::now();
    for p in &targets {
        std::hint::black_box(solver.solve(std::hint::black_box(p)));
    }
    let analytic_ns = start.elapsed().as_secs_f64() * 1e9 / poses.max(1) as f64;

    let mut stats = IkModelStats {
        model: name,
        poses,
        counts: [0; MAX_SOLUTIONS + 1],
        residuals: [0; RESIDUAL_BINS],
        max_residual: 0.0,
        max_matrix_check: 0.0,
        recovered: 0,
        numeric_poses: numeric_poses.min(poses),
        numeric_solved: 0,
        numeric_mean_restarts: 0.0,
    };
    for (q, target) in joints.iter().zip(&targets) {
        let sols = solver.solve(target);
        stats.counts[sols.len().min(MAX_SOLUTIONS)] += 1;
        for s in sols.iter() {
            stats.residuals[residual_bin(s.residual)] += 1;
            stats.max_residual = stats.max_residual.max(s.residual);
            let m = arm.fk_matrix(&s.joints)?;
            stats.max_matrix_check = stats.max_matrix_check.max(pose_error_matrix(&m, target));
        }
        if sols.iter().any(|s| same_joints(&s.joints, q)) {
            stats.recovered += 1;
        }
    }

    let ik = NumericIk::default();
    let mut out = [0.0; 6];
    let mut restarts = 0usize;
    let start = Instant::now();
    for target in targets.iter().take(stats.numeric_poses) {
        let report = ik.solve(&arm, target, &[0.0; 6], &mut out)?;
        stats.numeric_solved += usize::from(report.converged);
        restarts += report.restarts;
    }
    let numeric_ns = start.elapsed().as_secs_f64() * 1e9 / stats.numeric_poses.max(1) as f64;
    stats.numeric_mean_restarts = restarts as f64 / stats.numeric_poses.max(1) as f64;
    Ok(IkModel {
        stats,
        timing: IkModelTiming {
            analytic_ns,
            numeric_ns,
        },
    })
}

/// Every model of [`UrGeometry::MODELS`], one after the other (single-threaded timing).
pub fn run(
    poses: usize,
    numeric_poses: usize,
    seed: u64,
    progress: &ProgressBar,
) -> Result<Vec<IkModel>, ReportError> {
    UrGeometry::MODELS
        .iter()
        .enumerate()
        .map(|(k, (name, geometry))| {
            progress.set_message(*name);
            let m = model(
                name,
                *geometry,
                poses,
                numeric_poses,
                seed.wrapping_add(k as u64),
            );
            progress.inc(1);
            m
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn residual_bins_cover_the_decades() {
        assert_eq!(residual_bin(0.0), 0);
        assert_eq!(residual_bin(5e-17), 0);
        assert_eq!(residual_bin(1e-16), 1);
        assert_eq!(residual_bin(3e-15), 2);
        assert_eq!(residual_bin(5e-10), 7);
        assert_eq!(residual_bin(2e-9), 8);
        assert_eq!(residual_bin(f64::NAN), 8);
        assert_eq!(residual_bin_label(1), "1e-16");
    }

    #[test]
    fn ur5_poses_have_solutions_that_recover_their_joints() {
        let m = model("ur5", UrGeometry::UR5, 200, 5, 3).unwrap();
        assert_eq!(m.stats.counts.iter().sum::<usize>(), 200);
        assert!(m.stats.recovered >= 199, "{:?}", m.stats);
        assert!(m.stats.max_matrix_check < 1e-12, "{:?}", m.stats);
        assert_eq!(m.stats.numeric_poses, 5);
    }
}
