//! The shipped UR models: reference poses, folded elbows, the tool in the base, IK-branch
//! filtering, the table plane, meshes in both modes, determinism.

mod common;

use collide::{Geometry, MeshMode, Verdict};
use common::{HOME, MODELS, grooved_model, temp_dir, ur_chain, ur_model};
use dq_core::{Quaternion, UnitDualQuaternion};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};

#[test]
fn home_and_zero_poses_are_free_on_every_model() {
    for name in MODELS {
        let m = ur_model(name);
        let mut s = m.scratch();
        for q in [HOME, [0.0; 6]] {
            let r = m.check(&q, &mut s).unwrap();
            assert!(!r.collides, "{name} at {q:?}: {:?}", r.pairs);
            assert!(r.min_distance > 0.007, "{name}: {}", r.min_distance);
        }
    }
}

#[test]
fn ur5_clearance_matches_the_robots_readme() {
    let m = ur_model("ur5");
    let d = m.distance(&HOME, &mut m.scratch()).unwrap();
    assert!(
        (d.min_distance - 0.00735).abs() < 1e-6,
        "{}",
        d.min_distance
    );
    assert_eq!(
        m.pair_names(d.closest.unwrap()),
        ("base_link_inertia", "upper_arm_link")
    );
}

fn is_adjacent(model: &collide::CollisionModel, a: &str, b: &str) -> bool {
    model.allowed_collisions().is_allowed(a, b)
}

#[test]
fn folded_elbow_collides_with_a_non_adjacent_pair() {
    for name in MODELS {
        let m = ur_model(name);
        let mut s = m.scratch();
        for q3 in [3.0, -3.0, 3.1, -3.1] {
            let q = [0.0, -1.2, q3, 0.0, 0.0, 0.0];
            let pairs: Vec<_> = m.colliding_pairs(&q, &mut s).unwrap().to_vec();
            assert!(!pairs.is_empty(), "{name} q3 = {q3}");
            for p in &pairs {
                let (a, b) = m.pair_names(*p);
                assert!(
                    !is_adjacent(&m, a, b),
                    "{name}: adjacent pair {a}/{b} reported"
                );
            }
            let wrist_vs_arm = pairs.iter().any(|p| {
                let (a, b) = m.pair_names(*p);
                b.starts_with("wrist") && (a == "upper_arm_link" || a == "shoulder_link")
            });
            assert!(
                wrist_vs_arm,
                "{name} q3 = {q3}: {:?}",
                pairs.iter().map(|p| m.pair_names(*p)).collect::<Vec<_>>()
            );
        }
    }
}

#[test]
fn tool_driven_into_the_base_collides() {
    let chain = ur_chain("ur5");
    let solver = ur_analytic::UrSolver::from_chain(&chain).unwrap();
    let mut m = ur_model("ur5");
    let offset =
        UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.0, 0.0, 0.05]);
    m.attach(
        "tool",
        "tool0",
        Geometry::Cylinder {
            radius: 0.03,
            length: 0.1,
        },
        offset,
    )
    .unwrap();
    let mut s = m.scratch();
    // tool0 beside the base, its z axis (the tool) pointing at the base axis, the tool's
    // axis at base height: the tool reaches into the base housing.
    let toward_base = Quaternion::rot_y(-std::f64::consts::FRAC_PI_2);
    let mut rejected = 0;
    for target in [[0.15, 0.0, 0.015], [0.0, 0.14, 0.02], [-0.13, -0.05, 0.01]] {
        let dir: [f64; 3] = [-target[0], -target[1], 0.0];
        let yaw = dir[1].atan2(dir[0]) - std::f64::consts::PI;
        let rot = Quaternion::rot_z(yaw) * toward_base;
        let pose = UnitDualQuaternion::from_rotation_translation(rot, target);
        for sol in solver.solve(&pose).iter() {
            let r = m.check(&sol.joints, &mut s).unwrap();
            assert!(
                r.collides,
                "{:?} reaches into the base without a collision",
                sol.joints
            );
            let names: Vec<_> = r.pairs.iter().map(|p| m.pair_names(*p)).collect();
            assert!(
                names
                    .iter()
                    .any(|(a, b)| *b == "tool"
                        && (*a == "base_link_inertia" || *a == "shoulder_link")),
                "{names:?}"
            );
            rejected += 1;
        }
    }
    assert!(rejected > 0, "no IK solution reaches the base");
}

