//! The error of building and using a [`Robot`](crate::Robot).

/// What was wrong when a [`Robot`](crate::Robot) was built or asked something: each variant
/// names the input at fault.
///
/// ```
/// let err = dqk::Robot::new("ur7").unwrap_err();
/// assert!(matches!(err, dqk::RobotError::UnknownRobot { .. }));
/// assert!(err.to_string().contains("ur3 ur3e ur5"));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobotError {
    /// The name is neither a built-in robot nor an existing file.
    #[error(
        "unknown robot `{name}`: expected a built-in name ({built_in}) or the path of a URDF file"
    )]
    UnknownRobot {
        /// The name given.
        name: String,
        /// The built-in names, separated by spaces.
        built_in: String,
    },
    /// A URDF file could not be read.
    #[error("cannot read `{path}`: {message}")]
    File {
        /// The file.
        path: std::path::PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// The URDF does not give a usable chain: malformed XML, an unknown base or tip link,
    /// an unsupported joint, …
    #[error("{0}")]
    Chain(#[from] chain::ChainError),
    /// The collision model could not be built (a mesh not found or broken, an unknown
    /// package, bad geometry).
    #[error("collision model: {0}")]
    Collision(#[source] collide::CollideError),
    /// The SRDF could not be read or used.
    #[error("srdf {name}: {error}")]
    Srdf {
        /// The SRDF's file name, or `(text)` for one given as a string.
        name: String,
        /// What failed.
        #[source]
        error: collide::CollideError,
    },
    /// The floor height is NaN or infinite.
    #[error("floor: expected a finite height in metres, got {height}")]
    Floor {
        /// The height given.
        height: f64,
    },
    /// A joint vector (`what`: `joints` or `seed`) has the wrong length.
    #[error("{what}: expected {expected} values, got {got}")]
    JointCount {
        /// Which input.
        what: &'static str,
        /// The number of free joints.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// A joint value is NaN or infinite (`index` counts from 1).
    #[error("{what}: value {index} is not finite")]
    NonFiniteJoint {
        /// Which input.
        what: &'static str,
        /// Its position, from 1.
        index: usize,
    },
    /// A pose (`what`: `pose`, `tcp`, `mount`, …) is not a rigid transform: a coefficient
    /// is NaN or infinite, the rotation is not unit, the dual part not orthogonal to it, or
    /// the translation beyond ±1e6 m (where rounding alone breaks the other two).
    #[error("{what}: not a rigid transform ({detail})")]
    NotRigid {
        /// Which input.
        what: &'static str,
        /// What is off.
        detail: String,
    },
    /// An option of a request cannot be used (`name` as the CLI spells it: `steps`,
    /// `max-step`, …).
    #[error("{name}: {message}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// What was expected.
        message: String,
    },
    /// The chain has more free joints than the numerical solver handles.
    #[error("the chain has {dof} moving joints; the numerical solver handles at most {max}")]
    TooManyJoints {
        /// The chain's free joints.
        dof: usize,
        /// The numerical solver's limit.
        max: usize,
    },
}

/// How far from unit a pose given by a caller may be (a rigid transform read from text
/// carries rounding of its printed digits).
const RIGID_TOLERANCE: f64 = 1e-9;

/// Checks that `pose` is a rigid transform: finite, unit rotation, dual part orthogonal.
pub(crate) fn check_rigid(
    what: &'static str,
    pose: &dq_core::UnitDualQuaternion,
) -> Result<(), RobotError> {
    let (real, dual) = (pose.real(), pose.dual());
    let finite = real
        .to_array()
        .iter()
        .chain(dual.to_array().iter())
        .all(|c| c.is_finite());
    let detail = if !finite {
        "a NaN or infinite coefficient".to_owned()
    } else if (real.norm() - 1.0).abs() > RIGID_TOLERANCE {
        format!("|real| - 1 = {:.3e}", real.norm() - 1.0)
    } else if real.dot(dual).abs() > RIGID_TOLERANCE {
        format!("real · dual = {:.3e}", real.dot(dual))
    } else if let Some(c) = pose
        .translation()
        .into_iter()
        .find(|c| c.abs() > crate::pose::MAX_TRANSLATION)
    {
        format!(
            "the translation {c} m is beyond ±{:e} m",
            crate::pose::MAX_TRANSLATION
        )
    } else {
        return Ok(());
    };
    Err(RobotError::NotRigid { what, detail })
}

/// Checks a joint vector: `expected` values, all finite.
pub(crate) fn check_joints(
    what: &'static str,
    joints: &[f64],
    expected: usize,
) -> Result<(), RobotError> {
    if joints.len() != expected {
        return Err(RobotError::JointCount {
            what,
            expected,
            got: joints.len(),
        });
    }
    match joints.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RobotError::NonFiniteJoint { what, index: i + 1 }),
        None => Ok(()),
    }
}
