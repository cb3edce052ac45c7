//! `cargo xtask report`: runs every measurement and writes `report.md`, `index.html` and
//! the SVG plots into the output folder.

use std::path::{Path, PathBuf};
use std::time::Instant;

use dq_core::UnitDualQuaternion;
use dqk_benches::{Matrix3x4, QuatTrans};
use indicatif::{ProgressBar, ProgressStyle};
use nalgebra::{Isometry3, Matrix4};

use crate::ReportError;
use crate::collision::{self, CollisionStats};
use crate::doc::{Block, to_html, to_markdown};
use crate::drift::{self, DriftSeries};
use crate::fk_agreement::{self, FkAgreement};
use crate::ik_stats::{self, IkModel, IkModelStats, RESIDUAL_BINS, residual_bin_label};
use crate::machine::{self, Machine};
use crate::plots::{self, Series};
use crate::speed::{self, BATCH_POSES, Speed};
use crate::timing::Budget;

/// What to run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Smaller sample sizes and shorter timing (under a minute).
    pub quick: bool,
    /// Seed of every random input (same seed ⇒ same non-timing numbers).
    pub seed: u64,
    /// Output folder.
    pub out: PathBuf,
    /// The `robots/` folder with the nine URDFs.
    pub robots: PathBuf,
    /// The workspace root (for the git revision).
    pub root: PathBuf,
}

/// Screws of the drift section, quick and full (the run is cheap).
const DRIFT_SCREWS: usize = 16;

/// Sample sizes of the non-timing sections.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sizes {
    /// Joint vectors per model in the FK agreement.
    pub fk_samples: usize,
    /// Poses per model for the closed-form IK.
    pub ik_poses: usize,
    /// Of those, poses per model for the numerical IK.
    pub numeric_poses: usize,
    /// Largest composition count of the drift section.
    pub drift_max_n: u64,
    /// Screws of the drift section (medians are reported).
    pub drift_screws: usize,
    /// Poses per model of the self-collision section.
    pub collision_poses: usize,
}

impl Sizes {
    /// `--quick`.
    pub const QUICK: Self = Self {
        fk_samples: 10_000,
        ik_poses: 10_000,
        numeric_poses: 1_000,
        drift_max_n: 1_000_000,
        drift_screws: DRIFT_SCREWS,
        collision_poses: 1_000,
    };
    /// The full report.
    pub const FULL: Self = Self {
        fk_samples: 100_000,
        ik_poses: 100_000,
        numeric_poses: 100_000,
        drift_max_n: 1_000_000,
        drift_screws: DRIFT_SCREWS,
        collision_poses: 10_000,
    };
}

/// Floats per transform of one representation.
#[derive(Clone, Debug, PartialEq)]
pub struct Footprint {
    /// Representation (bench ID suffix).
    pub name: &'static str,
    /// What it stores.
    pub what: &'static str,
    /// f64 values per transform (from `size_of`).
    pub floats: usize,
}

/// The footprint table, from the types' sizes.
pub fn footprints() -> Vec<Footprint> {
    let floats = |bytes: usize| bytes / size_of::<f64>();
    vec![
        Footprint {
            name: "dq",
            what: "unit dual quaternion `q_r + ε q_d`",
            floats: floats(size_of::<UnitDualQuaternion>()),
        },
        Footprint {
            name: "matrix4",
            what: "nalgebra `Matrix4` (homogeneous 4×4)",
            floats: floats(size_of::<Matrix4<f64>>()),
        },
        Footprint {
            name: "isometry3x4",
            what: "`[R | t]` on plain arrays",
            floats: floats(size_of::<Matrix3x4>()),
        },
        Footprint {
            name: "quat_trans",
            what: "unit quaternion + translation",
            floats: floats(size_of::<QuatTrans>()),
        },
        Footprint {
            name: "na_isometry3",
            what: "nalgebra `Isometry3`",
            floats: floats(size_of::<Isometry3<f64>>()),
        },
    ]
}

/// Everything that must be identical between two runs with the same seed.
#[derive(Clone, Debug, PartialEq)]
pub struct Deterministic {
    /// Section 1.
    pub footprint: Vec<Footprint>,
    /// Section 3 (errors).
    pub drift: Vec<DriftSeries>,
    /// Section 4.
    pub fk: Vec<FkAgreement>,
    /// Section 5 (without timings).
    pub ik: Vec<IkModelStats>,
    /// Section 6.
    pub collision: Vec<CollisionStats>,
}

