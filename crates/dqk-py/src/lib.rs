//! Python bindings of dqk's [`dqk::Robot`]: the extension module `dqk._dqk`, which the Python
//! package `dqk` (in `python/`) re-exports. Built with maturin; tested with pytest
//! (`tests/`), since its functions take and return Python objects.
//!
//! Poses cross the boundary as numpy arrays in three forms, told apart by the last axis:
//! a 4×4 homogeneous matrix (`(..., 4, 4)`), the UR controller's pose
//! `[x, y, z, rx, ry, rz]` (rotation vector, `(..., 6)`), or a translation and unit
//! quaternion `[x, y, z, w, qx, qy, qz]` (`(..., 7)`). Joint vectors are `(dof,)` or
//! `(N, dof)`. A leading batch axis makes a call solve every row in parallel with the GIL
//! released.

mod convert;
mod robot;
mod solutions;

use pyo3::prelude::*;

pyo3::create_exception!(
    dqk,
    DqkError,
    pyo3::exceptions::PyValueError,
    "An input dqk refused (a bad URDF, an unknown link, a pose that is not rigid, a joint vector of the wrong length): the message names the input and what is wrong."
);

/// The extension module: `Robot`, `Solutions`, `CollisionReport`, `DqkError` and
/// `built_in_names()`.
#[pymodule]
fn _dqk(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<solutions::PySolutions>()?;
    m.add_class::<robot::PyCollisionReport>()?;
    m.add("DqkError", m.py().get_type::<DqkError>())?;
    m.add_function(wrap_pyfunction!(built_in_names, m)?)?;
    Ok(())
}

/// The names `Robot(name)` accepts besides a URDF path, e.g. `"ur5"`.
#[pyfunction]
fn built_in_names() -> Vec<&'static str> {
    dqk::built_in_names().collect()
}

/// Turns any displayable Rust error into a [`DqkError`] with its message.
pub(crate) fn refused(error: impl std::fmt::Display) -> PyErr {
    DqkError::new_err(error.to_string())
}
