//! Triangle meshes: STL (binary and ASCII) and OBJ readers, vertex welding, closedness.

use std::collections::HashMap;
use std::path::Path;

/// A triangle mesh: vertices and counter-clockwise (outward) index triples.
///
/// Readers weld vertices with bit-identical coordinates and drop degenerate triangles
/// (two equal indices), so that closedness can be decided from the index buffer.
///
/// ```
/// use collide::TriangleMesh;
/// let ascii = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
/// let mesh = TriangleMesh::from_stl_bytes(ascii.as_bytes()).unwrap();
/// assert_eq!((mesh.vertices.len(), mesh.triangles.len()), (3, 1));
/// assert!(!mesh.is_closed());
/// ```
#[derive(Clone, Debug, PartialEq, Default)]
pub struct TriangleMesh {
    /// Vertex positions, metres.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
}

/// Collects triangles given by corner positions, welding identical positions.
#[derive(Default)]
struct Welder {
    mesh: TriangleMesh,
    index: HashMap<[u64; 3], u32>,
}

impl Welder {
    fn vertex(&mut self, p: [f64; 3]) -> Result<u32, String> {
        if !p.iter().all(|c| c.is_finite()) {
            return Err(format!("non-finite vertex {p:?}"));
        }
        // +0.0 and -0.0 are the same point.
        let key = p.map(|c| (c + 0.0).to_bits());
        if let Some(&i) = self.index.get(&key) {
            return Ok(i);
        }
        let i = u32::try_from(self.mesh.vertices.len())
            .map_err(|_| "more than 2^32 vertices".to_owned())?;
        self.mesh.vertices.push(p);
        self.index.insert(key, i);
        Ok(i)
    }

    fn triangle(&mut self, corners: [[f64; 3]; 3]) -> Result<(), String> {
        let t = [
            self.vertex(corners[0])?,
            self.vertex(corners[1])?,
            self.vertex(corners[2])?,
        ];
        self.push(t);
        Ok(())
    }

    fn push(&mut self, t: [u32; 3]) {
        if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
            self.mesh.triangles.push(t);
        }
    }

    fn finish(self) -> Result<TriangleMesh, String> {
        if self.mesh.triangles.is_empty() {
            Err("the mesh has no (non-degenerate) triangles".to_owned())
        } else {
            Ok(self.mesh)
        }
    }
}

impl TriangleMesh {
    /// Reads an STL file's contents, binary or ASCII (binary when the size matches the
    /// triangle count in the header exactly, otherwise ASCII if it starts with `solid`).
    ///
    /// # Errors
    /// A message naming the byte offset or line of the first problem.
    ///
    /// ```
    /// use collide::TriangleMesh;
    /// let mut stl = vec![0u8; 80];
    /// stl.extend_from_slice(&1u32.to_le_bytes());
    /// for v in [[0.0f32; 3], [0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
    ///     for c in v { stl.extend_from_slice(&c.to_le_bytes()); }
    /// }
    /// stl.extend_from_slice(&[0, 0]);
    /// let mesh = TriangleMesh::from_stl_bytes(&stl).unwrap();
    /// assert_eq!(mesh.vertices[1], [1.0, 0.0, 0.0]);
    /// assert!(TriangleMesh::from_stl_bytes(b"garbage").is_err());
    /// ```
    pub fn from_stl_bytes(bytes: &[u8]) -> Result<Self, String> {
        let count = bytes
            .get(80..84)
            .and_then(|b| <[u8; 4]>::try_from(b).ok())
            .map(u32::from_le_bytes);
        if let Some(n) = count {
            if (n as usize).checked_mul(50).and_then(|b| b.checked_add(84)) == Some(bytes.len()) {
                return Self::from_binary_stl(bytes, n as usize);
            }
        }
        let trimmed = bytes
            .iter()
            .position(|b| !b.is_ascii_whitespace())
            .unwrap_or(0);
        if bytes
            .get(trimmed..)
            .is_some_and(|b| b.starts_with(b"solid"))
        {
            let text = std::str::from_utf8(bytes)
                .map_err(|e| format!("ASCII STL is not valid UTF-8 at byte {}", e.valid_up_to()))?;
            return Self::from_ascii_stl(text);
        }
        Err(match count {
            Some(n) => format!(
                "not an STL file: binary header announces {n} triangles ({} bytes) but the file has {} bytes, and it does not start with `solid`",
                84 + 50 * u64::from(n),
                bytes.len()
            ),
            None => format!("not an STL file: only {} bytes", bytes.len()),
        })
    }

