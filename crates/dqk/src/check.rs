//! `dqk check` and `ik --collision-free`: the collision model of a robot (the `collide`
//! crate) and the per-configuration check, one-shot or per JSON line.

use std::io::Write;
use std::sync::Arc;

use chain::Chain;
use collide::{CollisionModel, MeshMode, ObjectPair, PackageMap, Scratch};

use crate::error::CliError;
use crate::fk::{write_columns, write_titles};
use crate::jsonl::LineTask;
use crate::pose::JointsLine;

/// Where the collision model comes from: the robot's URDF, its meshes and an optional SRDF.
///
/// ```
/// let source = dqk::check::ModelSource { robot: "ur5".into(), ..Default::default() };
/// let chain = dqk::robot::load("ur5", None, None).unwrap();
/// let model = source.build(&chain).unwrap();
/// assert!(model.objects().count() > 0);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModelSource {
    /// The `--robot` argument (built-in name or URDF path).
    pub robot: String,
    /// `--package NAME=DIR` mappings; `ROS_PACKAGE_PATH` is searched after them.
    pub packages: Vec<(String, std::path::PathBuf)>,
    /// `--mesh`: meshes as solids or as convex hulls.
    pub mesh: MeshMode,
    /// `--srdf`: `<disable_collisions>` pairs to skip, besides adjacent links.
    pub srdf: Option<std::path::PathBuf>,
    /// `--floor Z`: an obstacle `floor`, the half-space below the plane `z = Z` of the
    /// chain's base frame.
    pub floor: Option<f64>,
}

impl ModelSource {
    /// Builds the collision model of `chain` (which must come from the same robot).
    ///
    /// # Errors
    /// [`CliError::Usage`] (exit 2) naming what failed: an unreadable URDF, a mesh that
    /// cannot be found or read, an unknown package, an unreadable SRDF.
    ///
    /// ```
    /// let source = dqk::check::ModelSource {
    ///     robot: "ur5".into(),
    ///     srdf: Some("/no/such.srdf".into()),
    ///     ..Default::default()
    /// };
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// assert!(source.build(&chain).unwrap_err().to_string().starts_with("--srdf"));
    /// ```
    pub fn build(&self, chain: &Chain) -> Result<CollisionModel, CliError> {
        let (urdf, folder) = crate::robot::urdf_source(&self.robot)?;
        let mut packages = PackageMap::from_env();
        for (name, dir) in &self.packages {
            packages.insert(name.clone(), dir.clone());
        }
        let mut model =
            CollisionModel::from_urdf_str(&urdf, folder.as_deref(), chain, &packages, self.mesh)
                .map_err(|e| {
                    CliError::Usage(format!("--robot {}: collision model: {e}", self.robot))
                })?;
        if let Some(z) = self.floor {
            if !z.is_finite() {
                return Err(CliError::Usage(format!(
                    "--floor: expected a finite height in metres, got {z}"
                )));
            }
            let pose = dq_core::UnitDualQuaternion::from_rotation_translation(
                dq_core::Quaternion::IDENTITY,
                [0.0, 0.0, z],
            );
            let floor = collide::Geometry::HalfSpace {
                normal: [0.0, 0.0, 1.0],
            };
            model
                .add_obstacle("floor", floor, pose)
                .map_err(|e| CliError::Usage(format!("--floor: {e}")))?;
        }
        if let Some(srdf) = &self.srdf {
            model
                .disable_from_srdf_file(srdf)
                .map_err(|e| CliError::Usage(format!("--srdf {}: {e}", srdf.display())))?;
        }
        Ok(model)
    }
}

/// The names of a pair, as the JSON `["a","b"]` they are printed as.
pub(crate) fn pair_names(model: &CollisionModel, pair: ObjectPair) -> [&str; 2] {
    let (a, b) = model.pair_names(pair);
    [a, b]
}

/// The collision check task: the model (shared between parallel workers), a scratch of
/// its own, and the last answer.
///
/// ```
/// use dqk::check::{CheckTask, ModelSource};
/// let chain = dqk::robot::load("ur5", None, None).unwrap();
/// let model = ModelSource { robot: "ur5".into(), ..Default::default() }.build(&chain).unwrap();
/// let mut task = CheckTask::new(model);
/// task.check(&[0.0, -1.5707963267948966, 0.0, -1.5707963267948966, 0.0, 0.0]).unwrap();
/// assert!(!task.collides() && task.pairs().is_empty());
/// task.check(&[0.0, -1.57, 3.1, 0.0, 0.0, 0.0]).unwrap(); // elbow folded onto the arm
/// assert!(task.collides());
/// assert!(task.check(&[0.0; 5]).unwrap_err().contains("expected 6 values, got 5"));
/// ```
#[derive(Clone)]
pub struct CheckTask {
    model: Arc<CollisionModel>,
    scratch: Scratch,
    pairs: Vec<[String; 2]>,
    min_distance: f64,
    closest: Option<[String; 2]>,
}

