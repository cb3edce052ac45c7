//! The answers of `Robot.ik` / `Robot.ik_nearest` as flat numpy arrays: one row per
//! solution, with the index of the pose it solves.

use numpy::{PyArray1, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;

/// The solutions of one pose or of a batch, one row per solution.
///
/// `joints` is `(M, dof)`; `pose_index` `(M,)` says which pose a row solves (always 0 for a
/// single pose); `branch` `(M, 3)` holds the closed form's signs `[shoulder, wrist, elbow]`
/// as ±1 (0 where the solver has no branches, as the numerical one); `singular` `(M, 3)`
/// flags `[shoulder, wrist, elbow]` singularities; `residual` `(M,)` is the FK error of each
/// solution. `count` `(N,)` is the number of solutions per pose and `reasons` says, per pose,
/// why it has none (`None` where it has some or no reason is known).
#[pyclass(name = "Solutions", module = "dqk", frozen)]
pub(crate) struct PySolutions {
    dof: usize,
    batched: bool,
    pose_index: Vec<i64>,
    joints: Vec<f64>,
    branch: Vec<i8>,
    singular: Vec<bool>,
    residual: Vec<f64>,
    count: Vec<i64>,
    reasons: Vec<Option<String>>,
}

impl PySolutions {
    /// Gathers the answers of every pose, in order.
    pub(crate) fn gather(dof: usize, batched: bool, answers: &[dqk::Solutions]) -> Self {
        let mut out = Self {
            dof,
            batched,
            pose_index: Vec::new(),
            joints: Vec::new(),
            branch: Vec::new(),
            singular: Vec::new(),
            residual: Vec::new(),
            count: Vec::with_capacity(answers.len()),
            reasons: Vec::with_capacity(answers.len()),
        };
        for (index, answer) in answers.iter().enumerate() {
            for s in answer {
                out.pose_index.push(index as i64);
                out.joints.extend_from_slice(s.joints());
                out.branch.extend(match s.branch() {
                    Some(b) => [b.shoulder, b.wrist, b.elbow].map(|x| x.as_f64() as i8),
                    None => [0; 3],
                });
                let flags = s.singularity().unwrap_or_default();
                out.singular
                    .extend([flags.shoulder, flags.wrist, flags.elbow]);
                out.residual.push(s.residual());
            }
            out.count.push(answer.len() as i64);
            out.reasons.push(answer.reason().map(|r| r.to_string()));
        }
        out
    }

    /// The number of solutions.
    fn rows(&self) -> usize {
        self.residual.len()
    }
}

/// A numpy array of `values` in `shape`.
fn array<'py, T: numpy::Element + Clone>(
    py: Python<'py>,
    values: &[T],
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    PyArray1::from_slice(py, values).reshape(shape)
}

#[pymethods]
impl PySolutions {
    /// The joint vectors, `(M, dof)`.
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &self.joints, &[self.rows(), self.dof])
    }

    /// The pose each row solves, `(M,)`.
    #[getter]
    fn pose_index<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<i64>>> {
        array(py, &self.pose_index, &[self.rows()])
    }

    /// The branch signs `[shoulder, wrist, elbow]` (±1, 0 without branches), `(M, 3)`.
    #[getter]
    fn branch<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<i8>>> {
        array(py, &self.branch, &[self.rows(), 3])
    }

    /// The singularity flags `[shoulder, wrist, elbow]`, `(M, 3)`.
    #[getter]
    fn singular<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
        array(py, &self.singular, &[self.rows(), 3])
    }

    /// The FK residual of each solution, `(M,)`.
    #[getter]
    fn residual<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &self.residual, &[self.rows()])
    }

    /// The number of solutions of each pose, `(N,)` (`(1,)` for a single pose).
    #[getter]
    fn count<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<i64>>> {
        array(py, &self.count, &[self.count.len()])
    }

    /// Per pose, why it has no solution, or `None`.
    #[getter]
    fn reasons(&self) -> Vec<Option<String>> {
        self.reasons.clone()
    }

    /// Why the pose has no solution (`None` when it has some); for a single pose.
    #[getter]
    fn reason(&self) -> Option<String> {
        self.reasons.first().cloned().flatten()
    }

    /// Whether the call had a batch axis.
    #[getter]
    fn batched(&self) -> bool {
        self.batched
    }

    fn __len__(&self) -> usize {
        self.rows()
    }

    fn __repr__(&self) -> String {
        format!(
            "Solutions({} solutions of {} pose(s), dof {})",
            self.rows(),
            self.count.len(),
            self.dof
        )
    }
}
