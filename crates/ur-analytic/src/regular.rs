//! The closed form of [`crate::closed_form`] in the regular case, all eight branches at once.
//!
//! Regular: the two shoulder roots apart, the wrist away from θ5 ∈ {0, π}, and every elbow
//! either clearly within reach or clearly out of it. That is almost every pose; the others
//! (each boundary and singular family) go through the branch-by-branch code, which handles
//! them one by one.
//!
//! Here the same equations are written for lanes: the two shoulder roots side by side in
//! two-lane vectors (`wide`), every sine and cosine carried algebraically, and only the
//! twenty angles of the answer (θ1, θ5, θ6 and θ2+θ3+θ4 per shoulder, |θ3| per shoulder and
//! wrist, θ2 per branch) turned into angles, two at a time ([`dq_core::fast::atan2_lanes_regular`], checked once at the
//! end). No
//! angle is turned back into a sine and cosine: θ6 comes from the half-angle terms as a
//! difference of two angles, whose sine and cosine are products of theirs. Values stay in
//! lanes to the end (staging them in arrays of scalars would cost a store-forwarding stall
//! at every reload as a pair).

use core::f64::consts::PI;

use dq_core::fast::{atan2_lanes_regular, wrap_angle_lanes};
use wide::f64x2;

use crate::closed_form::{PoseTerms, WRIST_SINGULAR};
use crate::{Branch, IkSolution, IkSolutions, Sign, Singularity, Unreachable, UrGeometry};

/// The order of the roots, `+` then `−`: of the shoulder lanes (θ1 from `±√disc`) and of the
/// elbows.
const ROOTS: [Sign; 2] = [Sign::Positive, Sign::Negative];

#[inline(always)]
fn splat(v: f64) -> f64x2 {
    f64x2::splat(v)
}

/// The number of (sine, cosine) pairs turned into angles per pose: θ1, θ5/2, θ6 and θ234
/// per shoulder lane, then per wrist the three of [`elbow_pairs`].
const ANGLE_PAIRS: usize = 10;

/// Where the pairs of wrist `wrist` (0 or 1) start: |θ3|, then θ2 of elbow +, then θ2 of
/// elbow −.
const fn elbow_pairs(wrist: usize) -> usize {
    4 + 3 * wrist
}

/// `atan2(y, x)` lane by lane for all the pairs of one pose, which are finite and not both
/// zero by construction, written over `y`; returns the sum of all angles, which is finite
/// exactly when every angle is (a degenerate pair gives NaN).
///
/// Out of line and looped on purpose: the solve is long straight-line code, and inlining
/// ten copies of the arctangent (some 3 KiB of instructions) makes it bound by instruction
/// fetch on cores whose decoded-instruction cache it overflows (measured).
#[inline(never)]
fn atan2_pairs_over_y(y: &mut [f64x2; ANGLE_PAIRS], x: &[f64x2; ANGLE_PAIRS]) -> f64x2 {
    let mut check = splat(0.0);
    for (y, x) in y.iter_mut().zip(x) {
        *y = f64x2::new(atan2_lanes_regular(y.to_array(), x.to_array()));
        check += *y;
    }
    check
}

/// [`dq_core::wrap_angle`] lane by lane.
#[inline(always)]
fn wrap(a: f64x2) -> f64x2 {
    f64x2::new(wrap_angle_lanes(a.to_array()))
}

