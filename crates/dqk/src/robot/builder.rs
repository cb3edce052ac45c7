//! [`RobotBuilder`]: the choices a [`Robot`] is built with.

use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

use chain::Chain;
use collide::MeshMode;
use dq_core::UnitDualQuaternion;

use super::collision::{CollisionSettings, Srdf};
use super::source::Source;
use super::{Robot, RobotError, check_rigid, solver};

/// The choices a [`Robot`] is built with; start from [`Robot::builder`],
/// [`Robot::from_urdf_file`] or [`Robot::from_urdf_str`], end with [`RobotBuilder::build`].
///
/// ```
/// use dq_core::{Quaternion, UnitDualQuaternion};
/// let tool = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.0, 0.0, 0.15]);
/// let arm = dqk::Robot::builder("ur5e")
///     .tcp(tool)
///     .mesh(dqk::MeshMode::Hull)
///     .floor(0.0)
///     .build()
///     .unwrap();
/// assert_eq!(arm.tcp(), tool);
/// ```
#[derive(Clone, Debug)]
#[must_use]
pub struct RobotBuilder {
    source: Source,
    base: Option<String>,
    tip: Option<String>,
    locks: Vec<(String, f64)>,
    tcp: UnitDualQuaternion,
    mount: UnitDualQuaternion,
    collision: CollisionSettings,
    eager_collision: bool,
}

impl RobotBuilder {
    pub(crate) fn new(source: Source) -> Self {
        Self {
            source,
            base: None,
            tip: None,
            locks: Vec::new(),
            tcp: UnitDualQuaternion::IDENTITY,
            mount: UnitDualQuaternion::IDENTITY,
            collision: CollisionSettings::default(),
            eager_collision: false,
        }
    }

    /// The chain's base link [default: `base` when the robot has it, else the root link].
    ///
    /// ```
    /// let arm = dqk::Robot::builder("ur5").base("base_link").build().unwrap();
    /// assert_eq!(arm.chain().base_link(), "base_link");
    /// ```
    pub fn base(mut self, link: &str) -> Self {
        self.base = Some(link.to_owned());
        self
    }

    /// The chain's tip link [default: `tool0` when the robot has it, else the only leaf].
    ///
    /// ```
    /// let err = dqk::Robot::builder("ur5").tip("nowhere").build().unwrap_err();
    /// assert!(err.to_string().contains("nowhere"));
    /// ```
    pub fn tip(mut self, link: &str) -> Self {
        self.tip = Some(link.to_owned());
        self
    }

    /// Holds the joint `name` at `value` (radians, or metres for a prismatic joint;
    /// repeatable): it is no longer one of the robot's joints, so joint vectors in and out
    /// have one value less, and the solver is chosen for the joints left (a seven-joint arm
    /// with one joint held can be a six-joint arm of the closed form).
    ///
    /// ```
    /// let arm = dqk::Robot::builder("ur5").lock("wrist_3_joint", 0.5).build().unwrap();
    /// assert_eq!(arm.dof(), 5);
    /// let full = dqk::Robot::new("ur5").unwrap();
    /// let q = [0.1, -1.2, 1.3, -0.4, 0.5];
    /// let pose = full.fk(&[0.1, -1.2, 1.3, -0.4, 0.5, 0.5]).unwrap();
    /// assert!(arm.fk(&q).unwrap().approx_eq(pose, 1e-15));
    /// let err = dqk::Robot::builder("ur5").lock("elbow", 0.0).build().unwrap_err();
    /// assert!(err.to_string().contains("elbow"));
    /// ```
    pub fn lock(mut self, name: &str, value: f64) -> Self {
        self.locks.push((name.to_owned(), value));
        self
    }

