//! Every subproblem on awkward input (zero, tiny and huge vectors, repeated and parallel
//! axes): a typed error or finite angles, never a panic or NaN; exact answers satisfy their
//! equation and least-squares errors are finite.

use super::test_support::{awkward_axis, awkward_point};
use super::vector::{Vec3, add, dot, norm, rotate, sub};
use super::{Fit, Solutions, sp1, sp2, sp3, sp4, sp5, sp6};
use proptest::prelude::*;

/// A solution: one angle or a tuple of them.
trait Angles: Copy {
    fn all_finite(self) -> bool;
}

impl Angles for f64 {
    fn all_finite(self) -> bool {
        self.is_finite()
    }
}

impl<const M: usize> Angles for [f64; M] {
    fn all_finite(self) -> bool {
        self.iter().all(|x| x.is_finite())
    }
}

fn finite_answer<T: Angles, const N: usize>(s: &Solutions<T, N>) -> bool {
    let error_ok = match s.fit() {
        Fit::Exact => true,
        Fit::LeastSquares { error } => error.is_finite() && error >= 0.0,
    };
    error_ok && s.iter().all(|t| t.all_finite())
}

/// Whether every exact solution leaves `residual` within 1e-13 of the instance's `size`.
fn exact_within<T: Copy, const N: usize>(
    s: &Solutions<T, N>,
    size: f64,
    residual: impl Fn(T) -> f64,
) -> bool {
    !s.is_exact() || s.iter().all(|&t| residual(t) <= 1e-13 * size)
}

fn length(vs: &[Vec3]) -> f64 {
    vs.iter().map(|&v| norm(v)).sum()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    #[test]
    fn sp1_to_sp4_answer_or_refuse(
        p1 in awkward_point(), p2 in awkward_point(), k1 in awkward_axis(), k2 in awkward_axis(),
        d in -1.0..3.0_f64,
    ) {
        if let Ok(s) = sp1(p1, p2, k1) {
            prop_assert!(finite_answer(&s));
            let size = length(&[p1, p2]);
            prop_assert!(exact_within(&s, size, |t| norm(sub(rotate(k1, t, p1), p2))));
        }
        if let Ok(s) = sp2(p1, p2, k1, k2) {
            prop_assert!(finite_answer(&s));
            let size = length(&[p1, p2]);
            let residual = |[a, b]: [f64; 2]| norm(sub(rotate(k1, a, p1), rotate(k2, b, p2)));
            prop_assert!(exact_within(&s, size, residual));
        }
        if let Ok(s) = sp3(p1, p2, k1, d) {
            prop_assert!(finite_answer(&s));
            let size = length(&[p1, p2]) + d.abs();
            prop_assert!(exact_within(&s, size, |t| (norm(sub(rotate(k1, t, p1), p2)) - d).abs()));
        }
        if let Ok(s) = sp4(p1, p2, k1, d) {
            prop_assert!(finite_answer(&s));
            let size = norm(p1) * norm(p2) + d.abs();
            prop_assert!(exact_within(&s, size, |t| (dot(p1, rotate(k1, t, p2)) - d).abs()));
        }
    }

    #[test]
    fn sp5_answers_or_refuses(
        p in [awkward_point(), awkward_point(), awkward_point(), awkward_point()],
        k in [awkward_axis(), awkward_axis(), awkward_axis()],
    ) {
        if let Ok(s) = sp5(p[0], p[1], p[2], p[3], k[0], k[1], k[2]) {
            prop_assert!(finite_answer(&s));
            let residual = |[a, b, c]: [f64; 3]| {
                let left = add(p[0], rotate(k[0], a, p[1]));
                norm(sub(left, rotate(k[1], b, add(p[2], rotate(k[2], c, p[3])))))
            };
            prop_assert!(exact_within(&s, length(&p), residual));
        }
    }

    #[test]
    fn sp6_answers_or_refuses(
        h in [awkward_point(), awkward_point(), awkward_point(), awkward_point()],
        k in [awkward_axis(), awkward_axis(), awkward_axis(), awkward_axis()],
        p in [awkward_point(), awkward_point(), awkward_point(), awkward_point()],
        d in [-2.0..2.0_f64, -2.0..2.0_f64],
    ) {
        if let Ok(s) = sp6(h, k, p, d[0], d[1]) {
            prop_assert!(finite_answer(&s));
            let side = |i: usize, t: f64| dot(h[i], rotate(k[i], t, p[i]));
            let size: f64 = (0..4).map(|i| norm(h[i]) * norm(p[i])).sum::<f64>() + d[0].abs() + d[1].abs();
            let residual = |[a, b]: [f64; 2]| {
                (side(0, a) + side(1, b) - d[0]).abs().max((side(2, a) + side(3, b) - d[1]).abs())
            };
            prop_assert!(exact_within(&s, size, residual));
        }
    }
}