#[test]
fn queries_agree_with_each_other_and_are_deterministic() {
    let m = grooved_model("ur5", &temp_dir("ur-agree"), MeshMode::Exact);
    let prim = ur_model("ur5");
    let mut rng = rand_pcg::Pcg64::seed_from_u64(42);
    for model in [&m, &prim] {
        let mut s = model.scratch();
        let mut s2 = model.scratch();
        for _ in 0..300 {
            let q: Vec<f64> = (0..6)
                .map(|_| (rng.random::<f64>() - 0.5) * 2.0 * std::f64::consts::PI)
                .collect();
            let first = model.collides(&q, &mut s).unwrap();
            let all = model.colliding_pairs(&q, &mut s).unwrap().to_vec();
            let d = model.distance(&q, &mut s).unwrap();
            let r = model.check(&q, &mut s2).unwrap();
            assert_eq!(first, all.first().copied());
            assert_eq!(r.pairs, &all[..]);
            assert_eq!(r.collides, first.is_some());
            assert_eq!(r.min_distance.to_bits(), d.min_distance.to_bits());
            assert_eq!(d.min_distance == 0.0, first.is_some(), "{q:?}: {d:?}");
            // Same answer again (fresh scratch state does not matter).
            assert_eq!(model.collides(&q, &mut s2).unwrap(), first);
        }
    }
}

#[test]
fn batch_matches_one_by_one() {
    let m = ur_model("ur10e");
    let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
    let configs: Vec<[f64; 6]> = (0..2000)
        .map(|_| std::array::from_fn(|_| (rng.random::<f64>() - 0.5) * 2.0 * std::f64::consts::PI))
        .collect();
    let batch = m.verdict_batch(&configs);
    let mut s = m.scratch();
    let mut collided = 0;
    for (q, v) in configs.iter().zip(&batch) {
        let one = m.verdict(q, &mut s).unwrap();
        assert_eq!(*v.as_ref().unwrap(), one);
        collided += usize::from(!one.is_free());
    }
    assert!(collided > 100 && collided < 1900, "{collided}");
}

fn pose_err(a: UnitDualQuaternion, b: UnitDualQuaternion) -> f64 {
    let d = a.distance(b);
    d.rotation.max(d.translation)
}

#[test]
fn filtering_ik_branches_of_a_pose_near_the_base() {
    let chain = ur_chain("ur5");
    let solver = ur_analytic::UrSolver::from_chain(&chain).unwrap();
    let m = ur_model("ur5");
    let mut s = m.scratch();
    // Poses around the base, low, tool pointing down or sideways.
    let mut mixed = 0;
    for (k, &(x, y, z)) in [
        (0.2, -0.15, 0.05),
        (0.25, 0.1, 0.1),
        (-0.2, 0.2, 0.15),
        (0.15, 0.2, 0.0),
        (-0.25, -0.1, 0.05),
        (0.3, 0.0, 0.2),
    ]
    .iter()
    .enumerate()
    {
        for rot in [
            Quaternion::rot_x(std::f64::consts::PI),
            Quaternion::rot_y(std::f64::consts::FRAC_PI_2),
        ] {
            let pose = UnitDualQuaternion::from_rotation_translation(rot, [x, y, z]);
            let sols: Vec<[f64; 6]> = solver.solve(&pose).iter().map(|s| s.joints).collect();
            let verdicts = m.filter(&sols, &mut s).unwrap();
            let free: Vec<_> = sols
                .iter()
                .zip(&verdicts)
                .filter(|(_, v)| v.is_free())
                .map(|(q, _)| *q)
                .collect();
            if !free.is_empty() && free.len() < sols.len() {
                mixed += 1;
            }
            for (q, v) in sols.iter().zip(&verdicts) {
                if let Verdict::Collides(p) = v {
                    let (a, b) = m.pair_names(*p);
                    assert!(
                        !m.allowed_collisions().is_allowed(a, b),
                        "pose {k}: {a}/{b}"
                    );
                    assert_eq!(m.collides(q, &mut s).unwrap(), Some(*p));
                }
            }
            for q in &free {
                assert!(pose_err(chain.fk(q).unwrap(), pose) < 1e-9, "pose {k}");
            }
            assert_eq!(m.free_solutions(&sols, &mut s).unwrap().len(), free.len());
        }
    }
    assert!(
        mixed >= 3,
        "only {mixed} poses near the base have both free and rejected branches"
    );
}

