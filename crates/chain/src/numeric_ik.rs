//! Generic numerical inverse kinematics for any chain: damped least squares with an
//! adaptive (Levenberg–Marquardt) damping, joint limits enforced by projection, and
//! restarts from deterministic pseudo-random seeds.
//!
//! The method is described on [`NumericIk`].

use core::f64::consts::PI;

use dq_core::{UnitDualQuaternion, wrap_angle};
use nalgebra::{Matrix6, Vector6};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use crate::{Chain, ChainError, JointKind};

/// The largest number of moving joints [`NumericIk::solve`] handles (its per-joint scratch
/// lives in fixed-size stack arrays).
///
/// ```
/// assert!(chain::NUMERIC_IK_MAX_DOF >= 7);
/// ```
pub const NUMERIC_IK_MAX_DOF: usize = 32;

/// `λ` never shrinks below this: keeps the 6×6 system positive definite in floating point
/// while being negligible against `J Jᵀ` entries of any real arm (≥ 1e-6).
const MIN_DAMPING: f64 = 1e-14;
/// An attempt whose damping grows past this is stuck in a local minimum (the step is then
/// below 1e-3 of the plain gradient step for any arm with `|J| ≈ 1`); restart.
const MAX_DAMPING: f64 = 1e3;
/// Damping factor after an accepted step (shrink) and after a rejected one (grow). Tuned
/// on the UR5 benchmark of `examples/numeric_ik_rate.rs`: a gentler shrink than the
/// textbook 0.1 takes fewer iterations per solve there and still reaches Gauss–Newton
/// within a few steps.
const DAMPING_SHRINK: f64 = 0.3;
const DAMPING_GROW: f64 = 10.0;
/// Stall test: every `STALL_WINDOW` steps the cost `|e|²` must have fallen below
/// `STALL_RATIO` times its value at the previous check, or the attempt restarts. Near a
/// solution the iteration converges quadratically, so this only ends attempts that creep
/// toward a local minimum (it cut the UR5 benchmark from 24 to 19.5 iterations per solve).
const STALL_WINDOW: usize = 10;
const STALL_RATIO: f64 = 0.5;
/// A failed attempt that ended with `|e|² <` this (errors below ≈ 3 mm / 3 mrad) was close:
/// every other restart then starts near it, displaced in each joint by up to
/// `KICK_FRACTION` of the joint's seed range (≈ 0.13 rad for a ±π joint). Without it, a
/// target within 1e-4 rad of a wrist singularity fails about once in 10⁵ UR5 poses.
const NEAR_COST: f64 = 1e-5;
const KICK_FRACTION: f64 = 0.02;
/// Range of random seeds for a joint without (finite) limits: revolute joints draw from
/// `[−π, π]`, prismatic ones from `[−UNBOUNDED_PRISMATIC_RANGE, +…]` metres.
const UNBOUNDED_PRISMATIC_RANGE: f64 = 1.0;

