//! Queries on one configuration: poses and bounding boxes into a reusable scratch, a
//! bounding-box broad phase, then parry's exact tests.

use dq_core::UnitDualQuaternion;
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query;

use crate::CollideError;
use crate::convert::pose;
use crate::model::{CollisionModel, ObjectPair};
use crate::shape::Part;

/// Reusable buffers for queries on one [`CollisionModel`]: link poses, part poses and
/// bounding boxes, and the list of colliding pairs. Make one per thread with
/// [`CollisionModel::scratch`]; queries then do not allocate.
///
/// ```
/// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
/// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
/// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
/// let mut scratch = model.scratch();
/// assert!(model.first_collision(&[0.0; 6], &mut scratch).unwrap().is_none());
/// ```
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    links: Vec<UnitDualQuaternion>,
    link_poses: Vec<Pose>,
    part_poses: Vec<Pose>,
    part_aabbs: Vec<Aabb>,
    object_aabbs: Vec<Aabb>,
    pairs: Vec<ObjectPair>,
}

/// The minimum distance over the tested pairs and the pair that attains it.
///
/// ```
/// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
/// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
/// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
/// let d = model.distance(&[0.0; 6], &mut model.scratch()).unwrap();
/// assert!(d.min_distance > 0.007 && d.closest.is_some());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistanceReport {
    /// Smallest separation (metres) between two tested objects; 0 when some pair touches
    /// or overlaps; `f64::INFINITY` when the model tests no pair.
    pub min_distance: f64,
    /// The pair at `min_distance` (the first one in pair order on ties).
    pub closest: Option<ObjectPair>,
}

/// Everything about one configuration: whether it collides, all colliding pairs, the
/// minimum distance and the closest pair. `pairs` borrows the scratch.
///
/// ```
/// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
/// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
/// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
/// let mut scratch = model.scratch();
/// let r = model.check(&[0.0, -1.5707963267948966, 0.0, -1.5707963267948966, 0.0, 0.0], &mut scratch).unwrap();
/// assert!(!r.collides && r.pairs.is_empty() && r.min_distance > 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CheckResult<'s> {
    /// Whether any tested pair is closer than the padding (or touches, with padding 0).
    pub collides: bool,
    /// Every colliding pair, in pair order.
    pub pairs: &'s [ObjectPair],
    /// As [`DistanceReport::min_distance`].
    pub min_distance: f64,
    /// As [`DistanceReport::closest`].
    pub closest: Option<ObjectPair>,
}

/// Lower bound of the distance between two boxes (0 when they overlap).
#[inline]
fn aabb_gap(a: &Aabb, b: &Aabb) -> f64 {
    let below = (b.mins - a.maxs).max(Vector::ZERO);
    let above = (a.mins - b.maxs).max(Vector::ZERO);
    (below + above).length()
}

/// Whether the closed mesh `outer` contains the shape `inner` (tested on one point of it;
/// only called when the surfaces do not meet, so one point decides).
#[inline]
fn contains(outer: &Part, po: &Pose, ao: &Aabb, inner: &Part, pi: &Pose, ai: &Aabb) -> bool {
    outer.solid_mesh
        && !inner.unbounded
        && ao.contains(ai)
        && outer
            .shape
            .contains_point(po, pi.transform_point(inner.probe))
}

impl CollisionModel {
    /// Fresh buffers sized for this model.
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let scratch = model.scratch();
    /// # let _ = scratch;
    /// ```
    #[must_use]
    pub fn scratch(&self) -> Scratch {
        let mut s = Scratch::default();
        self.fit(&mut s);
        s
    }

    /// Sizes the scratch for this model (allocates only when it does not fit yet).
    fn fit(&self, s: &mut Scratch) {
        let links = self.chain.links().len();
        let empty = Aabb::new(Vector::ZERO, Vector::ZERO);
        s.links.resize(links, UnitDualQuaternion::IDENTITY);
        s.link_poses.resize(links, Pose::IDENTITY);
        s.part_poses.resize(self.parts.len(), Pose::IDENTITY);
        s.part_aabbs.resize(self.parts.len(), empty);
        s.object_aabbs.resize(self.objects.len(), empty);
        if s.pairs.capacity() < self.pairs.len() {
            s.pairs.reserve(self.pairs.len() - s.pairs.len());
        }
    }

