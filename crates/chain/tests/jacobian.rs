//! Jacobians of `Chain` against central finite differences of its forward kinematics, on the
//! UR5 (DH) and on a URDF chain with prismatic joints, general axes and rotated origins.
//!
//! Tolerance: with step `h = 1e-6`, the central difference `(f(q+h) − f(q−h)) / 2h` has
//! truncation error `h²/6 · |f'''|` ≈ 2e-13 for these metre-sized arms (|f'''| ≲ 1: the
//! reach times the angular speeds cubed), and rounding error `ε_fk / h` where FK
//! coefficients carry ≈ 1e-15 absolute rounding, i.e. ≈ 1e-9. The bound `1e-8` is ten
//! times the worst of the two.

use std::f64::consts::{FRAC_PI_2, PI};

use chain::{Chain, ChainError, DhConvention, DhJoint};
use dq_core::UnitDualQuaternion;
use proptest::prelude::*;

const H: f64 = 1e-6;
const FD_TOLERANCE: f64 = 1e-8;

fn ur5() -> Chain {
    Chain::from_dh(
        DhConvention::Standard,
        &[
            DhJoint::revolute(0.089159, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(0.0, -0.425, 0.0, 0.0),
            DhJoint::revolute(0.0, -0.39225, 0.0, 0.0),
            DhJoint::revolute(0.10915, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(0.09465, 0.0, -FRAC_PI_2, 0.0),
            DhJoint::revolute(0.0823, 0.0, 0.0, 0.0),
        ],
    )
    .unwrap()
}

/// Five moving joints (two prismatic) with non-unit, non-coordinate axes and rotated
/// origins, plus a fixed tool link after the last joint and a side link.
const MIXED_URDF: &str = r#"<robot name="mixed">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <link name="e"/><link name="tool"/><link name="side"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="a"/>
    <origin xyz="0.1 -0.05 0.3" rpy="0.2 -0.1 0.4"/><axis xyz="0.3 0.4 1.2"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="a"/><child link="b"/>
    <origin xyz="0.0 0.2 0.1" rpy="-0.7 0.3 0.0"/><axis xyz="1 -2 0.5"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="b"/><child link="c"/>
    <origin xyz="0.25 0.0 -0.1" rpy="1.1 0.0 -0.6"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="side_mount" type="fixed">
    <parent link="c"/><child link="side"/>
    <origin xyz="0.0 0.3 0.0" rpy="0.0 0.5 0.0"/>
  </joint>
  <joint name="j4" type="prismatic">
    <parent link="c"/><child link="d"/>
    <origin xyz="0.0 0.0 0.15" rpy="0.0 0.0 0.9"/><axis xyz="0 0 -1"/>
    <limit lower="-0.3" upper="0.3" effort="1" velocity="1"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="d"/><child link="e"/>
    <origin xyz="0.05 0.1 0.2" rpy="0.3 0.8 -0.2"/><axis xyz="-0.6 0.0 0.8"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="e"/><child link="tool"/>
    <origin xyz="0.0 0.0 0.12" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>"#;

fn mixed() -> Chain {
    Chain::from_urdf_str(MIXED_URDF, Some("base"), Some("tool")).unwrap()
}

/// `f(q + h eᵢ)` and `f(q − h eᵢ)`.
fn perturbed<T>(q: &[f64], i: usize, f: impl Fn(&[f64]) -> T) -> (T, T) {
    let mut plus = q.to_vec();
    let mut minus = q.to_vec();
    plus[i] += H;
    minus[i] -= H;
    (f(&plus), f(&minus))
}

/// Central-difference geometric Jacobian of the pose `pose(q)`: linear rows from the
/// translation, angular rows from the rotation vector of `R(q+h) R(q−h)ᵀ` over `2h`.
fn fd_geometric(q: &[f64], pose: impl Fn(&[f64]) -> UnitDualQuaternion) -> Vec<[f64; 6]> {
    (0..q.len())
        .map(|i| {
            let (p, m) = perturbed(q, i, &pose);
            let (tp, tm) = (p.translation(), m.translation());
            let mut rel = p.real() * m.real().conjugate();
            if rel.w < 0.0 {
                rel = -rel;
            }
            let half = rel.log().vector();
            let s = 1.0 / (2.0 * H);
            [
                (tp[0] - tm[0]) * s,
                (tp[1] - tm[1]) * s,
                (tp[2] - tm[2]) * s,
                2.0 * half[0] * s,
                2.0 * half[1] * s,
                2.0 * half[2] * s,
            ]
        })
        .collect()
}

fn fd_pose(chain: &Chain, q: &[f64]) -> Vec<[f64; 8]> {
    (0..q.len())
        .map(|i| {
            let (p, m) = perturbed(q, i, |q| chain.fk(q).unwrap());
            let (p, m) = (
                p.to_dual_quaternion().to_array(),
                m.to_dual_quaternion().to_array(),
            );
            std::array::from_fn(|k| (p[k] - m[k]) / (2.0 * H))
        })
        .collect()
}

fn max_difference<const N: usize>(a: &[[f64; N]], b: &[[f64; N]]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn check_tip_jacobians(chain: &Chain, q: &[f64]) -> Result<(), TestCaseError> {
    let n = chain.dof();
    let mut geometric = vec![[0.0; 6]; n];
    let tip = chain.jacobian(q, &mut geometric).unwrap();
    prop_assert!(tip.approx_eq(chain.fk(q).unwrap(), 1e-15));
    let fd = fd_geometric(q, |q| chain.fk(q).unwrap());
    let err = max_difference(&geometric, &fd);
    prop_assert!(err < FD_TOLERANCE, "geometric Jacobian vs FD: {err:e}");

    let mut pose = vec![[0.0; 8]; n];
    let x = chain.pose_jacobian(q, &mut pose).unwrap();
    prop_assert_eq!(x, tip);
    let err = max_difference(&pose, &fd_pose(chain, q));
    prop_assert!(err < FD_TOLERANCE, "pose Jacobian vs FD: {err:e}");
    Ok(())
}

/// The tip velocity recovered from the pose Jacobian (`ṫ = 2 (ḋ r* + d ṙ*)`, `ω = 2 ṙ r*`)
/// equals the geometric Jacobian column.
fn check_pose_vs_geometric(chain: &Chain, q: &[f64]) -> Result<(), TestCaseError> {
    let n = chain.dof();
    let mut geometric = vec![[0.0; 6]; n];
    let mut pose = vec![[0.0; 8]; n];
    chain.jacobian(q, &mut geometric).unwrap();
    let x = chain.pose_jacobian(q, &mut pose).unwrap();
    let (r, d) = (x.real(), x.dual());
    for (g, p) in geometric.iter().zip(&pose) {
        let rdot = dq_core::Quaternion::new(p[0], p[1], p[2], p[3]);
        let ddot = dq_core::Quaternion::new(p[4], p[5], p[6], p[7]);
        let v = ((ddot * r.conjugate() + d * rdot.conjugate()) * 2.0).vector();
        let w = ((rdot * r.conjugate()) * 2.0).vector();
        for k in 0..3 {
            prop_assert!(
                (v[k] - g[k]).abs() < 1e-14,
                "linear {k}: {} vs {}",
                v[k],
                g[k]
            );
            prop_assert!(
                (w[k] - g[3 + k]).abs() < 1e-14,
                "angular {k}: {} vs {}",
                w[k],
                g[3 + k]
            );
        }
    }
    Ok(())
}

fn joints(n: usize, range: f64) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-range..range, n)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn ur5_jacobians_match_finite_differences(q in joints(6, PI)) {
        check_tip_jacobians(&ur5(), &q)?;
    }

    #[test]
    fn mixed_chain_jacobians_match_finite_differences(
        q in (joints(1, 3.0), joints(1, 0.5), joints(1, 6.0), joints(1, 0.3), joints(1, 3.0))
    ) {
        let q = [q.0[0], q.1[0], q.2[0], q.3[0], q.4[0]];
        check_tip_jacobians(&mixed(), &q)?;
    }

    #[test]
    fn pose_jacobian_agrees_with_geometric(q in joints(6, PI), p in joints(5, 0.3)) {
        check_pose_vs_geometric(&ur5(), &q)?;
        check_pose_vs_geometric(&mixed(), &p)?;
    }

    #[test]
    fn link_jacobians_match_finite_differences(q in joints(5, 0.3)) {
        let chain = mixed();
        let mut j = vec![[0.0; 6]; chain.dof()];
        for (index, link) in chain.links().iter().enumerate() {
            let pose = chain.link_jacobian_at(&q, index, &mut j).unwrap();
            prop_assert!(pose.approx_eq(chain.link_pose(&q, link.name()).unwrap(), 1e-15));
            let fd = fd_geometric(&q, |q| chain.link_pose(q, link.name()).unwrap());
            let err = max_difference(&j, &fd);
            prop_assert!(err < FD_TOLERANCE, "link {}: {err:e}", link.name());
            // Joints beyond the link do not move it: exactly zero columns.
            for column in &j[link.joints_before()..] {
                prop_assert_eq!(*column, [0.0; 6]);
            }
            let mut by_name = vec![[1.0; 6]; chain.dof()];
            chain.link_jacobian(&q, link.name(), &mut by_name).unwrap();
            prop_assert_eq!(&by_name, &j);
        }
    }
}

#[test]
fn ur5_tip_jacobian_at_zero_has_known_columns() {
    // At q = 0 the UR5 stretches along −x; joint 1 is the base z axis through the origin,
    // so its column is ω × p_tip with ω = z: (−p_y, p_x, 0; 0, 0, 1).
    let chain = ur5();
    let mut j = [[0.0; 6]; 6];
    let tip = chain.jacobian(&[0.0; 6], &mut j).unwrap();
    let p = tip.translation();
    let expected = [-p[1], p[0], 0.0, 0.0, 0.0, 1.0];
    for (a, b) in j[0].iter().zip(expected) {
        assert!((a - b).abs() < 1e-15, "{:?} vs {expected:?}", j[0]);
    }
    // Joints 2–4 are parallel, horizontal (base −y after α₁ = π/2: z₁ = (0, −1, 0)).
    for column in &j[1..4] {
        assert!((column[3]).abs() < 1e-15 && (column[4] + 1.0).abs() < 1e-15);
    }
}

#[test]
fn prismatic_column_is_the_axis_in_the_base_frame() {
    let chain = mixed();
    let q = [0.4, 0.1, -1.0, 0.2, 0.7];
    let mut j = [[0.0; 6]; 5];
    chain.jacobian(&q, &mut j).unwrap();
    // Prismatic joints 2 and 4: unit axis (any length in the URDF) as linear part, ω = 0.
    for column in [j[1], j[3]] {
        let norm = (column[0].powi(2) + column[1].powi(2) + column[2].powi(2)).sqrt();
        assert!((norm - 1.0).abs() < 1e-15);
        assert_eq!(&column[3..], &[0.0; 3]);
    }
}

#[test]
fn wrong_lengths_and_unknown_links_are_errors() {
    let chain = ur5();
    let mut short = [[0.0; 6]; 5];
    let mut six = [[0.0; 6]; 6];
    let mut pose_short = [[0.0; 8]; 5];
    let q = [0.0; 6];
    let count = |found| ChainError::JointCount { expected: 6, found };
    assert_eq!(chain.jacobian(&q, &mut short), Err(count(5)));
    assert_eq!(chain.jacobian(&q[..5], &mut six), Err(count(5)));
    assert_eq!(chain.pose_jacobian(&q, &mut pose_short), Err(count(5)));
    assert_eq!(chain.link_jacobian_at(&q, 1, &mut short), Err(count(5)));
    assert!(matches!(
        chain.link_jacobian(&q, "tool0", &mut six),
        Err(ChainError::UnknownLink { link, .. }) if link == "tool0"
    ));
    assert!(matches!(
        chain.link_jacobian_at(&q, 7, &mut six),
        Err(ChainError::UnknownLink { link, .. }) if link.contains("#7")
    ));
}
