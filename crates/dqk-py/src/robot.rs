//! `dqk.Robot`: the Rust [`dqk::Robot`] behind numpy-in, numpy-out methods; batches run on
//! every core with the GIL released.

use std::collections::BTreeMap;
use std::path::PathBuf;

use dq_core::UnitDualQuaternion;
use numpy::{AllowTypeChange, PyArray1, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::convert::{Joints, PoseForm, poses};
use crate::refused;
use crate::solutions::PySolutions;

/// A numpy array of floats, or anything numpy turns into one (lists, tuples).
type FloatArray<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;

/// A robot arm: its chain, its IK solver (chosen once: the UR closed form or the numerical
/// solver) and, on first use of `check`, its collision model.
///
/// `Robot(name)` takes a built-in name (`dqk.built_in_names()`) or a URDF path; the keyword
/// arguments pick the chain (`base`, `tip` link names), hold joints at values
/// (`lock={"name": value}`), and set the tool centre point relative to the tip (`tcp`) and
/// the mounting in the cell frame (`mount`), each a pose in any form `ik` takes.
#[pyclass(name = "Robot", module = "dqk", frozen)]
pub(crate) struct PyRobot {
    robot: dqk::Robot,
}

/// A pose argument (`tcp`, `mount`), read as a single pose.
fn single_pose(what: &str, a: FloatArray<'_>) -> PyResult<UnitDualQuaternion> {
    let read = poses(what, &a.as_array())?;
    match read.poses.first() {
        Some(pose) if !read.batched => Ok(*pose),
        _ => Err(refused(format!("{what}: expected one pose, not a batch"))),
    }
}

/// The keyword arguments every constructor takes (`base`, `tip`, `lock`, `tcp`, `mount`),
/// applied to `builder`; any other keyword is refused, not ignored.
fn configure(
    mut builder: dqk::RobotBuilder,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyRobot> {
    for (key, value) in options.into_iter().flat_map(|d| d.iter()) {
        let key: String = key.extract()?;
        builder = match key.as_str() {
            "base" => builder.base(&value.extract::<String>()?),
            "tip" => builder.tip(&value.extract::<String>()?),
            "lock" => {
                let held: BTreeMap<String, f64> = value.extract()?;
                held.iter().fold(builder, |b, (name, v)| b.lock(name, *v))
            }
            "tcp" => builder.tcp(single_pose("tcp", value.extract()?)?),
            "mount" => builder.mount(single_pose("mount", value.extract()?)?),
            other => {
                return Err(refused(format!(
                    "unknown keyword `{other}`: expected base, tip, lock, tcp or mount"
                )));
            }
        };
    }
    let robot = builder.build().map_err(refused)?;
    Ok(PyRobot { robot })
}

/// Runs `f` on every item, in parallel with the GIL released; the first error names its
/// index in the batch as `what[i]`.
fn each<T: Sync, R: Send>(
    py: Python<'_>,
    what: &str,
    batched: bool,
    items: &[T],
    f: impl Fn(&T) -> Result<R, dqk::RobotError> + Sync,
) -> PyResult<Vec<R>> {
    py.detach(|| {
        items
            .par_iter()
            .enumerate()
            .map(|(i, item)| {
                f(item).map_err(|e| {
                    if batched {
                        format!("{what}[{i}]: {e}")
                    } else {
                        e.to_string()
                    }
                })
            })
            .collect::<Result<Vec<R>, String>>()
    })
    .map_err(refused)
}

#[pymethods]
impl PyRobot {
    #[new]
    #[pyo3(signature = (name, **options))]
    fn new(name: &str, options: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        configure(dqk::Robot::builder(name), options)
    }

    /// The robot of the URDF file at `path`, with the keyword arguments of `Robot(...)`.
    #[staticmethod]
    #[pyo3(signature = (path, **options))]
    fn from_urdf(path: PathBuf, options: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        configure(dqk::Robot::from_urdf_file(path), options)
    }

    /// The robot of the URDF text `urdf`, with the keyword arguments of `Robot(...)`.
    #[staticmethod]
    #[pyo3(signature = (urdf, **options))]
    fn from_urdf_string(urdf: &str, options: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        configure(dqk::Robot::from_urdf_str(urdf), options)
    }

    /// The robot's name: the built-in name or the URDF's robot name.
    #[getter]
    fn name(&self) -> &str {
        self.robot.name()
    }

    /// The number of free joints (held joints not counted).
    #[getter]
    fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// The names of the free joints, base to tip.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        let chain = self.robot.chain();
        chain.joints().iter().map(|j| j.name().to_owned()).collect()
    }

    /// The IK solver's name (`"ur-analytic"`, `"numeric"`, …).
    #[getter]
    fn solver(&self) -> &'static str {
        self.robot.solver().name()
    }

    /// Why that solver was chosen.
    #[getter]
    fn solver_reason(&self) -> &str {
        self.robot.solver_reason()
    }

    /// The pose of the tool centre point for joints `q` (`(dof,)` or a batch `(N, dof)`), as
    /// `form`: `"matrix"` (`(4, 4)`), `"ur"` (`[x, y, z, rx, ry, rz]`) or `"quaternion"`
    /// (`[x, y, z, w, qx, qy, qz]`), after the batch axis if `q` has one.
    #[pyo3(signature = (q, form="matrix"))]
    fn fk<'py>(
        &self,
        py: Python<'py>,
        q: FloatArray<'py>,
        form: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let form = PoseForm::named(form)?;
        let joints = Joints::read("q", &q.as_array())?;
        let found = each(py, "q", joints.batched, &joints.rows(), |row| {
            self.robot.fk(row)
        })?;
        let mut flat = Vec::with_capacity(found.len() * 16);
        for pose in &found {
            form.write(pose, &mut flat);
        }
        let mut shape = Vec::new();
        if joints.batched {
            shape.push(found.len());
        }
        shape.extend_from_slice(form.shape());
        PyArray1::from_vec(py, flat).reshape(shape)
    }

    /// Every solution of `pose` (one pose in any form, or a batch of them): up to eight
    /// branches from the closed form, one from the numerical solver.
    fn ik(&self, py: Python<'_>, pose: FloatArray<'_>) -> PyResult<PySolutions> {
        let read = poses("pose", &pose.as_array())?;
        let found = each(py, "pose", read.batched, &read.poses, |p| self.robot.ik(p))?;
        Ok(PySolutions::gather(self.robot.dof(), read.batched, &found))
    }

    /// The solution nearest `seed` for `pose` (at most one per pose). `seed` is `(dof,)`,
    /// used for every pose, or `(N, dof)`, one per pose of a batch.
    fn ik_nearest(
        &self,
        py: Python<'_>,
        pose: FloatArray<'_>,
        seed: FloatArray<'_>,
    ) -> PyResult<PySolutions> {
        let read = poses("pose", &pose.as_array())?;
        let seeds = Joints::read("seed", &seed.as_array())?;
        let rows = seeds.rows();
        if seeds.batched && rows.len() != read.poses.len() {
            return Err(refused(format!(
                "seed: expected one seed per pose ({}), got {}",
                read.poses.len(),
                rows.len()
            )));
        }
        let pairs: Vec<(&UnitDualQuaternion, &[f64])> = read
            .poses
            .iter()
            .enumerate()
            .map(|(i, p)| (p, if seeds.batched { rows[i] } else { rows[0] }))
            .collect();
        let found = each(py, "pose", read.batched, &pairs, |(p, s)| {
            self.robot.ik_nearest(p, s)
        })?;
        Ok(PySolutions::gather(self.robot.dof(), read.batched, &found))
    }

    /// Self-collision (and floor) check of joints `q` (`(dof,)`); builds the collision model
    /// from the URDF's meshes on first use. A batch `(N, dof)` gives a list of reports.
    fn check(&self, py: Python<'_>, q: FloatArray<'_>) -> PyResult<Py<PyAny>> {
        let joints = Joints::read("q", &q.as_array())?;
        let found = each(py, "q", joints.batched, &joints.rows(), |row| {
            self.robot.check(row)
        })?;
        let mut reports = found.into_iter().map(PyCollisionReport::from);
        if joints.batched {
            let list: Vec<PyCollisionReport> = reports.collect();
            return Ok(list.into_pyobject(py)?.into_any().unbind());
        }
        match reports.next() {
            Some(report) => Ok(Py::new(py, report)?.into_any()),
            None => Err(refused("q: no joint vector given")),
        }
    }

    /// A description of the robot: name, dof, base and tip links, the free joints with their
    /// limits, the held joints, the links and the IK solver with its reason.
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let chain = self.robot.chain();
        let d = PyDict::new(py);
        d.set_item("name", self.robot.name())?;
        d.set_item("dof", self.robot.dof())?;
        d.set_item("base", chain.base_link())?;
        d.set_item("tip", chain.tip_link())?;
        let joints = chain
            .joints()
            .iter()
            .map(|j| {
                let limits = j.limits().map(|l| (l.lower, l.upper));
                (j.name().to_owned(), limits)
            })
            .collect::<Vec<_>>();
        d.set_item("joints", joints)?;
        let held = chain
            .locked_joints()
            .iter()
            .map(|l| (l.name().to_owned(), l.value()))
            .collect::<Vec<_>>();
        d.set_item("held", held)?;
        let links = chain.links().iter().map(|l| l.name().to_owned());
        d.set_item("links", links.collect::<Vec<_>>())?;
        d.set_item("solver", self.robot.solver().name())?;
        d.set_item("solver_reason", self.robot.solver_reason())?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Robot({:?}, dof={}, solver={:?})",
            self.robot.name(),
            self.robot.dof(),
            self.robot.solver().name()
        )
    }
}

