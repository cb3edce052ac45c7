//! The real roots of a polynomial of degree at most four, which subproblems 5 and 6 reduce to.
//!
//! Hand-written because nothing in the workspace's dependencies finds polynomial roots, and
//! the usual routes are weak exactly where the subproblems need strength: the closed-form
//! (Ferrari) solution cancels catastrophically for some coefficient patterns, and the
//! eigenvalues of the companion matrix turn a double root into a complex pair whose imaginary
//! parts are of the order of √ε, so a tangent solution is lost or needs an arbitrary
//! threshold. Here the real line is cut at the real roots of the derivative (found the same
//! way, down to a linear polynomial): the polynomial is monotone between them, so each sign
//! change brackets exactly one root, which a safeguarded Newton iteration converges to at full
//! precision. A critical point where the polynomial vanishes to rounding is a double (or
//! higher) root and is reported once. No allocation, no complex arithmetic.
//!
//! ```
//! use subproblem::sp::polynomial::real_roots;
//! // x⁴ − 5x² + 4 = (x² − 1)(x² − 4)
//! let roots = real_roots([4.0, 0.0, -5.0, 0.0, 1.0]).unwrap();
//! let expected = [-2.0, -1.0, 1.0, 2.0];
//! assert!(roots.iter().zip(expected).all(|(r, e)| (r - e).abs() < 1e-15));
//! ```

use super::error::SubproblemError;
use super::solutions::Solutions;

/// The real roots of a polynomial, in increasing order, each multiple root once.
///
/// ```
/// use subproblem::sp::polynomial::{real_roots, Roots};
/// let roots: Roots = real_roots([-1.0, 0.0, 1.0, 0.0, 0.0]).unwrap();
/// assert_eq!(roots.as_slice(), &[-1.0, 1.0]);
/// ```
pub type Roots = Solutions<f64, 4>;

/// The relative size (against `Σ |c_i| max(1, |x|)^i`, the scale of `p(x)`'s error when its
/// coefficients carry rounding) below which [`real_roots`] takes a local extremum for a double root: rounding of the evaluation alone, with room for the few dozen operations
/// that made the coefficients.
///
/// ```
/// assert!(subproblem::sp::polynomial::DOUBLE_ROOT_TOLERANCE < 1e-13);
/// ```
pub const DOUBLE_ROOT_TOLERANCE: f64 = 64.0 * f64::EPSILON;

/// The real roots of `c[0] + c[1] x + c[2] x² + c[3] x³ + c[4] x⁴` (leading coefficients may
/// be zero: the degree is that of the last nonzero one), increasing, each multiple root once.
/// A local extremum within [`DOUBLE_ROOT_TOLERANCE`] of zero is a double root.
///
/// # Errors
/// [`SubproblemError::NotFinite`] for a NaN or infinite coefficient,
/// [`SubproblemError::Degenerate`] when every coefficient is zero (every `x` is a root).
///
/// ```
/// use subproblem::sp::polynomial::real_roots;
/// // (x − 1)² (x + 2) (x − 3) = x⁴ − 3x³ − 3x² + 11x − 6: the double root comes out once.
/// let roots = real_roots([-6.0, 11.0, -3.0, -3.0, 1.0]).unwrap();
/// assert_eq!(roots.len(), 3);
/// for (r, expected) in roots.iter().zip([-2.0, 1.0, 3.0]) {
///     assert!((r - expected).abs() < 1e-12);
/// }
/// ```
pub fn real_roots(c: [f64; 5]) -> Result<Roots, SubproblemError> {
    real_roots_within(c, DOUBLE_ROOT_TOLERANCE)
}

