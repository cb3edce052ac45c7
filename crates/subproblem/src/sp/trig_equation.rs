//! The equation `a cos θ + b sin θ = c`, which subproblems 2–4 reduce to.

use super::solutions::Solutions;

/// The roots of `a cos θ + b sin θ = c`, or its least-squares angle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CosSinRoots {
    /// Two roots (one when the discriminant is exactly zero), or the least-squares angle.
    pub angles: Solutions<f64, 2>,
    /// `false` when `|c| > hypot(a, b)`: `angles` then holds the one angle that brings the
    /// left side closest to `c`.
    pub has_roots: bool,
}

/// Solves `a cos θ + b sin θ = c` for `θ ∈ (−π, π]`; `(a, b)` must not be zero.
///
/// Writing `(cos θ, sin θ) = (c (a, b) ± √(n² − c²) (−b, a)) / n²` with `n² = a² + b²` keeps
/// full accuracy near `|c| = n`, where an `acos` would lose half the digits.
pub(crate) fn solve_cos_sin(a: f64, b: f64, c: f64) -> CosSinRoots {
    let n2 = a * a + b * b;
    let disc = n2 - c * c;
    let mut angles = Solutions::new();
    if disc < 0.0 {
        // The left side ranges over [−n, n]; its end nearer c is at (a, b) or (−a, −b).
        let s = c.signum();
        angles.push((s * b).atan2(s * a));
        return CosSinRoots {
            angles,
            has_roots: false,
        };
    }
    let root = disc.sqrt();
    angles.push((c * b + root * a).atan2(c * a - root * b));
    if root > 0.0 {
        angles.push((c * b - root * a).atan2(c * a + root * b));
    }
    CosSinRoots {
        angles,
        has_roots: true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_roots_satisfy_the_equation() {
        let r = solve_cos_sin(3.0, -2.0, 1.5);
        assert!(r.has_roots);
        assert_eq!(r.angles.len(), 2);
        for &t in r.angles.iter() {
            assert!((3.0 * t.cos() - 2.0 * t.sin() - 1.5).abs() < 1e-14);
        }
    }

    #[test]
    fn out_of_range_gives_the_nearest_extreme() {
        let r = solve_cos_sin(0.0, 1.0, -4.0);
        assert!(!r.has_roots);
        assert!((r.angles.first().unwrap() + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }
}
