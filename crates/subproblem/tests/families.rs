//! Random arms of every family, in both chain directions: built from DH tables whose
//! lengths, offsets and twists are random except where the family pins them (a zero common
//! normal makes consecutive axes meet, a zero or half-turn twist makes them parallel), with
//! a random tool. Every solution reproduces the pose and the generating joints are among them.

mod common;

use std::f64::consts::PI;

use chain::{Chain, DhConvention, DhJoint};
use dq_core::UnitDualQuaternion;
use proptest::prelude::*;
use subproblem::{Family, GenericSolver, Shoulder};

/// What a family pins in the DH table (standard convention: row `i` has the common normal
/// `a` and twist `α` between axes `i` and `i + 1`, and the offset `d` along axis `i`).
#[derive(Clone, Copy, Debug)]
enum Layout {
    /// Axes 4–6 meet (`a₄ = a₅ = d₅ = 0`), axes 2 ∥ 3 (`α₂ ∈ {0, π}`).
    WristParallel23,
    /// Axes 4–6 meet, axes 1 ∩ 2 (`a₁ = 0`).
    WristIntersecting12,
    /// Axes 4–6 meet, axes 2 ∩ 3 (`a₂ = 0`).
    WristIntersecting23,
    /// Axes 4–6 meet, axes 1–3 general.
    WristGeneral,
    /// Axes 2 ∥ 3 ∥ 4 (`α₂, α₃ ∈ {0, π}`), axes 5 ∩ 6 (`a₅ = 0`).
    ThreeParallel,
    /// Axes 1–3 meet (`a₁ = a₂ = d₂ = 0`), axes 4 ∥ 5 (`α₄ ∈ {0, π}`).
    ShoulderParallel45,
    /// Axes 1–3 meet, axes 5 ∩ 6 (`a₅ = 0`).
    ShoulderIntersecting56,
    /// Axes 1–3 meet, axes 4 ∩ 5 (`a₄ = 0`).
    ShoulderIntersecting45,
    /// Axes 1–3 meet, axes 4–6 general.
    ShoulderGeneral,
    /// Axes 3 ∥ 4 ∥ 5 (`α₃, α₄ ∈ {0, π}`), axes 1 ∩ 2 (`a₁ = 0`).
    ThreeParallelReversed,
    /// Axes 2 ∥ 3 ∥ 4, the others general.
    ThreeParallelGeneral,
    /// Axes 3 ∥ 4 ∥ 5, the others general.
    ThreeParallelGeneralReversed,
}

impl Layout {
    fn expected(self) -> Family {
        let wrist = |reversed, shoulder| Family::SphericalWrist { reversed, shoulder };
        match self {
            Self::WristParallel23 => wrist(false, Shoulder::Parallel { first: 1 }),
            Self::WristIntersecting12 => wrist(false, Shoulder::Intersecting { first: 0 }),
            Self::WristIntersecting23 => wrist(false, Shoulder::Intersecting { first: 1 }),
            Self::WristGeneral => wrist(false, Shoulder::General),
            Self::ThreeParallel => Family::ThreeParallel { reversed: false },
            Self::ShoulderParallel45 => wrist(true, Shoulder::Parallel { first: 1 }),
            Self::ShoulderIntersecting56 => wrist(true, Shoulder::Intersecting { first: 0 }),
            Self::ShoulderIntersecting45 => wrist(true, Shoulder::Intersecting { first: 1 }),
            Self::ShoulderGeneral => wrist(true, Shoulder::General),
            Self::ThreeParallelReversed => Family::ThreeParallel { reversed: true },
            Self::ThreeParallelGeneral => Family::ThreeParallelGeneral { reversed: false },
            Self::ThreeParallelGeneralReversed => Family::ThreeParallelGeneral { reversed: true },
        }
    }