/// [`real_roots`] with another tolerance for double roots: a local extremum `x` where
/// `|p(x)|` is at most `double_root_tolerance` times `Σ |c_i| max(1, |x|)^i`, and
/// which does not cross zero, is reported as a root (one that crosses zero is merged into a
/// double root only within [`DOUBLE_ROOT_TOLERANCE`]). For callers whose coefficients carry more
/// error than rounding and who check every root on their own equations: a larger tolerance
/// keeps a tangent solution that the coefficients' error turned into a near miss.
///
/// # Errors
/// As [`real_roots`].
///
/// ```
/// use subproblem::sp::polynomial::real_roots_within;
/// // x² + 1e-12 misses zero by 1e-12 at x = 0: a near-double root at a loose tolerance only.
/// assert!(real_roots_within([1e-12, 0.0, 1.0, 0.0, 0.0], 1e-14).unwrap().is_empty());
/// assert_eq!(real_roots_within([1e-12, 0.0, 1.0, 0.0, 0.0], 1e-9).unwrap().as_slice(), &[0.0]);
/// ```
pub fn real_roots_within(
    c: [f64; 5],
    double_root_tolerance: f64,
) -> Result<Roots, SubproblemError> {
    if !c.iter().all(|x| x.is_finite()) {
        return Err(SubproblemError::NotFinite {
            input: "polynomial coefficient",
        });
    }
    let Some(degree) = c.iter().rposition(|&x| x != 0.0) else {
        return Err(SubproblemError::Degenerate {
            why: "the polynomial is identically zero",
        });
    };
    let mut roots = Roots::new();
    roots_of_degree(&c, degree, double_root_tolerance, &mut roots);
    Ok(roots)
}

/// The value of `c` (degree `n`) at `x`, and the scale of its error there when the
/// coefficients are known to a relative precision: `Σ |c_i| max(1, |x|)^i` (the coefficients'
/// size as a whole, so that a small constant term does not make a near miss look large).
fn evaluate(c: &[f64; 5], n: usize, x: f64) -> (f64, f64) {
    let (mut value, mut size) = (c[n], c[n].abs());
    let reach = x.abs().max(1.0);
    for i in (0..n).rev() {
        value = value * x + c[i];
        size = size * reach + c[i].abs();
    }
    (value, size)
}

/// The value of `c` (degree `n`) and of its derivative at `x`.
fn evaluate_with_slope(c: &[f64; 5], n: usize, x: f64) -> (f64, f64, f64) {
    let (mut value, mut slope, mut size) = (c[n], 0.0, c[n].abs());
    for i in (0..n).rev() {
        slope = slope * x + value;
        value = value * x + c[i];
        size = size * x.abs() + c[i].abs();
    }
    (value, slope, size)
}

/// The second derivative of `c` (degree `n`) at `x`.
fn curvature(c: &[f64; 5], n: usize, x: f64) -> f64 {
    let mut value = 0.0;
    for i in (2..=n).rev() {
        value = value * x + (i * (i - 1)) as f64 * c[i];
    }
    value
}

/// A first guess at the root next to the critical point `x` (where `c` has the value `v`),
/// on the side `direction` (±1): where the osculating parabola `v + c''(x)(t − x)²/2` vanishes.
fn beside_critical_point(c: &[f64; 5], n: usize, x: f64, v: f64, direction: f64) -> f64 {
    let offset2 = -2.0 * v / curvature(c, n, x);
    if offset2 > 0.0 {
        x + direction * offset2.sqrt()
    } else {
        f64::NAN
    }
}

/// Appends the real roots of `c` (degree `n ≥ 0`, `c[n] ≠ 0`), increasing, to `roots`.
fn roots_of_degree(c: &[f64; 5], n: usize, tolerance: f64, roots: &mut Roots) {
    match n {
        0 => {}
        1 => {
            roots.push(-c[0] / c[1]);
        }
        2 => quadratic_roots(c, tolerance, roots),
        _ => {
            let mut derivative = [0.0; 5];
            for i in 0..n {
                derivative[i] = (i + 1) as f64 * c[i + 1];
            }
            let mut critical = Roots::new();
            roots_of_degree(&derivative, n - 1, tolerance, &mut critical);
            // The points are the bounds and the critical points between them.
            let bound = root_bound(c, n);
            let mut points = [0.0; 5];
            let mut values = [0.0; 5];
            let mut sizes = [0.0; 5];
            let count = critical.len() + 2;
            points[0] = -bound;
            points[1..count - 1].copy_from_slice(critical.as_slice());
            points[count - 1] = bound;
            for i in 0..count {
                (values[i], sizes[i]) = evaluate(c, n, points[i]);
            }
            // A critical point is a root when the polynomial vanishes there to rounding (a
            // crossing that close is two roots the coefficients cannot tell apart), or comes
            // within the caller's tolerance of zero without crossing.
            let mut touches = [false; 5];
            for i in 1..count - 1 {
                let (v, size) = (values[i].abs(), sizes[i]);
                let stays_on_one_side =
                    values[i] * values[i - 1] > 0.0 && values[i] * values[i + 1] > 0.0;
                touches[i] = v <= DOUBLE_ROOT_TOLERANCE * size
                    || (v <= tolerance * size && stays_on_one_side);
                if touches[i] {
                    values[i] = 0.0;
                }
            }
            for i in 0..count {
                if touches[i] {
                    roots.push(points[i]);
                }
                if i + 1 < count && values[i] * values[i + 1] < 0.0 {
                    // Start beside the critical point nearer to zero (its parabola is the
                    // better model of the root), or beside the only one.
                    let left_is_better = i + 2 == count || values[i].abs() < values[i + 1].abs();
                    let guess = if i > 0 && left_is_better {
                        beside_critical_point(c, n, points[i], values[i], 1.0)
                    } else if i + 2 < count {
                        beside_critical_point(c, n, points[i + 1], values[i + 1], -1.0)
                    } else {
                        f64::NAN
                    };
                    let (lo, hi) = ((points[i], values[i]), (points[i + 1], values[i + 1]));
                    roots.push(bracketed_root(c, n, lo, hi, guess));
                }
            }
        }
    }
}