#[test]
fn table_plane_rejects_branches_below_it() {
    let chain = ur_chain("ur5");
    let solver = ur_analytic::UrSolver::from_chain(&chain).unwrap();
    let mut m = ur_model("ur5");
    m.add_obstacle(
        "table",
        Geometry::HalfSpace {
            normal: [0.0, 0.0, 1.0],
        },
        UnitDualQuaternion::IDENTITY,
    )
    .unwrap();
    let mut s = m.scratch();
    let names = [
        "shoulder_link",
        "upper_arm_link",
        "forearm_link",
        "wrist_1_link",
        "wrist_2_link",
        "wrist_3_link",
    ];
    let mut table_rejects = 0;
    let mut free_count = 0;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(9);
    for _ in 0..40 {
        // Poses above the table, tool pointing down.
        let t = [
            0.2 + 0.3 * rng.random::<f64>(),
            -0.4 + 0.8 * rng.random::<f64>(),
            0.1 + 0.3 * rng.random::<f64>(),
        ];
        let pose = UnitDualQuaternion::from_rotation_translation(
            Quaternion::rot_x(std::f64::consts::PI),
            t,
        );
        for sol in solver.solve(&pose).iter() {
            let q = sol.joints;
            let mut poses = vec![UnitDualQuaternion::IDENTITY; chain.links().len()];
            chain.fk_all(&q, &mut poses).unwrap();
            // Lowest point of the elbow or wrist frames (joint centres).
            let lowest = names
                .iter()
                .skip(2)
                .map(|n| poses[chain.link_index(n).unwrap()].translation()[2])
                .fold(f64::INFINITY, f64::min);
            let r = m.check(&q, &mut s).unwrap();
            let hits_table = r.pairs.iter().any(|p| m.pair_names(*p).1 == "table");
            if lowest < 0.0 {
                assert!(
                    hits_table,
                    "{q:?}: a joint centre at z = {lowest} but no table collision"
                );
                table_rejects += 1;
            }
            if !r.collides {
                free_count += 1;
                assert!(lowest > 0.0);
            }
        }
    }
    assert!(
        table_rejects > 10 && free_count > 10,
        "{table_rejects} {free_count}"
    );
}

#[test]
fn meshes_exact_inside_hull_inside_primitives() {
    let dir = temp_dir("ur-modes");
    let exact = grooved_model("ur5", &dir, MeshMode::Exact);
    let hull = grooved_model("ur5", &dir, MeshMode::Hull);
    let prim = ur_model("ur5");
    assert_eq!(exact.tested_pairs(), prim.tested_pairs());
    let (mut se, mut sh, mut sp) = (exact.scratch(), hull.scratch(), prim.scratch());
    for q in [HOME, [0.0; 6]] {
        assert!(exact.collides(&q, &mut se).unwrap().is_none());
        assert!(hull.collides(&q, &mut sh).unwrap().is_none());
    }
    let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
    let mut differ = 0;
    // Configurations where the grooves decide contact are rare (of the order of one in a
    // few thousand): keep sampling past the first 1,500 until one is found.
    let mut samples = 0;
    while samples < 1500 || (differ == 0 && samples < 30_000) {
        samples += 1;
        let q: Vec<f64> = (0..6)
            .map(|_| (rng.random::<f64>() - 0.5) * 2.0 * std::f64::consts::PI)
            .collect();
        let e = exact.distance(&q, &mut se).unwrap().min_distance;
        let h = hull.distance(&q, &mut sh).unwrap().min_distance;
        let p = prim.distance(&q, &mut sp).unwrap().min_distance;
        // Grooved mesh ⊂ its hull ⊂ the cylinder (polygon inscribed, f32 vertices).
        assert!(h <= e + 1e-9, "{q:?}: hull {h} > exact {e}");
        assert!(p <= h + 1e-6, "{q:?}: primitive {p} > hull {h}");
        if exact.collides(&q, &mut se).unwrap().is_some() {
            assert!(
                hull.collides(&q, &mut sh).unwrap().is_some(),
                "hull missed {q:?}"
            );
        }
        if (e == 0.0) != (h == 0.0) {
            differ += 1;
        }
    }
    assert!(
        differ > 0,
        "the grooves never mattered in {samples} samples"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn padding_is_monotone(q in proptest::array::uniform6(-std::f64::consts::PI..std::f64::consts::PI), pad in 0.0f64..0.05) {
        let mut m = ur_model("ur3");
        let mut s = m.scratch();
        let d = m.distance(&q, &mut s).unwrap().min_distance;
        m.set_padding(pad).unwrap();
        let padded = m.collides(&q, &mut s).unwrap().is_some();
        prop_assert_eq!(padded, d < pad || d == 0.0, "d = {}, pad = {}", d, pad);
    }
}
