//! Subproblem 4 (IK-Geo): the rotations that bring a point to a plane.

use super::error::{SubproblemError, finite, finite_scalar, negligible, off_axis, unit_axis};
use super::solutions::Solutions;
use super::trig_equation::solve_rotated_projection;
use super::vector::{Vec3, dot, norm, perpendicular, rotate};

/// Subproblem 4: the angles `θ` with `hᵀ R(k, θ) p = d` — the rotations of `p` about the unit
/// axis `k` that put it on the plane `{x : hᵀx = d}`.
///
/// Generically two solutions, one when the plane touches the circle `p` sweeps. When the
/// plane misses the circle there is none; then the one least-squares angle is returned,
/// which minimises `|hᵀ R(k, θ) p − d|`, flagged with that residual.
///
/// # Errors
/// [`SubproblemError::NotFinite`] / [`SubproblemError::NotUnitAxis`] for bad input;
/// [`SubproblemError::PointOnAxis`] when `p` lies on `k` and
/// [`SubproblemError::DirectionAlongAxis`] when `h` is zero or along `k` (the projection then
/// does not depend on `θ`).
///
/// ```
/// use subproblem::sp::sp4;
/// // Turn the x-axis about z until its y-coordinate is 0.5.
/// let s = sp4([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0.5).unwrap();
/// assert!(s.is_exact());
/// let mut angles: Vec<f64> = s.iter().copied().collect();
/// angles.sort_by(f64::total_cmp);
/// let pi = std::f64::consts::PI;
/// assert!((angles[0] - pi / 6.0).abs() < 1e-15 && (angles[1] - 5.0 * pi / 6.0).abs() < 1e-15);
/// ```
pub fn sp4(h: Vec3, p: Vec3, k: Vec3, d: f64) -> Result<Solutions<f64, 2>, SubproblemError> {
    finite(h, "h")?;
    finite(p, "p")?;
    unit_axis(k, "k")?;
    finite_scalar(d, "d")?;
    let (h_len, p_len) = (norm(h), norm(p));
    off_axis(p, k, p_len, "p", "k")?;
    if negligible(perpendicular(h, k), h_len) {
        return Err(SubproblemError::DirectionAlongAxis {
            direction: "h",
            axis: "k",
        });
    }
    let residual = |theta: f64| (dot(h, rotate(k, theta, p)) - d).abs();
    Ok(solve_rotated_projection(h, p, k, d).into_solutions(residual, (h_len * p_len).max(d.abs())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sp::test_support::{angle, angle_gap, best_nearby_or_on_grid, point, unit};
    use crate::sp::vector::cross;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn generic_instances_have_two_exact_solutions(
            h in point(), p in point(), k in unit(), theta in angle()
        ) {
            let size = norm(h) * norm(p);
            // A simple root (the plane crosses the circle, not tangent): both roots are simple.
            let slope = dot(h, cross(k, rotate(k, theta, p)));
            prop_assume!(slope.abs() > 0.01 * size);
            let d = dot(h, rotate(k, theta, p));
            let s = sp4(h, p, k, d).unwrap();
            prop_assert!(s.is_exact());
            prop_assert_eq!(s.len(), 2);
            for &t in s.iter() {
                prop_assert!((dot(h, rotate(k, t, p)) - d).abs() <= 1e-13 * size.max(d.abs()));
            }
            prop_assert!(s.iter().any(|&t| angle_gap(t, theta) < 1e-9));
        }

        #[test]
        fn a_missed_plane_gives_a_true_minimiser(
            h in point(), p in point(), k in unit(), beyond in 1e-3..1.0_f64, below in any::<bool>()
        ) {
            prop_assume!(norm(perpendicular(h, k)) > 0.1 && norm(perpendicular(p, k)) > 0.1);
            // The projection ranges over hᵀk kᵀp ± ‖h⊥‖‖p⊥‖; aim outside.
            let reach = norm(perpendicular(h, k)) * norm(perpendicular(p, k));
            let centre = dot(h, k) * dot(k, p);
            let d = if below { centre - reach - beyond } else { centre + reach + beyond };
            let s = sp4(h, p, k, d).unwrap();
            let error = s.least_squares_error().expect("the plane misses the circle");
            prop_assert_eq!(s.len(), 1);
            prop_assert!((error - beyond).abs() < 1e-12);
            let theta = s.first().unwrap();
            let residual = |t: f64| (dot(h, rotate(k, t, p)) - d).abs();
            prop_assert!(best_nearby_or_on_grid(residual, theta, 720) >= error - 1e-14);
        }
    }

    #[test]
    fn a_tangent_plane_gives_one_exact_solution() {
        // y-coordinate of the unit x-axis turned about z reaches 1 only at π/2.
        let s = sp4([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 1.0).unwrap();
        assert!(s.is_exact());
        assert_eq!(s.len(), 1);
        assert!((s.first().unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }

    #[test]
    fn degenerate_and_invalid_inputs_are_typed() {
        let (x, z) = ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
        assert_eq!(
            sp4(x, [0.0, 0.0, 2.0], z, 0.0).unwrap_err(),
            SubproblemError::PointOnAxis {
                point: "p",
                axis: "k"
            }
        );
        assert_eq!(
            sp4([0.0, 0.0, -1.0], x, z, 0.0).unwrap_err(),
            SubproblemError::DirectionAlongAxis {
                direction: "h",
                axis: "k"
            }
        );
        assert_eq!(
            sp4([0.0; 3], x, z, 0.0).unwrap_err(),
            SubproblemError::DirectionAlongAxis {
                direction: "h",
                axis: "k"
            }
        );
        assert_eq!(
            sp4(x, x, z, f64::INFINITY).unwrap_err(),
            SubproblemError::NotFinite { input: "d" }
        );
    }
}
