//! Test support shared by the integration tests and the benchmark (included with
//! `#[path]`): UR models from `robots/`, mesh writers, and grooved test meshes.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use collide::{CollisionModel, MeshMode, PackageMap, TriangleMesh};

/// The nine shipped models.
pub const MODELS: [&str; 9] = [
    "ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e", "ur20", "ur30",
];

/// Home pose of a UR arm.
pub const HOME: [f64; 6] = [
    0.0,
    -std::f64::consts::FRAC_PI_2,
    0.0,
    -std::f64::consts::FRAC_PI_2,
    0.0,
    0.0,
];

/// `robots/<name>.urdf` (from `crates/collide` or from `benches`).
pub fn robot_path(name: &str) -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = ["../../robots", "../robots"]
        .iter()
        .map(|r| manifest.join(r))
        .find(|p| p.is_dir())
        .unwrap();
    root.join(format!("{name}.urdf"))
}

/// The chain `base → tool0` of a shipped model.
pub fn ur_chain(name: &str) -> chain::Chain {
    chain::Chain::from_urdf_file(robot_path(name), Some("base"), Some("tool0")).unwrap()
}

/// The primitive collision model of a shipped model.
pub fn ur_model(name: &str) -> CollisionModel {
    let path = robot_path(name);
    CollisionModel::from_urdf_file(&path, &ur_chain(name), &PackageMap::new(), MeshMode::Exact)
        .unwrap()
}

/// A fresh, empty directory under the system temp dir.
pub fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("collide-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Binary STL bytes of a mesh (f32 coordinates, zero normals).
pub fn binary_stl(mesh: &TriangleMesh) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(mesh.triangles.len() as u32).to_le_bytes());
    for t in &mesh.triangles {
        out.extend_from_slice(&[0u8; 12]);
        for &i in t {
            for c in mesh.vertices[i as usize] {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

/// ASCII STL text of a mesh.
pub fn ascii_stl(mesh: &TriangleMesh) -> String {
    let mut out = String::from("solid test\n");
    for t in &mesh.triangles {
        out.push_str("  facet normal 0 0 0\n    outer loop\n");
        for &i in t {
            let v = mesh.vertices[i as usize];
            out.push_str(&format!("      vertex {} {} {}\n", v[0], v[1], v[2]));
        }
        out.push_str("    endloop\n  endfacet\n");
    }
    out.push_str("endsolid test\n");
    out
}

/// An axis-aligned closed box mesh with outward triangles, centred on `c`, half sizes `h`.
pub fn box_mesh(c: [f64; 3], h: [f64; 3]) -> TriangleMesh {
    let mut vertices = Vec::new();
    for k in 0..8 {
        let s = |bit: usize| if k & (1 << bit) != 0 { 1.0 } else { -1.0 };
        vertices.push([c[0] + s(0) * h[0], c[1] + s(1) * h[1], c[2] + s(2) * h[2]]);
    }
    // Faces as outward quads (vertex bits: x=1, y=2, z=4).
    let quads = [
        [0, 2, 3, 1], // z−
        [4, 5, 7, 6], // z+
        [0, 1, 5, 4], // y−
        [2, 6, 7, 3], // y+
        [0, 4, 6, 2], // x−
        [1, 3, 7, 5], // x+
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    TriangleMesh {
        vertices,
        triangles,
    }
}

/// A closed cylinder mesh along z, centred on the origin, with a groove: over the middle
/// third of its length the radius drops to `groove · radius`. `segments` around.
pub fn grooved_cylinder(radius: f64, length: f64, groove: f64, segments: usize) -> TriangleMesh {
    let h = length / 2.0;
    // Profile (z, r) from bottom to top.
    let third = length / 3.0;
    let profile = [
        (-h, radius),
        (-h + third, radius),
        (-h + third, radius * groove),
        (h - third, radius * groove),
        (h - third, radius),
        (h, radius),
    ];
    let mut vertices = Vec::new();
    for &(z, r) in &profile {
        for s in 0..segments {
            let a = std::f64::consts::TAU * s as f64 / segments as f64;
            vertices.push([r * a.cos(), r * a.sin(), z]);
        }
    }
    let bottom = vertices.len() as u32;
    vertices.push([0.0, 0.0, -h]);
    let top = vertices.len() as u32;
    vertices.push([0.0, 0.0, h]);
    let n = segments as u32;
    let at = |ring: u32, s: u32| ring * n + (s % n);
    let mut triangles = Vec::new();
    for ring in 0..(profile.len() as u32 - 1) {
        for s in 0..n {
            let (a, b, c, d) = (
                at(ring, s),
                at(ring, s + 1),
                at(ring + 1, s + 1),
                at(ring + 1, s),
            );
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    let last = profile.len() as u32 - 1;
    for s in 0..n {
        triangles.push([bottom, at(0, s + 1), at(0, s)]);
        triangles.push([top, at(last, s), at(last, s + 1)]);
    }
    TriangleMesh {
        vertices,
        triangles,
    }
}

/// Writes grooved STL meshes for every cylinder of `robots/<name>.urdf` into
/// `dir/meshes` and a URDF using them through `package://ur_test/meshes/...`; returns
/// the URDF path and the package map.
pub fn grooved_urdf(name: &str, dir: &Path) -> (PathBuf, PackageMap) {
    let text = std::fs::read_to_string(robot_path(name)).unwrap();
    std::fs::create_dir_all(dir.join("meshes")).unwrap();
    let mut out = String::new();
    let mut rest = text.as_str();
    while let Some(start) = rest.find("<collision>") {
        let end = rest[start..].find("</collision>").unwrap() + start;
        out.push_str(&rest[..start]);
        let block = &rest[start..end];
        let cyl = block.find("<cylinder").unwrap();
        let cyl_end = block[cyl..].find("/>").unwrap() + cyl + 2;
        let attr = |key: &str| -> f64 {
            let k = block[cyl..cyl_end].find(&format!("{key}=\"")).unwrap() + cyl + key.len() + 2;
            let e = block[k..].find('"').unwrap() + k;
            block[k..e].parse().unwrap()
        };
        let (r, l) = (attr("radius"), attr("length"));
        let file = format!("cyl_{r}_{l}.stl");
        let mesh = grooved_cylinder(r, l, 0.8, 32);
        std::fs::write(dir.join("meshes").join(&file), binary_stl(&mesh)).unwrap();
        out.push_str(&block[..cyl]);
        out.push_str(&format!(
            "<mesh filename=\"package://ur_test/meshes/{file}\"/>"
        ));
        out.push_str(&block[cyl_end..]);
        rest = &rest[end..];
    }
    out.push_str(rest);
    let urdf = dir.join(format!("{name}_meshes.urdf"));
    std::fs::write(&urdf, out).unwrap();
    let mut packages = PackageMap::new();
    packages.insert("ur_test", dir);
    (urdf, packages)
}

/// The grooved-mesh model of a shipped arm in `mode`.
pub fn grooved_model(name: &str, dir: &Path, mode: MeshMode) -> CollisionModel {
    let (urdf, packages) = grooved_urdf(name, dir);
    CollisionModel::from_urdf_file(&urdf, &ur_chain(name), &packages, mode).unwrap()
}
