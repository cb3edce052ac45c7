//! Branch-free sines and cosines of a batch of joint angles.
//!
//! `dq_core::sin_cos` branches on the quadrant (unpredictable for random joint values) and
//! rounds with `f64::round`, which is a library call on baseline x86-64. Forward kinematics
//! needs one pair per joint and all the angles are known up front, so this module computes
//! a whole batch in one loop without branches: round-to-nearest by adding and subtracting
//! 1.5·2⁵², the quadrant read from the low bits of that sum, and the quadrant rotation done
//! with bit masks. The reduction and the polynomial kernel are the ones of
//! `dq_core::sin_cos` (Cody–Waite by π/2, fdlibm's minimax coefficients), so the results
//! agree with it to an ulp. The coefficients are written with the digits fdlibm publishes.
#![allow(clippy::excessive_precision)]

/// Joint values per batch (the stack arrays are this long).
pub(crate) const BATCH: usize = 8;

const PIO2_HI: f64 = 1.570_796_326_734_125_614_17;
const PIO2_MID: f64 = 6.077_100_506_303_965_976_6e-11;
const PIO2_LO: f64 = 2.022_266_248_795_950_631_54e-21;
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;
/// Adding and subtracting this rounds to the nearest integer (|x| < 2⁵¹), and the sum's low
/// mantissa bits are that integer modulo 2⁵².
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// Largest |x| of the fast path (as in `dq_core::sin_cos`).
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

/// `(sin(scale·q[i]), cos(scale·q[i]))` for every `i < q.len() ≤ BATCH`; lanes beyond
/// `q.len()` hold `(0, 1)`. `scale` is ½ for dual-quaternion half angles, 1 for matrices.
#[inline(always)]
pub(crate) fn sin_cos_batch(q: &[f64], scale: f64) -> ([f64; BATCH], [f64; BATCH]) {
    let mut x = [0.0; BATCH];
    for (xi, &qi) in x.iter_mut().zip(q) {
        *xi = scale * qi;
    }
    // Huge or non-finite angles are rare: hand them to the standard library.
    // (`&` rather than `&&`/`all`, so the check has no early exits and vectorises.)
    if !x.iter().fold(true, |ok, v| ok & (v.abs() <= FAST_LIMIT)) {
        return sin_cos_batch_std(&x);
    }
    let mut s = [0.0; BATCH];
    let mut c = [0.0; BATCH];
    for ((xi, so), co) in x.iter().zip(&mut s).zip(&mut c) {
        let shifted = *xi * TWO_OVER_PI + ROUNDER;
        let k = shifted - ROUNDER;
        let quadrant = shifted.to_bits();
        let r = ((*xi - k * PIO2_HI) - k * PIO2_MID) - k * PIO2_LO;
        let z = r * r;
        let sin_r = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
        let p = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
        let hz = 0.5 * z;
        let w = 1.0 - hz;
        let cos_r = w + (((1.0 - w) - hz) + z * p);
        // Quadrant k: odd k swaps to (cos r, −sin r); k = 2, 3 (mod 4) negate both.
        let swap = 0u64.wrapping_sub(quadrant & 1);
        let negate = (quadrant & 2) << 62;
        let (sb, cb) = (sin_r.to_bits(), cos_r.to_bits());
        let sin_bits = (sb & !swap) | (cb & swap);
        let cos_bits = (cb & !swap) | ((sb ^ (1 << 63)) & swap);
        *so = f64::from_bits(sin_bits ^ negate);
        *co = f64::from_bits(cos_bits ^ negate);
    }
    (s, c)
}

/// The rare path: the standard library, lane by lane (kept out of line).
#[cold]
#[inline(never)]
fn sin_cos_batch_std(x: &[f64; BATCH]) -> ([f64; BATCH], [f64; BATCH]) {
    let mut s = [0.0; BATCH];
    let mut c = [1.0; BATCH];
    for ((xi, si), ci) in x.iter().zip(&mut s).zip(&mut c) {
        (*si, *ci) = xi.sin_cos();
    }
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_std_and_dq_core() {
        let n = 100_000;
        let mut worst: f64 = 0.0;
        for chunk in 0..n / BATCH {
            let q: Vec<f64> = (0..BATCH)
                .map(|i| -40.0 + 80.0 * ((chunk * BATCH + i) as f64) / n as f64)
                .collect();
            let (s, c) = sin_cos_batch(&q, 1.0);
            for i in 0..BATCH {
                let (se, ce) = q[i].sin_cos();
                worst = worst.max((s[i] - se).abs()).max((c[i] - ce).abs());
                let (sd, cd) = dq_core::sin_cos(q[i]);
                assert!(
                    (s[i] - sd).abs() <= 2.3e-16 && (c[i] - cd).abs() <= 2.3e-16,
                    "{}",
                    q[i]
                );
            }
        }
        assert!(worst <= 2.3e-16, "worst {worst:e}");
    }

    #[test]
    fn partial_batches_half_angles_and_fallback() {
        let (s, c) = sin_cos_batch(&[2.0, -3.0, 0.0], 0.5);
        assert!((s[0] - 1f64.sin()).abs() < 2e-16 && (c[1] - 1.5f64.cos()).abs() < 2e-16);
        assert_eq!((s[2], c[2]), (0.0, 1.0));
        assert_eq!((s[5], c[5]), (0.0, 1.0));
        let (s, c) = sin_cos_batch(&[1e7, 1.0], 1.0);
        assert_eq!((s[0], c[0]), 1e7f64.sin_cos());
        assert!((s[1] - 1f64.sin()).abs() < 2e-16);
        let (s, _) = sin_cos_batch(&[f64::NAN], 1.0);
        assert!(s[0].is_nan());
    }

    #[test]
    fn exact_quadrant_points() {
        let (s, c) = sin_cos_batch(&[0.0, -0.0, core::f64::consts::PI], 1.0);
        assert_eq!((s[0], c[0]), (0.0, 1.0));
        assert_eq!((s[1], c[1]), (0.0, 1.0));
        assert!((c[2] + 1.0).abs() < 1e-16 && s[2].abs() < 2e-16);
    }
}