fn bar(len: usize, what: &str) -> ProgressBar {
    let p = ProgressBar::new(len as u64);
    if let Ok(style) = ProgressStyle::with_template("{prefix:>14} [{bar:30}] {pos}/{len} {msg}") {
        p.set_style(style.progress_chars("=> "));
    }
    p.set_prefix(what.to_owned());
    p
}

/// Runs the non-timing sections (and collects the IK timings on the way).
pub fn deterministic(
    sizes: &Sizes,
    seed: u64,
    robots: &Path,
    show_progress: bool,
) -> Result<(Deterministic, Vec<IkModel>), ReportError> {
    let hidden = |p: ProgressBar| {
        if !show_progress {
            p.set_draw_target(indicatif::ProgressDrawTarget::hidden());
        }
        p
    };
    let p = hidden(bar(1, "drift"));
    let drift = drift::run(&drift::screws(sizes.drift_screws, seed), sizes.drift_max_n);
    p.finish_and_clear();
    let fk = fk_agreement::run(robots, sizes.fk_samples, seed)?;
    let p = hidden(bar(ur_analytic::UrGeometry::MODELS.len(), "IK"));
    let ik = ik_stats::run(
        sizes.ik_poses,
        sizes.numeric_poses,
        seed.wrapping_add(100),
        &p,
    )?;
    p.finish_and_clear();
    let p = hidden(bar(ur_analytic::UrGeometry::MODELS.len(), "self-collision"));
    let collision = collision::run(robots, sizes.collision_poses, seed.wrapping_add(200), &p)?;
    p.finish_and_clear();
    Ok((
        Deterministic {
            footprint: footprints(),
            drift,
            fk,
            ik: ik.iter().map(|m| m.stats.clone()).collect(),
            collision,
        },
        ik,
    ))
}

fn e(x: f64) -> String {
    if x == 0.0 {
        "0".to_owned()
    } else {
        format!("{x:.2e}")
    }
}

fn ns(x: f64) -> String {
    if x >= 1000.0 {
        format!("{:.0}", x)
    } else if x >= 10.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.2}")
    }
}

fn ratio(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => Some(a / b),
        _ => None,
    }
}

fn ratio_text(r: Option<f64>) -> String {
    r.map_or_else(|| "—".to_owned(), |r| format!("{r:.2}"))
}

/// "faster", "slower" or "about as fast" for a time ratio DQ / other, with a ±10 % band
/// for noise.
fn compare_speed(r: f64) -> String {
    if r < 0.9 {
        format!("DQ is faster ({:.2}× the speed)", 1.0 / r)
    } else if r > 1.1 {
        format!("DQ is slower ({r:.2}× the time)")
    } else {
        format!("about equal (ratio {r:.2}, within the ±10 % noise band)")
    }
}

const REPRESENTATIONS: [&str; 5] = ["dq", "matrix4", "isometry3x4", "quat_trans", "na_isometry3"];

fn footprint_blocks(d: &Deterministic) -> Vec<Block> {
    let rows = d
        .footprint
        .iter()
        .map(|f| {
            vec![
                format!("`{}`", f.name),
                f.what.to_owned(),
                f.floats.to_string(),
                (f.floats * 8).to_string(),
                f.floats.saturating_sub(6).to_string(),
            ]
        })
        .collect();
    vec![
        Block::Heading(2, "1. Footprint".into()),
        Block::Paragraph(
            "Storage per rigid transform (6 degrees of freedom). \"Redundant\" = stored numbers − 6: \
             constraints the representation must keep (unit norms, orthogonality, a constant row)."
                .into(),
        ),
        Block::Table(
            vec!["representation".into(), "stores".into(), "f64 values".into(), "bytes".into(), "redundant".into()],
            rows,
        ),
    ]
}