/// Settings of the generic numerical IK solver, which works on any chain (the fallback
/// when an arm has no closed form). Build with `NumericIk::default()` and override fields
/// as needed; solve with [`NumericIk::solve`].
///
/// **Error.** The pose error of a joint vector `q` with tip pose `x(q)` against the target
/// `x*` is the 6-vector `e = [p* − p(q); ρ]` in the base frame: the position difference
/// and the rotation vector `ρ` (axis × angle, angle in `[0, π]`) of `R* R(q)ᵀ`, taken from
/// the quaternion `q*_r · q_r(q)⁻¹` with its sign chosen so the angle is the short way
/// round. Its derivative is the geometric Jacobian [`Chain::jacobian`] (exactly for the
/// position rows, up to `O(|ρ|)` for the rotation rows), so the iteration converges
/// quadratically near a solution.
///
/// **Step.** With `J` the 6×n geometric Jacobian: for `n ≥ 6` solve `(J Jᵀ + λ I) y = e`
/// and step `Δq = Jᵀ y`; for `n < 6` solve `(Jᵀ J + λ I) Δq = Jᵀ e`. Both are one 6×6
/// Cholesky factorisation on the stack. A step that lowers `|e|²` is accepted and `λ`
/// shrinks (to Gauss–Newton near the solution); otherwise it is rejected and `λ` grows.
/// An attempt that stops making progress restarts from the next seed. Every trial joint
/// vector is clamped into the joint limits before it is evaluated, so no iterate — and no
/// answer — leaves the limits.
///
/// **Success** means the final joint vector (the one written to `out`) has position error
/// `≤ tolerance_position` and rotation error `≤ tolerance_rotation`, checked by a fresh
/// [`Chain::fk`]; otherwise the report says `converged: false` and `out` holds the best
/// joint vector found. Nothing allocates: per-joint scratch is fixed-size stack arrays of
/// [`NUMERIC_IK_MAX_DOF`] entries.
///
/// ```
/// use chain::NumericIk;
/// let ik = NumericIk { seed: 42, max_restarts: 10, ..NumericIk::default() };
/// assert_eq!(ik.tolerance_position, 1e-10);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NumericIk {
    /// Largest accepted distance between the reached and the target tip position (metres
    /// or the chain's length unit). Default `1e-10`.
    pub tolerance_position: f64,
    /// Largest accepted rotation angle between the reached and the target orientation
    /// (radians). Default `1e-10`.
    pub tolerance_rotation: f64,
    /// Iterations (trial steps) per attempt before restarting. Default 50.
    pub max_iterations: usize,
    /// Attempts after the first one (which starts from the caller's `initial` vector),
    /// each from a pseudo-random joint vector within the limits. Default 50.
    pub max_restarts: usize,
    /// Seed of the restart generator (`rand_pcg::Pcg64::seed_from_u64(seed)`, the same
    /// sequence on every platform): same settings, chain, target and initial vector ⇒ the
    /// same answer. Default 0.
    pub seed: u64,
    /// Initial damping `λ` of every attempt (added to the diagonal of the 6×6 system, in
    /// m² ≈ rad² units). Default `1e-3`.
    pub damping: f64,
}

impl Default for NumericIk {
    fn default() -> Self {
        Self {
            tolerance_position: 1e-10,
            tolerance_rotation: 1e-10,
            max_iterations: 50,
            max_restarts: 50,
            seed: 0,
            damping: 1e-3,
        }
    }
}

/// The outcome of [`NumericIk::solve`].
///
/// ```
/// use chain::{Chain, DhConvention, DhJoint, NumericIk};
/// let arm = Chain::from_dh(DhConvention::Standard, &[DhJoint::revolute(0.0, 1.0, 0.0, 0.0)]).unwrap();
/// let target = arm.fk(&[0.3]).unwrap();
/// let mut q = [0.0];
/// let report = NumericIk::default().solve(&arm, &target, &[0.0], &mut q).unwrap();
/// assert!(report.converged && report.restarts == 0);
/// assert!(report.position_error <= 1e-10 && report.rotation_error <= 1e-10);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NumericIkReport {
    /// Whether the joint vector written to `out` meets both tolerances.
    pub converged: bool,
    /// Trial steps taken over all attempts.
    pub iterations: usize,
    /// Restarts used (0 when the attempt from `initial` succeeded).
    pub restarts: usize,
    /// Distance between the tip position of `out` and the target's.
    pub position_error: f64,
    /// Rotation angle (radians, in `[0, π]`) between the tip orientation of `out` and the
    /// target's.
    pub rotation_error: f64,
}

/// Pose error of a reached pose against a target: the 6-vector `[Δp; ρ]` and its two
/// norms.
#[derive(Clone, Copy, Debug)]
struct PoseError {
    e: Vector6<f64>,
    position: f64,
    rotation: f64,
}

impl PoseError {
    #[inline]
    fn between(reached: UnitDualQuaternion, target: &UnitDualQuaternion) -> Self {
        let (pt, pr) = (target.translation(), reached.translation());
        let d = [pt[0] - pr[0], pt[1] - pr[1], pt[2] - pr[2]];
        let mut r = target.real() * reached.real().conjugate();
        if r.w < 0.0 {
            r = -r;
        }
        // log of a unit quaternion cos φ + n sin φ is φ n: half the rotation vector.
        let half = r.log().vector();
        let rho = [2.0 * half[0], 2.0 * half[1], 2.0 * half[2]];
        let e = Vector6::new(d[0], d[1], d[2], rho[0], rho[1], rho[2]);
        Self {
            e,
            position: e.fixed_rows::<3>(0).norm(),
            rotation: e.fixed_rows::<3>(3).norm(),
        }
    }