/// The result of `Robot.check`: whether the arm collides, which link pairs touch, and the
/// smallest distance between the links checked.
#[pyclass(name = "CollisionReport", module = "dqk", frozen)]
pub(crate) struct PyCollisionReport {
    collides: bool,
    pairs: Vec<(String, String)>,
    min_distance: f64,
    closest: Option<(String, String)>,
}

impl From<dqk::CollisionReport> for PyCollisionReport {
    fn from(r: dqk::CollisionReport) -> Self {
        let pair = |[a, b]: &[String; 2]| (a.clone(), b.clone());
        Self {
            collides: r.collides(),
            pairs: r.pairs().iter().map(pair).collect(),
            min_distance: r.min_distance(),
            closest: r.closest().map(pair),
        }
    }
}

#[pymethods]
impl PyCollisionReport {
    /// Whether any pair of links (or a link and the floor) touch.
    #[getter]
    fn collides(&self) -> bool {
        self.collides
    }

    /// The pairs of links that touch.
    #[getter]
    fn pairs(&self) -> Vec<(String, String)> {
        self.pairs.clone()
    }

    /// The smallest distance between the pairs checked, metres (0 when they touch).
    #[getter]
    fn min_distance(&self) -> f64 {
        self.min_distance
    }

    /// The pair at that distance, if any pair was checked.
    #[getter]
    fn closest(&self) -> Option<(String, String)> {
        self.closest.clone()
    }

    fn __bool__(&self) -> bool {
        self.collides
    }

    fn __repr__(&self) -> String {
        format!(
            "CollisionReport(collides={}, min_distance={}, pairs={:?})",
            self.collides, self.min_distance, self.pairs
        )
    }
}