    /// Forward kinematics and bounding boxes for `q` into the scratch.
    pub(crate) fn prepare(&self, q: &[f64], s: &mut Scratch) -> Result<(), CollideError> {
        if let Some(&bad) = q.iter().find(|v| !v.is_finite()) {
            return Err(CollideError::InvalidValue {
                what: "joint value",
                value: bad,
            });
        }
        self.fit(s);
        self.chain.fk_all(q, &mut s.links)?;
        for (p, l) in s.link_poses.iter_mut().zip(&s.links) {
            *p = pose(*l);
        }
        let huge = Aabb::new(Vector::splat(-f64::MAX), Vector::splat(f64::MAX));
        for ((part, slot), aabb) in self
            .parts
            .iter()
            .zip(s.part_poses.iter_mut())
            .zip(s.part_aabbs.iter_mut())
        {
            let frame = part.frame.and_then(|f| s.link_poses.get(f));
            *slot = frame.map_or(part.local, |f| *f * part.local);
            *aabb = if part.unbounded {
                huge
            } else {
                part.local_aabb.transform_by(slot)
            };
        }
        for (object, aabb) in self.objects.iter().zip(s.object_aabbs.iter_mut()) {
            let mut parts = s.part_aabbs.get(object.parts.clone()).unwrap_or(&[]).iter();
            if let Some(first) = parts.next() {
                *aabb = parts.fold(*first, |acc, a| acc.merged(a));
            }
        }
        Ok(())
    }

    /// Whether two parts at their scratch poses are closer than the padding.
    #[inline]
    fn parts_collide(&self, s: &Scratch, i: usize, j: usize) -> bool {
        let (Some(a), Some(b)) = (self.parts.get(i), self.parts.get(j)) else {
            return false;
        };
        let (Some(pa), Some(pb), Some(aa), Some(ab)) = (
            s.part_poses.get(i),
            s.part_poses.get(j),
            s.part_aabbs.get(i),
            s.part_aabbs.get(j),
        ) else {
            return false;
        };
        let gap = aabb_gap(aa, ab);
        if gap > 0.0 && gap >= self.padding {
            return false;
        }
        let contained = || contains(a, pa, aa, b, pb, ab) || contains(b, pb, ab, a, pa, aa);
        if self.padding > 0.0 {
            let d = self.parts_distance_raw(a, pa, b, pb);
            d < self.padding || contained()
        } else {
            // A pair the dispatcher cannot test counts as colliding: never miss one.
            query::intersection_test(pa, a.shape.as_ref(), pb, b.shape.as_ref())
                .map_or(true, |r| r.intersecting)
                || contained()
        }
    }

    #[inline]
    fn parts_distance_raw(&self, a: &Part, pa: &Pose, b: &Part, pb: &Pose) -> f64 {
        query::distance(pa, a.shape.as_ref(), pb, b.shape.as_ref()).map_or(0.0, |r| r.distance)
    }

    /// Separation of two parts (0 when they meet or one closed mesh contains the other).
    #[inline]
    fn parts_distance(&self, s: &Scratch, i: usize, j: usize) -> f64 {
        let (Some(a), Some(b)) = (self.parts.get(i), self.parts.get(j)) else {
            return f64::INFINITY;
        };
        let (Some(pa), Some(pb), Some(aa), Some(ab)) = (
            s.part_poses.get(i),
            s.part_poses.get(j),
            s.part_aabbs.get(i),
            s.part_aabbs.get(j),
        ) else {
            return f64::INFINITY;
        };
        let d = self.parts_distance_raw(a, pa, b, pb);
        if d > 0.0 && (contains(a, pa, aa, b, pb, ab) || contains(b, pb, ab, a, pa, aa)) {
            0.0
        } else {
            d
        }
    }

    /// Whether the objects of `pair` collide at the scratch poses.
    pub(crate) fn pair_collides(&self, s: &Scratch, pair: ObjectPair) -> bool {
        let (Some(a), Some(b)) = (
            self.objects.get(pair.first.index()),
            self.objects.get(pair.second.index()),
        ) else {
            return false;
        };
        if let (Some(aa), Some(ab)) = (
            s.object_aabbs.get(pair.first.index()),
            s.object_aabbs.get(pair.second.index()),
        ) {
            let gap = aabb_gap(aa, ab);
            if gap > 0.0 && gap >= self.padding {
                return false;
            }
        }
        a.parts
            .clone()
            .any(|i| b.parts.clone().any(|j| self.parts_collide(s, i, j)))
    }

    /// The distance between the objects of `pair`, or `None` if the boxes prove it is at
    /// least `bound`.
    fn pair_distance(&self, s: &Scratch, pair: ObjectPair, bound: f64) -> Option<f64> {
        let a = self.objects.get(pair.first.index())?;
        let b = self.objects.get(pair.second.index())?;
        let gap = aabb_gap(
            s.object_aabbs.get(pair.first.index())?,
            s.object_aabbs.get(pair.second.index())?,
        );
        if gap > 0.0 && gap >= bound {
            return None;
        }
        let mut best: Option<f64> = None;
        for i in a.parts.clone() {
            for j in b.parts.clone() {
                let limit = best.map_or(bound, |d| d.min(bound));
                let gap = aabb_gap(s.part_aabbs.get(i)?, s.part_aabbs.get(j)?);
                if gap > 0.0 && gap >= limit {
                    continue;
                }
                let d = self.parts_distance(s, i, j);
                if best.is_none_or(|b| d < b) {
                    best = Some(d);
                }
            }
        }
        best
    }