fn speed_blocks(s: &Speed, budget: &Budget, load: (&str, &str)) -> Vec<Block> {
    let mut blocks = vec![
        Block::Heading(2, "2. Speed".into()),
        Block::Paragraph(format!(
            "Every criterion bench ID, measured in this run by the report's own loop (same fixtures and \
             functions as `benches/`): calibrated batches of ≥ {} ms, {} ms warm-up, median of {} batches; \
             the whole table is measured {} time(s) and each ID keeps its fastest round (interference from other \
             processes only adds time); \"spread\" is the interquartile range of that round's batches over its median. Single thread except \
             `ik/batch_10k_ur5` (all cores; ns per pose of the {BATCH_POSES}-pose batch). Load average \
             (1/5/15 min) at the start: {}, at the end: {} — the machine is shared, so timings are noisy.",
            budget.batch.as_millis(),
            budget.warm_up.as_millis(),
            budget.batches,
            budget.rounds,
            load.0,
            load.1
        )),
    ];
    let mut rows = Vec::new();
    for op in ["compose", "transform_point"] {
        let t = |r: &str| s.ns(&format!("{op}/{r}"));
        let mut row = vec![format!("`{op}`")];
        row.extend(REPRESENTATIONS.iter().map(|r| t(r).map_or("—".into(), ns)));
        row.push(ratio_text(ratio(t("dq"), t("matrix4"))));
        row.push(ratio_text(ratio(t("dq"), t("isometry3x4"))));
        row.push(ratio_text(ratio(t("dq"), t("quat_trans"))));
        rows.push(row);
    }
    let mut header = vec!["operation (ns/op)".to_owned()];
    header.extend(REPRESENTATIONS.iter().map(|r| format!("`{r}`")));
    header.extend([
        "DQ : Matrix4".into(),
        "DQ : 3×4".into(),
        "DQ : quat_trans".into(),
    ]);
    blocks.push(Block::Table(header, rows));
    let fk_rows = [
        ("tip", "fk/ur5_dq", "fk/ur5_matrix"),
        (
            "all link frames",
            "fk/ur5_all_links_dq",
            "fk/ur5_all_links_matrix",
        ),
    ]
    .iter()
    .map(|(what, dq, m)| {
        vec![
            format!("UR5 FK, {what}"),
            s.ns(dq).map_or("—".into(), ns),
            s.ns(m).map_or("—".into(), ns),
            ratio_text(ratio(s.ns(dq), s.ns(m))),
        ]
    })
    .collect();
    blocks.push(Block::Table(
        vec![
            "forward kinematics (ns)".into(),
            "DQ".into(),
            "matrix (`chain`'s R, t steps, specialised like the DQ ones)".into(),
            "DQ : matrix".into(),
        ],
        fk_rows,
    ));
    blocks.push(Block::Plot(
        "speed.svg".into(),
        "Composition and point transform, ns per operation (lower is better)".into(),
    ));
    blocks.push(Block::Paragraph("All bench IDs:".into()));
    blocks.push(Block::Table(
        vec!["bench ID".into(), "ns/op".into(), "spread".into()],
        s.rows
            .iter()
            .map(|r| {
                vec![
                    format!("`{}`", r.id),
                    ns(r.timing.ns),
                    format!("{:.0} %", 100.0 * r.timing.spread),
                ]
            })
            .collect(),
    ));
    blocks
}

fn at(series: &DriftSeries, n: u64) -> Option<&drift::DriftPoint> {
    series.points.iter().find(|p| p.n == n)
}

