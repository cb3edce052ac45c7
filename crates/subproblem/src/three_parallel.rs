//! Arms with axes 2 ∥ 3 ∥ 4 whose axes 5 and 6 meet (the Universal Robots layout).
//!
//! With `x` the asked meeting point of axes 5 and 6 (`x₀` at zero) and rotations about the
//! three parallel axes keeping every `h₂` component:
//! - `h₂ᵀ R₁ᵀ (x − o₁) = h₂ᵀ (x₀ − o₁)`: subproblem 4 for `q₁`;
//! - `h₂ᵀ R₁ᵀ R₀₆ h₆ = h₂ᵀ R₅ h₆`: subproblem 4 for `q₅`;
//! - `R₆ᵀ R₅ᵀ h₂ = R₀₆ᵀ R₁ h₂`: subproblem 1 for `q₆`;
//! - `R₂R₃R₄ = R₁ᵀ R₀₆ R₆ᵀ R₅ᵀ`, one rotation about `h₂` by `q₂ ± q₃ ± q₄` (signs of the
//!   axes' directions): subproblem 1;
//! - the planar two-link part, `R₂((o₃ − o₂) + R₃(o₄ − o₃)) = z`: subproblem 3 for `q₃`,
//!   subproblem 1 for `q₂`; `q₄` is what remains of the sum.
//!
//! Two shoulders, two wrists, two elbows: 8 branches.

use crate::candidates::{Candidates, Target, angles_or_seed};
use crate::kinematics::{FAMILY_DOF, Kinematics};
use crate::sp::{sp1, sp3, sp4};
use crate::vector::{
    add, dot, mul_mm, mul_mtm, mul_mtv, mul_mv, neg, norm, rotation, sub, transpose,
};

/// Every branch of a three-parallel-axes arm for `target`, into `out`.
pub(crate) fn solve(
    k: &Kinematics,
    target: &Target,
    seed: &[f64; FAMILY_DOF],
    out: &mut Candidates,
) {
    let [h1, h2, h3, h4, h5, h6] = k.axes;
    let [o1, o2, o3, o4, ..] = k.points;
    let x0 = k.points[4];
    // Antiparallel axes turn the other way about h₂.
    let s3 = dot(h2, h3).signum();
    let s4 = dot(h2, h4).signum();
    let x = target.point_before_wrist(k, x0);
    let r06 = &target.r06;
    for &q1 in
        angles_or_seed(sp4(h2, sub(x, o1), neg(h1), dot(h2, sub(x0, o1))), seed[0]).as_slice()
    {
        let r1 = rotation(h1, q1);
        let r16 = mul_mtm(&r1, r06);
        let d5 = dot(h2, mul_mv(&r16, h6));
        for &q5 in angles_or_seed(sp4(h2, h6, h5, d5), seed[4]).as_slice() {
            let r5 = rotation(h5, q5);
            let seen = mul_mtv(&r16, h2);
            for &q6 in angles_or_seed(sp1(mul_mtv(&r5, h2), seen, neg(h6)), seed[5]).as_slice() {
                let r56 = mul_mm(&r5, &rotation(h6, q6));
                let r234 = mul_mm(&r16, &transpose(&r56));
                let sum = angles_or_seed(sp1(h5, mul_mv(&r234, h5), h2), 0.0).as_slice()[0];
                let z = sub(
                    sub(mul_mtv(&r1, sub(x, o1)), sub(o2, o1)),
                    mul_mv(&r234, sub(x0, o4)),
                );
                for &q3 in
                    angles_or_seed(sp3(sub(o4, o3), sub(o2, o3), h3, norm(z)), seed[2]).as_slice()
                {
                    let link = add(sub(o3, o2), mul_mv(&rotation(h3, q3), sub(o4, o3)));
                    for &q2 in angles_or_seed(sp1(link, z, h2), seed[1]).as_slice() {
                        let q4 = s4 * (sum - q2 - s3 * q3);
                        out.push([q1, q2, q3, q4, q5, q6]);
                    }
                }
            }
        }
    }
}