/// The roots of the quadratic `c` (`c[2] ≠ 0`) in closed form, by the same rules as the
/// higher degrees: its extremum is a root when it touches zero within the tolerances.
fn quadratic_roots(c: &[f64; 5], tolerance: f64, roots: &mut Roots) {
    let (a, b) = (c[2], c[1]);
    let vertex = -b / (2.0 * a);
    let (value, size) = evaluate(c, 2, vertex);
    // Far out the quadratic has the sign of a: the vertex stays on that side or crosses.
    let crosses = value * a < 0.0;
    let limit = if crosses {
        DOUBLE_ROOT_TOLERANCE
    } else {
        tolerance.max(DOUBLE_ROOT_TOLERANCE)
    };
    if value.abs() <= limit * size {
        roots.push(vertex);
    } else if crosses {
        // The larger-magnitude root without cancellation, the other from the product c/a.
        let q = -0.5 * (b + b.signum() * (b * b - 4.0 * a * c[0]).sqrt());
        let (r1, r2) = (q / a, c[0] / q);
        roots.push(r1.min(r2));
        roots.push(r1.max(r2));
    }
}

/// A bound beyond which `c` (degree `n ≥ 1`) has no root: Fujiwara's,
/// `2 max(|c[n−1]/c[n]|, |c[n−2]/c[n]|^½, …, |c[0]/(2 c[n])|^(1/n))` (with the cube root
/// bounded by square roots), a little enlarged so that the polynomial is nonzero at it.
fn root_bound(c: &[f64; 5], n: usize) -> f64 {
    let mut bound = 0.0_f64;
    for i in 1..=n {
        let mut ratio = (c[n - i] / c[n]).abs();
        if i == n {
            ratio *= 0.5;
        }
        let root = match i {
            1 => ratio,
            2 => ratio.sqrt(),
            // x^(1/3) ≤ max(x^(1/2), x^(1/4)) for every x ≥ 0; square roots cost far less
            // than a cube root.
            3 => ratio.sqrt().max(ratio.sqrt().sqrt()),
            _ => ratio.sqrt().sqrt(),
        };
        bound = bound.max(root);
    }
    2.0 * bound * (1.0 + 1e-6) + f64::MIN_POSITIVE
}

