//! Subproblem 6 (IK-Geo): two angles from two scalar conditions, each the sum of two rotated
//! projections.

use super::ellipse_intersection::{AngleEllipse, intersect};
use super::error::{SubproblemError, finite, finite_scalar, unit_axis};
use super::solutions::{EXACT_TOLERANCE, Solutions};
use super::vector::{Vec3, cross, dot, norm, perpendicular, rotate_cos_sin};

/// Subproblem 6: the angle pairs `[θ1, θ2]` with
///
/// ```text
/// h1ᵀ R(k1, θ1) p1 + h2ᵀ R(k2, θ2) p2 = d1
/// h3ᵀ R(k3, θ1) p3 + h4ᵀ R(k4, θ2) p4 = d2
/// ```
///
/// for unit axes `k1 … k4` (`h = [h1, h2, h3, h4]`, likewise `k` and `p`; IK-Geo's order).
///
/// At most four solutions, all exact; none (an empty list: this subproblem has no
/// least-squares form) when the conditions cannot hold together. Each projection is linear in
/// `cos θ` and `sin θ`, so `θ1` traces an ellipse in the plane of the two left sides and `θ2`
/// another; the solutions are their crossings (a quartic). Every candidate is checked on the
/// equations themselves and kept when both residuals are at most [`EXACT_TOLERANCE`] times
/// the instance's size, the larger of `‖h1‖‖p1‖ + ‖h2‖‖p2‖ + |d1|` and
/// `‖h3‖‖p3‖ + ‖h4‖‖p4‖ + |d2|`.
///
/// # Errors
/// [`SubproblemError::NotFinite`] / [`SubproblemError::NotUnitAxis`] for bad input, and
/// [`SubproblemError::Degenerate`] when an angle does not appear in the equations (every
/// projection of it is constant) or the equations leave a continuum of solutions.
///
/// ```
/// use subproblem::sp::sp6;
/// use subproblem::sp::vector::{dot, rotate};
/// let h = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.6, 0.0, 0.8]];
/// let k = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.6, 0.8]];
/// let p = [[0.1, 0.5, 0.2], [0.3, 0.1, 0.4], [0.7, 0.2, 0.1], [0.2, 0.4, 0.3]];
/// let side = |i: usize, theta: f64| dot(h[i], rotate(k[i], theta, p[i]));
/// let (d1, d2) = (side(0, 0.3) + side(1, -1.2), side(2, 0.3) + side(3, -1.2));
/// let s = sp6(h, k, p, d1, d2).unwrap();
/// assert!(s.iter().any(|t| (t[0] - 0.3).abs() < 1e-9 && (t[1] + 1.2).abs() < 1e-9));
/// for &[t1, t2] in s.iter() {
///     assert!((side(0, t1) + side(1, t2) - d1).abs() < 1e-13);
///     assert!((side(2, t1) + side(3, t2) - d2).abs() < 1e-13);
/// }
/// ```
pub fn sp6(
    h: [Vec3; 4],
    k: [Vec3; 4],
    p: [Vec3; 4],
    d1: f64,
    d2: f64,
) -> Result<Solutions<[f64; 2], 4>, SubproblemError> {
    const H: [&str; 4] = ["h1", "h2", "h3", "h4"];
    const K: [&str; 4] = ["k1", "k2", "k3", "k4"];
    const P: [&str; 4] = ["p1", "p2", "p3", "p4"];
    for i in 0..4 {
        finite(h[i], H[i])?;
        unit_axis(k[i], K[i])?;
        finite(p[i], P[i])?;
    }
    finite_scalar(d1, "d1")?;
    finite_scalar(d2, "d2")?;
    // hᵀR(k,θ)p = hᵀk kᵀp + [hᵀp⊥, hᵀ(k × p)] · [cos θ, sin θ].
    let constant = |i: usize| dot(h[i], k[i]) * dot(k[i], p[i]);
    let row = |i: usize| {
        [
            dot(h[i], perpendicular(p[i], k[i])),
            dot(h[i], cross(k[i], p[i])),
        ]
    };
    let reach = |i: usize| norm(h[i]) * norm(p[i]);
    let size = (reach(0) + reach(1) + d1.abs()).max(reach(2) + reach(3) + d2.abs());
    let first = AngleEllipse {
        centre: [0.0, 0.0],
        m: [row(0), row(2)],
    };
    let [r1, r3] = [row(1), row(3)];
    let second = AngleEllipse {
        centre: [
            d1 - constant(0) - constant(1),
            d2 - constant(2) - constant(3),
        ],
        m: [[-r1[0], -r1[1]], [-r3[0], -r3[1]]],
    };
    let side = |i: usize, [c, s]: [f64; 2]| dot(h[i], rotate_cos_sin(k[i], c, s, p[i]));
    let mut s = Solutions::new();
    for crossing in intersect(&first, &second, size)?.iter() {
        let [u1, u2] = crossing.units;
        let e1 = side(0, u1) + side(1, u2) - d1;
        let e2 = side(2, u1) + side(3, u2) - d2;
        if e1.abs().max(e2.abs()) <= EXACT_TOLERANCE * size {
            s.push(crossing.angles);
        }
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sp::sp4;
    use crate::sp::test_support::{
        Instances, assert_exact_with_generating, count_roots_on_two_branches,
        first_angles_closer_than,
    };
    use crate::sp::vector::{rotate, scale};

    struct Instance {
        h: [Vec3; 4],
        k: [Vec3; 4],
        p: [Vec3; 4],
        d: [f64; 2],
        theta: [f64; 2],
        size: f64,
    }

    impl Instance {
        fn side(&self, i: usize, theta: f64) -> f64 {
            dot(self.h[i], rotate(self.k[i], theta, self.p[i]))
        }

        fn residual(&self, t: [f64; 2]) -> f64 {
            let e1 = self.side(0, t[0]) + self.side(1, t[1]) - self.d[0];
            let e2 = self.side(2, t[0]) + self.side(3, t[1]) - self.d[1];
            e1.abs().max(e2.abs())
        }

        fn slope(&self, i: usize, theta: f64) -> f64 {
            dot(
                self.h[i],
                cross(self.k[i], rotate(self.k[i], theta, self.p[i])),
            )
        }

        /// The Jacobian at the generating angles is far from singular.
        fn generic(&self) -> bool {
            let [t1, t2] = self.theta;
            let det = self.slope(0, t1) * self.slope(3, t2) - self.slope(1, t2) * self.slope(2, t1);
            det.abs() > 1e-2 * self.size * self.size
        }

        fn solve(&self) -> Solutions<[f64; 2], 4> {
            sp6(self.h, self.k, self.p, self.d[0], self.d[1]).unwrap()
        }

        fn check(&self, s: &Solutions<[f64; 2], 4>, angle_tolerance: f64) {
            let residual = |t| self.residual(t);
            assert_exact_with_generating(s, residual, self.size, self.theta, angle_tolerance);
        }
    }

    fn instance(instances: &mut Instances, h: [Vec3; 4], k: [Vec3; 4], p: [Vec3; 4]) -> Instance {
        instance_at(h, k, p, [instances.angle(), instances.angle()])
    }

    fn instance_at(h: [Vec3; 4], k: [Vec3; 4], p: [Vec3; 4], theta: [f64; 2]) -> Instance {
        let mut i = Instance {
            h,
            k,
            p,
            d: [0.0; 2],
            theta,
            size: 0.0,
        };
        i.d = [
            i.side(0, theta[0]) + i.side(1, theta[1]),
            i.side(2, theta[0]) + i.side(3, theta[1]),
        ];
        let reach = |j: usize| norm(h[j]) * norm(p[j]);
        i.size = (reach(0) + reach(1) + i.d[0].abs()).max(reach(2) + reach(3) + i.d[1].abs());
        i
    }

    #[test]
    fn random_instances_give_the_generating_angles_and_only_exact_solutions() {
        let mut instances = Instances::new(6);
        let mut generic = 0;
        for _ in 0..20_000 {
            let h = [0; 4].map(|_| instances.point());
            let k = [0; 4].map(|_| instances.unit());
            let p = [0; 4].map(|_| instances.point());
            let i = instance(&mut instances, h, k, p);
            if !i.generic() {
                continue;
            }
            generic += 1;
            i.check(&i.solve(), 1e-8);
        }
        assert!(generic > 10_000, "only {generic} generic instances");
    }

    /// The solutions are all there: their count equals an independent count of sign changes
    /// along a grid of `θ1` (`θ2` from the first equation by subproblem 4), on instances
    /// whose solutions are more than a few grid steps apart.
    #[test]
    fn no_solution_is_missed() {
        let mut instances = Instances::new(11);
        let n = 4_000;
        let mut compared = 0;
        while compared < 1_000 {
            let h = [0; 4].map(|_| instances.point());
            let k = [0; 4].map(|_| instances.unit());
            let p = [0; 4].map(|_| instances.point());
            let i = instance(&mut instances, h, k, p);
            let Ok(s) = sp6(h, k, p, i.d[0], i.d[1]) else {
                continue;
            };
            let step = std::f64::consts::TAU / n as f64;
            if first_angles_closer_than(&s, 4.0 * step) {
                continue;
            }
            let branches = |t1: f64| match sp4(h[1], p[1], k[1], i.d[0] - i.side(0, t1)) {
                Ok(r) if r.is_exact() && r.len() == 2 => {
                    let g = |t2: f64| Some(i.side(2, t1) + i.side(3, t2) - i.d[1]);
                    [g(r.as_slice()[0]), g(r.as_slice()[1])]
                }
                _ => [None, None],
            };
            compared += 1;
            assert_eq!(
                count_roots_on_two_branches(n, branches),
                s.len(),
                "{:?}",
                s.as_slice()
            );
        }
    }

    /// Both angles' ellipses flat (the two equations weigh the same projections): the system
    /// separates into one equation per angle, two roots each, four pairs.
    #[test]
    fn separable_instances_have_four_solutions() {
        let mut instances = Instances::new(9);
        let mut checked = 0;
        while checked < 2_000 {
            let (h1, h2) = (instances.point(), instances.point());
            let (k1, k2) = (instances.unit(), instances.unit());
            let (p1, p2) = (instances.point(), instances.point());
            let h = [h1, h2, scale(2.0, h1), h2];
            let k = [k1, k2, k1, k2];
            let p = [p1, p2, p1, scale(-1.0, p2)];
            let i = instance(&mut instances, h, k, p);
            if !i.generic() {
                continue;
            }
            checked += 1;
            let s = i.solve();
            i.check(&s, 1e-8);
            assert_eq!(s.len(), 4);
        }
    }

    /// Ellipses that touch: `θ2` chosen where `θ2`'s ellipse runs parallel to `θ1`'s at the
    /// common point, so the solution is a double root of the quartic, which rounding may turn
    /// into a near miss. It must still be found (to the √ε a double root is determined to).
    #[test]
    fn touching_ellipses_keep_the_tangent_solution() {
        let mut instances = Instances::new(10);
        let mut checked = 0;
        while checked < 2_000 {
            let h = [0; 4].map(|_| instances.point());
            let k = [0; 4].map(|_| instances.unit());
            let p = [0; 4].map(|_| instances.point());
            let row = |i: usize| {
                [
                    dot(h[i], perpendicular(p[i], k[i])),
                    dot(h[i], cross(k[i], p[i])),
                ]
            };
            let (a, b) = ([row(0), row(2)], [row(1), row(3)]);
            let det_b = b[0][0] * b[1][1] - b[0][1] * b[1][0];
            let det_a = a[0][0] * a[1][1] - a[0][1] * a[1][0];
            let size = (0..4).map(|i| norm(h[i]) * norm(p[i])).fold(0.0, f64::max);
            if det_b.abs() < 0.1 * size * size || det_a.abs() < 0.1 * size * size {
                continue;
            }
            let theta1 = instances.angle();
            let t = [-theta1.sin(), theta1.cos()];
            let at = [
                a[0][0] * t[0] + a[0][1] * t[1],
                a[1][0] * t[0] + a[1][1] * t[1],
            ];
            // w = B⁻¹ A u'(θ1); u'(θ2) = (−sin θ2, cos θ2) ∥ w.
            let w = [
                (b[1][1] * at[0] - b[0][1] * at[1]) / det_b,
                (-b[1][0] * at[0] + b[0][0] * at[1]) / det_b,
            ];
            let theta2 = (-w[0]).atan2(w[1]);
            let i = instance_at(h, k, p, [theta1, theta2]);
            checked += 1;
            // A double root is determined to √ε only.
            i.check(&i.solve(), 1e-6);
        }
    }

    #[test]
    fn degenerate_and_invalid_inputs_are_typed() {
        let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        // θ1 appears in neither equation: p1 and p3 lie on their axes.
        assert!(matches!(
            sp6([x, x, y, y], [z, z, z, x], [z, x, z, y], 0.1, 0.2),
            Err(SubproblemError::Degenerate { .. })
        ));
        assert_eq!(
            sp6([x; 4], [z, z, scale(2.0, z), z], [x; 4], 0.0, 0.0).unwrap_err(),
            SubproblemError::NotUnitAxis {
                axis: "k3",
                length: 2.0
            }
        );
        assert_eq!(
            sp6([x; 4], [z; 4], [x; 4], 0.0, f64::NAN).unwrap_err(),
            SubproblemError::NotFinite { input: "d2" }
        );
    }
}
