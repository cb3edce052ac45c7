//! Verdicts on lists of joint vectors (IK branches) and batches over many configurations.

use rayon::prelude::*;

use crate::{CollideError, CollisionModel, ObjectPair, Scratch};

/// The verdict on one joint vector.
///
/// ```
/// assert!(collide::Verdict::Free.is_free());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// No tested pair collides.
    Free,
    /// Rejected: the first colliding pair found.
    Collides(ObjectPair),
}

impl Verdict {
    /// Whether the configuration is collision-free.
    ///
    /// ```
    /// assert!(collide::Verdict::Free.is_free());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_free(self) -> bool {
        matches!(self, Self::Free)
    }
}

impl CollisionModel {
    /// The verdict on one configuration (as [`CollisionModel::first_collision`]).
    ///
    /// # Errors
    /// As [`CollisionModel::first_collision`].
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// assert!(model.verdict(&[0.0; 6], &mut model.scratch()).unwrap().is_free());
    /// ```
    pub fn verdict(&self, q: &[f64], scratch: &mut Scratch) -> Result<Verdict, CollideError> {
        Ok(self
            .first_collision(q, scratch)?
            .map_or(Verdict::Free, Verdict::Collides))
    }

    /// One verdict per joint vector of `solutions` (e.g. the IK branches of a pose), in
    /// order: free ones are kept by the caller, rejected ones say which pair collided.
    ///
    /// # Errors
    /// The first joint vector's error (wrong length, non-finite value).
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let branches = [[0.0; 6], [0.0, -1.57, 3.1, 0.0, 0.0, 0.0]];
    /// let v = model.verdicts(&branches, &mut model.scratch()).unwrap();
    /// assert!(v[0].is_free() && !v[1].is_free());
    /// ```
    pub fn verdicts<Q: AsRef<[f64]>>(
        &self,
        solutions: &[Q],
        scratch: &mut Scratch,
    ) -> Result<Vec<Verdict>, CollideError> {
        solutions
            .iter()
            .map(|q| self.verdict(q.as_ref(), scratch))
            .collect()
    }

    /// The collision-free joint vectors of `solutions`, in order.
    ///
    /// # Errors
    /// As [`CollisionModel::verdicts`].
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let branches = vec![vec![0.0; 6], vec![0.0, -1.57, 3.1, 0.0, 0.0, 0.0]];
    /// assert_eq!(model.free_solutions(&branches, &mut model.scratch()).unwrap(), vec![&branches[0]]);
    /// ```
    pub fn free_solutions<'q, Q: AsRef<[f64]>>(
        &self,
        solutions: &'q [Q],
        scratch: &mut Scratch,
    ) -> Result<Vec<&'q Q>, CollideError> {
        let mut free = Vec::with_capacity(solutions.len());
        for q in solutions {
            if self.verdict(q.as_ref(), scratch)?.is_free() {
                free.push(q);
            }
        }
        Ok(free)
    }

    /// Verdicts on many configurations in parallel (rayon, one scratch per worker), in
    /// input order; the same answers as [`CollisionModel::verdict`] one by one.
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let configs = vec![vec![0.0; 6], vec![0.0; 3]];
    /// let v = model.verdict_batch(&configs);
    /// assert!(v[0].as_ref().unwrap().is_free() && v[1].is_err());
    /// ```
    pub fn verdict_batch<Q: AsRef<[f64]> + Sync>(
        &self,
        configs: &[Q],
    ) -> Vec<Result<Verdict, CollideError>> {
        configs
            .par_iter()
            .map_init(|| self.scratch(), |s, q| self.verdict(q.as_ref(), s))
            .collect()
    }
}
