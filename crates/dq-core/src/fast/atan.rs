//! A fast, accurate two-argument arctangent.
//!
//! A closed-form inverse-kinematics solve turns about twenty sines and cosines into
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

/// `atan(t) - t` for |t| ≤ 7/16: `−t·z·P(z)` with `z = t²` and `P` the fdlibm polynomial,
/// evaluated in Estrin's form (two coefficients at a time, then powers `z²`, `z⁴`, `z⁸`) for a
/// dependency chain about half as long as Horner's.
#[inline(always)]
fn atan_poly_tail(t: f64) -> f64 {
    let z = t * t;
    let (z2, z4) = (z * z, (z * z) * (z * z));
    let z8 = z4 * z4;
    let linear = |k: usize| AT[k] + z * AT[k + 1];
    let low = (linear(0) + z2 * linear(2)) + z4 * (linear(4) + z2 * linear(6));
    let high = linear(8) + z2 * AT[10];
    -t * (z * (low + z8 * high))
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
/// let a = dq_core::fast::atan2(1.0, -1.0);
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

/// [`atan2`] of `N` points at once, two lanes at a time (`wide`: SSE2 on every x86-64, NEON
/// on aarch64): `out[i] = atan2(y[i], x[i])`, lane for lane the same result as [`atan2`].
///
/// ```
/// let a = dq_core::fast::atan2_array(&[1.0, -2.0, 0.5], &[-1.0, 0.3, 0.0]);
/// for (got, (y, x)) in a.iter().zip([(1.0, -1.0), (-2.0, 0.3), (0.5, 0.0)]) {
///     assert_eq!(*got, dq_core::fast::atan2(y, x));
/// }
/// ```
#[inline(always)]
#[must_use]
pub fn atan2_array<const N: usize>(y: &[f64; N], x: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    for ((o, y), x) in out.chunks_mut(2).zip(y.chunks(2)).zip(x.chunks(2)) {
        let lanes = |v: &[f64]| [v[0], v.get(1).copied().unwrap_or(v[0])];
        let a = atan2_lanes(lanes(y), lanes(x));
        o.copy_from_slice(&a[..o.len()]);
    }
    out
}

/// [`atan2`] of two points in one pass of two-lane arithmetic: `[atan2(y[0], x[0]),
/// atan2(y[1], x[1])]`, bit for bit as [`atan2`]. A closed-form inverse kinematics that
/// carries its sines and cosines algebraically turns them into angles this way, two at a
/// time, at the end.
///
/// ```
/// let a = dq_core::fast::atan2_lanes([1.0, -2.0], [-1.0, 0.0]);
/// assert_eq!(a, [dq_core::fast::atan2(1.0, -1.0), dq_core::fast::atan2(-2.0, 0.0)]);
/// ```
#[inline(always)]
#[must_use]
pub fn atan2_lanes(y: [f64; 2], x: [f64; 2]) -> [f64; 2] {
    use wide::f64x2;
    let (yv, xv) = (f64x2::new(y), f64x2::new(x));
    // Finite and not both zero (|x| + |y| is NaN, infinite or zero otherwise, and at worst
    // overflows for huge finite points, which then take the exact path too), else the
    // standard library.
    let size = xv.abs() + yv.abs();
    let regular = size.simd_le(f64x2::splat(f64::MAX)) & size.simd_gt(f64x2::splat(0.0));
    if regular.all() {
        atan2_x2(yv, xv).to_array()
    } else {
        atan2_lanes_scalar(y, x)
    }
}

/// [`atan2_lanes`] without its test for zero or non-finite points: bit for bit the same for
/// finite points that are not both zero; for any other point the lane is unspecified
/// (`(0, 0)` gives NaN). For callers whose points are regular by construction and who check the
/// results (a sum of the angles is finite exactly when each is).
///
/// ```
/// let a = dq_core::fast::atan2_lanes_regular([1.0, -2.0], [-1.0, 0.0]);
/// assert_eq!(a, dq_core::fast::atan2_lanes([1.0, -2.0], [-1.0, 0.0]));
/// assert!(dq_core::fast::atan2_lanes_regular([0.0, 1.0], [0.0, 1.0])[0].is_nan());
/// ```
#[inline(always)]
#[must_use]
pub fn atan2_lanes_regular(y: [f64; 2], x: [f64; 2]) -> [f64; 2] {
    atan2_x2(wide::f64x2::new(y), wide::f64x2::new(x)).to_array()
}

/// The rare path of [`atan2_lanes`] (a zero or non-finite point), out of line.
#[cold]
#[inline(never)]
fn atan2_lanes_scalar(y: [f64; 2], x: [f64; 2]) -> [f64; 2] {
    [atan2(y[0], x[0]), atan2(y[1], x[1])]
}

/// [`atan2_finite`] on two lanes (finite, not both zero), its branches as lane arithmetic: the
/// ordered operands by `min`/`max`, and each "`c − v` where the mask is set, else `v`" as `(mask & c) ± v`, which
/// rounds exactly as the scalar form does.
#[inline(always)]
fn atan2_x2(y: wide::f64x2, x: wide::f64x2) -> wide::f64x2 {
    use wide::f64x2;
    let splat = f64x2::splat;
    let sign = splat(-0.0);
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay.simd_gt(ax);
    let (num, den) = (ax.fast_min(ay), ax.fast_max(ay));
    let big = num.simd_gt(splat(TAN_PI_8) * den);
    let (n, d) = (num - (big & den), den + (big & num));
    let u = n / d;
    let (hi, lo) = (big & splat(FRAC_PI_4), big & splat(PI_4_LO));
    // The same Estrin form as `atan_poly_tail`.
    let z = u * u;
    let (z2, z4) = (z * z, (z * z) * (z * z));
    let z8 = z4 * z4;
    let c = AT.map(splat);
    let linear = |k: usize| c[k] + z * c[k + 1];
    let low = (linear(0) + z2 * linear(2)) + z4 * (linear(4) + z2 * linear(6));
    let high = linear(8) + z2 * c[10];
    let tail = -u * (z * (low + z8 * high));
    let a = hi + ((tail + lo) + u);
    let a = (swap & splat(FRAC_PI_2)) + (a ^ (swap & sign));
    // `x < 0` rather than its sign bit: at x = −0 the angle is π/2 either way.
    let negative_x = x.simd_lt(splat(0.0));
    let a = (negative_x & splat(PI)) + (a ^ (negative_x & sign));
    // `a ≥ 0`: copy the sign of `y` onto it.
    a | (y & sign)
}

#[cfg(test)]
mod tests {
    use super::{atan2, atan2_array};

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
    fn lanes_agree_with_the_scalar_form_bit_for_bit() {
        let mut y = [0.0; 101];
        let mut x = [0.0; 101];
        for i in 0..101 {
            let phi = -3.3 + 0.066 * i as f64;
            let r = [1e-9, 0.7, 3.0, 1e150][i % 4];
            (y[i], x[i]) = (r * phi.sin(), r * phi.cos());
        }
        for (a, (yi, xi)) in atan2_array(&y, &x).iter().zip(y.iter().zip(&x)) {
            assert_eq!(a.to_bits(), atan2(*yi, *xi).to_bits(), "atan2({yi}, {xi})");
        }
        let special = atan2_array(
            &[0.0, 1.0, f64::NAN, -0.0],
            &[-1.0, f64::INFINITY, 1.0, 0.0],
        );
        let want = [atan2(0.0, -1.0), 0.0, f64::NAN, (-0.0f64).atan2(0.0)];
        for (a, b) in special.iter().zip(want) {
            assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()));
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