    fn from_binary_stl(bytes: &[u8], n: usize) -> Result<Self, String> {
        let mut welder = Welder::default();
        for k in 0..n {
            let start = 84 + 50 * k + 12;
            let mut corners = [[0.0; 3]; 3];
            for (v, corner) in corners.iter_mut().enumerate() {
                for (c, slot) in corner.iter_mut().enumerate() {
                    let at = start + 12 * v + 4 * c;
                    let raw = bytes
                        .get(at..at + 4)
                        .and_then(|b| <[u8; 4]>::try_from(b).ok())
                        .ok_or_else(|| format!("truncated triangle {k} at byte {at}"))?;
                    *slot = f64::from(f32::from_le_bytes(raw));
                }
            }
            welder
                .triangle(corners)
                .map_err(|e| format!("triangle {k} (byte {}): {e}", 84 + 50 * k))?;
        }
        welder.finish()
    }

    fn from_ascii_stl(text: &str) -> Result<Self, String> {
        let mut welder = Welder::default();
        let mut corners = Vec::with_capacity(3);
        for (line_no, line) in text.lines().enumerate() {
            let mut words = line.split_whitespace();
            match words.next() {
                Some("vertex") => {
                    let p =
                        parse_xyz(&mut words).map_err(|e| format!("line {}: {e}", line_no + 1))?;
                    corners.push(p);
                }
                Some("endloop") => {
                    if corners.len() != 3 {
                        return Err(format!(
                            "line {}: a facet has {} vertices, expected 3",
                            line_no + 1,
                            corners.len()
                        ));
                    }
                    welder
                        .triangle([corners[0], corners[1], corners[2]])
                        .map_err(|e| format!("line {}: {e}", line_no + 1))?;
                    corners.clear();
                }
                _ => {}
            }
        }
        welder.finish()
    }

    /// Reads a Wavefront OBJ text: `v x y z` vertices and `f` faces (`i`, `i/t`, `i//n`,
    /// `i/t/n` forms, negative indices relative to the end); polygons are fanned.
    ///
    /// # Errors
    /// A message naming the line of the first problem.
    ///
    /// ```
    /// use collide::TriangleMesh;
    /// let quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    /// assert_eq!(TriangleMesh::from_obj_str(quad).unwrap().triangles.len(), 2);
    /// assert!(TriangleMesh::from_obj_str("f 1 2 9\n").is_err());
    /// ```
    pub fn from_obj_str(text: &str) -> Result<Self, String> {
        let mut positions: Vec<[f64; 3]> = Vec::new();
        let mut welder = Welder::default();
        let mut face = Vec::new();
        for (line_no, line) in text.lines().enumerate() {
            let err = |e: String| format!("line {}: {e}", line_no + 1);
            let mut words = line.split_whitespace();
            match words.next() {
                Some("v") => positions.push(parse_xyz(&mut words).map_err(err)?),
                Some("f") => {
                    face.clear();
                    for w in words {
                        let first = w.split('/').next().unwrap_or("");
                        let i: i64 = first
                            .parse()
                            .map_err(|_| err(format!("bad face index `{w}`")))?;
                        let n = positions.len() as i64;
                        let resolved = if i > 0 { i - 1 } else { n + i };
                        if i == 0 || resolved < 0 || resolved >= n {
                            return Err(err(format!(
                                "face index {i} out of range (1..={n} vertices so far)"
                            )));
                        }
                        let p = positions
                            .get(resolved as usize)
                            .copied()
                            .ok_or_else(|| err(format!("face index {i} out of range")))?;
                        face.push(welder.vertex(p).map_err(err)?);
                    }
                    if face.len() < 3 {
                        return Err(err(format!("a face has {} vertices", face.len())));
                    }
                    for k in 1..face.len() - 1 {
                        welder.push([face[0], face[k], face[k + 1]]);
                    }
                }
                _ => {}
            }
        }
        welder.finish()
    }

