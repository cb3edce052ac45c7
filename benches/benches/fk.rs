//! Forward kinematics of the UR5: dual quaternions against homogeneous matrices, tip only
//! and every link frame. Inputs cycle over 1024 precomputed random joint vectors.

use std::f64::consts::FRAC_PI_2;
use std::hint::black_box;

use chain::{Chain, DhConvention, DhJoint};
use criterion::{Criterion, criterion_group, criterion_main};
use dq_core::UnitDualQuaternion;
use nalgebra::Matrix4;

/// UR5 from UR's published standard DH table (DESIGN.md §4).
fn ur5() -> Chain {
    let (d1, a2, a3, d4, d5, d6) = (0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823);
    Chain::from_dh(
        DhConvention::Standard,
        &[
            DhJoint::revolute(d1, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(0.0, a2, 0.0, 0.0),
            DhJoint::revolute(0.0, a3, 0.0, 0.0),
            DhJoint::revolute(d4, 0.0, FRAC_PI_2, 0.0),
            DhJoint::revolute(d5, 0.0, -FRAC_PI_2, 0.0),
            DhJoint::revolute(d6, 0.0, 0.0, 0.0),
        ],
    )
    .expect("the UR5 DH table is valid")
}

/// 1024 joint vectors in [−2π, 2π)⁶ from a fixed-seed xorshift generator.
fn joint_vectors() -> Vec<[f64; 6]> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..1024)
        .map(|_| std::array::from_fn(|_| (next() * 2.0 - 1.0) * 2.0 * std::f64::consts::PI))
        .collect()
}

fn bench_fk(c: &mut Criterion) {
    let arm = ur5();
    let qs = joint_vectors();
    let mut group = c.benchmark_group("fk");

    let mut i = 0usize;
    group.bench_function("ur5_dq", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            arm.fk(black_box(&qs[i]))
        })
    });
    group.bench_function("ur5_matrix", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            arm.fk_matrix(black_box(&qs[i]))
        })
    });

    let mut poses = vec![UnitDualQuaternion::IDENTITY; arm.links().len()];
    group.bench_function("ur5_all_links_dq", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let done = arm.fk_all(black_box(&qs[i]), &mut poses);
            black_box(&poses);
            done
        })
    });
    let mut matrices = vec![Matrix4::identity(); arm.links().len()];
    group.bench_function("ur5_all_links_matrix", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            let done = arm.fk_all_matrix(black_box(&qs[i]), &mut matrices);
            black_box(&matrices);
            done
        })
    });
    group.finish();
}

criterion_group!(benches, bench_fk);
criterion_main!(benches);
