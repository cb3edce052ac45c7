//! Recognising a UR-type arm in any chain: the joint-axis lines at the chain's zero, the
//! UR structure conditions, the nearest ideal geometry and the constant frames around it.

use chain::{Chain, JointLimits};
use dq_core::{Quaternion, UnitDualQuaternion};

use crate::solver::{JointMap, fk6};
use crate::{UrError, UrGeometry, UrSolver};

/// How far a chain may deviate from the ideal UR structure and still be solved (by the
/// closed form of the nearest ideal geometry plus refinement on the true chain), and below
/// which deviation of forward kinematics the ideal geometry counts as exact.
///
/// ```
/// use ur_analytic::RecognitionTolerance;
/// let t = RecognitionTolerance::default();
/// assert_eq!((t.angle, t.distance, t.exact), (0.01, 0.01, 1e-12));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecognitionTolerance {
    /// Largest deviation from parallel or perpendicular joint axes, in radians.
    pub angle: f64,
    /// Largest distance between axes that must intersect, and largest FK deviation of the
    /// ideal model, in metres.
    pub distance: f64,
    /// FK deviation (metres / radians) up to which the ideal geometry is taken as exact.
    pub exact: f64,
}

impl Default for RecognitionTolerance {
    /// 10 mrad and 10 mm: ten times what a UR calibration moves; exact below 1e-12.
    fn default() -> Self {
        Self {
            angle: 0.01,
            distance: 0.01,
            exact: 1e-12,
        }
    }
}

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add_scaled(a: V3, s: f64, b: V3) -> V3 {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}
fn unit(a: V3) -> V3 {
    let n = norm(a);
    [a[0] / n, a[1] / n, a[2] / n]
}

/// A joint axis as a line in the base frame at the chain's zero configuration.
#[derive(Clone, Copy)]
struct Line {
    point: V3,
    dir: V3,
}

impl Line {
    /// The points of `self` and `other` closest to each other, and their distance.
    fn closest(&self, other: &Line) -> (V3, V3, f64) {
        let w = sub(self.point, other.point);
        let b = dot(self.dir, other.dir);
        let (d, e) = (dot(self.dir, w), dot(other.dir, w));
        let den = 1.0 - b * b;
        let (s, t) = if den < 1e-24 {
            (0.0, e)
        } else {
            ((b * e - d) / den, (e - b * d) / den)
        };
        let p = add_scaled(self.point, s, self.dir);
        let q = add_scaled(other.point, t, other.dir);
        (p, q, norm(sub(p, q)))
    }

    /// Where the line crosses the plane through `origin` with unit normal `normal`.
    fn meet_plane(&self, origin: V3, normal: V3) -> V3 {
        let t = -dot(sub(self.point, origin), normal) / dot(self.dir, normal);
        add_scaled(self.point, t, self.dir)
    }
}

/// The rigid transform with axes `x`, `z` (orthonormal) and origin `o`.
fn frame(x: V3, z: V3, o: V3) -> UnitDualQuaternion {
    let y = cross(z, x);
    let rows = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]];
    let q = Quaternion::from_rotation_matrix(rows);
    UnitDualQuaternion::from_rotation_translation(q, o)
}

/// Signed angle from `a` to `b` about `axis` (all unit, `a`, `b` ⟂ `axis`).
fn angle_about(a: V3, b: V3, axis: V3) -> f64 {
    dot(cross(a, b), axis).atan2(dot(a, b))
}

struct Checker {
    tolerance: RecognitionTolerance,
}

impl Checker {
    fn angle(&self, condition: &str, size: f64) -> Result<(), UrError> {
        self.check(condition, size, self.tolerance.angle)
    }
    fn distance(&self, condition: &str, size: f64) -> Result<(), UrError> {
        self.check(condition, size, self.tolerance.distance)
    }
    fn check(&self, condition: &str, size: f64, tolerance: f64) -> Result<(), UrError> {
        if size <= tolerance {
            Ok(())
        } else {
            Err(UrError::NotUrShaped {
                condition: condition.to_string(),
                size,
                tolerance,
            })
        }
    }
}

/// Deterministic joint vectors spread over the workspace for the FK comparison.
fn probe_configurations() -> impl Iterator<Item = [f64; 6]> {
    (0..12).map(|k| {
        let k = f64::from(k);
        core::array::from_fn(|i| ((i as f64 + 1.0) * 1.7 + k * 2.3).sin() * 3.0)
    })
}

