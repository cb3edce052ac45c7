//! `dqk ik`: inverse kinematics, one-shot or per JSON line.

use std::io::Write;

use std::sync::Arc;

use chain::Chain;
use collide::{CollisionModel, Scratch, Verdict};
use dq_core::UnitDualQuaternion;
use ur_analytic::{IkSolution, IkSolutions, Sign, SolvePath, Unreachable, UrSolver};

use crate::fk::{write_columns, write_titles};
use crate::jsonl::LineTask;
use crate::pose::{expect_len, parse_pose_line};

/// What an `ik` run asks for besides the pose.
///
/// ```
/// let o = dqk::ik::IkOptions::default();
/// assert!(o.seed.is_none() && !o.nearest && !o.all_turns && !o.ur_input);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IkOptions {
    /// `--seed`: for the closed form (six values) sort the solutions by joint distance to
    /// it and take θ6 from it at wrist singularities; for the numerical solver (one value
    /// per joint) the starting point.
    pub seed: Option<Vec<f64>>,
    /// `--nearest`: answer only the solution nearest the seed (zeros without a seed), each
    /// joint at its 2π variant within the limits nearest the seed.
    pub nearest: bool,
    /// `--all-turns`: every 2π variant of every solution within the joint limits.
    pub all_turns: bool,
    /// `--ur`: input lines carry `"pose_ur":[x,y,z,rx,ry,rz]` instead of
    /// `"translation"` and `"rotation"`.
    pub ur_input: bool,
}

/// The inverse-kinematics task: the solver built once for the chain, the options, and the
/// last answer.
///
/// ```
/// use dqk::ik::{IkOptions, IkTask};
/// let chain = dqk::robot::load("ur5", None, None).unwrap();
/// let pose = chain.fk(&[0.1, -1.2, 1.3, -0.4, 0.5, 0.6]).unwrap();
/// let mut task = IkTask::new(&chain, IkOptions::default()).unwrap();
/// task.solve(&pose);
/// assert_eq!(task.solutions().len(), 8);
/// ```
#[derive(Clone, Debug)]
pub struct IkTask {
    solver: UrSolver,
    options: IkOptions,
    seed: Option<[f64; 6]>,
    /// The answer when it is at most eight solutions (no heap).
    closed: IkSolutions,
    /// The answer with `--all-turns`.
    turns: Vec<IkSolution>,
    reason: Option<Unreachable>,
    /// `--collision-free`: the model, and the solutions it rejected.
    collision: Option<CollisionFilter>,
}

/// The collision filter of `--collision-free`: a shared model, a scratch of this task's own,
/// and the rejected joint vectors of the last pose with the pair that collided.
#[derive(Clone)]
struct CollisionFilter {
    model: Arc<CollisionModel>,
    scratch: Scratch,
    rejected: Vec<(Vec<f64>, [String; 2])>,
}

impl core::fmt::Debug for CollisionFilter {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("CollisionFilter")
            .field("rejected", &self.rejected)
            .finish_non_exhaustive()
    }
}

impl CollisionFilter {
    fn new(model: CollisionModel) -> Self {
        Self {
            scratch: model.scratch(),
            model: Arc::new(model),
            rejected: Vec::new(),
        }
    }

    /// Whether `joints` is free; a colliding one is recorded with its pair. A check that
    /// fails (it cannot for joint vectors of the chain's length) counts as a rejection.
    fn keep(&mut self, joints: &[f64]) -> bool {
        let pair = match self.model.verdict(joints, &mut self.scratch) {
            Ok(Verdict::Free) => return true,
            Ok(Verdict::Collides(pair)) => {
                crate::check::pair_names(&self.model, pair).map(str::to_owned)
            }
            Err(e) => [format!("check failed: {e}"), String::new()],
        };
        self.rejected.push((joints.to_vec(), pair));
        false
    }

