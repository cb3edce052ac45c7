//! Fast, accurate `sin`/`cos`, of one angle or of a joint vector two lanes at a time, and
//! angle wrapping two lanes at a time.
//!
//! Forward kinematics needs one sine and cosine per joint, and a libm `sin_cos` call costs
//! about as much as the whole rest of a six-joint product. The standard library offers no
//! inlinable f64 `sin_cos` and the `libm` crate is a port of the same out-of-line routines,
//! so this module writes them by hand: Cody–Waite reduction by π/2 and the minimax
//! polynomials of fdlibm's `__kernel_sin` / `__kernel_cos` (coefficients published by Sun
//! Microsystems with fdlibm, freely usable). The result is within about one unit in the
//! last place of the correctly rounded value for |x| ≤ 1e5; larger or non-finite arguments
//! fall back to the standard library. The lane forms ([`sin_cos_batch`], [`sin_cos_array`],
//! [`wrap_angle_lanes`]) use `wide`'s two-lane vectors (SSE2 on every x86-64, NEON on
//! aarch64) and give the same bits as the scalar forms.

// The constants are fdlibm's published values, kept digit for digit.
#![allow(clippy::excessive_precision, clippy::neg_cmp_op_on_partial_ord)]

use crate::SinCos;

/// π/2 split into a 33-bit head (so `k * PIO2_HI` is exact for |k| < 2^20) and a tail.
const PIO2_HI: f64 = 1.570_796_326_734_125_614_17;
/// Second part of π/2: `PIO2_HI + PIO2_MID` is π/2 to about 2^-86.
const PIO2_MID: f64 = 6.077_100_506_303_965_976_6e-11;
/// Third part of π/2, for the last bits of the reduction.
const PIO2_LO: f64 = 2.022_266_248_795_950_631_54e-21;
/// 2/π.
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;
/// Largest |x| reduced by the fast path; beyond it the three-part reduction loses bits.
const FAST_LIMIT: f64 = 1.0e5;

const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// Sine and cosine of `r` for |r| ≤ π/4. The polynomials in `z = r²` are evaluated in
/// Estrin's form (`z`, `z²` and two coefficients at a time side by side) rather than Horner's:
/// the same terms, a dependency chain half as long.
#[inline(always)]
fn kernel(r: f64) -> (f64, f64) {
    let z = r * r;
    let z2 = z * z;
    let sp = (S1 + z * S2) + z2 * ((S3 + z * S4) + z2 * (S5 + z * S6));
    let s = r + r * z * sp;
    let cp = (C1 + z * C2) + z2 * ((C3 + z * C4) + z2 * (C5 + z * C6));
    let p = z * cp;
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (((1.0 - w) - hz) + z * p);
    (s, c)
}

/// The sine and cosine of `x`.
///
/// Agrees with [`f64::sin_cos`] to about one unit in the last place and is several times
/// faster: it inlines into the caller, shares the argument reduction, and has no branch on
/// the quadrant (random joint angles make it unpredictable) nor a libm call for rounding.
///
/// ```
/// let a = dq_core::fast::sin_cos(0.5);
/// assert!((a.sin - 0.5f64.sin()).abs() < 1e-16);
/// assert!((a.cos - 0.5f64.cos()).abs() < 1e-16);
/// ```
#[inline]
#[must_use]
pub fn sin_cos(x: f64) -> SinCos {
    // NaN, infinities and huge arguments go to the standard library.
    let (sin, cos) = if x.abs() <= FAST_LIMIT {
        sin_cos_fast(x)
    } else {
        x.sin_cos()
    };
    SinCos { sin, cos }
}

/// Lanes of [`sin_cos_batch`].
pub const SIN_COS_BATCH: usize = 8;

