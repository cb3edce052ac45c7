//! The generic numerical IK of `chain` on the UR5: one solve of a random reachable pose
//! (`fk` of a joint vector uniform in `[−π, π]⁶`) from the zero vector, default settings
//! (tolerance 1e-10 m / 1e-10 rad, restart seed 0). Inputs cycle over 1024 precomputed
//! targets drawn with `dqk_benches::joint_vectors` (seed 1). Also the Jacobians the solver runs on
//! (`jacobian/ur5_geometric`, `jacobian/ur5_pose`), over the joint vectors of those targets.

use std::hint::black_box;

use chain::NumericIk;
use criterion::{Criterion, criterion_group, criterion_main};

fn bench_numeric_ik(c: &mut Criterion) {
    let arm =
        dqk_benches::ur_dh_chain(&ur_analytic::UrGeometry::UR5).expect("the UR5 DH table is valid");
    let joints = dqk_benches::joint_vectors(1024, 1);
    let targets: Vec<_> = joints
        .iter()
        .map(|q| arm.fk(q).expect("six joint values"))
        .collect();
    let ik = NumericIk::default();
    let mut out = [0.0; 6];
    let mut i = 0usize;
    let mut group = c.benchmark_group("ik");
    group.bench_function("numeric_ur5", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            ik.solve(&arm, black_box(&targets[i]), &[0.0; 6], &mut out)
        })
    });
    group.finish();

    let mut group = c.benchmark_group("jacobian");
    let mut geometric = [[0.0; 6]; 6];
    group.bench_function("ur5_geometric", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            arm.jacobian(black_box(&joints[i]), &mut geometric)
        })
    });
    let mut pose = [[0.0; 8]; 6];
    group.bench_function("ur5_pose", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            arm.pose_jacobian(black_box(&joints[i]), &mut pose)
        })
    });
    group.bench_function("ur5_fk_same_inputs", |b| {
        b.iter(|| {
            i = (i + 1) & 1023;
            arm.fk(black_box(&joints[i]))
        })
    });
    group.finish();
}

criterion_group!(benches, bench_numeric_ik);
criterion_main!(benches);
