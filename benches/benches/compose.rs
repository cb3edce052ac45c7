//! Composing two rigid transforms in each representation: dq-core's unit dual quaternion,
//! nalgebra's `Matrix4`, a hand-written 3×4 `[R | t]` product, the quaternion–translation
//! pair, and nalgebra's `Isometry3`. Every representation holds the same 1024 fixed-seed
//! transform pairs (converted from one list); each iteration composes the next pair.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dqk_benches::{
    INPUTS, compose_dq, compose_isometry3x4, compose_matrix4, compose_na_isometry3,
    compose_quat_trans, renormalize_dq, renormalize_inputs, renormalize_isometry3x4,
    renormalize_matrix4, renormalize_matrix4_svd, renormalize_quat_trans, to_matrix4,
    to_na_isometry3, transforms,
};

fn bench_compose(c: &mut Criterion) {
    let a = transforms(INPUTS, 21);
    let b = transforms(INPUTS, 22);
    let mut group = c.benchmark_group("compose");
    let mut i = 0usize;

    group.bench_function("dq", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            compose_dq(black_box(&a[i]), black_box(&b[i]))
        })
    });
    let (am, bm): (Vec<_>, Vec<_>) = (
        a.iter().map(to_matrix4).collect(),
        b.iter().map(to_matrix4).collect(),
    );
    group.bench_function("matrix4", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            compose_matrix4(black_box(&am[i]), black_box(&bm[i]))
        })
    });
    let (a34, b34): (Vec<_>, Vec<_>) = (
        a.iter().map(|t| t.to_matrix3x4()).collect(),
        b.iter().map(|t| t.to_matrix3x4()).collect(),
    );
    group.bench_function("isometry3x4", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            compose_isometry3x4(black_box(&a34[i]), black_box(&b34[i]))
        })
    });
    let (aqt, bqt): (Vec<_>, Vec<_>) = (
        a.iter().map(|t| t.to_rotation_translation()).collect(),
        b.iter().map(|t| t.to_rotation_translation()).collect(),
    );
    group.bench_function("quat_trans", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            compose_quat_trans(black_box(&aqt[i]), black_box(&bqt[i]))
        })
    });
    let (aiso, biso): (Vec<_>, Vec<_>) = (
        a.iter().map(to_na_isometry3).collect(),
        b.iter().map(to_na_isometry3).collect(),
    );
    group.bench_function("na_isometry3", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            compose_na_isometry3(black_box(&aiso[i]), black_box(&biso[i]))
        })
    });
    group.finish();
}

fn bench_renormalize(c: &mut Criterion) {
    let inputs = renormalize_inputs(INPUTS, 21);
    let mut group = c.benchmark_group("renormalize");
    let mut i = 0usize;
    group.bench_function("dq", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            renormalize_dq(black_box(&inputs.dq[i]))
        })
    });
    group.bench_function("quat_trans", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            renormalize_quat_trans(black_box(&inputs.quat_trans[i]))
        })
    });
    group.bench_function("isometry3x4_gram_schmidt", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            renormalize_isometry3x4(black_box(&inputs.isometry3x4[i]))
        })
    });
    group.bench_function("matrix4_gram_schmidt", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            renormalize_matrix4(black_box(&inputs.matrix4[i]))
        })
    });
    group.bench_function("matrix4_svd", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            renormalize_matrix4_svd(black_box(&inputs.matrix4[i]))
        })
    });
    group.finish();
}

criterion_group!(benches, bench_compose, bench_renormalize);
criterion_main!(benches);