    /// Appends `,"rejected":[{"joints":[...],"pair":["a","b"]},...]`.
    fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        out.extend_from_slice(b",\"rejected\":[");
        for (i, (joints, pair)) in self.rejected.iter().enumerate() {
            if i > 0 {
                out.push(b',');
            }
            out.extend_from_slice(b"{\"joints\":");
            serde_json::to_writer(&mut *out, joints)?;
            out.extend_from_slice(b",\"pair\":");
            serde_json::to_writer(&mut *out, pair)?;
            out.push(b'}');
        }
        out.push(b']');
        Ok(())
    }

    /// Writes one text row per rejected solution.
    fn write_text(&self, out: &mut Vec<u8>, line: Option<usize>) -> std::io::Result<()> {
        for (joints, [a, b]) in &self.rejected {
            if let Some(n) = line {
                write!(out, "{n:>8}")?;
            }
            write!(out, "{:>6} {:>11}", "x", "")?;
            write_columns(out, joints)?;
            writeln!(out, "  rejected: {a} collides with {b}")?;
        }
        Ok(())
    }
}

impl IkTask {
    /// Builds the solver for `chain`: the UR closed form when the chain is a UR-type arm.
    ///
    /// # Errors
    /// A message saying why no closed form applies (the recognition's reason), when the
    /// chain is not a UR-type arm (use [`NumericTask`] then), or that `--seed` does not
    /// have six values.
    ///
    /// ```
    /// use dqk::ik::{IkOptions, IkTask};
    /// let wrist = dqk::robot::load("ur5", None, Some("wrist_2_link")).unwrap();
    /// let err = IkTask::new(&wrist, IkOptions::default()).unwrap_err();
    /// assert!(err.contains("has 5 moving joints"));
    /// let seeded = IkOptions { seed: Some(vec![0.0; 5]), ..IkOptions::default() };
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// assert!(IkTask::new(&chain, seeded).unwrap_err().contains("expected 6 values"));
    /// ```
    pub fn new(chain: &Chain, options: IkOptions) -> Result<Self, String> {
        let solver = UrSolver::from_chain(chain).map_err(|e| {
            format!(
                "no closed-form IK applies to {} -> {}: {e}",
                chain.base_link(),
                chain.tip_link()
            )
        })?;
        let seed = match &options.seed {
            Some(values) => {
                expect_len(values, 6, "--seed")?;
                let mut seed = [0.0; 6];
                seed.copy_from_slice(values);
                Some(seed)
            }
            None => None,
        };
        Ok(Self {
            solver,
            options,
            seed,
            closed: IkSolutions::new(),
            turns: Vec::new(),
            reason: None,
            collision: None,
        })
    }

    /// The same task answering only collision-free solutions (`--collision-free`): every
    /// solution is checked against `model` (2π variants share their branch's verdict) and
    /// the rejected ones are listed with the pair that collided. With `--nearest`, the
    /// nearest free solution is answered.
    ///
    /// ```
    /// use dqk::ik::{IkOptions, IkTask};
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// let model = dqk::check::ModelSource { robot: "ur5".into(), ..Default::default() }
    ///     .build(&chain).unwrap();
    /// let mut task = IkTask::new(&chain, IkOptions::default()).unwrap().with_collision_model(model);
    /// task.solve(&chain.fk(&[0.1, -1.2, 1.3, -0.4, 0.5, 0.6]).unwrap());
    /// assert_eq!(task.solutions().len() + task.rejected().len(), 8);
    /// ```
    #[must_use]
    pub fn with_collision_model(mut self, model: CollisionModel) -> Self {
        self.collision = Some(CollisionFilter::new(model));
        self
    }

    /// The solutions of the last pose that `--collision-free` rejected, each with the
    /// names of the pair that collided (empty without a collision model).
    ///
    /// ```
    /// use dqk::ik::{IkOptions, IkTask};
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// assert!(IkTask::new(&chain, IkOptions::default()).unwrap().rejected().is_empty());
    /// ```
    #[must_use]
    pub fn rejected(&self) -> &[(Vec<f64>, [String; 2])] {
        self.collision
            .as_ref()
            .map_or(&[], |c| c.rejected.as_slice())
    }