    #[inline]
    fn cost(&self) -> f64 {
        self.e.norm_squared()
    }
}

/// The per-joint scratch of one solve, on the stack: two joint vectors with their
/// Jacobians, the current iterate and the trial step, swapped by index (not by copy) when a
/// step is accepted.
struct Scratch {
    q: [[f64; NUMERIC_IK_MAX_DOF]; 2],
    jacobian: [[[f64; 6]; NUMERIC_IK_MAX_DOF]; 2],
    current: usize,
}

impl Scratch {
    fn new() -> Self {
        Self {
            q: [[0.0; NUMERIC_IK_MAX_DOF]; 2],
            jacobian: [[[0.0; 6]; NUMERIC_IK_MAX_DOF]; 2],
            current: 0,
        }
    }

    /// The current joint vector.
    #[inline]
    fn current_mut(&mut self) -> &mut [f64; NUMERIC_IK_MAX_DOF] {
        &mut self.q[self.current & 1]
    }

    /// The current joint vector and Jacobian, and the trial ones, in that order.
    #[inline]
    #[allow(clippy::type_complexity)]
    fn split(
        &mut self,
    ) -> (
        (&[f64; NUMERIC_IK_MAX_DOF], &[[f64; 6]; NUMERIC_IK_MAX_DOF]),
        (
            &mut [f64; NUMERIC_IK_MAX_DOF],
            &mut [[f64; 6]; NUMERIC_IK_MAX_DOF],
        ),
    ) {
        let [q0, q1] = &mut self.q;
        let [j0, j1] = &mut self.jacobian;
        if self.current & 1 == 0 {
            ((q0, j0), (q1, j1))
        } else {
            ((q1, j1), (q0, j0))
        }
    }
}

/// A uniform number in `[lower, upper)`, scaled by hand rather than with `random_range`,
/// which refuses an empty range (a joint whose limits are equal, a zero kick).
#[inline]
fn uniform(rng: &mut Pcg64, lower: f64, upper: f64) -> f64 {
    let unit: f64 = rng.random();
    lower + (upper - lower) * unit
}

/// `x` clamped into the joint's limits (unchanged without limits).
#[inline]
fn clamp_to_limits(chain: &Chain, i: usize, x: f64) -> f64 {
    match chain.joints().get(i).and_then(|j| j.limits()) {
        Some(l) => x.clamp(l.lower, l.upper),
        None => x,
    }
}