fn drift_blocks(d: &Deterministic, sizes: &Sizes, speed: Option<&Speed>) -> Vec<Block> {
    let max_n = sizes.drift_max_n;
    let step = drift::STEP;
    let mid = 1000.min(max_n);
    let mut blocks = vec![
        Block::Heading(2, "3. Numerical drift".into()),
        Block::Paragraph(format!(
            "A screw motion T composed with itself N times, `acc = acc · T`, in each representation — optionally renormalised after every \
             product (DQ `normalize`; quaternion normalisation; Gram–Schmidt of the rotation block for the \
             matrices) — against the exact N-fold screw (rotation N·θ about the same axis, reduced modulo 2π \
             in double-double arithmetic, and slide N·d). {} screws: axis direction {:?} through {:?}, {} rad and \
             {} m per step, and {} more with random axis, point in [−0.5, 0.5)³ m, angle in [0.1, 3) rad and slide \
             in [−2, 2) mm per step; the figures are medians over the screws (the largest rotation error is shown \
             too). Rotation error: Frobenius norm of R − R_exact (R read as the user would, without normalising); \
             translation error relative to |t_exact|; constraint violation: √((|q_r|² − 1)² + (2 q_r·q_d)²) for \
             a DQ, ‖RᵀR − I‖_F for a matrix, ||q|² − 1| for the pair.",
            sizes.drift_screws,
            step.axis,
            step.point,
            step.angle,
            step.slide,
            sizes.drift_screws.saturating_sub(1)
        )),
    ];
    let rows = d
        .drift
        .iter()
        .map(|s| {
            let get = |n: u64, f: fn(&drift::DriftPoint) -> f64| {
                at(s, n).map_or("—".into(), |p| e(f(p)))
            };
            vec![
                s.label(),
                get(mid, |p| p.rotation),
                get(max_n, |p| p.rotation),
                get(max_n, |p| p.rotation_max),
                get(mid, |p| p.translation),
                get(max_n, |p| p.translation),
                get(max_n, |p| p.constraint),
            ]
        })
        .collect();
    blocks.push(Block::Table(
        vec![
            "representation".into(),
            format!("rotation, N = {mid}"),
            format!("rotation, N = {max_n}"),
            format!("worst rotation, N = {max_n}"),
            format!("translation (rel.), N = {mid}"),
            format!("translation (rel.), N = {max_n}"),
            format!("constraint violation, N = {max_n}"),
        ],
        rows,
    ));
    blocks.push(Block::Plot(
        "drift_rotation.svg".into(),
        "Median rotation error vs N (log–log); thin lines with dots: renormalised every step"
            .into(),
    ));
    blocks.push(Block::Plot(
        "drift_translation.svg".into(),
        "Median relative translation error vs N (log–log)".into(),
    ));
    if let Some(s) = speed {
        let compose = |r: &str| s.ns(&format!("compose/{r}"));
        let rows = [
            (
                "dq",
                "renormalize/dq",
                "DQ `normalize` (restores |q_r| = 1 and q_r·q_d = 0)",
            ),
            (
                "quat_trans",
                "renormalize/quat_trans",
                "quaternion normalisation",
            ),
            (
                "isometry3x4",
                "renormalize/isometry3x4_gram_schmidt",
                "Gram–Schmidt on `[R | t]`",
            ),
            (
                "matrix4",
                "renormalize/matrix4_gram_schmidt",
                "Gram–Schmidt on `Matrix4`",
            ),
            (
                "matrix4",
                "renormalize/matrix4_svd",
                "SVD polar factor on `Matrix4`",
            ),
        ]
        .iter()
        .map(|(rep, id, what)| {
            vec![
                what.to_string(),
                s.ns(id).map_or("—".into(), ns),
                ratio_text(ratio(s.ns(id), compose(rep))),
            ]
        })
        .collect();
        blocks.push(Block::Paragraph("Cost of renormalising once:".into()));
        blocks.push(Block::Table(
            vec![
                "renormalisation".into(),
                "ns".into(),
                "÷ one composition in the same representation".into(),
            ],
            rows,
        ));
    }
    blocks
}

fn fk_blocks(d: &Deterministic, sizes: &Sizes) -> Vec<Block> {
    vec![
        Block::Heading(2, "4. Forward kinematics agreement".into()),
        Block::Paragraph(format!(
            "`Chain::fk` (dual quaternions) against `Chain::fk_matrix` (homogeneous matrices, built independently \
             from the same URDF), `base` → `tool0` of `robots/<model>.urdf`, {} joint vectors uniform in [−π, π)⁶ \
             per model.",
            sizes.fk_samples
        )),
        Block::Table(
            vec![
                "model".into(),
                "max |Δt| (m)".into(),
                "rms |Δt| (m)".into(),
                "max ‖ΔR‖_F".into(),
                "rms ‖ΔR‖_F".into(),
            ],
            d.fk.iter()
                .map(|f| {
                    vec![
                        f.model.to_owned(),
                        e(f.max_translation),
                        e(f.rms_translation),
                        e(f.max_rotation),
                        e(f.rms_rotation),
                    ]
                })
                .collect(),
        ),
    ]
}