    /// Which solver answers: `"closed-form"` (exact UR geometry) or `"closed-form+refined"`
    /// (UR-like arm whose constants differ from the ideal geometry).
    ///
    /// ```
    /// use dqk::ik::{IkOptions, IkTask};
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// let task = IkTask::new(&chain, IkOptions::default()).unwrap();
    /// assert!(task.solver_name().starts_with("closed-form"));
    /// ```
    #[must_use]
    pub fn solver_name(&self) -> &'static str {
        match self.solver.path() {
            SolvePath::Exact => "closed-form",
            SolvePath::Refined => "closed-form+refined",
        }
    }

    /// Solves `pose` (chain base → chain tip) under the task's options; read the answer
    /// with [`IkTask::solutions`] and [`IkTask::reason`].
    ///
    /// ```
    /// use dqk::ik::{IkOptions, IkTask};
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// let mut task = IkTask::new(&chain, IkOptions::default()).unwrap();
    /// task.solve(&UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [9.0, 0.0, 0.0]));
    /// assert!(task.solutions().is_empty() && task.reason().is_some());
    /// ```
    pub fn solve(&mut self, pose: &UnitDualQuaternion) {
        let options = &self.options;
        let seed = self.seed.unwrap_or([0.0; 6]);
        self.turns.clear();
        if let Some(filter) = &mut self.collision {
            filter.rejected.clear();
        }
        if options.nearest && self.collision.is_none() {
            self.closed =
                self.solver
                    .nearest_in(&self.solver.solve_seeded(pose, &seed), &seed, &[1.0; 6]);
            self.reason = self.closed.unreachable();
            return;
        }
        self.closed = match self.seed {
            Some(seed) => self.solver.solve_seeded(pose, &seed),
            None => self.solver.solve(pose),
        };
        self.reason = self.closed.unreachable();
        if let Some(filter) = &mut self.collision {
            // One verdict per branch (its 2π variants put every link in the same place).
            let mut free = [false; ur_analytic::MAX_SOLUTIONS];
            for (slot, s) in free.iter_mut().zip(self.closed.iter()) {
                *slot = filter.keep(&s.joints);
            }
            let mut index = 0;
            self.closed.retain(|_| {
                let keep = free.get(index).copied().unwrap_or(false);
                index += 1;
                keep
            });
            if options.nearest {
                // The nearest free solution over every 2π variant within the limits.
                self.closed = self.solver.nearest_in(&self.closed, &seed, &[1.0; 6]);
                return;
            }
        }
        if options.all_turns {
            self.turns = self.solver.all_turns(&self.closed);
        }
        if let Some(seed) = self.seed {
            let by_distance = |a: &IkSolution, b: &IkSolution| {
                distance2(&a.joints, &seed).total_cmp(&distance2(&b.joints, &seed))
            };
            if options.all_turns {
                self.turns.sort_by(by_distance);
            } else {
                self.closed.sort_by(by_distance);
            }
        }
    }

    /// The solutions of the last [`IkTask::solve`].
    ///
    /// ```
    /// use dqk::ik::{IkOptions, IkTask};
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// let task = IkTask::new(&chain, IkOptions::default()).unwrap();
    /// assert!(task.solutions().is_empty());
    /// ```
    #[must_use]
    pub fn solutions(&self) -> &[IkSolution] {
        if self.options.all_turns && !self.options.nearest {
            &self.turns
        } else {
            self.closed.as_slice()
        }
    }

    /// Why the last pose has no solution, when it has none.
    ///
    /// ```
    /// use dqk::ik::{IkOptions, IkTask};
    /// let chain = dqk::robot::load("ur5", None, None).unwrap();
    /// let mut task = IkTask::new(&chain, IkOptions::default()).unwrap();
    /// task.solve(&chain.fk(&[0.3; 6]).unwrap());
    /// assert!(task.reason().is_none());
    /// ```
    #[must_use]
    pub fn reason(&self) -> Option<Unreachable> {
        self.reason
    }

    /// Why the answer is empty: the solver's reason, or that every solution collides.
    fn reason_text(&self) -> Option<String> {
        match self.reason {
            Some(reason) => Some(reason.to_string()),
            None if self.solutions().is_empty() && !self.rejected().is_empty() => Some(format!(
                "every solution collides ({} rejected)",
                self.rejected().len()
            )),
            None => None,
        }
    }
}