impl CheckTask {
    /// A task checking configurations against `model`.
    ///
    /// ```
    /// # use dqk::check::{CheckTask, ModelSource};
    /// # let chain = dqk::robot::load("ur3", None, None).unwrap();
    /// # let model = ModelSource { robot: "ur3".into(), ..Default::default() }.build(&chain).unwrap();
    /// let task = CheckTask::new(model);
    /// assert!(!task.collides());
    /// ```
    #[must_use]
    pub fn new(model: CollisionModel) -> Self {
        let scratch = model.scratch();
        Self {
            model: Arc::new(model),
            scratch,
            pairs: Vec::new(),
            min_distance: f64::INFINITY,
            closest: None,
        }
    }

    /// Checks one configuration: every colliding pair, the minimum distance, the closest
    /// pair.
    ///
    /// # Errors
    /// A message when the joint count is wrong or a value is not finite.
    ///
    /// ```
    /// # use dqk::check::{CheckTask, ModelSource};
    /// # let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// # let model = ModelSource { robot: "ur5".into(), ..Default::default() }.build(&chain).unwrap();
    /// let mut task = CheckTask::new(model);
    /// task.check(&[0.0; 6]).unwrap();
    /// assert!(task.min_distance() > 0.0);
    /// ```
    pub fn check(&mut self, joints: &[f64]) -> Result<(), String> {
        crate::pose::expect_len(joints, self.model.chain().dof(), "joints")?;
        if let Some(i) = joints.iter().position(|v| !v.is_finite()) {
            return Err(format!("joints: value {} is not finite", i + 1));
        }
        let model = Arc::clone(&self.model);
        let result = model
            .check(joints, &mut self.scratch)
            .map_err(|e| e.to_string())?;
        let name = |p: ObjectPair| pair_names(&model, p).map(str::to_owned);
        self.pairs.clear();
        self.pairs.extend(result.pairs.iter().map(|&p| name(p)));
        self.min_distance = result.min_distance;
        self.closest = result.closest.map(name);
        Ok(())
    }

    /// Whether the last configuration collides.
    ///
    /// ```
    /// # use dqk::check::{CheckTask, ModelSource};
    /// # let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// # let model = ModelSource { robot: "ur5".into(), ..Default::default() }.build(&chain).unwrap();
    /// assert!(!CheckTask::new(model).collides());
    /// ```
    #[must_use]
    pub fn collides(&self) -> bool {
        !self.pairs.is_empty()
    }

    /// The colliding pairs of the last configuration.
    ///
    /// ```
    /// # use dqk::check::{CheckTask, ModelSource};
    /// # let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// # let model = ModelSource { robot: "ur5".into(), ..Default::default() }.build(&chain).unwrap();
    /// let mut task = CheckTask::new(model);
    /// task.check(&[0.0, -1.57, 3.1, 0.0, 0.0, 0.0]).unwrap();
    /// assert!(task.pairs().iter().any(|[a, b]| a == "upper_arm_link" || b == "upper_arm_link"));
    /// ```
    #[must_use]
    pub fn pairs(&self) -> &[[String; 2]] {
        &self.pairs
    }

    /// The smallest distance between tested objects at the last configuration (0 when
    /// some pair touches; infinite when the model tests no pair).
    ///
    /// ```
    /// # use dqk::check::{CheckTask, ModelSource};
    /// # let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// # let model = ModelSource { robot: "ur5".into(), ..Default::default() }.build(&chain).unwrap();
    /// assert_eq!(CheckTask::new(model).min_distance(), f64::INFINITY);
    /// ```
    #[must_use]
    pub fn min_distance(&self) -> f64 {
        self.min_distance
    }
}

/// The answer object of `check`.
#[derive(serde::Serialize)]
struct CheckJson<'a> {
    collides: bool,
    pairs: &'a [[String; 2]],
    /// `null` when no pair is tested (infinite).
    min_distance: Option<f64>,
    closest: Option<&'a [String; 2]>,
}

impl LineTask for CheckTask {
    fn answer_line(&mut self, line: &str) -> Result<(), String> {
        let parsed: JointsLine = serde_json::from_str(line).map_err(|e| e.to_string())?;
        self.check(&parsed.joints)
    }

    fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        let json = CheckJson {
            collides: self.collides(),
            pairs: &self.pairs,
            min_distance: self.min_distance.is_finite().then_some(self.min_distance),
            closest: self.closest.as_ref(),
        };
        serde_json::to_writer(out, &json)?;
        Ok(())
    }

    fn write_text_header(&self, out: &mut Vec<u8>, with_line: bool) -> std::io::Result<()> {
        writeln!(
            out,
            "# check {} -> {} ({} mesh mode; metres)",
            self.model.chain().base_link(),
            self.model.chain().tip_link(),
            match self.model.mesh_mode() {
                MeshMode::Exact => "exact",
                MeshMode::Hull => "hull",
            }
        )?;
        if with_line {
            write!(out, "{:>8}", "line")?;
        }
        write!(out, " {:>8}", "collides")?;
        write_titles(out, &["min distance"])?;
        writeln!(out, "  pairs")
    }

    fn write_text(&self, out: &mut Vec<u8>, line: Option<usize>) -> std::io::Result<()> {
        if let Some(n) = line {
            write!(out, "{n:>8}")?;
        }
        write!(out, " {:>8}", if self.collides() { "yes" } else { "no" })?;
        write_columns(out, &[self.min_distance])?;
        let pairs: Vec<String> = self.pairs.iter().map(|[a, b]| format!("{a}-{b}")).collect();
        writeln!(out, "  {}", pairs.join(" "))
    }
}
