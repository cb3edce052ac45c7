//! Collision checks of the UR5: one configuration against all non-adjacent pairs, with
//! the shipped primitive cylinders and with grooved (concave) STL meshes generated from
//! them at bench start, in hull and exact mode. Inputs cycle over fixed-seed
//! collision-free configurations (every pair is tested: no early-out).

use std::hint::black_box;

use collide::{CollisionModel, MeshMode};
use criterion::{Criterion, criterion_group, criterion_main};

#[path = "../../crates/collide/tests/common/mod.rs"]
mod common;

const CONFIGS: usize = 256;

/// Fixed-seed random configurations free of collision in every model.
fn free_configs(models: &[&CollisionModel]) -> Vec<[f64; 6]> {
    let mut rng = dqk_benches::rng(2024);
    let mut scratches: Vec<_> = models.iter().map(|m| m.scratch()).collect();
    let mut out = Vec::with_capacity(CONFIGS);
    while out.len() < CONFIGS {
        let q = dqk_benches::joint_vector(&mut rng);
        let free = models
            .iter()
            .zip(scratches.iter_mut())
            .all(|(m, s)| m.collides(&q, s).unwrap().is_none());
        if free {
            out.push(q);
        }
    }
    out
}

fn bench_collide(c: &mut Criterion) {
    let dir = common::temp_dir("bench");
    let primitives = common::ur_model("ur5");
    let hull = common::grooved_model("ur5", &dir, MeshMode::Hull);
    let exact = common::grooved_model("ur5", &dir, MeshMode::Exact);
    let configs = free_configs(&[&primitives, &hull, &exact]);
    let mut group = c.benchmark_group("collide");
    for (name, model) in [
        ("ur5_self", &primitives),
        ("ur5_self_hull", &hull),
        ("ur5_self_exact", &exact),
    ] {
        let mut scratch = model.scratch();
        let mut i = 0usize;
        group.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) % CONFIGS;
                model
                    .collides(black_box(&configs[i]), &mut scratch)
                    .unwrap()
            })
        });
    }
    for (name, model) in [
        ("ur5_self_check", &primitives),
        ("ur5_self_hull_check", &hull),
        ("ur5_self_exact_check", &exact),
    ] {
        let mut scratch = model.scratch();
        let mut i = 0usize;
        group.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) % CONFIGS;
                model
                    .check(black_box(&configs[i]), &mut scratch)
                    .unwrap()
                    .min_distance
            })
        });
    }
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench_collide);
criterion_main!(benches);