    /// The first colliding pair of `q` in pair order, `None` if `q` is collision-free
    /// (early-out). Deterministic.
    ///
    /// # Errors
    /// [`CollideError::Chain`] for a wrong number of joint values,
    /// [`CollideError::InvalidValue`] for a non-finite one.
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let mut scratch = model.scratch();
    /// // Elbow folded back onto the upper arm.
    /// let hit = model.first_collision(&[0.0, -1.57, 3.1, 0.0, 0.0, 0.0], &mut scratch).unwrap();
    /// assert!(hit.is_some());
    /// assert!(model.first_collision(&[0.0; 5], &mut scratch).is_err());
    /// ```
    pub fn first_collision(
        &self,
        q: &[f64],
        scratch: &mut Scratch,
    ) -> Result<Option<ObjectPair>, CollideError> {
        self.prepare(q, scratch)?;
        Ok(self
            .pairs
            .iter()
            .copied()
            .find(|&p| self.pair_collides(scratch, p)))
    }

    /// Every colliding pair at `q`, in pair order (written into the scratch).
    ///
    /// # Errors
    /// As [`CollisionModel::first_collision`].
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let mut scratch = model.scratch();
    /// assert!(model.colliding_pairs(&[0.0; 6], &mut scratch).unwrap().is_empty());
    /// ```
    pub fn colliding_pairs<'s>(
        &self,
        q: &[f64],
        scratch: &'s mut Scratch,
    ) -> Result<&'s [ObjectPair], CollideError> {
        self.prepare(q, scratch)?;
        let mut pairs = std::mem::take(&mut scratch.pairs);
        pairs.clear();
        pairs.extend(
            self.pairs
                .iter()
                .copied()
                .filter(|&p| self.pair_collides(scratch, p)),
        );
        scratch.pairs = pairs;
        Ok(&scratch.pairs)
    }

    /// The minimum distance over the tested pairs at `q` and the closest pair
    /// (branch and bound on the bounding boxes).
    ///
    /// # Errors
    /// As [`CollisionModel::first_collision`].
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let d = model.distance(&[0.0; 6], &mut model.scratch()).unwrap();
    /// // The UR5's base clears the upper arm by 7.35 mm (robots/README.md).
    /// assert!((d.min_distance - 0.00735).abs() < 1e-6);
    /// ```
    pub fn distance(
        &self,
        q: &[f64],
        scratch: &mut Scratch,
    ) -> Result<DistanceReport, CollideError> {
        self.prepare(q, scratch)?;
        let mut report = DistanceReport {
            min_distance: f64::INFINITY,
            closest: None,
        };
        for &pair in &self.pairs {
            if let Some(d) = self.pair_distance(scratch, pair, report.min_distance) {
                if d < report.min_distance {
                    report = DistanceReport {
                        min_distance: d,
                        closest: Some(pair),
                    };
                }
            }
        }
        Ok(report)
    }

    /// Collision verdict, all colliding pairs, minimum distance and closest pair at `q`.
    ///
    /// # Errors
    /// As [`CollisionModel::first_collision`].
    ///
    /// ```
    /// # let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
    /// # let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
    /// # let model = collide::CollisionModel::from_urdf_file(path, &chain, &collide::PackageMap::new(), collide::MeshMode::Exact).unwrap();
    /// let mut scratch = model.scratch();
    /// let r = model.check(&[0.0, -1.57, 3.1, 0.0, 0.0, 0.0], &mut scratch).unwrap();
    /// assert!(r.collides && r.min_distance == 0.0 && r.closest == Some(r.pairs[0]));
    /// ```
    pub fn check<'s>(
        &self,
        q: &[f64],
        scratch: &'s mut Scratch,
    ) -> Result<CheckResult<'s>, CollideError> {
        self.prepare(q, scratch)?;
        let mut pairs = std::mem::take(&mut scratch.pairs);
        pairs.clear();
        let mut min_distance = f64::INFINITY;
        let mut closest = None;
        for &pair in &self.pairs {
            let bound = min_distance.max(self.padding);
            let Some(d) = self.pair_distance(scratch, pair, bound) else {
                continue;
            };
            let colliding = if self.padding > 0.0 {
                d < self.padding
            } else {
                d <= 0.0
            };
            if colliding {
                pairs.push(pair);
            }
            if d < min_distance {
                min_distance = d;
                closest = Some(pair);
            }
        }
        scratch.pairs = pairs;
        Ok(CheckResult {
            collides: !scratch.pairs.is_empty(),
            pairs: &scratch.pairs,
            min_distance,
            closest,
        })
    }
}