/// The one root of `c` (degree `n`) between `lo` and `hi` (each an abscissa and the value
/// there, of opposite signs), where `c` is monotone, from `guess` if it lies inside. Newton
/// steps while they stay inside the bracket; otherwise a false-position step on the bracket,
/// with the Illinois rule (an end kept twice has its value halved) so that it converges fast
/// from either side. Stops when the value, a step or the bracket is down to rounding.
fn bracketed_root(c: &[f64; 5], n: usize, lo: (f64, f64), hi: (f64, f64), guess: f64) -> f64 {
    let ((mut a, mut fa), (mut b, mut fb)) = (lo, hi);
    let false_position = |a: f64, fa: f64, b: f64, fb: f64| {
        let x = a - fa * (b - a) / (fb - fa);
        if x > a && x < b { x } else { 0.5 * (a + b) }
    };
    let mut x = if guess > a && guess < b {
        guess
    } else {
        false_position(a, fa, b, fb)
    };
    // Which end the last step replaced: −1 the left, +1 the right.
    let mut last = 0;
    for _ in 0..200 {
        let (value, slope, size) = evaluate_with_slope(c, n, x);
        if value.abs() <= 2.0 * n as f64 * f64::EPSILON * size {
            return x; // zero to the rounding of its own evaluation
        }
        if (value < 0.0) == (fa < 0.0) {
            (a, fa) = (x, value);
            if last == -1 {
                fb *= 0.5;
            }
            last = -1;
        } else {
            (b, fb) = (x, value);
            if last == 1 {
                fa *= 0.5;
            }
            last = 1;
        }
        let newton = x - value / slope;
        let next = if newton > a && newton < b {
            newton
        } else {
            false_position(a, fa, b, fb)
        };
        let rounding = 4.0 * f64::EPSILON * next.abs().max(f64::MIN_POSITIVE);
        if (next - x).abs() <= rounding || b - a <= rounding {
            return next;
        }
        x = next;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sp::test_support::Instances;

    /// The coefficients of `Π (x − r)` over `roots` times `lead`.
    fn from_roots(lead: f64, roots: &[f64]) -> [f64; 5] {
        let mut c = [0.0; 5];
        c[0] = lead;
        for (k, &r) in roots.iter().enumerate() {
            for i in (0..=k + 1).rev() {
                let shifted = if i > 0 { c[i - 1] } else { 0.0 };
                c[i] = shifted - r * c[i];
            }
        }
        c
    }

    #[test]
    fn four_random_real_roots_are_found_to_full_precision() {
        let mut instances = Instances::new(7);
        for _ in 0..20_000 {
            let [a, b, _] = instances.point();
            let [c, d, lead] = instances.point();
            let mut expected = [a, b, c, d];
            expected.sort_by(f64::total_cmp);
            if expected.windows(2).any(|w| w[1] - w[0] < 1e-3) || lead.abs() < 1e-2 {
                continue;
            }
            let roots = real_roots(from_roots(lead, &expected)).unwrap();
            assert_eq!(roots.len(), 4, "{expected:?}");
            for (r, e) in roots.iter().zip(expected) {
                assert!((r - e).abs() < 1e-9, "{r} vs {e}");
            }
        }
    }

    #[test]
    fn complex_pairs_are_not_real_roots() {
        // (x² + 1)(x − 2)(x + 0.5)
        let c = [-1.0, -1.5, 0.0, -1.5, 1.0];
        let roots = real_roots(c).unwrap();
        assert_eq!(roots.as_slice().len(), 2);
        assert!((roots.as_slice()[0] + 0.5).abs() < 1e-14);
        assert!((roots.as_slice()[1] - 2.0).abs() < 1e-14);
        assert!(real_roots([1.0, 0.0, 2.0, 0.0, 1.0]).unwrap().is_empty()); // (x² + 1)²
    }

    #[test]
    fn double_and_quadruple_roots_are_reported_once() {
        let mut instances = Instances::new(8);
        for _ in 0..5_000 {
            let [a, b, lead] = instances.point();
            if (a - b).abs() < 1e-2 || lead.abs() < 1e-2 {
                continue;
            }
            let roots = real_roots(from_roots(lead, &[a, a, b, b])).unwrap();
            assert_eq!(roots.len(), 2, "{a} {b}");
            let (lo, hi) = (a.min(b), a.max(b));
            // A double root is determined only to √ε by its coefficients' rounding.
            assert!((roots.as_slice()[0] - lo).abs() < 1e-7);
            assert!((roots.as_slice()[1] - hi).abs() < 1e-7);
        }
        let quadruple = real_roots(from_roots(2.0, &[0.5; 4])).unwrap();
        assert_eq!(quadruple.len(), 1);
        assert!((quadruple.as_slice()[0] - 0.5).abs() < 1e-3);
    }

    #[test]
    fn lower_degrees_and_bad_input() {
        assert_eq!(
            real_roots([-2.0, 1.0, 0.0, 0.0, 0.0]).unwrap().as_slice(),
            &[2.0]
        );
        let quadratic = real_roots([-1.0, 0.0, 1.0, 0.0, 0.0]).unwrap();
        assert_eq!(quadratic.as_slice(), &[-1.0, 1.0]);
        assert!(real_roots([3.0, 0.0, 0.0, 0.0, 0.0]).unwrap().is_empty());
        assert!(matches!(
            real_roots([0.0; 5]),
            Err(SubproblemError::Degenerate { .. })
        ));
        assert!(matches!(
            real_roots([0.0, f64::NAN, 0.0, 0.0, 1.0]),
            Err(SubproblemError::NotFinite { .. })
        ));
    }
}