/// Writes all solutions of `terms`'s pose into the empty `out` and returns `true` when the
/// pose is regular; else leaves `out` untouched and returns `false` (the caller then solves
/// it branch by branch).
#[inline]
pub(crate) fn solve_regular(terms: PoseTerms, out: &mut IkSolutions) -> bool {
    let PoseTerms {
        geometry,
        r,
        n,
        o,
        p05,
        scale,
        slack,
        near_miss,
        ..
    } = terms;
    let UrGeometry {
        d1, a2, a3, d4, d5, ..
    } = geometry;

    // θ1: the two roots of s1·x5 − c1·y5 = d4, apart by more than the rounding slack.
    let radius2 = p05[0] * p05[0] + p05[1] * p05[1];
    let disc = radius2 - d4 * d4;
    let shoulder_slack = slack * (radius2.sqrt() + d4.abs());
    if disc <= shoulder_slack {
        return false;
    }
    let root = disc.sqrt();
    let k = f64x2::new([root, -root]);
    let (x5, y5) = (splat(p05[0]), splat(p05[1]));
    // |(x5·k − y5·d4, y5·k + x5·d4)|² = (x5² + y5²)(k² + d4²) = radius², so the division by
    // the radius² (ready early) normalises without a square root on the way.
    let inv_radius2 = splat(1.0 / radius2);
    let (c1, s1) = (
        (x5 * k - y5 * splat(d4)) * inv_radius2,
        (y5 * k + x5 * splat(d4)) * inv_radius2,
    );

    // Rotation of Q1⁻¹ · pose, e = Rx(π/2)* · Rz(θ1/2)* · r, with the half angle of θ1 by
    // the better-conditioned identity (as the branch-by-branch code) but left unnormalised:
    // (ch, sh) = λ·(cos, sin)(θ1/2) with λ² = 2 ± 2·c1 ∈ [2, 4]. Every later use of e is
    // a ratio or an angle, where λ cancels, so no square root and division wait here.
    let one = splat(1.0);
    let right_half = c1.simd_ge(splat(0.0));
    let (ch, sh) = (
        right_half.select(one + c1, s1),
        right_half.select(s1, one - c1),
    );
    let scale2 = ch * ch + sh * sh;
    let (w, x, y, z) = (splat(r.w), splat(r.x), splat(r.y), splat(r.z));
    let (w1, x1, y1, z1) = (
        ch * w + sh * z,
        ch * x + sh * y,
        ch * y - sh * x,
        ch * z - sh * w,
    );
    let h = splat(core::f64::consts::FRAC_1_SQRT_2);
    let (ew, ex, ey, ez) = (
        h * w1 + h * x1,
        h * x1 - h * w1,
        h * y1 + h * z1,
        h * z1 - h * y1,
    );
    // e/λ = Rz(θ234)·Ry(−θ5)·Rz(θ6): (ew, ez) = λ·cos(θ5/2)·(cos, sin)σ and
    // (ey, −ex) = λ·sin(θ5/2)·(cos, sin)δ, σ = (θ234 + θ6)/2, δ = (θ234 − θ6)/2.
    let (sin2, cos2) = (ex * ex + ey * ey, ew * ew + ez * ez);
    // Wrist singular: sin or cos of θ5/2 at most WRIST_SINGULAR (compared squared, × λ²).
    let limit = splat(WRIST_SINGULAR * WRIST_SINGULAR) * scale2;
    if (sin2.simd_le(limit) | cos2.simd_le(limit)).any() {
        return false;
    }
    let (sin_half, cos_half) = (sin2.sqrt(), cos2.sqrt());
    // θ6 = σ − δ and θ234 = σ + δ, from the products of their sines and cosines (scaled by
    // cos(θ5/2)·sin(θ5/2), which atan2 does not see); the wrist flip adds π to both.
    let (sin6, cos6) = (ez * ey + ew * ex, ew * ey - ez * ex);
    let (sin234, cos234) = (ez * ey - ew * ex, ew * ey + ez * ex);
    let unscale = one / (cos_half * sin_half);
    let (s6, c6) = (sin6 * unscale, cos6 * unscale);

    // The planar elbow per wrist sign (θ6 + π turns the joint-5 axis z4 = −s6·x6 − c6·y6
    // around): its target (px, py) in frame 1, then cos θ3; for each elbow the (sine,
    // cosine) of θ2, scaled by the reach².
    let t = [0, 1, 2].map(|j| s6 * splat(n[j]) + c6 * splat(o[j]));
    let along = c1 * t[0] + s1 * t[1];
    let (d5v, a2a3) = (splat(d5), (a2 * a3).abs());
    let mut reachable = [[false; 2]; 2];
    let mut closest_cos3 = f64::INFINITY;
    let mut y = [s1, sin_half, sin6, sin234, one, one, one, one, one, one];
    let mut x = [c1, cos_half, cos6, cos234, one, one, one, one, one, one];
    for (wrist, wrist_sign) in [1.0, -1.0].into_iter().enumerate() {
        let sign = splat(wrist_sign);
        let px = k + d5v * (sign * along);
        let py = (splat(p05[2]) + d5v * (sign * t[2])) - splat(d1);
        let reach2 = px * px + py * py;
        let cos3 = (reach2 - splat(a2 * a2) - splat(a3 * a3)) * splat(0.5 / (a2 * a3));
        // The branch-by-branch tests `excess > near_miss·scale·L` and `excess ≥ −slack·L`
        // (L the reach), compared squared so that no square root of L is needed.
        let excess = (cos3.abs() - one) * splat(a2a3);
        let excess2 = excess * excess;
        let zero = splat(0.0);
        let out_of_reach =
            excess.simd_gt(zero) & excess2.simd_gt(splat((near_miss * scale).powi(2)) * reach2);
        let on_boundary =
            !out_of_reach & (excess.simd_ge(zero) | excess2.simd_le(splat(slack * slack) * reach2));
        if on_boundary.any() {
            return false;
        }
        let cos3_abs = cos3.abs().to_array();
        closest_cos3 = closest_cos3.min(cos3_abs[0]).min(cos3_abs[1]);
        let out = out_of_reach.to_array();
        reachable[wrist] = [out[0] == 0.0, out[1] == 0.0];
        // Lanes out of reach get a harmless stand-in (they are not read back).
        let cos3 = out_of_reach.select(one, cos3);
        let sin3_abs = ((one - cos3) * (one + cos3)).sqrt();
        let ka = splat(a2) + splat(a3) * cos3;
        let kb = splat(a3) * sin3_abs;
        // Elbow +: sin θ3 = +|sin θ3|; elbow −: the products with it change sign.
        let at = elbow_pairs(wrist);
        (y[at], x[at]) = (sin3_abs, cos3);
        (y[at + 1], x[at + 1]) = (py * ka - px * kb, px * ka + py * kb);
        (y[at + 2], x[at + 2]) = (py * ka + px * kb, px * ka - py * kb);
    }

    let check = atan2_pairs_over_y(&mut y, &x);
    let angles = y;
    if !(check * splat(0.0)).simd_eq(splat(0.0)).all() {
        return false;
    }
    let theta1 = angles[0].to_array();
    let beta = (splat(2.0) * angles[1]).to_array();
    // atan2 gives [−π, π]: the wrapped angle is π at −π; turned by π, it is in [0, 2π].
    let pi = splat(PI);
    let theta6 = [
        angles[2].simd_eq(-pi).select(pi, angles[2]).to_array(),
        wrap(angles[2] + pi).to_array(),
    ];
    // Per wrist and elbow (index 2·wrist + elbow): θ2, θ3, θ4 for both shoulder lanes.
    let joints: [[[f64; 2]; 3]; 4] = core::array::from_fn(|index| {
        let (wrist, elbow) = (index / 2, index % 2);
        let at = elbow_pairs(wrist);
        let theta3 = if elbow == 0 { angles[at] } else { -angles[at] };
        let theta2 = angles[at + 1 + elbow];
        let theta234 = angles[3] + splat(if wrist == 0 { 0.0 } else { PI });
        [theta2, theta3, wrap(theta234 - theta2 - theta3)].map(f64x2::to_array)
    });

    let mut writer = out.kept_writer();
    for (lane, shoulder) in ROOTS.into_iter().enumerate() {
        for (wrist, wrist_sign) in [Sign::Negative, Sign::Positive].into_iter().enumerate() {
            // θ5 = ±β with β ∈ [0, π]: only −π needs wrapping.
            let theta5 = wrist_sign.as_f64() * beta[lane];
            for (elbow, elbow_sign) in ROOTS.into_iter().enumerate() {
                let [theta2, theta3, theta4] = joints[2 * wrist + elbow];
                let solution = IkSolution {
                    joints: [
                        theta1[lane],
                        theta2[lane],
                        theta3[lane],
                        theta4[lane],
                        if theta5 == -PI { PI } else { theta5 },
                        theta6[wrist][lane],
                    ],
                    branch: Branch {
                        shoulder,
                        wrist: wrist_sign,
                        elbow: elbow_sign,
                    },
                    singularity: Singularity::default(),
                    residual: f64::NAN,
                };
                writer.push(solution, reachable[wrist][lane]);
            }
        }
    }
    writer.finish();
    if out.is_empty() {
        out.set_unreachable(Unreachable::ElbowOutOfReach {
            cos_theta3: closest_cos3,
        });
    }
    true
}

