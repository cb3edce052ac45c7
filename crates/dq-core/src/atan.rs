//! A fast, accurate two-argument arctangent.
//!
//! A closed-form inverse-kinematics solve turns about twenty (sine, cosine) pairs into
//! angles per pose; with the out-of-line libm `atan2` that alone would cost more than the
//! rest of the solve.
//! No well-kept crate offers an inlinable f64 `atan2` of full precision, so this is written
//! here: reduction of `min/max` by tan(π/8) and the minimax polynomial of fdlibm's
//! `atan` (coefficients published with fdlibm by Sun Microsystems, freely usable). The result
//! agrees with the correctly rounded value to about two units in the last place.

// The constants are fdlibm's published values, kept digit for digit.
#![allow(clippy::excessive_precision)]

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// Tail of π/4 beyond the f64 `FRAC_PI_4`.
const PI_4_LO: f64 = 3.061_616_997_868_383_017_93e-17;

const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];

/// `atan(t) - t` for |t| ≤ 7/16, split into even/odd halves for shorter dependency chains.
#[inline(always)]
fn atan_poly_tail(t: f64) -> f64 {
    let z = t * t;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    -t * (s1 + s2)
}

/// tan(π/8): above it, `atan t = π/4 + atan((t − 1)/(t + 1))` with |(t − 1)/(t + 1)| ≤ tan(π/8),
/// inside the polynomial's interval |u| < 7/16.
const TAN_PI_8: f64 = 0.414_213_562_373_095_03;

/// `atan(num / den)` for `0 ≤ num ≤ den`, branch-free (the reduction is selected, not jumped
/// to: the angles of random joint values make it unpredictable) and with one division.
#[inline(always)]
fn atan_ratio(num: f64, den: f64) -> f64 {
    let big = num > TAN_PI_8 * den;
    let (n, d) = if big {
        (num - den, num + den)
    } else {
        (num, den)
    };
    let u = n / d;
    let (hi, lo) = if big {
        (FRAC_PI_4, PI_4_LO)
    } else {
        (0.0, 0.0)
    };
    hi + ((atan_poly_tail(u) + lo) + u)
}

/// `atan2(y, x)`: the angle of the point `(x, y)` in (−π, π], like [`f64::atan2`] to about
/// two units in the last place, and inlinable. Non-finite input and `(±0, ±0)` are handed to
/// the standard library, so signed zeros and infinities behave as there.
///
/// ```
/// let a = dq_core::atan2(1.0, -1.0);
/// assert!((a - 3.0 * std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// ```
#[inline(always)]
#[must_use]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    if !(ax.is_finite() && ay.is_finite()) || (ay == 0.0 && ax == 0.0) {
        return y.atan2(x);
    }
    atan2_finite(y, x)
}

/// `atan2` for finite arguments not both zero, without branches.
#[inline(always)]
fn atan2_finite(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    let a = atan_ratio(num, den);
    let a = if swap { FRAC_PI_2 - a } else { a };
    let a = if x.is_sign_negative() { PI - a } else { a };
    a.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::atan2;

    #[test]
    fn agrees_with_std_on_a_dense_circle_and_rays() {
        let mut worst: f64 = 0.0;
        let n = 100_000;
        for i in 0..n {
            let phi = -3.2 + 6.4 * f64::from(i) / f64::from(n);
            for r in [1e-300, 1e-8, 0.3, 1.0, 7.0, 1e200] {
                let (y, x) = (r * phi.sin(), r * phi.cos());
                let (got, want) = (atan2(y, x), y.atan2(x));
                let ulp = (got - want).abs() / (want.abs().max(1e-300) * f64::EPSILON);
                worst = worst.max(ulp.min((got - want).abs() / f64::EPSILON));
            }
        }
        assert!(worst <= 2.0, "worst error {worst} ulp");
    }

    #[test]
    fn small_ratios_keep_relative_precision() {
        for y in [1e-20, 3e-12, 1e-9] {
            let (got, want) = (atan2(y, 1.0), y.atan2(1.0));
            assert!((got - want).abs() <= 2.0 * f64::EPSILON * want);
        }
    }

    #[test]
    fn axes_zeros_and_non_finite() {
        use core::f64::consts::{FRAC_PI_2, PI};
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert_eq!(atan2(1.0, 0.0), FRAC_PI_2);
        assert_eq!(atan2(-1.0, 0.0), -FRAC_PI_2);
        assert_eq!(atan2(0.0, -1.0), PI);
        assert_eq!(atan2(0.0, 0.0), 0.0);
        assert!(atan2(f64::NAN, 1.0).is_nan());
        assert_eq!(atan2(1.0, f64::INFINITY), 0.0);
    }
}
