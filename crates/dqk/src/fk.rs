//! `dqk fk`: forward kinematics, one-shot or per JSON line.

use std::io::Write;

use chain::Chain;
use dq_core::UnitDualQuaternion;

use crate::jsonl::LineTask;
use crate::pose::{JointsLine, rotation_vector};

/// Column width and decimals of the text tables.
pub(crate) const WIDTH: usize = 13;
pub(crate) const DECIMALS: usize = 9;

/// The forward-kinematics task: a chain, the last pose computed, and whether to add the
/// UR form `pose_ur` to the answer.
///
/// ```
/// use dqk::fk::FkTask;
/// use dqk::jsonl::LineTask;
/// let mut task = FkTask::new(dqk::robot::load("ur5", None, None).unwrap(), false);
/// task.compute(&[0.1, -1.2, 1.3, -0.4, 0.5, 0.6]).unwrap();
/// assert!((task.pose().translation()[0] + 0.588803324).abs() < 1e-9);
/// assert_eq!(task.compute(&[0.0; 5]).unwrap_err(), "joints: expected 6 values, got 5");
/// let mut out = Vec::new();
/// task.answer_line(r#"{"joints":[0,0,0,0,0,0],"note":"ignored"}"#).unwrap();
/// task.write_json(&mut out).unwrap();
/// assert!(String::from_utf8(out).unwrap().starts_with(r#"{"translation":["#));
/// ```
#[derive(Clone, Debug)]
pub struct FkTask {
    chain: Chain,
    with_ur: bool,
    with_dual_quaternion: bool,
    pose: UnitDualQuaternion,
}

impl FkTask {
    /// A task for `chain`; `with_ur` adds `"pose_ur":[x,y,z,rx,ry,rz]` to the answers.
    ///
    /// ```
    /// let task = dqk::fk::FkTask::new(dqk::robot::load("ur3", None, None).unwrap(), true);
    /// assert_eq!(task.pose(), dq_core::UnitDualQuaternion::IDENTITY);
    /// ```
    #[must_use]
    pub fn new(chain: Chain, with_ur: bool) -> Self {
        Self {
            chain,
            with_ur,
            with_dual_quaternion: false,
            pose: UnitDualQuaternion::IDENTITY,
        }
    }

    /// The same task, adding `"dual_quaternion":[rw,rx,ry,rz,dw,dx,dy,dz]` (the eight
    /// coefficients, sign chosen with `rw ≥ 0`) to the answers when `on` — the form
    /// `dqk ik --input` reads back.
    ///
    /// ```
    /// use dqk::jsonl::LineTask;
    /// let arm = dqk::robot::load("ur3", None, None).unwrap();
    /// let mut task = dqk::fk::FkTask::new(arm, false).with_dual_quaternion(true);
    /// task.compute(&[0.0; 6]).unwrap();
    /// let mut out = Vec::new();
    /// task.write_json(&mut out).unwrap();
    /// let answer: serde_json::Value = serde_json::from_slice(&out).unwrap();
    /// let coefficients: Vec<f64> = serde_json::from_value(answer["dual_quaternion"].clone()).unwrap();
    /// let back = dqk::pose::pose_from_dual_quaternion(coefficients.try_into().unwrap()).unwrap();
    /// assert!(back.distance(task.pose()).translation < 1e-15);
    /// ```
    #[must_use]
    pub fn with_dual_quaternion(mut self, on: bool) -> Self {
        self.with_dual_quaternion = on;
        self
    }

    /// Computes the tip pose of `joints` (one value per moving joint, finite).
    ///
    /// # Errors
    /// A message naming the expected and the given count, or the first non-finite value.
    ///
    /// ```
    /// let mut task = dqk::fk::FkTask::new(dqk::robot::load("ur5", None, None).unwrap(), false);
    /// assert!(task.compute(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]).is_err());
    /// ```
    pub fn compute(&mut self, joints: &[f64]) -> Result<(), String> {
        crate::pose::expect_len(joints, self.chain.dof(), "joints")?;
        if let Some(i) = joints.iter().position(|v| !v.is_finite()) {
            return Err(format!("joints: value {} is not finite", i + 1));
        }
        self.pose = self.chain.fk(joints).map_err(|e| e.to_string())?;
        Ok(())
    }