#[cfg(test)]
mod tests {
    use super::solve_regular;
    use crate::closed_form::{NEAR_MISS, PoseTerms};
    use crate::{IkSolutions, UrGeometry, UrSolver};
    use rand::{RngExt, SeedableRng};
    use rand_pcg::Pcg64;

    /// The regular path and the branch-by-branch path are two codings of the same
    /// equations: on random joints of all nine models they must give the same solutions
    /// (branches, order, joints to rounding), and the regular one must serve nearly all poses.
    #[test]
    fn regular_path_agrees_with_the_branch_by_branch_path() {
        let mut rng = Pcg64::seed_from_u64(7);
        let mut unit = || rng.random::<f64>();
        for (name, geometry) in UrGeometry::MODELS {
            let solver = UrSolver::new(geometry).unwrap();
            let (mut regular, trials) = (0, 20_000);
            for _ in 0..trials {
                let q: [f64; 6] = core::array::from_fn(|_| (2.0 * unit() - 1.0) * 3.2);
                let pose = solver.fk(&q);
                let terms = PoseTerms::new(&geometry, &pose, 0.0, NEAR_MISS).unwrap();
                let (mut fast, mut slow) = (IkSolutions::new(), IkSolutions::new());
                terms.solve_by_branches(&mut slow);
                if !solve_regular(terms, &mut fast) {
                    assert!(fast.is_empty());
                    continue;
                }
                regular += 1;
                assert_eq!(fast.len(), slow.len(), "{name} {q:?}");
                assert_eq!(fast.unreachable(), slow.unreachable());
                for (a, b) in fast.iter().zip(slow.iter()) {
                    assert_eq!((a.branch, a.singularity), (b.branch, b.singularity));
                    // Each reproduces the pose; the two agree to rounding, amplified near the
                    // elbow and wrist singularities (the Jacobian's determinant is
                    // proportional to sin θ3 · sin θ5).
                    let d = solver.fk(&a.joints).distance(pose);
                    assert!(d.within(1e-12, 1e-12), "{name} {q:?}: residual {d:?}");
                    let conditioning = (a.joints[2].sin() * a.joints[4].sin()).abs();
                    let bound = 1e-12 + 1e-14 / conditioning;
                    for (x, y) in a.joints.iter().zip(b.joints) {
                        let gap = crate::wrap_angle(x - y).abs();
                        assert!(
                            gap < bound,
                            "{name} {q:?}: {:?} vs {:?}",
                            a.joints,
                            b.joints
                        );
                    }
                }
            }
            assert!(
                regular * 100 >= trials * 99,
                "{name}: {regular} of {trials} regular"
            );
        }
    }

    #[test]
    fn special_poses_leave_the_regular_path() {
        let solver = UrSolver::new(UrGeometry::UR5).unwrap();
        // Wrist singular (θ5 = 0), elbow stretched (θ3 = 0), both exactly.
        for q in [
            [0.3, -1.0, 1.2, 0.4, 0.0, 0.5],
            [0.3, -1.0, 0.0, 0.4, 0.9, 0.5],
        ] {
            let terms = PoseTerms::new(&UrGeometry::UR5, &solver.fk(&q), 0.0, NEAR_MISS).unwrap();
            let mut out = IkSolutions::new();
            assert!(!solve_regular(terms, &mut out));
            assert!(out.is_empty());
        }
    }
}
