//! `dqk fk`: forward kinematics, one-shot or per JSON line.

use std::io::Write;

use std::sync::Arc;

use chain::Chain;
use dq_core::UnitDualQuaternion;

use crate::jsonl::LineTask;
use crate::pose::{JointsLine, rotation_vector};
use crate::robot::Robot;

/// Column width and decimals of the text tables.
pub(crate) const WIDTH: usize = 13;
pub(crate) const DECIMALS: usize = 9;

/// The forward-kinematics task: a chain, the last pose computed, and whether to add the
/// UR form `pose_ur` to the answer.
#[derive(Clone, Debug)]
pub struct FkTask {
    robot: Arc<Robot>,
    with_ur: bool,
    with_dual_quaternion: bool,
    pose: UnitDualQuaternion,
}

impl FkTask {
    /// A task for `chain`; `with_ur` adds `"pose_ur":[x,y,z,rx,ry,rz]` to the answers.
    #[must_use]
    pub fn new(robot: Arc<Robot>, with_ur: bool) -> Self {
        Self {
            robot,
            with_ur,
            with_dual_quaternion: false,
            pose: UnitDualQuaternion::IDENTITY,
        }
    }

    /// The same task, adding `"dual_quaternion":[rw,rx,ry,rz,dw,dx,dy,dz]` (the eight
    /// coefficients, sign chosen with `rw ≥ 0`) to the answers when `on` — the form
    /// `dqk ik --input` reads back.
    #[must_use]
    pub fn with_dual_quaternion(mut self, on: bool) -> Self {
        self.with_dual_quaternion = on;
        self
    }

    /// Computes the tip pose of `joints` (one value per moving joint, finite).
    ///
    /// # Errors
    /// A message naming the expected and the given count, or the first non-finite value.
    pub fn compute(&mut self, joints: &[f64]) -> Result<(), String> {
        self.pose = self.robot.fk(joints).map_err(|e| e.to_string())?;
        Ok(())
    }

    /// The chain the task evaluates.
    #[must_use]
    pub fn chain(&self) -> &Chain {
        self.robot.chain()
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
            self.robot.chain().base_link(),
            self.robot.chain().tip_link(),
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