/// The sine and cosine of `scale·q[i]` for every `i < q.len() ≤` [`SIN_COS_BATCH`], two
/// lanes at a time and without branches (forward kinematics knows all its joint angles up
/// front); lanes beyond `q.len()` (and beyond the batch) hold sine 0, cosine 1. `scale` is ½ for
/// dual-quaternion half angles, 1 for matrices.
///
/// ```
/// let a = dq_core::fast::sin_cos_batch(&[0.2, -1.0, 3.0], 0.5);
/// assert!((a.sin[1] - (-0.5f64).sin()).abs() < 1e-16 && (a.cos[2] - 1.5f64.cos()).abs() < 1e-16);
/// assert_eq!(a.at(5), dq_core::SinCos::ZERO);
/// ```
#[inline(always)]
#[must_use]
pub fn sin_cos_batch(q: &[f64], scale: f64) -> SinCos<[f64; SIN_COS_BATCH]> {
    let mut x = [0.0; SIN_COS_BATCH];
    for (xi, &qi) in x.iter_mut().zip(q) {
        *xi = scale * qi;
    }
    // Huge or non-finite angles are rare: hand them to the standard library. (`&` rather
    // than `&&`/`all`, so the check has no early exit and vectorises.)
    if !x.iter().fold(true, |ok, v| ok & (v.abs() <= FAST_LIMIT)) {
        return sin_cos_batch_std(&x);
    }
    // Two lanes at a time with `wide` (SSE2 on every x86-64, NEON on aarch64), and only as
    // many two-lane vectors as there are angles: the compiler does not vectorise the scalar
    // lane code by itself.
    let mut s = [0.0; SIN_COS_BATCH];
    let mut c = [1.0; SIN_COS_BATCH];
    let vectors = q.len().min(SIN_COS_BATCH).div_ceil(2);
    for ((xs, ss), cs) in x
        .chunks_exact(2)
        .zip(s.chunks_exact_mut(2))
        .zip(c.chunks_exact_mut(2))
        .take(vectors)
    {
        let (sv, cv) = sin_cos_x2(wide::f64x2::new([xs[0], xs[1]]));
        ss.copy_from_slice(&sv.to_array());
        cs.copy_from_slice(&cv.to_array());
    }
    SinCos { sin: s, cos: c }
}

/// The sine and cosine of `scale·q[i]` for a fixed number of angles: [`sin_cos_batch`]
/// with the loop unrolled at compile time and each two lanes loaded straight from `q`.
///
/// ```
/// let a = dq_core::fast::sin_cos_array(&[0.2, -1.0, 3.0], 0.5);
/// assert_eq!(a.at(1), dq_core::fast::sin_cos(-0.5));
/// assert!((a.cos[2] - 1.5f64.cos()).abs() < 1e-16);
/// ```
#[inline(always)]
#[must_use]
pub fn sin_cos_array<const N: usize>(q: &[f64; N], scale: f64) -> SinCos<[f64; N]> {
    use wide::f64x2;
    let mut s = [0.0; N];
    let mut c = [1.0; N];
    let mut fast = true;
    for k in 0..N.div_ceil(2) {
        let second = if 2 * k + 1 < N { q[2 * k + 1] } else { 0.0 };
        let x = f64x2::new([q[2 * k], second]) * f64x2::splat(scale);
        // `&`, not `&&`: no early exit, nothing to mispredict.
        fast &= x.abs().simd_le(f64x2::splat(FAST_LIMIT)).all();
        let (sv, cv) = sin_cos_x2(x);
        let (sv, cv) = (sv.to_array(), cv.to_array());
        s[2 * k] = sv[0];
        c[2 * k] = cv[0];
        if 2 * k + 1 < N {
            s[2 * k + 1] = sv[1];
            c[2 * k + 1] = cv[1];
        }
    }
    if !fast {
        for ((qi, si), ci) in q.iter().zip(&mut s).zip(&mut c) {
            (*si, *ci) = (scale * qi).sin_cos();
        }
    }
    SinCos { sin: s, cos: c }
}

/// [`sin_cos_fast`] on two lanes: the same reduction and kernel, the quadrant
/// `m = k mod 4` taken with float arithmetic (`k − 4·⌊k/4⌋`, the floor by rounding
/// `k/4 − 3/8`, which never ties) and applied with lane selects.
#[inline(always)]
fn sin_cos_x2(x: wide::f64x2) -> (wide::f64x2, wide::f64x2) {
    use wide::f64x2;
    let magic = f64x2::splat(ROUNDING_MAGIC);
    let k = (x * f64x2::splat(TWO_OVER_PI) + magic) - magic;
    let r =
        ((x - k * f64x2::splat(PIO2_HI)) - k * f64x2::splat(PIO2_MID)) - k * f64x2::splat(PIO2_LO);
    let z = r * r;
    let z2 = z * z;
    let estrin = |c: [f64; 6]| {
        let [a, b, c, d, e, f] = c.map(f64x2::splat);
        (a + z * b) + z2 * ((c + z * d) + z2 * (e + z * f))
    };
    let sin_r = r + r * z * estrin([S1, S2, S3, S4, S5, S6]);
    let p = z * estrin([C1, C2, C3, C4, C5, C6]);
    let one = f64x2::splat(1.0);
    let hz = f64x2::splat(0.5) * z;
    let w = one - hz;
    let cos_r = w + (((one - w) - hz) + z * p);
    let quarter = (k * f64x2::splat(0.25) - f64x2::splat(0.375) + magic) - magic;
    let m = k - f64x2::splat(4.0) * quarter;
    let (m1, m2, m3) = (
        m.simd_eq(f64x2::splat(1.0)),
        m.simd_eq(f64x2::splat(2.0)),
        m.simd_eq(f64x2::splat(3.0)),
    );
    let odd = m1 | m3;
    let negate_sin = m.simd_ge(f64x2::splat(2.0));
    let negate_cos = m1 | m2;
    // Swap where odd, then flip sign bits.
    let sign_bit = f64x2::splat(-0.0);
    let sin = odd.select(cos_r, sin_r) ^ (negate_sin & sign_bit);
    let cos = odd.select(sin_r, cos_r) ^ (negate_cos & sign_bit);
    (sin, cos)
}