/// Squared joint distance.
#[inline]
fn distance2(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

pub(crate) fn sign_str(s: Sign) -> &'static str {
    match s {
        Sign::Positive => "+",
        Sign::Negative => "-",
    }
}

/// Appends one number as JSON (shortest round-trip form; `null` for NaN).
#[inline]
fn push_number(out: &mut Vec<u8>, value: f64) -> std::io::Result<()> {
    serde_json::to_writer(&mut *out, &value)?;
    Ok(())
}

/// Appends one solution object. The keys and signs are fixed ASCII, so the object is
/// written directly; only the numbers go through the JSON number formatter.
fn push_solution(out: &mut Vec<u8>, s: &IkSolution) -> std::io::Result<()> {
    out.extend_from_slice(b"{\"joints\":[");
    for (i, v) in s.joints.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        push_number(out, *v)?;
    }
    let b = s.branch;
    write!(
        out,
        "],\"branch\":{{\"shoulder\":\"{}\",\"wrist\":\"{}\",\"elbow\":\"{}\"}},\"residual\":",
        sign_str(b.shoulder),
        sign_str(b.wrist),
        sign_str(b.elbow)
    )?;
    push_number(out, s.residual)?;
    let f = s.singularity;
    write!(
        out,
        ",\"singular\":{{\"wrist\":{},\"shoulder\":{},\"elbow\":{}}}}}",
        f.wrist, f.shoulder, f.elbow
    )
}

impl LineTask for IkTask {
    fn answer_line(&mut self, line: &str) -> Result<(), String> {
        let pose = parse_pose_line(line, self.options.ur_input)?;
        self.solve(&pose);
        Ok(())
    }

    fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        out.extend_from_slice(b"{\"solutions\":[");
        for (i, s) in self.solutions().iter().enumerate() {
            if i > 0 {
                out.push(b',');
            }
            push_solution(out, s)?;
        }
        write!(out, "],\"solver\":\"{}\"", self.solver_name())?;
        if let Some(reason) = self.reason_text() {
            out.extend_from_slice(b",\"reason\":");
            serde_json::to_writer(&mut *out, &reason)?;
        }
        if let Some(filter) = &self.collision {
            filter.write_json(out)?;
        }
        out.push(b'}');
        Ok(())
    }

    fn write_text_header(&self, out: &mut Vec<u8>, with_line: bool) -> std::io::Result<()> {
        writeln!(out, "# ik, solver {} (radians)", self.solver_name())?;
        if with_line {
            write!(out, "{:>8}", "line")?;
        }
        write!(out, "{:>6} {:>3} {:>3} {:>3}", "sol", "sh", "wr", "el")?;
        write_titles(out, &["q1", "q2", "q3", "q4", "q5", "q6"])?;
        writeln!(out, " {:>9}  singular", "residual")
    }

    fn write_text(&self, out: &mut Vec<u8>, line: Option<usize>) -> std::io::Result<()> {
        let solutions = self.solutions();
        if solutions.is_empty() {
            if let Some(n) = line {
                write!(out, "{n:>8}")?;
            }
            let reason = self.reason_text().unwrap_or_default();
            writeln!(out, "{:>6} no solution: {reason}", "-")?;
            return match &self.collision {
                Some(filter) => filter.write_text(out, line),
                None => Ok(()),
            };
        }
        for (i, s) in solutions.iter().enumerate() {
            if let Some(n) = line {
                write!(out, "{n:>8}")?;
            }
            let b = s.branch;
            write!(
                out,
                "{:>6} {:>3} {:>3} {:>3}",
                i + 1,
                sign_str(b.shoulder),
                sign_str(b.wrist),
                sign_str(b.elbow)
            )?;
            write_columns(out, &s.joints)?;
            write!(out, " {:>9.1e} ", s.residual)?;
            let flags = [
                (s.singularity.shoulder, " shoulder"),
                (s.singularity.elbow, " elbow"),
                (s.singularity.wrist, " wrist"),
            ];
            for (set, name) in flags {
                if set {
                    out.extend_from_slice(name.as_bytes());
                }
            }
            writeln!(out)?;
        }
        match &self.collision {
            Some(filter) => filter.write_text(out, line),
            None => Ok(()),
        }
    }
}