    /// Reads a mesh file, choosing the format by extension (`.stl`, `.obj`, any case).
    ///
    /// # Errors
    /// `Err((true, message))` if the file cannot be read, `Err((false, message))` if its
    /// contents are not a valid mesh or the extension is not supported.
    ///
    /// ```
    /// use collide::TriangleMesh;
    /// assert!(matches!(TriangleMesh::read(std::path::Path::new("/no/such.stl")), Err((true, _))));
    /// ```
    pub fn read(path: &Path) -> Result<Self, (bool, String)> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let bytes = std::fs::read(path).map_err(|e| (true, e.to_string()))?;
        match ext.as_deref() {
            Some("stl") => Self::from_stl_bytes(&bytes).map_err(|e| (false, e)),
            Some("obj") => {
                let text = String::from_utf8(bytes)
                    .map_err(|_| (false, "OBJ file is not valid UTF-8".to_owned()))?;
                Self::from_obj_str(&text).map_err(|e| (false, e))
            }
            other => Err((
                false,
                format!(
                    "unsupported mesh format `{}` (supported: .stl, .obj)",
                    other.unwrap_or("")
                ),
            )),
        }
    }

    /// The mesh with every vertex multiplied component-wise by `scale` (the URDF's mesh
    /// `scale`). A negative determinant (a mirror) reverses the triangles to keep them
    /// outward.
    ///
    /// ```
    /// use collide::TriangleMesh;
    /// let m = TriangleMesh { vertices: vec![[1.0, 2.0, 3.0]], triangles: vec![] };
    /// assert_eq!(m.scaled([2.0, 1.0, 0.5]).vertices[0], [2.0, 2.0, 1.5]);
    /// ```
    #[must_use]
    pub fn scaled(mut self, scale: [f64; 3]) -> Self {
        for v in &mut self.vertices {
            for k in 0..3 {
                v[k] *= scale[k];
            }
        }
        if scale[0] * scale[1] * scale[2] < 0.0 {
            for t in &mut self.triangles {
                t.swap(1, 2);
            }
        }
        self
    }

    /// Whether every edge is shared by exactly two triangles that traverse it in opposite
    /// directions: the mesh bounds a solid, so "inside" is defined.
    ///
    /// ```
    /// use collide::TriangleMesh;
    /// let tetra = TriangleMesh {
    ///     vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ///     triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
    /// };
    /// assert!(tetra.is_closed());
    /// ```
    #[must_use]
    pub fn is_closed(&self) -> bool {
        let mut directed: HashMap<(u32, u32), i32> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *directed.entry((a, b)).or_insert(0) += 1;
            }
        }
        directed
            .iter()
            .all(|(&(a, b), &n)| n == 1 && directed.get(&(b, a)) == Some(&1))
    }

    /// Six times the signed volume enclosed (positive for outward triangles of a closed
    /// mesh).
    ///
    /// ```
    /// use collide::TriangleMesh;
    /// let tetra = TriangleMesh {
    ///     vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ///     triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
    /// };
    /// assert!((tetra.signed_volume_6() - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn signed_volume_6(&self) -> f64 {
        let at = |i: u32| self.vertices.get(i as usize).copied().unwrap_or([0.0; 3]);
        self.triangles
            .iter()
            .map(|t| {
                let (a, b, c) = (at(t[0]), at(t[1]), at(t[2]));
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            })
            .sum()
    }
}

fn parse_xyz<'a>(words: &mut impl Iterator<Item = &'a str>) -> Result<[f64; 3], String> {
    let mut p = [0.0; 3];
    for slot in &mut p {
        let w = words.next().ok_or("expected three coordinates")?;
        *slot = w.parse().map_err(|_| format!("bad coordinate `{w}`"))?;
    }
    Ok(p)
}
