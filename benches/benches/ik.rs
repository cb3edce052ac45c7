//! Closed-form UR5 inverse kinematics: all branches of one pose (bare closed form returned
//! by value, the same into a list the caller keeps, and with every answer checked by forward
//! kinematics), the nearest-to-seed query, and a 10 000-pose
//! batch over all cores. Inputs cycle over fixed-seed reachable poses.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use dqk_benches::{INPUTS, joint_vectors, ur5_poses, ur5_solver};
use ur_analytic::{IkSolutions, UrGeometry, solve_dh, solve_dh_into};

fn bench_ik(c: &mut Criterion) {
    let solver = ur5_solver();
    let poses = ur5_poses(INPUTS, 11);
    let seeds = joint_vectors(INPUTS, 12);
    let mut group = c.benchmark_group("ik");

    let mut i = 0usize;
    group.bench_function("ur5_all_branches", |b| {
        b.iter(|| {
            i = (i + 1) % INPUTS;
            solve_dh(&UrGeometry::UR5, black_box(&poses[i]), 0.0)
        })
    });
    let mut kept = IkSolutions::new();
    group.bench_function("ur5_all_branches_into", |b| {
        b.iter(|| {
            i = (i + 1) % INPUTS;
            solve_dh_into(&UrGeometry::UR5, black_box(&poses[i]), 0.0, &mut kept);
            black_box(&kept);
        })
    });
    group.bench_function("ur5_all_branches_checked", |b| {
        b.iter(|| {
            i = (i + 1) % INPUTS;
            solver.solve(black_box(&poses[i]))
        })
    });
    group.bench_function("ur5_nearest_seed", |b| {
        b.iter(|| {
            i = (i + 1) % INPUTS;
            solver.nearest(black_box(&poses[i]), &seeds[i], &[1.0; 6])
        })
    });

    let batch = ur5_poses(10_000, 13);
    let mut out = vec![IkSolutions::new(); batch.len()];
    group.throughput(Throughput::Elements(batch.len() as u64));
    group.bench_function("batch_10k_ur5", |b| {
        b.iter(|| solver.solve_batch(black_box(&batch), &mut out))
    });
    group.finish();
}

criterion_group!(benches, bench_ik);
criterion_main!(benches);
