//! The inverse-kinematics solver of a robot, chosen once when the robot is built.

use chain::{Chain, NumericIk};
use ur_analytic::{SolveMode, UrSolver};

/// The solver that answers a robot's inverse kinematics, with the reason it was chosen
/// (what `dqk info` prints).
///
/// ```
/// let arm = dqk::Robot::new("ur5").unwrap();
/// assert!(matches!(arm.solver(), dqk::IkSolver::Ur(_)));
/// assert_eq!(arm.solver().name(), "closed-form");
/// let wrist = dqk::Robot::builder("ur5").tip("wrist_2_link").build().unwrap();
/// assert!(matches!(wrist.solver(), dqk::IkSolver::Numeric(_)));
/// ```
#[derive(Clone, Debug)]
#[non_exhaustive]
pub enum IkSolver {
    /// The UR closed form (every branch, exact or refined on a calibrated chain): a UR-type
    /// arm of six free joints. Boxed: the solver carries its calibrated chain and is far
    /// larger than the other variants.
    Ur(Box<UrSolver>),
    /// Damped least squares with restarts: any other serial arm, one solution per request.
    Numeric(NumericIk),
    // The generic analytic solver (crate `subproblem`) becomes a variant here: its test in
    // `choose` (before the numerical fallback) and an arm in every `match` on `IkSolver`
    // (the compiler lists them).
}

impl IkSolver {
    /// The solver's name as the CLI's `"solver"` field gives it: `closed-form`,
    /// `closed-form+refined` or `numeric`.
    ///
    /// ```
    /// let arm = dqk::Robot::new("ur3e").unwrap();
    /// assert_eq!(arm.solver().name(), "closed-form");
    /// ```
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            IkSolver::Ur(solver) => match solver.mode() {
                SolveMode::Exact => "closed-form",
                SolveMode::Refined => "closed-form+refined",
            },
            IkSolver::Numeric(_) => "numeric",
        }
    }
}

/// Chooses the solver of `chain` and says why: the closed form when the chain is a UR-type
/// arm, else the numerical solver with the condition that ruled the closed form out.
pub(crate) fn choose(chain: &Chain) -> (IkSolver, String) {
    match UrSolver::from_chain(chain) {
        Ok(solver) => {
            let why = match solver.mode() {
                SolveMode::Exact => {
                    "UR-type arm (joints 2-4 parallel, 1 ⟂ 2, 5 ⟂ 4, 6 ⟂ 5, axes 1-2, 4-5, 5-6 intersecting) whose forward kinematics equals the ideal geometry: the closed form is exact"
                }
                SolveMode::Refined => {
                    "UR-type arm within the recognition tolerance (10 mrad, 10 mm) whose forward kinematics differs from the nearest ideal geometry by more than 1e-12: closed-form answers refined by Newton steps on the true chain"
                }
            };
            (IkSolver::Ur(Box::new(solver)), why.to_owned())
        }
        Err(e) => (
            IkSolver::Numeric(NumericIk::default()),
            format!(
                "no closed form: {e}; the generic numerical solver (damped least squares with restarts, one solution per pose) answers"
            ),
        ),
    }
}