/// Inverse kinematics of any chain with the chain crate's generic numerical solver
/// ([`chain::NumericIk`], damped least squares with restarts): one solution per pose, or
/// none with the errors it reached. Used when no closed form applies.
///
/// ```
/// use dqk::ik::{IkOptions, NumericTask};
/// let arm = dqk::robot::load("ur5", None, Some("wrist_2_link")).unwrap(); // 5 joints
/// let target = arm.fk(&[0.1, -1.2, 1.3, -0.4, 0.5]).unwrap();
/// let mut task = NumericTask::new(arm, IkOptions::default()).unwrap();
/// task.solve(&target).unwrap();
/// assert!(task.joints().is_some_and(|q| q.len() == 5));
/// ```
#[derive(Clone, Debug)]
pub struct NumericTask {
    chain: Chain,
    solver: chain::NumericIk,
    ur_input: bool,
    initial: Vec<f64>,
    joints: Vec<f64>,
    report: Option<chain::NumericIkReport>,
    collision: Option<CollisionFilter>,
}

impl NumericTask {
    /// A numerical task for `chain`; `--seed` (one value per joint) is the starting point,
    /// else the zero vector (clamped into the limits by the solver).
    ///
    /// # Errors
    /// A message when the seed has the wrong length, when `--all-turns` is asked (it needs
    /// the closed form), or when the chain has more joints than the solver handles.
    ///
    /// ```
    /// use dqk::ik::{IkOptions, NumericTask};
    /// let arm = dqk::robot::load("ur5", None, Some("wrist_2_link")).unwrap();
    /// let turns = IkOptions { all_turns: true, ..IkOptions::default() };
    /// assert!(NumericTask::new(arm, turns).unwrap_err().contains("--all-turns"));
    /// ```
    pub fn new(chain: Chain, options: IkOptions) -> Result<Self, String> {
        let n = chain.dof();
        if options.all_turns {
            return Err("--all-turns needs the closed-form solver (a UR-type arm)".to_owned());
        }
        if n > chain::NUMERIC_IK_MAX_DOF {
            return Err(format!(
                "the chain has {n} moving joints; the numerical solver handles at most {}",
                chain::NUMERIC_IK_MAX_DOF
            ));
        }
        let initial = match options.seed {
            Some(seed) => {
                expect_len(&seed, n, "--seed")?;
                seed
            }
            None => vec![0.0; n],
        };
        Ok(Self {
            chain,
            solver: chain::NumericIk::default(),
            ur_input: options.ur_input,
            joints: vec![0.0; n],
            initial,
            report: None,
            collision: None,
        })
    }

    /// The same task rejecting a solution that collides (`--collision-free`); the
    /// rejected one is listed with the pair that collided.
    ///
    /// ```
    /// use dqk::ik::{IkOptions, NumericTask};
    /// let arm = dqk::robot::load("ur5", None, Some("wrist_2_link")).unwrap();
    /// let model = dqk::check::ModelSource { robot: "ur5".into(), ..Default::default() }
    ///     .build(&arm).unwrap();
    /// let mut task = NumericTask::new(arm.clone(), IkOptions::default()).unwrap()
    ///     .with_collision_model(model);
    /// task.solve(&arm.fk(&[0.1, -1.2, 1.3, -0.4, 0.5]).unwrap()).unwrap();
    /// assert!(task.joints().is_some());
    /// ```
    #[must_use]
    pub fn with_collision_model(mut self, model: CollisionModel) -> Self {
        self.collision = Some(CollisionFilter::new(model));
        self
    }

