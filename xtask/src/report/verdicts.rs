//! Verdicts: the thesis's claims judged from this run's numbers (nothing here is fixed text
//! that could disagree with the tables).

use crate::ik_stats::IkModel;
use crate::speed::Speed;

use super::gather::Deterministic;
use super::render::{e, ns, ratio};

/// "faster", "slower" or "about as fast" for a time ratio DQ / other, with a ±10 % band
/// for noise.
pub fn compare_speed(r: f64) -> String {
    if r < 0.9 {
        format!("DQ is faster ({:.2}× the speed)", 1.0 / r)
    } else if r > 1.1 {
        format!("DQ is slower ({r:.2}× the time)")
    } else {
        format!("about equal (ratio {r:.2}, within the ±10 % noise band)")
    }
}

/// "DQ is more/less precise" for two errors, with a factor-2 band for "alike".
pub fn compare_error(dq: f64, matrix: f64) -> String {
    let (a, b) = (e(dq), e(matrix));
    if dq < 0.5 * matrix {
        format!(
            "DQ is more precise ({a} vs {b}, {:.1}× smaller): the claim holds",
            matrix / dq
        )
    } else if dq > 2.0 * matrix {
        format!(
            "DQ is less precise ({a} vs {b}, {:.1}× larger): the claim does not hold",
            dq / matrix
        )
    } else {
        format!(
            "DQ and matrices are alike ({a} vs {b}, within a factor 2): the claim is not borne out"
        )
    }
}

/// The compactness claim judged from the stored floats per transform of a DQ, a 4×4 matrix,
/// a 3×4 `[R | t]` and the quaternion–translation pair.
pub fn compactness(dq: usize, m4: usize, m34: usize, qt: usize) -> String {
    let share = |other: usize| 100.0 * dq as f64 / other.max(1) as f64;
    let verdict = match (dq < m4, dq < m34) {
        (true, true) => "holds against matrices",
        (true, false) => "holds against the 4×4 matrix only",
        (false, true) => "holds against the 3×4 `[R | t]` only",
        (false, false) => "does not hold",
    };
    let pair = match qt.cmp(&dq) {
        std::cmp::Ordering::Less => "smaller still",
        std::cmp::Ordering::Equal => "as small",
        std::cmp::Ordering::Greater => "larger",
    };
    format!(
        "**Compactness** — {verdict}: a DQ stores {dq} numbers, {:.0} % of a 4×4 matrix ({m4}) and \
         {:.0} % of a 3×4 `[R | t]` ({m34}). The quaternion–translation pair is {pair} ({qt}).",
        share(m4),
        share(m34)
    )
}