fn ik_blocks(d: &Deterministic, sizes: &Sizes) -> Vec<Block> {
    let mut header = vec!["model".to_owned()];
    header.extend((0..=ur_analytic::MAX_SOLUTIONS).map(|k| format!("{k} sol.")));
    header.extend([
        "generator recovered".into(),
        "max residual".into(),
        "max matrix-FK check".into(),
    ]);
    let count_rows =
        d.ik.iter()
            .map(|m| {
                let mut row = vec![m.model.to_owned()];
                row.extend(m.counts.iter().map(|c| c.to_string()));
                row.push(format!(
                    "{:.3} %",
                    100.0 * m.recovered as f64 / m.poses.max(1) as f64
                ));
                row.push(e(m.max_residual));
                row.push(e(m.max_matrix_check));
                row
            })
            .collect();
    let mut res_header = vec!["model".to_owned()];
    res_header.extend((0..RESIDUAL_BINS).map(residual_bin_label));
    let res_rows =
        d.ik.iter()
            .map(|m| {
                let mut row = vec![m.model.to_owned()];
                row.extend(m.residuals.iter().map(|c| c.to_string()));
                row
            })
            .collect();
    vec![
        Block::Heading(2, "5. Inverse kinematics".into()),
        Block::Paragraph(format!(
            "`UrSolver::solve` (closed form, answers checked) on {} poses per model: FK of joint vectors uniform \
             in [−π, π)⁶. \"Generator recovered\": the joint vector the pose came from is among the answers (up to \
             2π, 1e-6 rad). Residual: the solver's own pose error (max of metres and radians); \"matrix-FK check\": \
             every answer re-evaluated with the independent matrix FK of the DH chain.",
            sizes.ik_poses
        )),
        Block::Paragraph("Solution counts (poses with k solutions):".into()),
        Block::Table(header, count_rows),
        Block::Paragraph(
            "Residual histogram (solutions per decade; bin `1eK` is [1eK, 1eK+1)):".into(),
        ),
        Block::Table(res_header, res_rows),
        Block::Plot(
            "ik_residuals.svg".into(),
            "IK residual distribution per model (fraction of solutions per decade)".into(),
        ),
        Block::Plot(
            "ik_solution_counts.svg".into(),
            "Number of IK solutions per pose (fraction of poses)".into(),
        ),
    ]
}

fn ik_timing_blocks(ik: &[IkModel], sizes: &Sizes) -> Vec<Block> {
    let rows = ik
        .iter()
        .map(|m| {
            let s = &m.stats;
            vec![
                s.model.to_owned(),
                ns(m.timing.analytic_ns),
                ns(m.timing.numeric_ns),
                format!(
                    "{:.0}",
                    m.timing.numeric_ns / m.timing.analytic_ns.max(1e-9)
                ),
                format!(
                    "{} / {} ({:.3} %)",
                    s.numeric_solved,
                    s.numeric_poses,
                    100.0 * s.numeric_solved as f64 / s.numeric_poses.max(1) as f64
                ),
                format!("{:.2}", s.numeric_mean_restarts),
            ]
        })
        .collect();
    vec![
        Block::Paragraph(format!(
            "Closed form against the generic numerical solver `chain::NumericIk` (default settings: LM, \
             1e-10 m / 1e-10 rad, ≤ 50 restarts, start at the zero vector) on the first {} of the same poses per \
             model (fewer than for the closed form because it is slower); one thread each. The closed form returns \
             every branch, the numerical solver one.",
            sizes.numeric_poses
        )),
        Block::Table(
            vec![
                "model".into(),
                "closed form ns/pose (all branches)".into(),
                "numerical ns/pose".into(),
                "numerical ÷ closed form".into(),
                "numerical solved".into(),
                "mean restarts".into(),
            ],
            rows,
        ),
    ]
}

fn collision_blocks(d: &Deterministic, sizes: &Sizes) -> Vec<Block> {
    let pct = |a: usize, b: usize| format!("{a} ({:.1} %)", 100.0 * a as f64 / b.max(1) as f64);
    let rows = d
        .collision
        .iter()
        .map(|c| {
            vec![
                c.model.to_owned(),
                c.branches.to_string(),
                pct(c.free_branches, c.branches),
                pct(c.poses_with_free_branch, c.poses),
                pct(c.poses_all_free, c.poses),
                pct(c.generator_free, c.poses),
            ]
        })
        .collect();
    vec![
        Block::Heading(2, "6. Self-collision".into()),
        Block::Paragraph(format!(
            "{} poses per model: FK of the URDF chain (`base` → `tool0`) at joint vectors uniform in [−π, π)⁶; \
             every branch of `UrSolver::from_chain(..).solve` checked with `collide::CollisionModel` (the shipped \
             primitive collision geometry of `robots/<model>.urdf`, exact mode, adjacent links skipped, no \
             environment). The generating joint vector itself is checked too (random joint vectors often put the \
             arm through itself).",
            sizes.collision_poses
        )),
        Block::Table(
            vec![
                "model".into(),
                "branches".into(),
                "collision-free branches".into(),
                "poses with a free branch".into(),
                "poses with all branches free".into(),
                "generating vector free".into(),
            ],
            rows,
        ),
    ]
}