    /// Solves `pose` from the starting point.
    ///
    /// # Errors
    /// The chain crate's error (it cannot occur for a task built by [`NumericTask::new`]).
    ///
    /// ```
    /// use dqk::ik::{IkOptions, NumericTask};
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let arm = dqk::robot::load("ur5", None, Some("wrist_2_link")).unwrap();
    /// let mut task = NumericTask::new(arm, IkOptions::default()).unwrap();
    /// task.solve(&UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [9.0, 0.0, 0.0])).unwrap();
    /// assert!(task.joints().is_none());
    /// ```
    pub fn solve(&mut self, pose: &UnitDualQuaternion) -> Result<(), String> {
        self.report = None;
        let mut report = self
            .solver
            .solve(&self.chain, pose, &self.initial, &mut self.joints)
            .map_err(|e| e.to_string())?;
        if let Some(filter) = &mut self.collision {
            filter.rejected.clear();
            if report.converged && !filter.keep(&self.joints) {
                report.converged = false;
            }
        }
        self.report = Some(report);
        Ok(())
    }

    /// The solution of the last [`NumericTask::solve`], when it converged.
    ///
    /// ```
    /// use dqk::ik::{IkOptions, NumericTask};
    /// let arm = dqk::robot::load("ur5", None, Some("wrist_2_link")).unwrap();
    /// assert!(NumericTask::new(arm, IkOptions::default()).unwrap().joints().is_none());
    /// ```
    #[must_use]
    pub fn joints(&self) -> Option<&[f64]> {
        self.report
            .filter(|r| r.converged)
            .map(|_| self.joints.as_slice())
    }

    fn residual(&self) -> f64 {
        self.report
            .map_or(f64::NAN, |r| r.position_error.max(r.rotation_error))
    }

    fn reason(&self) -> String {
        if let Some(filter) = self.collision.as_ref().filter(|f| !f.rejected.is_empty()) {
            return format!(
                "the solution found collides ({} rejected)",
                filter.rejected.len()
            );
        }
        self.report.map_or_else(String::new, |r| {
            format!(
                "the numerical solver did not converge after {} restarts (best position error {:e} m, rotation error {:e} rad)",
                r.restarts, r.position_error, r.rotation_error
            )
        })
    }
}

impl LineTask for NumericTask {
    fn answer_line(&mut self, line: &str) -> Result<(), String> {
        let pose = parse_pose_line(line, self.ur_input)?;
        self.solve(&pose)
    }

    fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        out.extend_from_slice(b"{\"solutions\":[");
        if let Some(joints) = self.joints() {
            out.extend_from_slice(b"{\"joints\":[");
            for (i, v) in joints.iter().enumerate() {
                if i > 0 {
                    out.push(b',');
                }
                push_number(out, *v)?;
            }
            out.extend_from_slice(b"],\"residual\":");
            push_number(out, self.residual())?;
            out.push(b'}');
        }
        out.extend_from_slice(b"],\"solver\":\"numeric\"");
        if self.joints().is_none() {
            out.extend_from_slice(b",\"reason\":");
            serde_json::to_writer(&mut *out, &self.reason())?;
        }
        if let Some(filter) = &self.collision {
            filter.write_json(out)?;
        }
        out.push(b'}');
        Ok(())
    }

    fn write_text_header(&self, out: &mut Vec<u8>, with_line: bool) -> std::io::Result<()> {
        writeln!(out, "# ik, solver numeric (radians / metres)")?;
        if with_line {
            write!(out, "{:>8}", "line")?;
        }
        write!(out, "{:>6}", "sol")?;
        for i in 1..=self.chain.dof() {
            write_titles(out, &[&format!("q{i}")])?;
        }
        writeln!(out, " {:>9}", "residual")
    }

    fn write_text(&self, out: &mut Vec<u8>, line: Option<usize>) -> std::io::Result<()> {
        if let Some(n) = line {
            write!(out, "{n:>8}")?;
        }
        match self.joints() {
            Some(joints) => {
                write!(out, "{:>6}", 1)?;
                write_columns(out, joints)?;
                writeln!(out, " {:>9.1e}", self.residual())
            }
            None => writeln!(out, "{:>6} no solution: {}", "-", self.reason()),
        }?;
        match &self.collision {
            Some(filter) => filter.write_text(out, line),
            None => Ok(()),
        }
    }
}