    /// The tool centre point: the tool frame relative to the tip link.
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let tool = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.0, 0.0, 0.1]);
    /// let plain = dqk::Robot::new("ur5").unwrap();
    /// let tooled = dqk::Robot::builder("ur5").tcp(tool).build().unwrap();
    /// let q = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
    /// assert!(tooled.fk(&q).unwrap().approx_eq(plain.fk(&q).unwrap() * tool, 1e-15));
    /// ```
    pub fn tcp(mut self, tcp: UnitDualQuaternion) -> Self {
        self.tcp = tcp;
        self
    }

    /// The mounting: the base link's pose in the cell frame, in which poses are then given
    /// and answered.
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let on_table = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [1.0, 0.0, 0.8]);
    /// let arm = dqk::Robot::builder("ur5").mount(on_table).build().unwrap();
    /// assert!((arm.fk(&[0.0; 6]).unwrap().translation()[2] - 0.8 - 0.089159 + 0.09465).abs() < 1e-12);
    /// ```
    pub fn mount(mut self, mount: UnitDualQuaternion) -> Self {
        self.mount = mount;
        self
    }

    /// How meshes collide: as solids ([`MeshMode::Exact`], the default) or as their convex
    /// hulls ([`MeshMode::Hull`]: faster, conservative).
    ///
    /// ```
    /// let arm = dqk::Robot::builder("ur3").mesh(dqk::MeshMode::Hull).build().unwrap();
    /// assert_eq!(arm.collision_model().unwrap().mesh_mode(), dqk::MeshMode::Hull);
    /// ```
    pub fn mesh(mut self, mode: MeshMode) -> Self {
        self.collision.mesh = mode;
        self
    }

    /// Where `package://NAME/...` mesh URIs point (repeatable; the folders of
    /// `ROS_PACKAGE_PATH` are searched after these).
    ///
    /// ```
    /// let arm = dqk::Robot::builder("ur5").package("ur_description", "/opt/ur").build();
    /// assert!(arm.is_ok());
    /// ```
    pub fn package(mut self, name: &str, dir: impl Into<PathBuf>) -> Self {
        self.collision.packages.push((name.to_owned(), dir.into()));
        self
    }

    /// An SRDF file whose `<disable_collisions>` pairs are not checked (adjacent links
    /// never are).
    ///
    /// ```
    /// let arm = dqk::Robot::builder("ur5").srdf_file("/no/such.srdf").build().unwrap();
    /// assert!(matches!(arm.collision_model(), Err(dqk::RobotError::Srdf { .. })));
    /// ```
    pub fn srdf_file(mut self, path: impl Into<PathBuf>) -> Self {
        self.collision.srdf = Some(Srdf::File(path.into()));
        self
    }

    /// [`RobotBuilder::srdf_file`] from SRDF text.
    ///
    /// ```
    /// let srdf = r#"<robot name="ur5"><disable_collisions link1="base_link_inertia" link2="upper_arm_link" reason="Never"/></robot>"#;
    /// let arm = dqk::Robot::builder("ur5").srdf_str(srdf).build().unwrap();
    /// assert!(arm.collision_model().is_ok());
    /// ```
    pub fn srdf_str(mut self, srdf: &str) -> Self {
        self.collision.srdf = Some(Srdf::Text(srdf.to_owned()));
        self
    }

    /// Also check against a floor: the half-space below `z = height` of the cell frame
    /// (the base frame without a mounting); links fixed to the base are not checked
    /// against it.
    ///
    /// ```
    /// let err = dqk::Robot::builder("ur5").floor(f64::NAN).build().unwrap_err();
    /// assert!(matches!(err, dqk::RobotError::Floor { .. }));
    /// ```
    pub fn floor(mut self, height: f64) -> Self {
        self.collision.floor = Some(height);
        self
    }

    /// Builds the collision model in [`RobotBuilder::build`] (its errors reported there)
    /// instead of on the first request that needs it.
    ///
    /// ```
    /// let err = dqk::Robot::builder("ur5").srdf_file("/no/such.srdf").with_collision().build();
    /// assert!(matches!(err, Err(dqk::RobotError::Srdf { .. })));
    /// ```
    pub fn with_collision(mut self) -> Self {
        self.eager_collision = true;
        self
    }

    /// Reads and parses the URDF once, builds the chain and chooses its IK solver.
    ///
    /// # Errors
    /// [`RobotError::UnknownRobot`], [`RobotError::File`], [`RobotError::Chain`] (a bad
    /// URDF, an unknown link, a joint that cannot be held), [`RobotError::NotRigid`] for a TCP or mounting that is not a
    /// rigid transform, [`RobotError::Floor`] for a non-finite floor, and with
    /// [`RobotBuilder::with_collision`] the errors of [`Robot::collision_model`].
    ///
    /// ```
    /// assert!(dqk::Robot::builder("ur30").build().is_ok());
    /// ```
    pub fn build(self) -> Result<Robot, RobotError> {
        check_rigid("tcp", &self.tcp)?;
        check_rigid("mount", &self.mount)?;
        if let Some(height) = self.collision.floor.filter(|z| !z.is_finite()) {
            return Err(RobotError::Floor { height });
        }
        let loaded = self.source.load()?;
        let mut chain =
            Chain::from_urdf_robot(&loaded.urdf, self.base.as_deref(), self.tip.as_deref())?;
        if !self.locks.is_empty() {
            chain = chain.with_locked_joints(&self.locks)?;
        }
        let (solver, solver_reason) = solver::choose(&chain);
        let robot = Robot {
            name: loaded.name,
            urdf: Arc::new(loaded.urdf),
            folder: loaded.folder,
            chain,
            tcp: self.tcp,
            mount: self.mount,
            mount_inverse: self.mount.inverse(),
            tcp_inverse: self.tcp.inverse(),
            solver,
            solver_reason,
            collision_settings: self.collision,
            collision: OnceLock::new(),
        };
        if self.eager_collision {
            robot.collision_model()?;
        }
        Ok(robot)
    }
}
