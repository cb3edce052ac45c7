//! Forward kinematics of the UR5: dual quaternions against homogeneous matrices, tip only
//! and every link frame. Inputs cycle over 1024 precomputed random joint vectors
//! (`dqk_benches::joint_vectors`, uniform in [−π, π)⁶).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dq_core::UnitDualQuaternion;
use nalgebra::Matrix4;

fn bench_fk(c: &mut Criterion) {
    let arm =
        dqk_benches::ur_dh_chain(&ur_analytic::UrGeometry::UR5).expect("the UR5 DH table is valid");
    let qs = dqk_benches::joint_vectors(1024, 3);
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
