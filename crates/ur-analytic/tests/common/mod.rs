//! Helpers shared by the ur-analytic integration tests.
#![allow(dead_code)]

use std::f64::consts::PI;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use ur_analytic::{IkSolution, IkSolutions, UrGeometry, wrap_angle};

/// The tests' seeded generator (`rand_pcg`), so every run tests the same vectors.
pub struct Rng(Pcg64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(Pcg64::seed_from_u64(seed))
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0.random::<f64>()
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Six joint angles uniform in [−π, π).
    pub fn joints(&mut self) -> [f64; 6] {
        std::array::from_fn(|_| self.range(-PI, PI))
    }
}

/// Largest joint difference modulo 2π.
pub fn joint_gap(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| wrap_angle(x - y).abs())
        .fold(0.0, f64::max)
}

/// The solution closest (modulo 2π) to `q`, and its gap.
pub fn closest<'a>(sols: &'a IkSolutions, q: &[f64; 6]) -> Option<(&'a IkSolution, f64)> {
    sols.iter()
        .map(|s| (s, joint_gap(&s.joints, q)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// The smallest gap between two of the solutions (∞ for fewer than two).
pub fn min_solution_gap(sols: &IkSolutions) -> f64 {
    let s = sols.as_slice();
    let mut best = f64::INFINITY;
    for i in 0..s.len() {
        for j in i + 1..s.len() {
            best = best.min(joint_gap(&s[i].joints, &s[j].joints));
        }
    }
    best
}

/// Recovery bound on the joints. The pose is reproduced to rounding (`RESIDUAL`), but the
/// joints are only as well determined as the Jacobian allows: for a UR arm
/// `det J = a2·a3·sin θ3·sin θ5·h` with `h = a2 cos θ2 + a3 cos(θ2+θ3) + d5 sin(θ2+θ3+θ4)` (the
/// wrist centre's distance from the shoulder singularity), so near the elbow, wrist and
/// shoulder singularities a pose error δ moves the joints by about δ / |sin θ3 · sin θ5 · h/reach|.
/// The bound scales with that conditioning, so it is equally strict everywhere.
pub fn recovery_bound(g: &UrGeometry, q: &[f64; 6]) -> f64 {
    let h = g.a2 * q[1].cos() + g.a3 * (q[1] + q[2]).cos() + g.d5 * (q[1] + q[2] + q[3]).sin();
    let reach = g.a2.abs() + g.a3.abs();
    let sigma = (q[2].sin() * q[4].sin() * h / reach).abs();
    1e-11 + 1e-14 / sigma.max(1e-300)
}

/// The smallest singular value of the UR arm's geometric Jacobian at `q` (DH frames).
pub fn sigma_min(g: &UrGeometry, q: &[f64; 6]) -> f64 {
    let arm = g.to_chain().unwrap();
    let mut columns = [[0.0; 6]; 6];
    arm.jacobian(q, &mut columns).unwrap();
    let j = nalgebra::Matrix6::from_fn(|r, c| columns[c][r]);
    j.singular_values().min()
}

/// Recovery bound from the Jacobian's conditioning: a pose reproduced to rounding (~1e-15)
/// pins the joints only to about 1e-15 / σ_min. At an exact singularity σ_min is 0 and the
/// joints are not pinned at all; only the pose is checked there.
pub fn conditioned_bound(g: &UrGeometry, q: &[f64; 6]) -> f64 {
    1e-9 + 1e-14 / sigma_min(g, q).max(1e-300)
}

/// Six random joints away from every singularity (|sin θ3|, |sin θ5| and the shoulder
/// distance h/reach all above `margin`), so that a test can put one joint exactly on a
/// singularity and know it is the only one; stacked singularities have their own test.
pub fn generic_joints_with_margin(rng: &mut Rng, g: &UrGeometry, margin: f64) -> [f64; 6] {
    loop {
        let q = rng.joints();
        let h = g.a2 * q[1].cos() + g.a3 * (q[1] + q[2]).cos() + g.d5 * (q[1] + q[2] + q[3]).sin();
        let reach = g.a2.abs() + g.a3.abs();
        if q[2].sin().abs() > margin && q[4].sin().abs() > margin && (h / reach).abs() > margin {
            return q;
        }
    }
}

/// Random joints with the elbow at `theta3` and every other singularity at least 0.05 away
/// (the shoulder distance depends on θ3, so it is checked after θ3 is set).
pub fn generic_joints_with_elbow(rng: &mut Rng, g: &UrGeometry, theta3: f64) -> [f64; 6] {
    loop {
        let mut q = generic_joints(rng, g);
        q[2] = theta3;
        let h = g.a2 * q[1].cos() + g.a3 * (q[1] + q[2]).cos() + g.d5 * (q[1] + q[2] + q[3]).sin();
        if (h / (g.a2.abs() + g.a3.abs())).abs() > 0.05 {
            return q;
        }
    }
}

/// [`generic_joints_with_margin`] with a margin of 0.05.
pub fn generic_joints(rng: &mut Rng, g: &UrGeometry) -> [f64; 6] {
    generic_joints_with_margin(rng, g, 0.05)
}