    /// Pins the family's parameters in `rows` (`flip` picks 0 or π for a parallel pair).
    fn pin(self, rows: &mut [DhJoint; 6], flip: [bool; 2]) {
        let parallel = |f: bool| if f { PI } else { 0.0 };
        let wrist = |rows: &mut [DhJoint; 6]| {
            rows[3].a = 0.0;
            rows[4].a = 0.0;
            rows[4].d = 0.0;
        };
        let shoulder = |rows: &mut [DhJoint; 6]| {
            rows[0].a = 0.0;
            rows[1].a = 0.0;
            rows[1].d = 0.0;
        };
        match self {
            Self::WristParallel23 => {
                wrist(rows);
                rows[1].alpha = parallel(flip[0]);
            }
            Self::WristIntersecting12 => {
                wrist(rows);
                rows[0].a = 0.0;
            }
            Self::WristIntersecting23 => {
                wrist(rows);
                rows[1].a = 0.0;
            }
            Self::WristGeneral => wrist(rows),
            Self::ShoulderGeneral => shoulder(rows),
            Self::ThreeParallel => {
                rows[1].alpha = parallel(flip[0]);
                rows[2].alpha = parallel(flip[1]);
                rows[4].a = 0.0;
            }
            Self::ShoulderParallel45 => {
                shoulder(rows);
                rows[3].alpha = parallel(flip[0]);
            }
            Self::ShoulderIntersecting56 => {
                shoulder(rows);
                rows[4].a = 0.0;
            }
            Self::ShoulderIntersecting45 => {
                shoulder(rows);
                rows[3].a = 0.0;
            }
            Self::ThreeParallelReversed => {
                rows[2].alpha = parallel(flip[0]);
                rows[3].alpha = parallel(flip[1]);
                rows[0].a = 0.0;
            }
            Self::ThreeParallelGeneral => {
                rows[1].alpha = parallel(flip[0]);
                rows[2].alpha = parallel(flip[1]);
            }
            Self::ThreeParallelGeneralReversed => {
                rows[2].alpha = parallel(flip[0]);
                rows[3].alpha = parallel(flip[1]);
            }
        }
    }
}

const LAYOUTS: [Layout; 12] = [
    Layout::WristParallel23,
    Layout::WristIntersecting12,
    Layout::WristIntersecting23,
    Layout::WristGeneral,
    Layout::ThreeParallel,
    Layout::ShoulderParallel45,
    Layout::ShoulderIntersecting56,
    Layout::ShoulderIntersecting45,
    Layout::ShoulderGeneral,
    Layout::ThreeParallelReversed,
    Layout::ThreeParallelGeneral,
    Layout::ThreeParallelGeneralReversed,
];

/// A length of either sign, away from zero (a free parameter near zero would make a
/// nearly-special arm, which is a different test).
fn length() -> impl Strategy<Value = f64> {
    (0.05..0.8f64, any::<bool>()).prop_map(|(l, neg)| if neg { -l } else { l })
}

/// A twist away from 0 and π (free axes clearly not parallel).
fn twist() -> impl Strategy<Value = f64> {
    (0.25..PI - 0.25, any::<bool>()).prop_map(|(t, neg)| if neg { -t } else { t })
}

fn joints() -> impl Strategy<Value = [f64; 6]> {
    prop::array::uniform6(-PI..PI)
}

/// A random arm of `layout`: DH rows, then a random tool (rotation about a random axis and
/// a translation).
fn arm(layout: Layout) -> impl Strategy<Value = Chain> {
    nearly(layout, 0.0)
}

