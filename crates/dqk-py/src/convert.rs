//! numpy arrays to and from poses and joint vectors, with the shape checks that say which
//! axis is wrong.

use dq_core::{Quaternion, UnitDualQuaternion};
use numpy::ndarray::ArrayViewD;
use pyo3::PyResult;

use crate::refused;

/// How far a rotation may be from orthonormal (matrix) or unit (quaternion) before it is
/// refused rather than re-normalised: loose enough for poses printed with a few digits.
pub(crate) const ROTATION_TOLERANCE: f64 = 1e-6;

/// The three pose forms, told apart by the length of the last axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PoseForm {
    /// A 4×4 homogeneous matrix.
    Matrix,
    /// `[x, y, z, rx, ry, rz]`, the rotation as a rotation vector (the UR controller's form).
    Ur,
    /// `[x, y, z, w, qx, qy, qz]`.
    Quaternion,
}

impl PoseForm {
    /// The form named `name` (`"matrix"`, `"ur"` or `"quaternion"`).
    pub(crate) fn named(name: &str) -> PyResult<Self> {
        match name {
            "matrix" => Ok(Self::Matrix),
            "ur" => Ok(Self::Ur),
            "quaternion" => Ok(Self::Quaternion),
            other => Err(refused(format!(
                "form: expected \"matrix\", \"ur\" or \"quaternion\", got {other:?}"
            ))),
        }
    }

    /// The shape of one pose in this form.
    pub(crate) fn shape(self) -> &'static [usize] {
        match self {
            Self::Matrix => &[4, 4],
            Self::Ur => &[6],
            Self::Quaternion => &[7],
        }
    }

    /// The coefficients of `pose` in this form, appended to `out`.
    pub(crate) fn write(self, pose: &UnitDualQuaternion, out: &mut Vec<f64>) {
        let t = pose.translation();
        match self {
            Self::Matrix => out.extend(pose.to_homogeneous().iter().flatten()),
            Self::Ur => {
                let (axis, angle) = pose.rotation().to_axis_angle();
                out.extend(t);
                out.extend(axis.map(|a| a * angle));
            }
            Self::Quaternion => {
                out.extend(t);
                out.extend(pose.rotation().to_array());
            }
        }
    }
}

/// Poses read from an array: `batched` when the array had a leading batch axis.
pub(crate) struct Poses {
    pub(crate) poses: Vec<UnitDualQuaternion>,
    pub(crate) batched: bool,
}

/// Reads `what` as one pose or a batch of them in any [`PoseForm`].
pub(crate) fn poses(what: &str, a: &ArrayViewD<'_, f64>) -> PyResult<Poses> {
    let shape = a.shape();
    let form = match shape.last() {
        Some(4) if shape.len() >= 2 && shape[shape.len() - 2] == 4 => PoseForm::Matrix,
        Some(6) => PoseForm::Ur,
        Some(7) => PoseForm::Quaternion,
        _ => {
            return Err(refused(format!(
                "{what}: expected shape (4, 4), (6,) or (7,), or one of them after a batch axis, got {shape:?}"
            )));
        }
    };
    let one = form.shape().len();
    if shape.len() > one + 1 {
        return Err(refused(format!(
            "{what}: expected at most one batch axis, got shape {shape:?}"
        )));
    }
    let batched = shape.len() == one + 1;
    let width: usize = form.shape().iter().product();
    let flat: Vec<f64> = a.iter().copied().collect();
    let poses = flat
        .chunks_exact(width)
        .enumerate()
        .map(|(i, c)| {
            pose(form, c).map_err(|e| {
                if batched {
                    refused(format!("{what}[{i}]: {e}"))
                } else {
                    refused(format!("{what}: {e}"))
                }
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(Poses { poses, batched })
}

/// One pose from its coefficients in `form` (row-major for the matrix).
fn pose(form: PoseForm, c: &[f64]) -> Result<UnitDualQuaternion, dq_core::DqError> {
    match form {
        PoseForm::Matrix => {
            let mut m = [[0.0; 4]; 4];
            for (row, values) in m.iter_mut().zip(c.chunks_exact(4)) {
                row.copy_from_slice(values);
            }
            UnitDualQuaternion::try_from_homogeneous(m, ROTATION_TOLERANCE)
        }
        PoseForm::Ur => {
            let r = [c[3], c[4], c[5]];
            let angle = r.iter().map(|x| x * x).sum::<f64>().sqrt();
            // A zero rotation vector has no axis; any axis gives the identity rotation.
            let axis = if angle > 0.0 {
                r.map(|x| x / angle)
            } else {
                [0.0, 0.0, 1.0]
            };
            UnitDualQuaternion::try_from_axis_angle_translation(
                axis,
                angle,
                [c[0], c[1], c[2]],
                ROTATION_TOLERANCE,
            )
        }
        PoseForm::Quaternion => UnitDualQuaternion::try_from_rotation_translation(
            Quaternion::new(c[3], c[4], c[5], c[6]),
            [c[0], c[1], c[2]],
            ROTATION_TOLERANCE,
        ),
    }
}

/// Joint vectors read from an array: rows of `width` values, `batched` when the array was 2-D.
pub(crate) struct Joints {
    pub(crate) flat: Vec<f64>,
    pub(crate) width: usize,
    pub(crate) batched: bool,
    /// The number of rows (1 without a batch axis).
    pub(crate) count: usize,
}

impl Joints {
    /// Reads `what` as one joint vector `(dof,)` or a batch `(N, dof)`; the length of a row
    /// is checked by the robot, whose error names the expected count.
    pub(crate) fn read(what: &str, a: &ArrayViewD<'_, f64>) -> PyResult<Self> {
        let shape = a.shape();
        let (width, batched, count) = match shape {
            [n] => (*n, false, 1),
            [rows, n] => (*n, true, *rows),
            _ => {
                return Err(refused(format!(
                    "{what}: expected shape (dof,) or (N, dof), got {shape:?}"
                )));
            }
        };
        Ok(Self {
            flat: a.iter().copied().collect(),
            width,
            batched,
            count,
        })
    }

    /// The rows, one joint vector each (empty rows kept, so that their length is reported
    /// rather than ignored).
    pub(crate) fn rows(&self) -> Vec<&[f64]> {
        if self.width == 0 {
            return vec![&[]; self.count];
        }
        self.flat.chunks_exact(self.width).collect()
    }
}
