//! A robot's collision model (the `collide` crate): how it is built from the URDF parsed
//! once, and the answer of one check.

use std::path::PathBuf;

use chain::Chain;
use collide::{CollisionModel, MeshMode, PackageMap};
use dq_core::{Quaternion, UnitDualQuaternion};

use super::RobotError;

/// An SRDF as given to the builder.
#[derive(Clone, Debug)]
pub(crate) enum Srdf {
    File(PathBuf),
    Text(String),
}

/// What the collision model is built from besides the URDF.
#[derive(Clone, Debug, Default)]
pub(crate) struct CollisionSettings {
    pub(crate) mesh: MeshMode,
    pub(crate) packages: Vec<(String, PathBuf)>,
    pub(crate) srdf: Option<Srdf>,
    pub(crate) floor: Option<f64>,
}

impl CollisionSettings {
    /// Builds the model of `chain` from the parsed `urdf`; the floor is the half-space
    /// below `z = floor` of the cell frame, which `mount` places the base in.
    pub(crate) fn build(
        &self,
        urdf: &urdf_rs::Robot,
        folder: Option<&std::path::Path>,
        chain: &Chain,
        mount: UnitDualQuaternion,
    ) -> Result<CollisionModel, RobotError> {
        let mut packages = PackageMap::from_env();
        for (name, dir) in &self.packages {
            packages.insert(name.clone(), dir.clone());
        }
        let mut model = CollisionModel::from_urdf_robot(urdf, folder, chain, &packages, self.mesh)
            .map_err(RobotError::Collision)?;
        if let Some(height) = self.floor {
            let in_cell = UnitDualQuaternion::from_rotation_translation(
                Quaternion::IDENTITY,
                [0.0, 0.0, height],
            );
            let floor = collide::Geometry::HalfSpace {
                normal: [0.0, 0.0, 1.0],
            };
            model
                .add_obstacle("floor", floor, mount.inverse() * in_cell)
                .map_err(RobotError::Collision)?;
        }
        match &self.srdf {
            Some(Srdf::File(path)) => {
                model
                    .disable_from_srdf_file(path)
                    .map_err(|error| RobotError::Srdf {
                        name: path.display().to_string(),
                        error,
                    })?;
            }
            Some(Srdf::Text(text)) => {
                model
                    .disable_from_srdf_str(text)
                    .map_err(|error| RobotError::Srdf {
                        name: "(text)".to_owned(),
                        error,
                    })?;
            }
            None => {}
        }
        Ok(model)
    }
}

/// The answer of one collision check: the pairs in contact, the smallest distance, and the
/// closest pair, by the names of their links (or obstacles).
///
/// ```
/// let arm = dqk::Robot::new("ur5").unwrap();
/// let folded = arm.check(&[0.0, -1.57, 3.1, 0.0, 0.0, 0.0]).unwrap();
/// assert!(folded.collides() && folded.min_distance() == 0.0);
/// let home = arm.check(&[0.0, -1.5707963267948966, 0.0, -1.5707963267948966, 0.0, 0.0]).unwrap();
/// assert!(!home.collides() && home.closest().is_some());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct CollisionReport {
    pairs: Vec<[String; 2]>,
    min_distance: f64,
    closest: Option<[String; 2]>,
}

impl CollisionReport {
    /// Reads the answer of the model.
    pub(crate) fn new(model: &CollisionModel, result: &collide::CheckResult<'_>) -> Self {
        let name = |p: collide::ObjectPair| {
            let (a, b) = model.pair_names(p);
            [a.to_owned(), b.to_owned()]
        };
        Self {
            pairs: result.pairs.iter().map(|&p| name(p)).collect(),
            min_distance: result.min_distance,
            closest: result.closest.map(name),
        }
    }

    /// Whether some pair is in contact.
    ///
    /// ```
    /// let arm = dqk::Robot::new("ur5").unwrap();
    /// assert!(arm.check(&[0.0, -1.57, 3.1, 0.0, 0.0, 0.0]).unwrap().collides());
    /// ```
    #[must_use]
    pub fn collides(&self) -> bool {
        !self.pairs.is_empty()
    }

    /// The pairs in contact.
    ///
    /// ```
    /// let arm = dqk::Robot::new("ur5").unwrap();
    /// let r = arm.check(&[0.0, -1.57, 3.1, 0.0, 0.0, 0.0]).unwrap();
    /// assert!(r.pairs().iter().flatten().any(|name| name == "upper_arm_link"));
    /// ```
    #[must_use]
    pub fn pairs(&self) -> &[[String; 2]] {
        &self.pairs
    }

    /// The smallest distance between tested objects (0 when some pair touches; infinite
    /// when the model tests no pair).
    ///
    /// ```
    /// let arm = dqk::Robot::new("ur5").unwrap();
    /// assert!(arm.check(&[0.0; 6]).unwrap().min_distance() > 0.0);
    /// ```
    #[must_use]
    pub fn min_distance(&self) -> f64 {
        self.min_distance
    }

    /// The pair at [`CollisionReport::min_distance`], when some pair is tested.
    ///
    /// ```
    /// let arm = dqk::Robot::new("ur5").unwrap();
    /// assert!(arm.check(&[0.0; 6]).unwrap().closest().is_some());
    /// ```
    #[must_use]
    pub fn closest(&self) -> Option<&[String; 2]> {
        self.closest.as_ref()
    }
}