/// The rare path of [`sin_cos_batch`]: the standard library, lane by lane.
#[cold]
#[inline(never)]
fn sin_cos_batch_std(x: &[f64; SIN_COS_BATCH]) -> SinCos<[f64; SIN_COS_BATCH]> {
    let mut s = [0.0; SIN_COS_BATCH];
    let mut c = [1.0; SIN_COS_BATCH];
    for ((xi, si), ci) in x.iter().zip(&mut s).zip(&mut c) {
        (*si, *ci) = xi.sin_cos();
    }
    SinCos { sin: s, cos: c }
}

/// `(sin x, cos x)` for |x| ≤ `FAST_LIMIT`, without branches: round-to-nearest by adding and
/// subtracting 1.5·2⁵² (whose sum's low mantissa bits are the quadrant), Cody–Waite
/// reduction, the kernel, and the quadrant rotation done with bit masks.
#[inline(always)]
fn sin_cos_fast(x: f64) -> (f64, f64) {
    let shifted = x * TWO_OVER_PI + ROUNDING_MAGIC;
    let k = shifted - ROUNDING_MAGIC;
    let quadrant = shifted.to_bits();
    let r = ((x - k * PIO2_HI) - k * PIO2_MID) - k * PIO2_LO;
    let (sin_r, cos_r) = kernel(r);
    // Quadrant k: odd k swaps to (cos r, −sin r); k = 2, 3 (mod 4) negate both.
    let swap = 0u64.wrapping_sub(quadrant & 1);
    let negate = (quadrant & 2) << 62;
    let (sb, cb) = (sin_r.to_bits(), cos_r.to_bits());
    let sin_bits = (sb & !swap) | (cb & swap);
    let cos_bits = (cb & !swap) | ((sb ^ (1 << 63)) & swap);
    (
        f64::from_bits(sin_bits ^ negate),
        f64::from_bits(cos_bits ^ negate),
    )
}

/// 1.5 · 2⁵²: adding and subtracting it rounds any |x| < 2⁵¹ to the nearest integer (ties to
/// even) in the default rounding mode.
const ROUNDING_MAGIC: f64 = 6_755_399_441_055_744.0;

/// `x` rounded to the nearest integer, for |x| < 2⁵¹. On baseline x86-64 (no SSE4.1)
/// `f64::round` is a call into libm; this is two additions.
///
#[inline(always)]
#[must_use]
pub(crate) fn round_small(x: f64) -> f64 {
    (x + ROUNDING_MAGIC) - ROUNDING_MAGIC
}