impl UrSolver {
    /// Recognises a UR-type arm in any chain (from URDF or DH) with the default
    /// [`RecognitionTolerance`] and builds a solver in the chain's own frames and joint
    /// conventions.
    ///
    /// # Errors
    /// [`UrError::WrongJoints`] unless the chain has six rotational joints;
    /// [`UrError::NotUrShaped`] naming the first structural condition that fails and by how
    /// much.
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// use ur_analytic::{SolveMode, UrGeometry, UrSolver};
    /// let h = std::f64::consts::FRAC_PI_2;
    /// let g = UrGeometry::UR5;
    /// let rows = [
    ///     DhJoint::revolute(g.d1, 0.0, h, 0.0),
    ///     DhJoint::revolute(0.0, g.a2, 0.0, 0.0),
    ///     DhJoint::revolute(0.0, g.a3, 0.0, 0.0),
    ///     DhJoint::revolute(g.d4, 0.0, h, 0.0),
    ///     DhJoint::revolute(g.d5, 0.0, -h, 0.0),
    ///     DhJoint::revolute(g.d6, 0.0, 0.0, 0.0),
    /// ];
    /// let chain = Chain::from_dh(DhConvention::Standard, &rows).unwrap();
    /// let solver = UrSolver::from_chain(&chain).unwrap();
    /// assert_eq!(solver.mode(), SolveMode::Exact);
    /// let found = solver.geometry();
    /// assert!((found.a2 - g.a2).abs() < 1e-12 && (found.d6 - g.d6).abs() < 1e-12);
    /// ```
    pub fn from_chain(chain: &Chain) -> Result<Self, UrError> {
        Self::from_chain_with_tolerance(chain, RecognitionTolerance::default())
    }