    /// The last pose computed.
    ///
    /// ```
    /// let task = dqk::fk::FkTask::new(dqk::robot::load("ur5", None, None).unwrap(), false);
    /// assert_eq!(task.pose().translation(), [0.0; 3]);
    /// ```
    #[must_use]
    pub fn pose(&self) -> UnitDualQuaternion {
        self.pose
    }

    /// The chain the task evaluates.
    ///
    /// ```
    /// let task = dqk::fk::FkTask::new(dqk::robot::load("ur5", None, None).unwrap(), false);
    /// assert_eq!(task.chain().tip_link(), "tool0");
    /// ```
    #[must_use]
    pub fn chain(&self) -> &Chain {
        &self.chain
    }
}

/// The answer object `{"translation":…,"rotation":…[,"pose_ur":…]}`.
#[derive(serde::Serialize)]
struct FkJson {
    translation: [f64; 3],
    rotation: [f64; 4],
    #[serde(skip_serializing_if = "Option::is_none")]
    pose_ur: Option<[f64; 6]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    dual_quaternion: Option<[f64; 8]>,
}

/// Translation, sign-canonical rotation `[w, x, y, z]` and (when asked) the UR form and
/// the eight dual-quaternion coefficients (with the rotation's sign).
fn pose_parts(pose: &UnitDualQuaternion, with_ur: bool, with_dq: bool) -> FkJson {
    let t = pose.translation();
    let rotation = pose.rotation().canonical().to_array();
    let pose_ur = with_ur.then(|| {
        let r = rotation_vector(pose);
        [t[0], t[1], t[2], r[0], r[1], r[2]]
    });
    let dual_quaternion = with_dq.then(|| {
        let sign = if pose.real().to_array() == rotation {
            1.0
        } else {
            -1.0
        };
        let [rw, rx, ry, rz] = pose.real().to_array().map(|c| sign * c);
        let [dw, dx, dy, dz] = pose.dual().to_array().map(|c| sign * c);
        [rw, rx, ry, rz, dw, dx, dy, dz]
    });
    FkJson {
        translation: t,
        rotation,
        pose_ur,
        dual_quaternion,
    }
}

/// Writes `values` right-aligned in table columns.
pub(crate) fn write_columns(out: &mut Vec<u8>, values: &[f64]) -> std::io::Result<()> {
    for v in values {
        write!(out, " {v:>WIDTH$.DECIMALS$}")?;
    }
    Ok(())
}

/// Writes column titles right-aligned over [`write_columns`] values.
pub(crate) fn write_titles(out: &mut Vec<u8>, titles: &[&str]) -> std::io::Result<()> {
    for t in titles {
        write!(out, " {t:>WIDTH$}")?;
    }
    Ok(())
}

impl LineTask for FkTask {
    fn answer_line(&mut self, line: &str) -> Result<(), String> {
        let parsed: JointsLine = serde_json::from_str(line).map_err(|e| e.to_string())?;
        self.compute(&parsed.joints)
    }

    fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        serde_json::to_writer(
            out,
            &pose_parts(&self.pose, self.with_ur, self.with_dual_quaternion),
        )?;
        Ok(())
    }

    fn write_text_header(&self, out: &mut Vec<u8>, with_line: bool) -> std::io::Result<()> {
        writeln!(
            out,
            "# fk {} -> {} (metres; quaternion w x y z{})",
            self.chain.base_link(),
            self.chain.tip_link(),
            if self.with_ur {
                "; rotation vector rx ry rz, radians"
            } else {
                ""
            }
        )?;
        if with_line {
            write!(out, "{:>8}", "line")?;
        }
        write_titles(out, &["x", "y", "z", "qw", "qx", "qy", "qz"])?;
        if self.with_ur {
            write_titles(out, &["rx", "ry", "rz"])?;
        }
        writeln!(out)
    }

    fn write_text(&self, out: &mut Vec<u8>, line: Option<usize>) -> std::io::Result<()> {
        let parts = pose_parts(&self.pose, self.with_ur, self.with_dual_quaternion);
        if let Some(n) = line {
            write!(out, "{n:>8}")?;
        }
        write_columns(out, &parts.translation)?;
        write_columns(out, &parts.rotation)?;
        if let Some(ur) = parts.pose_ur {
            write_columns(out, &ur[3..])?;
        }
        writeln!(out)
    }
}