/// The verdicts on the thesis's claims, computed from the numbers of this run.
pub fn verdicts(d: &Deterministic, s: &Speed, ik: &[IkModel], max_n: u64) -> Vec<String> {
    let mut out = Vec::new();
    let floats = |n: &str| {
        d.footprint
            .iter()
            .find(|f| f.name == n)
            .map_or(0, |f| f.floats)
    };
    let (dq, m4, m34, qt) = (
        floats("dq"),
        floats("matrix4"),
        floats("isometry3x4"),
        floats("quat_trans"),
    );
    out.push(compactness(dq, m4, m34, qt));
    let mut speed = Vec::new();
    for (what, dq_id, others) in [
        (
            "composition",
            "compose/dq",
            vec![
                ("nalgebra Matrix4", "compose/matrix4"),
                ("hand-written 3×4", "compose/isometry3x4"),
                ("quaternion + vector", "compose/quat_trans"),
            ],
        ),
        (
            "point transform",
            "transform_point/dq",
            vec![
                ("nalgebra Matrix4", "transform_point/matrix4"),
                ("hand-written 3×4", "transform_point/isometry3x4"),
                ("quaternion + vector", "transform_point/quat_trans"),
            ],
        ),
        (
            "UR5 FK (tip)",
            "fk/ur5_dq",
            vec![("matrix FK", "fk/ur5_matrix")],
        ),
        (
            "UR5 FK (all links)",
            "fk/ur5_all_links_dq",
            vec![("matrix FK", "fk/ur5_all_links_matrix")],
        ),
    ] {
        let parts: Vec<String> = others
            .iter()
            .filter_map(|(name, id)| {
                ratio(s.ns(dq_id), s.ns(id)).map(|r| format!("vs {name}: {}", compare_speed(r)))
            })
            .collect();
        speed.push(format!("{what} — {}", parts.join("; ")));
    }
    out.push(format!("**Speed** — {}.", speed.join(". ")));
    let ur5 = ik.iter().find(|m| m.stats.model == "ur5");
    if let Some(m) = ur5 {
        out.push(format!(
            "**IK** — the dual-quaternion closed form (all branches, checked) takes {} ns per UR5 pose against {} ns \
             for one answer of the numerical solver ({:.0}× faster), which solved {:.1} % of the poses.",
            ns(m.timing.analytic_ns),
            ns(m.timing.numeric_ns),
            m.timing.numeric_ns / m.timing.analytic_ns.max(1e-9),
            100.0 * m.stats.numeric_solved as f64 / m.stats.numeric_poses.max(1) as f64
        ));
    }
    let final_rot = |rep: &str, renorm: bool| {
        d.drift
            .iter()
            .find(|x| x.representation == rep && x.renormalized == renorm)
            .and_then(|x| x.points.last())
            .map(|p| p.rotation)
    };
    if let (Some(dq_raw), Some(m4_raw), Some(m34_raw), Some(qt_raw)) = (
        final_rot("dq", false),
        final_rot("matrix4", false),
        final_rot("isometry3x4", false),
        final_rot("quat_trans", false),
    ) {
        let best_matrix = m4_raw.min(m34_raw);
        let raw = compare_error(dq_raw, best_matrix);
        let renorm = match (
            final_rot("dq", true),
            final_rot("matrix4", true).zip(final_rot("isometry3x4", true)),
        ) {
            (Some(a), Some((b, c))) => format!(
                "; renormalised after every product (Gram–Schmidt for the matrices), {}",
                compare_error(a, b.min(c))
            ),
            _ => String::new(),
        };
        let cost = match (
            s.ns("renormalize/dq"),
            s.ns("renormalize/matrix4_gram_schmidt"),
            s.ns("renormalize/matrix4_svd"),
        ) {
            (Some(a), Some(b), Some(c)) => format!(
                ". Renormalising costs {} ns for a DQ vs {} ns (Gram–Schmidt) or {} ns (SVD) for a matrix",
                ns(a),
                ns(b),
                ns(c)
            ),
            _ => String::new(),
        };
        out.push(format!(
            "**Precision** (rotation error after {max_n} compositions, DQ vs the better matrix) — unnormalised, {raw} \
             (quaternion + vector: {}){renorm}{cost}.",
            e(qt_raw)
        ));
    }
    let final_translation = |rep: &str| {
        d.drift
            .iter()
            .find(|x| x.representation == rep && !x.renormalized)
            .and_then(|x| x.points.last())
            .map(|p| p.translation)
    };
    if let (Some(dq), Some(m4), Some(m34), Some(qt)) = (
        final_translation("dq"),
        final_translation("matrix4"),
        final_translation("isometry3x4"),
        final_translation("quat_trans"),
    ) {
        out.push(format!(
            "**Precision of the translation** (relative error after {max_n} unnormalised compositions) — against the \
             better matrix, {}; against the quaternion + vector pair ({}), DQ is {:.0}× {}.",
            compare_error(dq, m4.min(m34)),
            e(qt),
            if dq < qt { qt / dq } else { dq / qt },
            if dq < qt { "more precise" } else { "less precise" }
        ));
    }
    let fk_max =
        d.fk.iter()
            .map(|f| f.max_translation.max(f.max_rotation))
            .fold(0.0f64, f64::max);
    out.push(format!(
        "**FK agreement** — DQ and matrix FK agree to {} (largest difference over the nine models), i.e. at rounding level \
         for a single evaluation; the precision difference appears only over long products.",
        e(fk_max)
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compactness_follows_the_counts() {
        let today = compactness(8, 16, 12, 7);
        assert!(today.contains("holds against matrices"), "{today}");
        assert!(
            today.contains("50 %") && today.contains("67 %") && today.contains("smaller still")
        );
        assert!(compactness(16, 16, 12, 7).contains("does not hold"));
        assert!(compactness(13, 16, 12, 13).contains("4×4 matrix only"));
        assert!(compactness(8, 16, 12, 9).contains("is larger"));
    }

    #[test]
    fn speed_and_error_comparisons_take_every_side() {
        assert!(compare_speed(0.5).starts_with("DQ is faster (2.00×"));
        assert!(compare_speed(2.0).starts_with("DQ is slower (2.00×"));
        assert!(compare_speed(1.05).starts_with("about equal"));
        assert!(compare_error(1e-16, 1e-14).contains("the claim holds"));
        assert!(compare_error(1e-14, 1e-16).contains("does not hold"));
        assert!(compare_error(1e-15, 1.5e-15).contains("not borne out"));
    }
}