/// [`wrap_angle`](crate::wrap_angle) of two angles in one pass of two-lane arithmetic, bit for bit the same.
/// The angles must be below 2⁵¹ turns in magnitude (any sum of a few joint angles is).
///
/// ```
/// use std::f64::consts::PI;
/// let w = dq_core::fast::wrap_angle_lanes([3.0 * PI / 2.0, -PI]);
/// assert_eq!(w, [dq_core::wrap_angle(3.0 * PI / 2.0), PI]);
/// ```
#[inline(always)]
#[must_use]
pub fn wrap_angle_lanes(angles: [f64; 2]) -> [f64; 2] {
    use core::f64::consts::{PI, TAU};
    use wide::f64x2;
    let a = f64x2::new(angles);
    let (magic, tau) = (f64x2::splat(ROUNDING_MAGIC), f64x2::splat(TAU));
    let whole = (a * f64x2::splat(1.0 / TAU) + magic) - magic;
    let wrapped = a - tau * whole;
    let low = wrapped.simd_le(f64x2::splat(-PI));
    let high = wrapped.simd_gt(f64x2::splat(PI));
    // At most one of the two corrections applies; adding ±0 leaves the others unchanged.
    ((wrapped + (low & tau)) - (high & tau)).to_array()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrap_angle;

    fn ulps(a: f64, b: f64) -> f64 {
        let scale = b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / (scale * f64::EPSILON)
    }

    #[test]
    fn agrees_with_std_over_a_dense_grid() {
        let mut worst_abs: f64 = 0.0;
        let n = 200_000;
        for i in 0..=n {
            let x = -40.0 + 80.0 * f64::from(i) / f64::from(n);
            let SinCos { sin: s, cos: c } = sin_cos(x);
            let (se, ce) = x.sin_cos();
            worst_abs = worst_abs.max((s - se).abs()).max((c - ce).abs());
        }
        assert!(worst_abs <= 2.3e-16, "worst absolute error {worst_abs:e}");
    }

    #[test]
    #[allow(clippy::approx_constant)] // deliberately near (not at) π/2, π, 2π
    fn relative_accuracy_near_zero_and_at_quadrant_edges() {
        for &x in &[
            1e-300, 1e-20, 1e-8, 1e-3, 0.785, 0.786, 1.5707, 3.14159, -2.0, 6.283,
        ] {
            let SinCos { sin: s, cos: c } = sin_cos(x);
            let (se, ce) = f64::sin_cos(x);
            assert!(ulps(s, se) <= 2.0, "sin({x}) off by {} ulp", ulps(s, se));
            assert!((c - ce).abs() <= 2.3e-16, "cos({x})");
        }
    }

    #[test]
    fn large_and_non_finite_arguments_fall_back() {
        for &x in &[1e6, -3e9, 1e300] {
            let SinCos { sin, cos } = sin_cos(x);
            assert_eq!((sin, cos), x.sin_cos());
        }
        let SinCos { sin: s, cos: c } = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let SinCos { sin: s, cos: c } = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
    }

    #[test]
    fn quadrants_match_std_on_every_multiple_of_a_quarter_turn() {
        for k in -9..=9 {
            let x = f64::from(k) * core::f64::consts::FRAC_PI_2 + 0.3;
            let SinCos { sin: s, cos: c } = sin_cos(x);
            assert!(
                (s - x.sin()).abs() < 3e-16 && (c - x.cos()).abs() < 3e-16,
                "k = {k}"
            );
        }
    }

    #[test]
    fn round_small_and_wrap_angle() {
        for x in [-3.5, -2.5, -0.5, 0.49, 0.5, 1.5, 1e14 + 0.5] {
            assert_eq!(round_small(x), x.round_ties_even());
        }
        for a in [-7.0, -3.2, 0.0, 3.2, 100.0, -1e16] {
            let w = wrap_angle(a);
            assert!(w > -core::f64::consts::PI && w <= core::f64::consts::PI);
            assert!(((a - w) / core::f64::consts::TAU).fract().abs() < 1e-9 || a.abs() > 1e15);
        }
    }

    #[test]
    fn wrap_lanes_agree_with_the_scalar_form() {
        let angles: [f64; 41] = core::array::from_fn(|i| {
            let k = i as f64 - 20.0;
            k * core::f64::consts::FRAC_PI_2 + [0.0, 1e-12, -0.3][i % 3]
        });
        for two in angles.chunks_exact(2) {
            let w = wrap_angle_lanes([two[0], two[1]]);
            for (w, a) in w.iter().zip(two) {
                assert_eq!(w.to_bits(), wrap_angle(*a).to_bits(), "wrap({a})");
            }
        }
    }

    #[test]
    fn batch_agrees_with_scalar_and_std() {
        let mut worst: f64 = 0.0;
        for chunk in 0..10_000 {
            let q: [f64; SIN_COS_BATCH] =
                core::array::from_fn(|i| -40.0 + 0.001 * f64::from(chunk * 8 + i as i32));
            let SinCos { sin: s, cos: c } = sin_cos_batch(&q, 0.5);
            for i in 0..SIN_COS_BATCH {
                assert_eq!(
                    SinCos {
                        sin: s[i],
                        cos: c[i]
                    },
                    sin_cos(0.5 * q[i])
                );
                let (se, ce) = (0.5 * q[i]).sin_cos();
                worst = worst.max((s[i] - se).abs()).max((c[i] - ce).abs());
            }
        }
        assert!(worst <= 2.3e-16, "worst {worst:e}");
        let SinCos { sin: s, cos: c } = sin_cos_batch(&[1.0, f64::NAN, 1e7], 1.0);
        assert_eq!((s[0], c[0]), 1.0f64.sin_cos());
        assert!(s[1].is_nan() && c[1].is_nan());
        assert_eq!((s[2], c[2]), 1e7f64.sin_cos());
    }

    #[test]
    fn exact_values() {
        assert_eq!(sin_cos(0.0), SinCos { sin: 0.0, cos: 1.0 });
        let SinCos { sin: s, cos: c } = sin_cos(core::f64::consts::FRAC_PI_2);
        assert!((s - 1.0).abs() < 1e-16 && c.abs() < 1e-16);
    }
}
