//! Section 4 of the report: dual-quaternion FK against the homogeneous-matrix FK of the
//! same chain (`Chain::fk` vs `Chain::fk_matrix`), on the nine URDFs of `robots/`
//! (`base` → `tool0`), over random joint vectors.

use std::path::Path;

use chain::Chain;
use rayon::prelude::*;
use ur_analytic::UrGeometry;

use crate::ReportError;

/// Agreement statistics of one model.
#[derive(Clone, Debug, PartialEq)]
pub struct FkAgreement {
    /// Model name (`ur5`, …).
    pub model: &'static str,
    /// Joint vectors compared.
    pub samples: usize,
    /// Largest translation difference, metres.
    pub max_translation: f64,
    /// Root mean square translation difference, metres.
    pub rms_translation: f64,
    /// Largest Frobenius norm of the rotation-block difference.
    pub max_rotation: f64,
    /// Root mean square of it.
    pub rms_rotation: f64,
}

fn compare(
    model: &'static str,
    arm: &Chain,
    samples: usize,
    seed: u64,
) -> Result<FkAgreement, ReportError> {
    let mut rng = dqk_benches::rng(seed);
    let (mut max_t, mut sum_t, mut max_r, mut sum_r) = (0.0f64, 0.0, 0.0f64, 0.0);
    for _ in 0..samples {
        let q = dqk_benches::joint_vector(&mut rng);
        let dq = arm.fk(&q)?;
        let m = arm.fk_matrix(&q)?;
        let t = dq.translation();
        let r = dq.rotation().to_rotation_matrix();
        let dt2: f64 = (0..3).map(|i| (t[i] - m[(i, 3)]).powi(2)).sum();
        let dr2: f64 = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| (r[i][j] - m[(i, j)]).powi(2))
            .sum();
        max_t = max_t.max(dt2.sqrt());
        max_r = max_r.max(dr2.sqrt());
        sum_t += dt2;
        sum_r += dr2;
    }
    let n = samples.max(1) as f64;
    Ok(FkAgreement {
        model,
        samples,
        max_translation: max_t,
        rms_translation: (sum_t / n).sqrt(),
        max_rotation: max_r,
        rms_rotation: (sum_r / n).sqrt(),
    })
}

/// Every model of [`UrGeometry::MODELS`], loading `robots/<model>.urdf` under `robots`.
pub fn run(robots: &Path, samples: usize, seed: u64) -> Result<Vec<FkAgreement>, ReportError> {
    UrGeometry::MODELS
        .par_iter()
        .enumerate()
        .map(|(k, (name, _))| {
            let path = robots.join(format!("{name}.urdf"));
            let arm = Chain::from_urdf_file(&path, Some("base"), Some("tool0"))?;
            compare(name, &arm, samples, seed.wrapping_add(k as u64))
        })
        .collect()
}
