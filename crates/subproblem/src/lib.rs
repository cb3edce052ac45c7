//! # subproblem — analytic inverse kinematics of decomposable arms
//!
//! The generic solver of dqk: the geometric subproblems (Paden–Kahan 1–3 and the further
//! three of IK-Geo), the decomposition of a kinematic chain into a family whose inverse
//! kinematics they solve in closed form, and the solvers of those families.

pub mod sp;
