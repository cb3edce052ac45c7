//! quick
use ur_analytic::*;
#[test]
fn ur5_urdf() {
    for (name, g) in UrGeometry::MODELS {
        let path = format!("{}/../../robots/{name}.urdf", env!("CARGO_MANIFEST_DIR"));
        let chain = chain::Chain::from_urdf_file(&path, None, None).unwrap();
        let solver = UrSolver::from_chain(&chain).unwrap();
        eprintln!("{name}: {:?} {:?}", solver.path(), solver.geometry());
        let found = solver.geometry().to_array();
        for (a, b) in found.iter().zip(g.to_array()) { assert!((a - b).abs() < 1e-12, "{name} {a} {b}"); }
        let q = [0.1, -1.2, 1.3, -0.4, 0.5, 0.6];
        let pose = chain.fk(&q).unwrap();
        let sols = solver.solve(&pose);
        eprintln!("{} sols, residuals {:?}", sols.len(), sols.iter().map(|s| s.residual).collect::<Vec<_>>());
        assert!(sols.iter().any(|s| s.joints.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9)));
    }
}
