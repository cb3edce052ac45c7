//! Applying a rigid transform to a point in each representation: dq-core's unit dual
//! quaternion, nalgebra's `Matrix4` on `(p, 1)`, a hand-written 3×4 `[R | t]`, the
//! quaternion–translation pair, and nalgebra's `Isometry3`. 1024 fixed-seed transforms and
//! points, the same in every representation; each iteration maps the next point.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dqk_benches::{
    INPUTS, points, to_matrix4, to_na_isometry3, transform_point_dq, transform_point_isometry3x4,
    transform_point_matrix4, transform_point_na_isometry3, transform_point_quat_trans, transforms,
};

fn bench_transform_point(c: &mut Criterion) {
    let ts = transforms(INPUTS, 31);
    let ps = points(INPUTS, 32);
    let mut group = c.benchmark_group("transform_point");
    let mut i = 0usize;

    group.bench_function("dq", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            transform_point_dq(black_box(&ts[i]), black_box(&ps[i]))
        })
    });
    let ms: Vec<_> = ts.iter().map(to_matrix4).collect();
    group.bench_function("matrix4", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            transform_point_matrix4(black_box(&ms[i]), black_box(&ps[i]))
        })
    });
    let m34: Vec<_> = ts.iter().map(|t| t.to_matrix3x4()).collect();
    group.bench_function("isometry3x4", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            transform_point_isometry3x4(black_box(&m34[i]), black_box(&ps[i]))
        })
    });
    let qt: Vec<_> = ts.iter().map(|t| t.to_rotation_translation()).collect();
    group.bench_function("quat_trans", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            transform_point_quat_trans(black_box(&qt[i]), black_box(&ps[i]))
        })
    });
    let iso: Vec<_> = ts.iter().map(to_na_isometry3).collect();
    group.bench_function("na_isometry3", |bench| {
        bench.iter(|| {
            i = (i + 1) % INPUTS;
            transform_point_na_isometry3(black_box(&iso[i]), black_box(&ps[i]))
        })
    });
    group.finish();
}

criterion_group!(benches, bench_transform_point);
criterion_main!(benches);