/// [`arm`] with every DH length and offset moved by up to `miss` (metres): within the
/// detection tolerance for `miss` well below 1e-8, so the closed form misses by about
/// `miss` and the polish on the chain has to close the gap.
fn nearly(layout: Layout, miss: f64) -> impl Strategy<Value = Chain> {
    (
        prop::array::uniform6(length()),
        prop::array::uniform6(length()),
        prop::array::uniform6(twist()),
        prop::array::uniform2(any::<bool>()),
        prop::array::uniform3(-1.0..1.0f64),
        -PI..PI,
        prop::array::uniform3(-0.2..0.2f64),
        prop::array::uniform12(-1.0..1.0f64),
    )
        .prop_filter_map(
            "tool axis too short",
            move |(d, a, alpha, flip, axis, angle, t, jitter)| {
                let mut rows: [DhJoint; 6] =
                    std::array::from_fn(|i| DhJoint::revolute(d[i], a[i], alpha[i], 0.0));
                layout.pin(&mut rows, flip);
                // Lengths only: a twist within 1e-9 of a quarter or half turn meets a
                // rounding of `Chain::fk` (it departs from the chain's Jacobian pass and its
                // matrix reference by a few 1e-12 there), which is the chain's to fix.
                for (row, j) in rows.iter_mut().zip(jitter.chunks(2)) {
                    row.d += miss * j[0];
                    row.a += miss * j[1];
                }
                let n = axis.iter().map(|x| x * x).sum::<f64>().sqrt();
                if n < 0.1 {
                    return None;
                }
                let tool =
                    UnitDualQuaternion::from_axis_angle_translation(axis.map(|x| x / n), angle, t);
                Some(
                    Chain::from_dh(DhConvention::Standard, &rows)
                        .ok()?
                        .with_tool(tool),
                )
            },
        )
}

fn check_layout(layout: Layout, chain: &Chain, q: &[f64; 6]) -> Result<(), TestCaseError> {
    check_layout_with(layout, chain, q, 1e-8)
}

/// The round trip, the generating joints found within `found_within`.
fn check_layout_with(
    layout: Layout,
    chain: &Chain,
    q: &[f64; 6],
    found_within: f64,
) -> Result<(), TestCaseError> {
    let solver =
        GenericSolver::from_chain(chain).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(solver.family(), layout.expected());
    common::round_trip_within(chain, &solver, q, found_within).map_err(TestCaseError::fail)?;
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn spherical_wrist_joints_2_parallel_3(chain in arm(Layout::WristParallel23), q in joints()) {
        check_layout(Layout::WristParallel23, &chain, &q)?;
    }

    #[test]
    fn spherical_wrist_joints_1_meet_2(chain in arm(Layout::WristIntersecting12), q in joints()) {
        check_layout(Layout::WristIntersecting12, &chain, &q)?;
    }

    #[test]
    fn spherical_wrist_joints_2_meet_3(chain in arm(Layout::WristIntersecting23), q in joints()) {
        check_layout(Layout::WristIntersecting23, &chain, &q)?;
    }

    #[test]
    fn spherical_wrist_general_first_axes(chain in arm(Layout::WristGeneral), q in joints()) {
        check_layout(Layout::WristGeneral, &chain, &q)?;
    }

    #[test]
    fn spherical_shoulder_general_last_axes(chain in arm(Layout::ShoulderGeneral), q in joints()) {
        check_layout(Layout::ShoulderGeneral, &chain, &q)?;
    }

    #[test]
    fn three_parallel_axes(chain in arm(Layout::ThreeParallel), q in joints()) {
        check_layout(Layout::ThreeParallel, &chain, &q)?;
    }

    #[test]
    fn spherical_shoulder_joints_4_parallel_5(chain in arm(Layout::ShoulderParallel45), q in joints()) {
        check_layout(Layout::ShoulderParallel45, &chain, &q)?;
    }

    #[test]
    fn spherical_shoulder_joints_5_meet_6(chain in arm(Layout::ShoulderIntersecting56), q in joints()) {
        check_layout(Layout::ShoulderIntersecting56, &chain, &q)?;
    }

    #[test]
    fn spherical_shoulder_joints_4_meet_5(chain in arm(Layout::ShoulderIntersecting45), q in joints()) {
        check_layout(Layout::ShoulderIntersecting45, &chain, &q)?;
    }

    #[test]
    fn three_parallel_axes_the_others_general(chain in arm(Layout::ThreeParallelGeneral), q in joints()) {
        check_layout(Layout::ThreeParallelGeneral, &chain, &q)?;
    }

    #[test]
    fn three_parallel_axes_the_others_general_reversed(chain in arm(Layout::ThreeParallelGeneralReversed), q in joints()) {
        check_layout(Layout::ThreeParallelGeneralReversed, &chain, &q)?;
    }

    #[test]
    fn three_parallel_axes_reversed(chain in arm(Layout::ThreeParallelReversed), q in joints()) {
        check_layout(Layout::ThreeParallelReversed, &chain, &q)?;
    }
}