    /// [`UrSolver::from_chain`] with explicit tolerances.
    ///
    /// # Errors
    /// As [`UrSolver::from_chain`].
    ///
    /// ```
    /// use chain::{Chain, DhConvention, DhJoint};
    /// use ur_analytic::{RecognitionTolerance, UrError, UrSolver};
    /// // Six parallel joints: not a UR arm.
    /// let rows = [DhJoint::revolute(0.0, 0.3, 0.0, 0.0); 6];
    /// let chain = Chain::from_dh(DhConvention::Standard, &rows).unwrap();
    /// let err = UrSolver::from_chain_with_tolerance(&chain, RecognitionTolerance::default());
    /// assert!(matches!(err, Err(UrError::NotUrShaped { .. })));
    /// ```
    pub fn from_chain_with_tolerance(
        chain: &Chain,
        tolerance: RecognitionTolerance,
    ) -> Result<Self, UrError> {
        let joints = chain.joints();
        if joints.len() != 6 {
            return Err(UrError::WrongJoints(format!(
                "the chain {} → {} has {} moving joints, a UR arm has 6",
                chain.base_link(),
                chain.tip_link(),
                joints.len()
            )));
        }
        if let Some(j) = joints.iter().find(|j| !j.kind().is_rotational()) {
            return Err(UrError::WrongJoints(format!(
                "joint {} is prismatic; a UR arm has six revolute joints",
                j.name()
            )));
        }
        let names: Vec<&str> = joints.iter().map(|j| j.name()).collect();

        // Joint frames and axis lines at q = 0.
        let mut frame_i = UnitDualQuaternion::IDENTITY;
        let mut lines = [Line {
            point: [0.0; 3],
            dir: [0.0; 3],
        }; 6];
        for (line, joint) in lines.iter_mut().zip(joints) {
            frame_i *= joint.origin();
            *line = Line {
                point: frame_i.translation(),
                dir: unit(frame_i.transform_vector(joint.axis())),
            };
        }
        let tip = frame_i * chain.tip_offset();

        let check = Checker { tolerance };
        let [l1, l2, l3, l4, l5, l6] = lines;
        let between = |a: usize, b: usize| format!("joints {} and {}", names[a], names[b]);
        check.angle(
            &format!("{} perpendicular", between(0, 1)),
            dot(l1.dir, l2.dir).abs().asin(),
        )?;
        // The planar joints 2–4 must be parallel; an anti-parallel axis turns the other way.
        let z1 = l2.dir;
        let mut sign = [1.0; 6];
        for (k, line) in [(2usize, l3), (3, l4)] {
            check.angle(
                &format!("{} parallel", between(1, k)),
                norm(cross(z1, line.dir)).asin(),
            )?;
            sign[k] = dot(z1, line.dir).signum();
        }
        check.angle(
            &format!("{} perpendicular", between(3, 4)),
            dot(z1, l5.dir).abs().asin(),
        )?;
        check.angle(
            &format!("{} perpendicular", between(4, 5)),
            dot(l5.dir, l6.dir).abs().asin(),
        )?;
        let (_, o1, gap12) = l1.closest(&l2);
        check.distance(&format!("{} intersecting", between(0, 1)), gap12)?;
        let l4_ideal = Line {
            point: l4.point,
            dir: z1,
        };
        let (_, o4, gap45) = l4_ideal.closest(&l5);
        check.distance(&format!("{} intersecting", between(3, 4)), gap45)?;
        let (_, o5, gap56) = l5.closest(&l6);
        check.distance(&format!("{} intersecting", between(4, 5)), gap56)?;

        // DH frames of the nearest ideal geometry (UR convention: a2, a3 < 0).
        let z0 = l1.dir;
        let o0 = add_scaled(l1.point, -dot(l1.point, z0), z0);
        let x1 = unit(cross(z0, z1));
        let d1 = dot(sub(o1, o0), z0);
        let o2 = l3.meet_plane(o1, z1);
        let o3 = l4.meet_plane(o1, z1);
        let (v2, v3) = (sub(o2, o1), sub(o3, o2));
        let (a2, a3) = (-norm(v2), -norm(v3));
        if a2 == 0.0 || a3 == 0.0 {
            return Err(UrError::NotUrShaped {
                condition: format!(
                    "{} apart (the upper arm or forearm has zero length)",
                    between(1, 2)
                ),
                size: a2.abs().min(a3.abs()),
                tolerance: 0.0,
            });
        }
        let x2 = unit([-v2[0], -v2[1], -v2[2]]);
        let x3 = unit([-v3[0], -v3[1], -v3[2]]);
        let z4 = unit(add_scaled(l5.dir, -dot(l5.dir, z1), z1));
        let d4 = dot(sub(o4, o1), z1);
        let x4 = unit(cross(z1, z4));
        let z5 = unit(add_scaled(l6.dir, -dot(l6.dir, z4), z4));
        let d5 = dot(sub(o5, add_scaled(o3, d4, z1)), z4);
        let x5 = unit(cross(z5, z4));
        let o5_ideal = add_scaled(add_scaled(o3, d4, z1), d5, z4);
        let d6 = dot(sub(tip.translation(), o5_ideal), z5);

        let offset = [
            0.0,
            angle_about(x1, x2, z1),
            angle_about(x2, x3, z1),
            angle_about(x3, x4, z1),
            angle_about(x4, x5, z4),
            0.0,
        ];
        let base_to_dh = frame(x1, z0, o0);
        let frame6 = frame(x5, z5, add_scaled(o5_ideal, d6, z5));
        let dh_to_tip = frame6.inverse() * tip;
        let geometry = UrGeometry {
            d1,
            a2,
            a3,
            d4,
            d5,
            d6,
        };
        let map = JointMap { sign, offset };
        let limits: [JointLimits; 6] = core::array::from_fn(|i| {
            joints[i].limits().unwrap_or(JointLimits {
                lower: f64::NEG_INFINITY,
                upper: f64::INFINITY,
            })
        });

        let ideal = UrSolver::from_parts(geometry, base_to_dh, dh_to_tip, map, limits, None)?;
        let deviation = probe_configurations()
            .map(|q| crate::residual::residual(&ideal.fk(&q), &fk6(chain, &q)))
            .fold(0.0, f64::max);
        check.distance(
            "the ideal UR model reproducing the chain's forward kinematics",
            deviation,
        )?;
        if deviation <= tolerance.exact {
            Ok(ideal)
        } else {
            UrSolver::from_parts(
                geometry,
                base_to_dh,
                dh_to_tip,
                map,
                limits,
                Some(chain.clone()),
            )
        }
    }
}
