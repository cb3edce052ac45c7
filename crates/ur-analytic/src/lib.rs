//! # ur-analytic — closed-form inverse kinematics of Universal Robots arms
//!
//! ```
//! use ur_analytic::{UrGeometry, UrSolver};
//! let solver = UrSolver::new(UrGeometry::UR5).unwrap();
//! let q = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
//! let solutions = solver.solve(&solver.fk(&q));
//! assert_eq!(solutions.len(), 8);
//! assert!(solutions.iter().all(|s| s.residual < 1e-12));
//! ```
//!
//! The thesis's dual-quaternion route (§4.3) made complete: θ1 from the wrist-centre
//! position, θ5, θ6 and θ2+θ3+θ4 from the half-angle terms of the rotation, then θ3, θ2, θ4
//! of the planar elbow — up to eight solutions, each exact to rounding by construction (no
//! candidate generation filtered by a forward-kinematics tolerance).
//!
//! - [`UrSolver`]: frames, joint limits, residuals, 2π variants, seeds, batches, and arms
//!   recognised in any [`chain::Chain`] (refined on the true chain when not exact);
//! - [`UrGeometry`]: the six DH lengths and the nine built-in models;
//! - [`solve_dh`]: the bare closed form in DH frames (no heap, no residuals), or
//!   [`solve_dh_into`] into a caller's list. Regular poses (nearly all) get all eight
//!   branches at once on two-lane vectors, with every angle computed once at the end;
//!   singular and boundary poses go branch by branch, each special case where it arises.
//!
//! Joint limits, 2π variants and the nearest-to-seed choice go through [`chain::turns`],
//! the code every solver of the workspace shares.

mod angles;
mod batch;
mod closed_form;
mod error;
mod geometry;
mod pose_terms;
mod recognise;
mod refine;
mod regular;
mod residual;
mod solution;
mod solver;

pub use angles::wrap_angle;
pub use closed_form::{solve_dh, solve_dh_into};
pub use error::UrError;
pub use geometry::UrGeometry;
pub use pose_terms::WRIST_SINGULAR;
pub use recognise::RecognitionTolerance;
pub use solution::{
    Branch, IkSolution, IkSolutions, MAX_SOLUTIONS, Sign, Singularity, Unreachable,
};
pub use solver::{SolveMode, UrSolver};