#[test]
fn every_layout_is_named_in_the_chains_own_joint_numbers() {
    let names: Vec<String> = LAYOUTS.iter().map(|l| l.expected().to_string()).collect();
    assert_eq!(
        names,
        [
            "spherical wrist (axes 4–6 meet at a point), joints 2 ∥ 3",
            "spherical wrist (axes 4–6 meet at a point), joints 1 ∩ 2",
            "spherical wrist (axes 4–6 meet at a point), joints 2 ∩ 3",
            "spherical wrist (axes 4–6 meet at a point), axes 1–3 general",
            "axes 2 ∥ 3 ∥ 4, axes 5 ∩ 6",
            "spherical shoulder (axes 1–3 meet at a point), joints 4 ∥ 5",
            "spherical shoulder (axes 1–3 meet at a point), joints 5 ∩ 6",
            "spherical shoulder (axes 1–3 meet at a point), joints 4 ∩ 5",
            "spherical shoulder (axes 1–3 meet at a point), axes 4–6 general",
            "axes 3 ∥ 4 ∥ 5, axes 1 ∩ 2",
            "axes 2 ∥ 3 ∥ 4, the others general",
            "axes 3 ∥ 4 ∥ 5, the others general",
        ]
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Arms that miss their family by 1e-10 (rounded published tables) are still detected, and the polish on the true chain brings every branch
    /// to 1e-12.
    #[test]
    fn arms_within_the_detection_tolerance_are_polished_to_the_residual(
        (layout, chain) in (0..LAYOUTS.len()).prop_flat_map(|i| (Just(LAYOUTS[i]), nearly(LAYOUTS[i], 1e-10))),
        q in joints(),
    ) {
        check_layout_with(layout, &chain, &q, 1e-8)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// An independent path to the branches: damped least squares from random starts. Every
    /// answer it converges to is one the closed form returned (it finds no branch more).
    #[test]
    fn numeric_ik_finds_no_branch_the_closed_form_misses(
        (layout, chain) in (0..LAYOUTS.len()).prop_flat_map(|i| (Just(LAYOUTS[i]), arm(LAYOUTS[i]))),
        q in joints(),
        seed in any::<u64>(),
    ) {
        use rand::{RngExt, SeedableRng};
        let solver = GenericSolver::from_chain(&chain).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(solver.family(), layout.expected());
        let pose = chain.fk(&q).unwrap();
        let found = solver.solve(&pose);
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        let ik = chain::NumericIk { max_restarts: 0, max_iterations: 100, ..chain::NumericIk::default() };
        let mut converged = 0;
        for _ in 0..40 {
            let start: [f64; 6] = std::array::from_fn(|_| rng.random_range(-PI..PI));
            let mut numeric = [0.0; 6];
            let report = ik.solve(&chain, &pose, &start, &mut numeric).unwrap();
            if report.converged {
                converged += 1;
                let nearest = common::nearest_gap(found.iter().map(|s| &s.q), &numeric);
                // Which branch, not how precisely: the numeric 1e-10 on the pose leaves up to
                // 1e-10 / σ_min in the joints (1e-6 near a stretched elbow); precision is the
                // round trip's 1e-12 above.
                prop_assert!(nearest < 1e-4, "numeric answer {:?} not among {:?}", numeric, found.as_slice());
            }
        }
        // The pose is reachable (made from q), so the comparison has something to compare.
        prop_assert!(converged > 0, "no numeric start converged");
    }
}
