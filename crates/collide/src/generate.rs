//! The allowed-collision-matrix generator: sample random configurations and disable the
//! link pairs that are always or never in collision, as robot-setup tools do.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use crate::acm::{AllowedCollisionMatrix, DisableReason};
use crate::model::{ObjectId, ObjectKind, ObjectPair};
use crate::{CollideError, CollisionModel};

/// What the generator found: the matrix (adjacent pairs, pairs colliding at the default
/// configuration, always and never colliding pairs) and per checked pair how many
/// samples collided.
///
/// ```
/// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
/// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
/// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
/// let report = model.generate_acm(200, 7).unwrap();
/// assert_eq!(report.samples, 200);
/// assert!(report.acm.is_allowed("shoulder_link", "upper_arm_link"));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct AcmReport {
    /// The generated matrix; write it with [`AllowedCollisionMatrix::to_srdf_string`].
    pub acm: AllowedCollisionMatrix,
    /// Number of random configurations sampled.
    pub samples: usize,
    /// Per sampled link pair (names), the number of samples in collision.
    pub collision_counts: Vec<((String, String), usize)>,
}

impl CollisionModel {
    /// Samples `samples` random configurations (uniform within the joint limits; ±π for
    /// unbounded joints), seeded by `seed` (deterministic), and builds the matrix of link
    /// pairs that need no checking: adjacent ones, those colliding at the default
    /// configuration (zeros clamped into the limits), and those in collision in every
    /// sample or in none. Attached objects and obstacles are not considered; the model's
    /// own matrix is not consulted.
    ///
    /// # Errors
    /// [`CollideError::InvalidValue`] if `samples` is 0.
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let srdf = model.generate_acm(500, 1).unwrap().acm.to_srdf_string("ur5");
    /// assert!(srdf.contains("<disable_collisions"));
    /// ```
    pub fn generate_acm(&self, samples: usize, seed: u64) -> Result<AcmReport, CollideError> {
        if samples == 0 {
            return Err(CollideError::InvalidValue {
                what: "sample count",
                value: 0.0,
            });
        }
        let mut acm = self.default_adjacent();
        let mut candidates: Vec<ObjectPair> = Vec::new();
        for (i, a) in self.objects.iter().enumerate() {
            for (j, b) in self.objects.iter().enumerate().skip(i + 1) {
                let links = a.kind == ObjectKind::Link && b.kind == ObjectKind::Link;
                if links && a.body != b.body && !acm.is_allowed(&a.name, &b.name) {
                    candidates.push(ObjectPair {
                        first: ObjectId(i as u32),
                        second: ObjectId(j as u32),
                    });
                }
            }
        }
        let bounds: Vec<(f64, f64)> = self
            .chain
            .joints()
            .iter()
            .map(|j| match j.limits() {
                Some(l) => (
                    l.lower.max(-std::f64::consts::PI * 4.0),
                    l.upper.min(std::f64::consts::PI * 4.0),
                ),
                None => (-std::f64::consts::PI, std::f64::consts::PI),
            })
            .map(|(lo, hi)| {
                if lo.is_finite() && hi.is_finite() {
                    (lo, hi)
                } else {
                    (-std::f64::consts::PI, std::f64::consts::PI)
                }
            })
            .collect();
        let mut scratch = self.scratch();
        let default: Vec<f64> = bounds
            .iter()
            .map(|&(lo, hi)| 0.0f64.clamp(lo, hi))
            .collect();
        self.prepare(&default, &mut scratch)?;
        candidates.retain(|&p| {
            if self.pair_collides(&scratch, p) {
                let (a, b) = self.pair_names(p);
                acm.allow(a, b, DisableReason::Default);
                false
            } else {
                true
            }
        });
        let mut counts = vec![0usize; candidates.len()];
        let mut rng = Pcg64::seed_from_u64(seed);
        let mut q = vec![0.0; bounds.len()];
        for _ in 0..samples {
            for (v, &(lo, hi)) in q.iter_mut().zip(&bounds) {
                *v = lo + (hi - lo) * rng.random::<f64>();
            }
            self.prepare(&q, &mut scratch)?;
            for (count, &p) in counts.iter_mut().zip(&candidates) {
                if self.pair_collides(&scratch, p) {
                    *count += 1;
                }
            }
        }
        let mut collision_counts = Vec::with_capacity(candidates.len());
        for (&p, &count) in candidates.iter().zip(&counts) {
            let (a, b) = self.pair_names(p);
            if count == 0 {
                acm.allow(a, b, DisableReason::Never);
            } else if count == samples {
                acm.allow(a, b, DisableReason::Always);
            }
            collision_counts.push(((a.to_owned(), b.to_owned()), count));
        }
        Ok(AcmReport {
            acm,
            samples,
            collision_counts,
        })
    }
}
