//! `dqk info`: what a robot's chain is and which IK solver answers for it, and why.

use std::io::Write;

use chain::{Chain, JointKind};
use serde::Serialize;
use ur_analytic::{SolvePath, UrGeometry, UrSolver};

use crate::fk::{write_columns, write_titles};

/// A description of a chain: frames, joints, links and the IK solver `dqk ik` uses on it.
///
/// ```
/// let arm = dqk::robot::load("ur5", None, None).unwrap();
/// let info = dqk::info::ChainInfo::new("ur5", &arm);
/// assert_eq!(info.ik.solver, "closed-form");
/// assert_eq!(info.ik.model.as_deref(), Some("ur5"));
/// assert_eq!(info.joints.len(), 6);
/// let wrist = dqk::robot::load("ur5", None, Some("wrist_2_link")).unwrap();
/// let info = dqk::info::ChainInfo::new("ur5", &wrist);
/// assert_eq!(info.ik.solver, "numeric");
/// assert!(info.ik.reason.contains("5 moving joints"));
/// ```
#[derive(Clone, Debug, Serialize)]
pub struct ChainInfo {
    /// The `--robot` argument.
    pub robot: String,
    /// The base link of the chain.
    pub base: String,
    /// The tip link of the chain.
    pub tip: String,
    /// The number of moving joints.
    pub dof: usize,
    /// The moving joints, base to tip.
    pub joints: Vec<JointInfo>,
    /// Every link frame the chain carries (also those fixed to a moving link), base to tip.
    pub links: Vec<String>,
    /// The inverse-kinematics solver.
    pub ik: SolverInfo,
}

/// One moving joint of [`ChainInfo`].
///
/// ```
/// let arm = dqk::robot::load("ur3", None, None).unwrap();
/// let info = dqk::info::ChainInfo::new("ur3", &arm);
/// assert_eq!(info.joints[5].kind, "continuous"); // UR3 wrist 3 has no limits
/// assert!(info.joints[5].limits.is_none());
/// ```
#[derive(Clone, Debug, Serialize)]
pub struct JointInfo {
    /// The URDF joint name.
    pub name: String,
    /// `revolute`, `continuous` or `prismatic`.
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// The link the joint moves.
    pub child_link: String,
    /// The unit axis in the joint frame.
    pub axis: [f64; 3],
    /// `[lower, upper]` (radians or metres), when the joint has limits.
    pub limits: Option<[f64; 2]>,
}

/// Which IK solver applies, and why.
///
/// ```
/// let arm = dqk::robot::load("ur10e", None, None).unwrap();
/// let ik = dqk::info::ChainInfo::new("ur10e", &arm).ik;
/// assert_eq!(ik.geometry.unwrap()[1], -0.6127); // a2
/// ```
#[derive(Clone, Debug, Serialize)]
pub struct SolverInfo {
    /// `closed-form` (exact UR geometry), `closed-form+refined` (UR-like arm whose
    /// constants differ from the ideal: closed form, then Newton steps on the true chain),
    /// or `numeric` (any other serial arm: damped least squares with restarts).
    pub solver: &'static str,
    /// Why this solver: the recognised structure, or the condition that ruled the closed
    /// form out.
    pub reason: String,
    /// The extracted UR geometry `[d1, a2, a3, d4, d5, d6]` (metres), for the closed forms.
    pub geometry: Option<[f64; 6]>,
    /// The built-in model whose published DH table the geometry equals (within 1e-9 m).
    pub model: Option<String>,
}

/// Geometry lengths this close (metres) to a published table count as that model.
const MODEL_MATCH: f64 = 1e-9;

fn kind_name(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "revolute",
        JointKind::Continuous => "continuous",
        JointKind::Prismatic => "prismatic",
    }
}

/// The built-in model whose DH table `geometry` equals, if any.
fn matching_model(geometry: &UrGeometry) -> Option<String> {
    let lengths = geometry.to_array();
    UrGeometry::MODELS.iter().find_map(|(name, model)| {
        let close = model
            .to_array()
            .iter()
            .zip(lengths)
            .all(|(a, b)| (a - b).abs() <= MODEL_MATCH);
        close.then(|| (*name).to_owned())
    })
}

