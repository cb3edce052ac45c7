//! The UR3 at its "home" pose, as in the thesis (§4.5, Table 4.2), with dual quaternions.
//!
//! Run with `cargo run --release -p dqk-core --example thesis_ur3_home`.
//!
//! Forward kinematics in standard Denavit–Hartenberg form: joint i contributes
//! `Rz(θᵢ) · Tz(dᵢ) · Tx(aᵢ) · Rx(αᵢ)`, and the pose of the flange frame `tool0` in the
//! `base` frame (DH frame 0 is `base`, DH frame 6 is `tool0`) is the product
//! of the six joint transforms, each a unit dual quaternion.
//!
//! Frames of the TCP point. The thesis's program offers two variants of the same TCP:
//! - "end frame" (its transformation-matrix variant): the point `(0, 0, 0.2)` given in
//!   `tool0` coordinates, 0.2 m out along the flange axis. It is mapped by the DH product.
//! - "base frame" (its axis–angle variant, the one printed with the result
//!   (0, −0.39425, 0.69415)): the point `(0, −0.2, 0)` is the same offset *written in the base
//!   frame's axes at the zero pose* `q = 0`, where the flange axis points along −y of `base`.
//!   Its per-joint dual quaternions are rotations about base-frame axes, so their product is
//!   `FK(q) · FK(0)⁻¹` in rotation; the offset must therefore first be taken back into
//!   `tool0` coordinates with `R(0)ᵀ`. The program checks numerically that
//!   `R(0)ᵀ (0, −0.2, 0) = (0, 0, 0.2)`, i.e. that both variants are the same point.

use std::f64::consts::FRAC_PI_2;

use dq_core::{Quaternion, UnitDualQuaternion};

/// The UR3 DH parameters (Universal Robots' published table): `(d, a, α)` per joint, metres and radians.
const UR3_DH: [(f64, f64, f64); 6] = [
    (0.1519, 0.0, FRAC_PI_2),
    (0.0, -0.24365, 0.0),
    (0.0, -0.21325, 0.0),
    (0.11235, 0.0, FRAC_PI_2),
    (0.08535, 0.0, -FRAC_PI_2),
    (0.0819, 0.0, 0.0),
];

/// One standard-DH joint, `Rz(θ) · Tz(d) · Tx(a) · Rx(α)`, as a unit dual quaternion.
fn dh_joint(theta: f64, d: f64, a: f64, alpha: f64) -> UnitDualQuaternion {
    UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(theta), [0.0; 3])
        .mul_translation([a, 0.0, d]) // Tz(d)·Tx(a) = one translation, in the rotated frame
        .mul_rotation(Quaternion::rot_x(alpha))
}

/// `base → tool0` as the product of the six joint dual quaternions.
fn forward_kinematics(q: [f64; 6]) -> UnitDualQuaternion {
    q.iter().zip(UR3_DH).fold(
        UnitDualQuaternion::IDENTITY,
        |pose, (&theta, (d, a, alpha))| pose * dh_joint(theta, d, a, alpha),
    )
}

fn fmt3(v: [f64; 3]) -> String {
    format!("({:+.6}, {:+.6}, {:+.6})", v[0], v[1], v[2])
}

fn fmt_q(q: Quaternion) -> String {
    format!(
        "[w {:+.6}, x {:+.6}, y {:+.6}, z {:+.6}]",
        q.w, q.x, q.y, q.z
    )
}

fn max_error(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

fn main() {
    let home = [0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0];
    println!("UR3 forward kinematics with unit dual quaternions (standard DH, base -> tool0)");
    println!("joint angles q = (0, -pi/2, 0, -pi/2, 0, 0) rad\n");

    for (i, (&theta, (d, a, alpha))) in home.iter().zip(UR3_DH).enumerate() {
        let (r, t) = dh_joint(theta, d, a, alpha).to_rotation_translation();
        println!(
            "joint {}: rotation {}  translation {}",
            i + 1,
            fmt_q(r.canonical()),
            fmt3(t)
        );
    }
    let pose = forward_kinematics(home);

    let (rotation, flange) = pose.to_rotation_translation();
    let expected_flange = [0.0, -0.19425, 0.69415];
    println!("\nflange (tool0) pose in base:");
    println!("  translation  {}  m", fmt3(flange));
    println!(
        "  rotation     {}  (thesis: [0, 0, 0.707107, -0.707107])",
        fmt_q(rotation)
    );
    println!(
        "  thesis Table 4.2: {}  -> max deviation {:.1e} m",
        fmt3(expected_flange),
        max_error(flange, expected_flange)
    );
    let dq = pose.to_dual_quaternion().to_array();
    println!("  as 8 numbers [real | dual]: {dq:+.6?}");

    // The TCP point, in the thesis's base-frame-at-zero-pose convention.
    let tcp_base_axes = [0.0, -0.2, 0.0];
    let zero_pose = forward_kinematics([0.0; 6]);
    let tcp_in_tool0 = zero_pose.inverse().transform_vector(tcp_base_axes);
    let tcp = pose.transform_point(tcp_in_tool0);
    let expected_tcp = [0.0, -0.39425, 0.69415];
    println!("\nTCP point:");
    println!(
        "  given in base axes at the zero pose:   {}",
        fmt3(tcp_base_axes)
    );
    println!(
        "  the same offset in tool0 coordinates:  {}  (= R(0)^T p)",
        fmt3(tcp_in_tool0)
    );
    println!("  mapped by the home pose, in base:      {}  m", fmt3(tcp));
    println!(
        "  thesis §4.5: {}  -> max deviation {:.1e} m",
        fmt3(expected_tcp),
        max_error(tcp, expected_tcp)
    );

    let ok = max_error(flange, expected_flange) < 1e-12
        && max_error(tcp, expected_tcp) < 1e-12
        && max_error(tcp_in_tool0, [0.0, 0.0, 0.2]) < 1e-12;
    println!(
        "\n{}",
        if ok {
            "OK: matches the thesis."
        } else {
            "MISMATCH with the thesis!"
        }
    );
    if !ok {
        std::process::exit(1);
    }
}
