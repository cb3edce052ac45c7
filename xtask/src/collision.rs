//! Section 6 of the report: self-collision of IK branches. For random reachable poses of
//! each model (FK of the URDF chain at random joint vectors), every closed-form branch is
//! checked against the model's own collision geometry (`collide`, the shipped primitives of
//! `robots/<model>.urdf`, adjacent links skipped).

use std::path::Path;

use chain::Chain;
use collide::{CollisionModel, MeshMode, PackageMap};
use indicatif::ProgressBar;
use ur_analytic::{UrGeometry, UrSolver};

use crate::ReportError;

/// Self-collision statistics of one model.
#[derive(Clone, Debug, PartialEq)]
pub struct CollisionStats {
    /// Model name.
    pub model: &'static str,
    /// Poses sampled.
    pub poses: usize,
    /// IK branches over all poses.
    pub branches: usize,
    /// Of those, collision-free.
    pub free_branches: usize,
    /// Poses with at least one collision-free branch.
    pub poses_with_free_branch: usize,
    /// Poses whose branches are all collision-free.
    pub poses_all_free: usize,
    /// Poses whose generating joint vector is itself collision-free.
    pub generator_free: usize,
}

fn model(
    name: &'static str,
    robots: &Path,
    poses: usize,
    seed: u64,
) -> Result<CollisionStats, ReportError> {
    let path = robots.join(format!("{name}.urdf"));
    let arm = Chain::from_urdf_file(&path, Some("base"), Some("tool0"))?;
    let collision =
        CollisionModel::from_urdf_file(&path, &arm, &PackageMap::new(), MeshMode::Exact)?;
    let solver = UrSolver::from_chain(&arm)?;
    let mut rng = dqk_benches::rng(seed);
    let mut scratch = collision.scratch();
    let mut stats = CollisionStats {
        model: name,
        poses,
        branches: 0,
        free_branches: 0,
        poses_with_free_branch: 0,
        poses_all_free: 0,
        generator_free: 0,
    };
    for _ in 0..poses {
        let q = dqk_benches::joint_vector(&mut rng);
        let pose = arm.fk(&q)?;
        let sols = solver.solve(&pose);
        let branches: Vec<[f64; 6]> = sols.iter().map(|s| s.joints).collect();
        let verdicts = collision.filter(&branches, &mut scratch)?;
        let free = verdicts.iter().filter(|v| v.is_free()).count();
        stats.branches += verdicts.len();
        stats.free_branches += free;
        stats.poses_with_free_branch += usize::from(free > 0);
        stats.poses_all_free += usize::from(free == verdicts.len() && free > 0);
        stats.generator_free += usize::from(collision.verdict(&q, &mut scratch)?.is_free());
    }
    Ok(stats)
}

/// Every model of [`UrGeometry::MODELS`] (in parallel over models; deterministic).
pub fn run(
    robots: &Path,
    poses: usize,
    seed: u64,
    progress: &ProgressBar,
) -> Result<Vec<CollisionStats>, ReportError> {
    use rayon::prelude::*;
    UrGeometry::MODELS
        .par_iter()
        .enumerate()
        .map(|(k, (name, _))| {
            let s = model(name, robots, poses, seed.wrapping_add(k as u64));
            progress.inc(1);
            s
        })
        .collect()
}

/// `collide/ur5_self` of the criterion benches: the primitive UR5 model, one
/// collision-free configuration per call (every pair tested), over 256 configurations from
/// the bench's generator and seed (the bench also requires them free in its mesh models, so
/// the two sets differ somewhat).
pub struct Ur5SelfBench {
    /// The collision model.
    pub model: CollisionModel,
    /// Collision-free configurations.
    pub configs: Vec<[f64; 6]>,
}

impl Ur5SelfBench {
    /// Builds the model and the configurations.
    pub fn new(robots: &Path) -> Result<Self, ReportError> {
        let path = robots.join("ur5.urdf");
        let arm = Chain::from_urdf_file(&path, Some("base"), Some("tool0"))?;
        let model =
            CollisionModel::from_urdf_file(&path, &arm, &PackageMap::new(), MeshMode::Exact)?;
        let mut rng = dqk_benches::rng(2024);
        let mut scratch = model.scratch();
        let mut configs = Vec::with_capacity(256);
        // Free configurations are common (about half of random ones); the cap only guards
        // against a model that collides everywhere.
        for _ in 0..1_000_000 {
            if configs.len() == 256 {
                break;
            }
            let q = dqk_benches::joint_vector(&mut rng);
            if model.collides(&q, &mut scratch)?.is_none() {
                configs.push(q);
            }
        }
        Ok(Self { model, configs })
    }
}
