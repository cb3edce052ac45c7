//! Shared fixtures of the dqk criterion benchmarks: the UR5 model and fixed-seed inputs, so
//! every bench measures the same data and figures compare across versions.

use std::f64::consts::PI;

use dq_core::UnitDualQuaternion;
use ur_analytic::{UrGeometry, UrSolver};

/// Inputs per bench: enough to defeat branch prediction on the data, small enough for L1.
pub const INPUTS: usize = 1024;

/// `n` joint vectors uniform in [−π, π)⁶ from a fixed-seed xorshift generator.
///
/// ```
/// let qs = dqk_benches::joint_vectors(4, 1);
/// assert_eq!(qs.len(), 4);
/// assert!(qs.iter().flatten().all(|q| q.abs() <= std::f64::consts::PI));
/// ```
#[must_use]
pub fn joint_vectors(n: usize, seed: u64) -> Vec<[f64; 6]> {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| std::array::from_fn(|_| (next() * 2.0 - 1.0) * PI))
        .collect()
}

/// The exact UR5 solver (DH frames, `base` → `tool0`).
///
/// ```
/// assert_eq!(dqk_benches::ur5_solver().geometry(), ur_analytic::UrGeometry::UR5);
/// ```
#[must_use]
pub fn ur5_solver() -> UrSolver {
    UrSolver::new(UrGeometry::UR5).expect("the built-in UR5 geometry is valid")
}

/// `n` reachable UR5 poses: FK of [`joint_vectors`].
///
/// ```
/// assert_eq!(dqk_benches::ur5_poses(3, 7).len(), 3);
/// ```
#[must_use]
pub fn ur5_poses(n: usize, seed: u64) -> Vec<UnitDualQuaternion> {
    let solver = ur5_solver();
    joint_vectors(n, seed)
        .iter()
        .map(|q| solver.fk(q))
        .collect()
}