impl SolverInfo {
    /// The solver `dqk ik` uses for `chain` (the same decision: [`UrSolver::from_chain`]).
    ///
    /// ```
    /// let arm = dqk::robot::load("ur5", None, None).unwrap();
    /// assert!(dqk::info::SolverInfo::of(&arm).reason.contains("UR-type"));
    /// ```
    #[must_use]
    pub fn of(chain: &Chain) -> Self {
        match UrSolver::from_chain(chain) {
            Ok(solver) => {
                let geometry = solver.geometry();
                let (solver_name, why) = match solver.path() {
                    SolvePath::Exact => (
                        "closed-form",
                        "UR-type arm (joints 2-4 parallel, 1 ⟂ 2, 5 ⟂ 4, 6 ⟂ 5, axes 1-2, 4-5, 5-6 intersecting) whose forward kinematics equals the ideal geometry: the closed form is exact",
                    ),
                    SolvePath::Refined => (
                        "closed-form+refined",
                        "UR-type arm within the recognition tolerance (10 mrad, 10 mm) whose forward kinematics differs from the nearest ideal geometry by more than 1e-12: closed-form answers refined by Newton steps on the true chain",
                    ),
                };
                Self {
                    solver: solver_name,
                    reason: why.to_owned(),
                    geometry: Some(geometry.to_array()),
                    model: matching_model(&geometry),
                }
            }
            Err(e) => Self {
                solver: "numeric",
                reason: format!(
                    "no closed form: {e}; the generic numerical solver (damped least squares with restarts, one solution per pose) answers"
                ),
                geometry: None,
                model: None,
            },
        }
    }
}

impl ChainInfo {
    /// Describes `chain`, loaded from the `--robot` argument `robot`.
    ///
    /// ```
    /// let arm = dqk::robot::load("ur5", Some("base_link"), None).unwrap();
    /// let info = dqk::info::ChainInfo::new("ur5", &arm);
    /// assert_eq!((info.base.as_str(), info.tip.as_str()), ("base_link", "tool0"));
    /// assert!(info.links.iter().any(|l| l == "flange"));
    /// ```
    #[must_use]
    pub fn new(robot: &str, chain: &Chain) -> Self {
        let joints = chain
            .joints()
            .iter()
            .map(|j| JointInfo {
                name: j.name().to_owned(),
                kind: kind_name(j.kind()),
                child_link: j.child_link().to_owned(),
                axis: j.axis(),
                limits: j.limits().map(|l| [l.lower, l.upper]),
            })
            .collect();
        Self {
            robot: robot.to_owned(),
            base: chain.base_link().to_owned(),
            tip: chain.tip_link().to_owned(),
            dof: chain.dof(),
            joints,
            links: chain.links().iter().map(|l| l.name().to_owned()).collect(),
            ik: SolverInfo::of(chain),
        }
    }

    /// Writes the description as one JSON object (no line break).
    ///
    /// # Errors
    /// Errors of the writer.
    ///
    /// ```
    /// let arm = dqk::robot::load("ur5", None, None).unwrap();
    /// let mut out = Vec::new();
    /// dqk::info::ChainInfo::new("ur5", &arm).write_json(&mut out).unwrap();
    /// let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    /// assert_eq!(v["joints"][0]["name"], "shoulder_pan_joint");
    /// ```
    pub fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        serde_json::to_writer(out, self)?;
        Ok(())
    }

    /// Writes the description as readable text.
    ///
    /// # Errors
    /// Errors of the writer.
    ///
    /// ```
    /// let arm = dqk::robot::load("ur5", None, None).unwrap();
    /// let mut out = Vec::new();
    /// dqk::info::ChainInfo::new("ur5", &arm).write_text(&mut out).unwrap();
    /// assert!(String::from_utf8(out).unwrap().contains("ik solver: closed-form"));
    /// ```
    pub fn write_text(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        writeln!(out, "robot:     {}", self.robot)?;
        writeln!(
            out,
            "chain:     {} -> {} ({} moving joints)",
            self.base, self.tip, self.dof
        )?;
        writeln!(out, "ik solver: {}", self.ik.solver)?;
        writeln!(out, "  why:     {}", self.ik.reason)?;
        if let Some(g) = self.ik.geometry {
            write!(out, "  geometry (m):")?;
            write_titles(out, &["d1", "a2", "a3", "d4", "d5", "d6"])?;
            write!(out, "\n              ")?;
            write_columns(out, &g)?;
            writeln!(out)?;
            if let Some(model) = &self.ik.model {
                writeln!(out, "  equals the published DH table of {model}")?;
            }
        }
        writeln!(out, "joints:")?;
        for (i, j) in self.joints.iter().enumerate() {
            let limits = j.limits.map_or_else(
                || "no limits".to_owned(),
                |[lo, hi]| format!("[{lo:.6}, {hi:.6}]"),
            );
            writeln!(
                out,
                "  {:>2} {:<22} {:<10} axis [{:.6}, {:.6}, {:.6}]  limits {limits}  moves {}",
                i + 1,
                j.name,
                j.kind,
                j.axis[0],
                j.axis[1],
                j.axis[2],
                j.child_link
            )?;
        }
        writeln!(out, "links:     {}", self.links.join(" "))
    }
}
