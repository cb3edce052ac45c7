//! Subproblem 3 (Paden–Kahan): the rotations that put a point at a given distance from
//! another.

use super::error::{SubproblemError, finite, finite_scalar, off_axis, unit_axis};
use super::solutions::Solutions;
use super::trig_equation::solve_rotated_projection;
use super::vector::{Vec3, dot, norm, rotate, sub};

/// Subproblem 3: the angles `θ` with `‖R(k, θ) p1 − p2‖ = d`, for a unit axis `k` through
/// the origin and a distance `d ≥ 0`.
///
/// Generically two solutions, one when the sphere of radius `d` about `p2` touches the circle
/// `p1` sweeps. When they do not meet, the one least-squares angle is returned: it minimises
/// `|‖R(k, θ) p1 − p2‖ − d|` and is flagged with that residual.
///
/// Squaring turns the equation into subproblem 4:
/// `p2ᵀ R(k, θ) p1 = (‖p1‖² + ‖p2‖² − d²) / 2`.
///
/// # Errors
/// [`SubproblemError::NotFinite`] / [`SubproblemError::NotUnitAxis`] for bad input,
/// [`SubproblemError::NegativeDistance`] for `d < 0`, and
/// [`SubproblemError::PointOnAxis`] when `p1` or `p2` lies on `k` (the distance then does
/// not depend on `θ`).
///
/// ```
/// use subproblem::sp::sp3;
/// // Turn (1, 0, 0) about z until it is √2 away from (0, 1, 0): θ = 0 or θ = π.
/// let s = sp3([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], 2f64.sqrt()).unwrap();
/// assert!(s.is_exact() && s.len() == 2);
/// for &theta in s.iter() {
///     let q = [theta.cos(), theta.sin(), 0.0];
///     let dist = (q[0].powi(2) + (q[1] - 1.0).powi(2)).sqrt();
///     assert!((dist - 2f64.sqrt()).abs() < 1e-14);
/// }
/// ```
pub fn sp3(p1: Vec3, p2: Vec3, k: Vec3, d: f64) -> Result<Solutions<f64, 2>, SubproblemError> {
    finite(p1, "p1")?;
    finite(p2, "p2")?;
    unit_axis(k, "k")?;
    finite_scalar(d, "d")?;
    if d < 0.0 {
        return Err(SubproblemError::NegativeDistance {
            input: "d",
            value: d,
        });
    }
    let size = norm(p1).max(norm(p2)).max(d);
    off_axis(p1, k, size, "p1", "k")?;
    off_axis(p2, k, size, "p2", "k")?;
    let target = 0.5 * (dot(p1, p1) + dot(p2, p2) - d * d);
    let residual = |theta: f64| (norm(sub(rotate(k, theta, p1), p2)) - d).abs();
    Ok(solve_rotated_projection(p2, p1, k, target).into_solutions(residual, size))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sp::test_support::{angle, angle_gap, best_nearby_or_on_grid, point, unit};
    use crate::sp::vector::{cross, perpendicular};
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn generic_instances_have_two_exact_solutions(
            p1 in point(), p2 in point(), k in unit(), theta in angle()
        ) {
            let q = rotate(k, theta, p1);
            let d = norm(sub(q, p2));
            let size = norm(p1).max(norm(p2)).max(d);
            // The distance changes with θ at the generating angle: a simple root.
            let slope = dot(p2, cross(k, q));
            prop_assume!(slope.abs() > 0.01 * size * size);
            let s = sp3(p1, p2, k, d).unwrap();
            prop_assert!(s.is_exact());
            prop_assert_eq!(s.len(), 2);
            for &t in s.iter() {
                prop_assert!((norm(sub(rotate(k, t, p1), p2)) - d).abs() <= 1e-13 * size);
            }
            prop_assert!(s.iter().any(|&t| angle_gap(t, theta) < 1e-9));
        }

        #[test]
        fn an_unreachable_distance_gives_a_true_minimiser(
            p1 in point(), p2 in point(), k in unit(), factor in 0.0..3.0_f64
        ) {
            prop_assume!(norm(perpendicular(p1, k)) > 0.1 && norm(perpendicular(p2, k)) > 0.1);
            let d = factor * (norm(p1) + norm(p2));
            let s = sp3(p1, p2, k, d).unwrap();
            let dist = |t: f64| (norm(sub(rotate(k, t, p1), p2)) - d).abs();
            match s.least_squares_error() {
                None => {
                    for &t in s.iter() {
                        prop_assert!(dist(t) <= 1e-13 * (norm(p1) + norm(p2) + d));
                    }
                }
                Some(error) => {
                    prop_assert_eq!(s.len(), 1);
                    let theta = s.first().unwrap();
                    prop_assert!((dist(theta) - error).abs() < 1e-14);
                    prop_assert!(best_nearby_or_on_grid(dist, theta, 720) >= error - 1e-13);
                }
            }
        }
    }

    #[test]
    fn degenerate_and_invalid_inputs_are_typed() {
        let (x, z) = ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
        assert_eq!(
            sp3(x, [0.0, 0.0, 1.0], z, 1.0).unwrap_err(),
            SubproblemError::PointOnAxis {
                point: "p2",
                axis: "k"
            }
        );
        assert_eq!(
            sp3([0.0; 3], x, z, 1.0).unwrap_err(),
            SubproblemError::PointOnAxis {
                point: "p1",
                axis: "k"
            }
        );
        assert_eq!(
            sp3(x, x, z, -1.0).unwrap_err(),
            SubproblemError::NegativeDistance {
                input: "d",
                value: -1.0
            }
        );
        assert_eq!(
            sp3(x, x, [f64::NAN, 0.0, 1.0], 1.0).unwrap_err(),
            SubproblemError::NotFinite { input: "k" }
        );
    }
}
