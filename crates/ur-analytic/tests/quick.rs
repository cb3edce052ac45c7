use ur_analytic::{UrGeometry, UrSolver};

#[test]
fn quick_round_trip() {
    let solver = UrSolver::new(UrGeometry::UR5).unwrap();
    let mut state = 12345u64;
    let mut rnd = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 * std::f64::consts::PI - std::f64::consts::PI
    };
    let mut worst: f64 = 0.0;
    let mut missing = 0;
    for _ in 0..20000 {
        let q: [f64; 6] = std::array::from_fn(|_| rnd());
        let pose = solver.fk(&q);
        let sols = solver.solve(&pose);
        for s in &sols {
            worst = worst.max(s.residual);
        }
        let found = sols.iter().any(|s| {
            s.joints.iter().zip(q).all(|(a, b)| ur_analytic::wrap_angle(a - b).abs() < 1e-8)
        });
        if !found {
            missing += 1;
            if missing < 5 {
                eprintln!("missing {q:?}: {} sols {:?}", sols.len(), sols.iter().map(|s| s.joints).collect::<Vec<_>>());
            }
        }
    }
    eprintln!("worst residual {worst:e}, missing {missing}");
    assert_eq!(missing, 0);
    assert!(worst < 1e-12);
}