fn machine_blocks(m: &Machine, quick: bool, seed: u64, elapsed: f64) -> Vec<Block> {
    vec![
        Block::Heading(2, "7. Machine".into()),
        Block::List(vec![
            format!("CPU: {}", m.cpu),
            format!("logical CPUs available: {}", m.cores),
            format!("load average at the end (1/5/15 min): {}", m.load_average),
            format!("date: {}", m.date),
            format!("git revision: `{}`", m.revision),
            format!(
                "mode: {}; seed {seed}; run time {elapsed:.1} s",
                if quick { "`--quick`" } else { "full" }
            ),
        ]),
    ]
}

/// "DQ is more/less precise" for two errors, with a factor-2 band for "alike".
fn compare_error(dq: f64, matrix: f64) -> String {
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
    out.push(format!(
        "**Compactness** — holds against matrices: a DQ stores {dq} numbers, {:.0} % of a 4×4 matrix ({m4}) and \
         {:.0} % of a 3×4 `[R | t]` ({m34}). The quaternion–translation pair is smaller still ({qt}).",
        100.0 * dq as f64 / m4 as f64,
        100.0 * dq as f64 / m34 as f64
    ));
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

/// Writes the SVG plots.
fn plots(out: &Path, d: &Deterministic, s: &Speed) -> Result<(), ReportError> {
    let floor = 1e-18;
    let curve = |f: fn(&drift::DriftPoint) -> f64| {
        d.drift
            .iter()
            .map(|x| Series {
                label: x.label(),
                points: x.points.iter().map(|p| (p.n as f64, f(p))).collect(),
            })
            .collect::<Vec<_>>()
    };
    plots::log_log(
        &out.join("drift_rotation.svg"),
        "Rotation drift of N-fold composition",
        "N (compositions)",
        "‖R − R_exact‖_F",
        floor,
        &curve(|p| p.rotation),
    )?;
    plots::log_log(
        &out.join("drift_translation.svg"),
        "Translation drift of N-fold composition",
        "N (compositions)",
        "|t − t_exact| / |t_exact|",
        floor,
        &curve(|p| p.translation),
    )?;
    let categories = vec!["compose".to_owned(), "transform_point".to_owned()];
    let series: Vec<(String, Vec<f64>)> = REPRESENTATIONS
        .iter()
        .map(|r| {
            (
                r.to_string(),
                categories
                    .iter()
                    .map(|c| s.ns(&format!("{c}/{r}")).unwrap_or(0.0))
                    .collect(),
            )
        })
        .collect();
    plots::grouped_bars(
        &out.join("speed.svg"),
        "ns per operation",
        "ns",
        &categories,
        &series,
    )?;
    let bins: Vec<String> = (0..RESIDUAL_BINS).map(residual_bin_label).collect();
    let per_model = |f: fn(&IkModelStats) -> Vec<f64>| {
        d.ik.iter()
            .map(|m| (m.model.to_owned(), f(m)))
            .collect::<Vec<_>>()
    };
    plots::grouped_bars(
        &out.join("ik_residuals.svg"),
        "IK residuals (fraction of solutions)",
        "fraction",
        &bins,
        &per_model(|m| {
            let total = m.residuals.iter().sum::<usize>().max(1) as f64;
            m.residuals.iter().map(|&c| c as f64 / total).collect()
        }),
    )?;
    let counts: Vec<String> = (0..=ur_analytic::MAX_SOLUTIONS)
        .map(|k| k.to_string())
        .collect();
    plots::grouped_bars(
        &out.join("ik_solution_counts.svg"),
        "IK solutions per pose (fraction of poses)",
        "fraction",
        &counts,
        &per_model(|m| {
            let total = m.poses.max(1) as f64;
            m.counts.iter().map(|&c| c as f64 / total).collect()
        }),
    )?;
    Ok(())
}

/// The Markdown of the non-timing sections (used by the reproducibility test).
#[cfg(test)]
pub fn deterministic_markdown(d: &Deterministic, sizes: &Sizes) -> String {
    let mut blocks = footprint_blocks(d);
    blocks.extend(drift_blocks(d, sizes, None));
    blocks.extend(fk_blocks(d, sizes));
    blocks.extend(ik_blocks(d, sizes));
    blocks.extend(collision_blocks(d, sizes));
    to_markdown(&blocks)
}

/// Runs the whole report and writes its files; returns the paths written.
pub fn run(options: &Options) -> Result<Vec<PathBuf>, ReportError> {
    let started = Instant::now();
    let load_start = machine::load_average();
    let (sizes, budget) = if options.quick {
        (Sizes::QUICK, Budget::QUICK)
    } else {
        (Sizes::FULL, Budget::FULL)
    };
    std::fs::create_dir_all(&options.out).map_err(|source| ReportError::Io {
        path: options.out.clone(),
        source,
    })?;

    let p = bar(speed::COUNT * budget.rounds, "speed");
    let speed = speed::run(&budget, &options.robots, &p)?;
    p.finish_and_clear();
    let (d, ik) = deterministic(&sizes, options.seed, &options.robots, true)?;
    let machine = machine::describe(&options.root);
    plots(&options.out, &d, &speed)?;

    let mut blocks = vec![
        Block::Heading(1, "dqk report: dual quaternions vs matrices".into()),
        Block::Paragraph(format!(
            "Generated by `cargo xtask report{}` on {} (revision `{}`). Timings are from this run on this machine; \
             every other number depends only on the seed ({}).",
            if options.quick { " --quick" } else { "" },
            machine.date,
            machine.revision,
            options.seed
        )),
    ];
    blocks.extend(footprint_blocks(&d));
    blocks.extend(speed_blocks(
        &speed,
        &budget,
        (&load_start, &machine.load_average),
    ));
    blocks.extend(drift_blocks(&d, &sizes, Some(&speed)));
    blocks.extend(fk_blocks(&d, &sizes));
    blocks.extend(ik_blocks(&d, &sizes));
    blocks.extend(ik_timing_blocks(&ik, &sizes));
    blocks.extend(collision_blocks(&d, &sizes));
    blocks.extend(machine_blocks(
        &machine,
        options.quick,
        options.seed,
        started.elapsed().as_secs_f64(),
    ));
    blocks.push(Block::Heading(
        2,
        "8. Verdict on the thesis's claims".into(),
    ));
    blocks.push(Block::List(verdicts(&d, &speed, &ik, sizes.drift_max_n)));

    let write = |name: &str, text: &str| {
        let path = options.out.join(name);
        std::fs::write(&path, text).map_err(|source| ReportError::Io {
            path: path.clone(),
            source,
        })?;
        Ok::<PathBuf, ReportError>(path)
    };
    let md = write("report.md", &to_markdown(&blocks))?;
    let html = to_html("dqk report", &blocks, |file| {
        std::fs::read_to_string(options.out.join(file)).ok()
    });
    let html = write("index.html", &html)?;
    Ok(vec![md, html])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robots() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots")
    }

    #[test]
    fn same_seed_gives_the_same_non_timing_numbers() {
        let sizes = Sizes {
            fk_samples: 300,
            ik_poses: 300,
            numeric_poses: 3,
            drift_max_n: 2_000,
            drift_screws: 3,
            collision_poses: 20,
        };
        let (a, _) = deterministic(&sizes, 7, &robots(), false).unwrap();
        let (b, _) = deterministic(&sizes, 7, &robots(), false).unwrap();
        assert_eq!(a, b);
        assert_eq!(
            deterministic_markdown(&a, &sizes),
            deterministic_markdown(&b, &sizes)
        );
        // A different seed changes the sampled sections (so the test can fail).
        let (c, _) = deterministic(&sizes, 8, &robots(), false).unwrap();
        assert_ne!(a.fk, c.fk);
        assert_ne!(a.drift, c.drift);
        assert_eq!(a.fk.len(), 9);
        assert!(
            a.fk.iter()
                .all(|f| f.max_translation < 1e-13 && f.max_rotation < 1e-13),
            "{:?}",
            a.fk
        );
    }

    #[test]
    fn footprints_count_floats() {
        let f = footprints();
        let get = |n: &str| f.iter().find(|x| x.name == n).unwrap().floats;
        assert_eq!(
            (
                get("dq"),
                get("matrix4"),
                get("isometry3x4"),
                get("quat_trans")
            ),
            (8, 16, 12, 7)
        );
    }
}
