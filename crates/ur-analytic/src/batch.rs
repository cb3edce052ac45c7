//! Solving many poses on all cores.

use dq_core::UnitDualQuaternion;
use rayon::prelude::*;

use crate::{IkSolutions, UrSolver};

/// Poses per rayon task: large enough that scheduling costs nothing next to the solves.
const CHUNK: usize = 256;

impl UrSolver {
    /// Solves every pose of `poses` into the matching slot of `out` (which must have the same
    /// length; extra slots on either side are left alone), in parallel over all cores with
    /// rayon. The answers are exactly those of [`UrSolver::solve`], pose by pose.
    ///
    /// ```
    /// use ur_analytic::{IkSolutions, UrGeometry, UrSolver};
    /// let solver = UrSolver::new(UrGeometry::UR5).unwrap();
    /// let poses: Vec<_> = (0..1000).map(|i| solver.fk(&[0.001 * i as f64; 6])).collect();
    /// let mut out = vec![IkSolutions::new(); poses.len()];
    /// solver.solve_batch(&poses, &mut out);
    /// assert_eq!(out[17], solver.solve(&poses[17]));
    /// ```
    pub fn solve_batch(&self, poses: &[UnitDualQuaternion], out: &mut [IkSolutions]) {
        poses
            .par_chunks(CHUNK)
            .zip(out.par_chunks_mut(CHUNK))
            .for_each(|(p, o)| {
                for (pose, slot) in p.iter().zip(o.iter_mut()) {
                    self.solve_into(pose, slot);
                }
            });
    }

    /// [`UrSolver::solve_batch`] returning a new vector.
    ///
    /// ```
    /// use ur_analytic::{UrGeometry, UrSolver};
    /// let solver = UrSolver::new(UrGeometry::UR10).unwrap();
    /// let poses = vec![solver.fk(&[0.2; 6]); 10];
    /// assert_eq!(solver.solve_many(&poses).len(), 10);
    /// ```
    #[must_use]
    pub fn solve_many(&self, poses: &[UnitDualQuaternion]) -> Vec<IkSolutions> {
        let mut out = vec![IkSolutions::new(); poses.len()];
        self.solve_batch(poses, &mut out);
        out
    }
}