impl NumericIk {
    /// Solves `chain.fk(q) ≈ target` for `q`, starting from `initial` (clamped into the
    /// limits; non-finite entries replaced by the middle of the joint's range, or 0), then
    /// from up to [`NumericIk::max_restarts`] pseudo-random joint vectors. Writes the answer
    /// into `out`: within the joint limits always; angles of revolute joints without limits
    /// wrapped into `(−π, π]`. Check [`NumericIkReport::converged`]: when it is `false`,
    /// `out` is the best vector found, not a solution.
    ///
    /// # Errors
    /// [`ChainError::JointCount`] if `initial.len()` or `out.len()` differs from
    /// [`Chain::dof`], or (with `expected` = [`NUMERIC_IK_MAX_DOF`]) if the chain has more
    /// moving joints than that.
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint, NumericIk};
    /// use std::f64::consts::FRAC_PI_2;
    /// let ur5 = Chain::from_dh(DhConvention::Standard, &[
    ///     DhJoint::revolute(0.089159, 0.0, FRAC_PI_2, 0.0),
    ///     DhJoint::revolute(0.0, -0.425, 0.0, 0.0),
    ///     DhJoint::revolute(0.0, -0.39225, 0.0, 0.0),
    ///     DhJoint::revolute(0.10915, 0.0, FRAC_PI_2, 0.0),
    ///     DhJoint::revolute(0.09465, 0.0, -FRAC_PI_2, 0.0),
    ///     DhJoint::revolute(0.0823, 0.0, 0.0, 0.0),
    /// ]).unwrap();
    /// let target = ur5.fk(&[0.1, -1.2, 1.3, -0.4, 0.5, 0.6]).unwrap();
    /// let mut q = [0.0; 6];
    /// let report = NumericIk::default().solve(&ur5, &target, &[0.0; 6], &mut q).unwrap();
    /// assert!(report.converged);
    /// assert!(ur5.fk(&q).unwrap().distance(target).within(1e-10, 1e-10));
    /// // A pose 5 m away is out of reach: reported, not faked.
    /// let far = dq_core::UnitDualQuaternion::from_rotation_translation(
    ///     dq_core::Quaternion::IDENTITY, [5.0, 0.0, 0.0]);
    /// let ik = NumericIk { max_restarts: 3, ..NumericIk::default() };
    /// assert!(!ik.solve(&ur5, &far, &[0.0; 6], &mut q).unwrap().converged);
    /// ```
    pub fn solve(
        &self,
        chain: &Chain,
        target: &UnitDualQuaternion,
        initial: &[f64],
        out: &mut [f64],
    ) -> Result<NumericIkReport, ChainError> {
        let n = chain.dof();
        if n > NUMERIC_IK_MAX_DOF {
            return Err(ChainError::JointCount {
                expected: NUMERIC_IK_MAX_DOF,
                found: n,
            });
        }
        for found in [initial.len(), out.len()] {
            if found != n {
                return Err(ChainError::JointCount { expected: n, found });
            }
        }
        let mut scratch = Scratch::new();
        let mut rng = Pcg64::seed_from_u64(self.seed);
        let mut best_cost = f64::INFINITY;
        let mut iterations = 0;
        let mut restarts = 0;
        for attempt in 0..=self.max_restarts {
            restarts = attempt;
            let q = &mut scratch.current_mut()[..n];
            if attempt == 0 {
                for (i, (slot, &x)) in q.iter_mut().zip(initial).enumerate() {
                    *slot = if x.is_finite() {
                        clamp_to_limits(chain, i, x)
                    } else {
                        self.middle_of_range(chain, i)
                    };
                }
            } else if attempt % 2 == 1 && best_cost < NEAR_COST {
                // Close but stuck: typically a target next to a singularity, where the
                // iterates settle onto the singular configuration itself. Restart from a
                // small random displacement of the best vector, off the singularity.
                for (i, (slot, &best)) in q.iter_mut().zip(out.iter()).enumerate() {
                    let (lower, upper) = Self::seed_range(chain, i);
                    let kick = KICK_FRACTION * (upper - lower);
                    *slot = clamp_to_limits(chain, i, best + uniform(&mut rng, -kick, kick));
                }
            } else {
                for (i, slot) in q.iter_mut().enumerate() {
                    *slot = Self::random_in_range(chain, i, &mut rng);
                }
            }
            let (error, used) = self.descend(chain, target, &mut scratch)?;
            iterations += used;
            let cost = error.cost();
            if cost < best_cost || attempt == 0 {
                best_cost = cost;
                out.copy_from_slice(&scratch.current_mut()[..n]);
            }
            if self.meets_tolerance(&error) {
                break;
            }
        }
        for (joint, x) in chain.joints().iter().zip(out.iter_mut()) {
            if joint.kind().is_rotational() && joint.limits().is_none() {
                *x = wrap_angle(*x);
            }
        }
        let error = PoseError::between(chain.fk(out)?, target);
        Ok(NumericIkReport {
            converged: self.meets_tolerance(&error),
            iterations,
            restarts,
            position_error: error.position,
            rotation_error: error.rotation,
        })
    }

    #[inline]
    fn meets_tolerance(&self, error: &PoseError) -> bool {
        error.position <= self.tolerance_position && error.rotation <= self.tolerance_rotation
    }

    /// Finite bounds of joint `i`'s seed range: its limits where finite, else the default
    /// range of its kind.
    fn seed_range(chain: &Chain, i: usize) -> (f64, f64) {
        let Some(joint) = chain.joints().get(i) else {
            return (0.0, 0.0);
        };
        let half = match joint.kind() {
            JointKind::Prismatic => UNBOUNDED_PRISMATIC_RANGE,
            JointKind::Revolute | JointKind::Continuous => PI,
        };
        match joint.limits() {
            // An infinite side is replaced so that the range is `[−half, half]` when that
            // fits, or `2·half` wide next to the finite bound.
            Some(l) => (
                if l.lower.is_finite() {
                    l.lower
                } else {
                    l.upper.min(half) - 2.0 * half
                },
                if l.upper.is_finite() {
                    l.upper
                } else {
                    l.lower.max(-half) + 2.0 * half
                },
            ),
            None => (-half, half),
        }
    }

    fn middle_of_range(&self, chain: &Chain, i: usize) -> f64 {
        let (lower, upper) = Self::seed_range(chain, i);
        clamp_to_limits(chain, i, 0.5 * (lower + upper))
    }

    fn random_in_range(chain: &Chain, i: usize, rng: &mut Pcg64) -> f64 {
        let (lower, upper) = Self::seed_range(chain, i);
        clamp_to_limits(chain, i, uniform(rng, lower, upper))
    }

    /// One Levenberg–Marquardt descent from the current vector of `scratch`; leaves the
    /// last accepted iterate current and returns its error and the number of trial steps.
    fn descend(
        &self,
        chain: &Chain,
        target: &UnitDualQuaternion,
        scratch: &mut Scratch,
    ) -> Result<(PoseError, usize), ChainError> {
        let n = chain.dof();
        let current = scratch.current & 1;
        let reached = chain.jacobian(
            &scratch.q[current][..n],
            &mut scratch.jacobian[current][..n],
        )?;
        let mut error = PoseError::between(reached, target);
        let mut lambda = self.damping.abs().max(MIN_DAMPING);
        let mut used = 0;
        let mut checked_cost = error.cost();
        while used < self.max_iterations && !self.meets_tolerance(&error) {
            if used > 0 && used % STALL_WINDOW == 0 {
                if error.cost() > STALL_RATIO * checked_cost {
                    break;
                }
                checked_cost = error.cost();
            }
            used += 1;
            let ((q, jacobian), (trial, trial_jacobian)) = scratch.split();
            let Some(step) = Self::damped_step(&jacobian[..n], &error.e, lambda) else {
                lambda *= DAMPING_GROW;
                if lambda > MAX_DAMPING {
                    break;
                }
                continue;
            };
            for (i, ((t, &qi), &dq)) in trial[..n]
                .iter_mut()
                .zip(&q[..n])
                .zip(&step[..n])
                .enumerate()
            {
                *t = clamp_to_limits(chain, i, qi + dq);
            }
            let reached = chain.jacobian(&trial[..n], &mut trial_jacobian[..n])?;
            let trial_error = PoseError::between(reached, target);
            if trial_error.cost() < error.cost() {
                error = trial_error;
                scratch.current ^= 1;
                lambda = (lambda * DAMPING_SHRINK).max(MIN_DAMPING);
            } else {
                lambda *= DAMPING_GROW;
                if lambda > MAX_DAMPING {
                    break;
                }
            }
        }
        Ok((error, used))
    }

    /// The damped least-squares step for the columns `jacobian` and error `e`, into a
    /// fixed-size array (only the first `jacobian.len()` entries are meaningful); `None` if
    /// the 6×6 system is not numerically positive definite.
    #[inline]
    fn damped_step(
        jacobian: &[[f64; 6]],
        e: &Vector6<f64>,
        lambda: f64,
    ) -> Option<[f64; NUMERIC_IK_MAX_DOF]> {
        let mut step = [0.0; NUMERIC_IK_MAX_DOF];
        let n = jacobian.len();
        if n >= 6 {
            // (J Jᵀ + λ I) y = e, Δq = Jᵀ y.
            let mut a = Matrix6::from_diagonal_element(lambda);
            for c in jacobian {
                let c = Vector6::from_column_slice(c);
                a += c * c.transpose();
            }
            let y = a.cholesky()?.solve(e);
            for (s, c) in step.iter_mut().zip(jacobian) {
                *s = Vector6::from_column_slice(c).dot(&y);
            }
        } else {
            // (Jᵀ J + λ I) Δq = Jᵀ e, padded to 6×6 with the identity.
            let mut a = Matrix6::identity();
            let mut b = Vector6::zeros();
            for (i, ci) in jacobian.iter().enumerate() {
                let ci = Vector6::from_column_slice(ci);
                b[i] = ci.dot(e);
                for (k, ck) in jacobian.iter().enumerate() {
                    a[(i, k)] = ci.dot(&Vector6::from_column_slice(ck));
                }
                a[(i, i)] += lambda;
            }
            let x = a.cholesky()?.solve(&b);
            for (s, xi) in step.iter_mut().zip(x.iter()).take(n) {
                *s = *xi;
            }
        }
        step.iter().all(|s| s.is_finite()).then_some(step)
    }
}
