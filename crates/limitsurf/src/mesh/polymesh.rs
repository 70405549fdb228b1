//! The flat-array polygon mesh, as USD and OpenSubdiv lay it out.

/// A polygon mesh in flat arrays: `positions` holds x, y, z per vertex; face `f` has
/// `face_sizes[f]` corners, listed counter-clockwise (seen from outside) in
/// `face_vertices`, one face after another.
///
/// `normals`, when present, holds one unit normal (x, y, z) per vertex; readers fill it
/// when the file has per-vertex normals, and the limit-surface operations fill it with
/// exact limit normals. Nothing here is validated: see [`crate::mesh::Topology::new`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PolyMesh {
    /// Vertex coordinates, `3 * vertex_count()` values.
    pub positions: Vec<f64>,
    /// Number of corners of each face.
    pub face_sizes: Vec<u32>,
    /// Vertex indices of each face's corners (0-based), concatenated.
    pub face_vertices: Vec<u32>,
    /// Optional per-vertex unit normals, `3 * vertex_count()` values.
    pub normals: Option<Vec<f64>>,
    /// Creases, corners, holes and the rules the file names (empty by default).
    pub tags: super::SubdivisionTags,
    /// Optional texture coordinates, one value per face corner (OBJ `vt`).
    pub uvs: Option<super::FaceVarying>,
}

impl PolyMesh {
    /// A mesh from positions (one `[x, y, z]` per vertex) and faces (lists of indices).
    pub fn from_faces(positions: &[[f64; 3]], faces: &[Vec<u32>]) -> Self {
        PolyMesh {
            positions: positions.iter().flatten().copied().collect(),
            face_sizes: faces.iter().map(|f| f.len() as u32).collect(),
            face_vertices: faces.iter().flatten().copied().collect(),
            normals: None,
            tags: Default::default(),
            uvs: None,
        }
    }

    /// The texture coordinates if they name one value per face corner, every index in
    /// range, and there is a corner at all (writers ignore inconsistent ones rather than
    /// emit a contradictory file, and a mesh without faces has nothing to attach them
    /// to).
    pub fn usable_uvs(&self) -> Option<&super::FaceVarying> {
        self.uvs.as_ref().filter(|t| {
            let count = t.value_count();
            !t.indices.is_empty()
                && t.indices.len() == self.face_vertices.len()
                && t.indices.iter().all(|&i| (i as usize) < count)
        })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len() / 3
    }

    /// Number of faces.
    pub fn face_count(&self) -> usize {
        self.face_sizes.len()
    }

    /// Position of vertex `v`.
    pub fn position(&self, v: usize) -> [f64; 3] {
        [
            self.positions[3 * v],
            self.positions[3 * v + 1],
            self.positions[3 * v + 2],
        ]
    }

    /// Iterator over the faces as slices of vertex indices.
    pub fn faces(&self) -> impl Iterator<Item = &[u32]> + '_ {
        let mut start = 0usize;
        self.face_sizes.iter().map(move |&n| {
            let end = (start + n as usize).min(self.face_vertices.len());
            let face = &self.face_vertices[start.min(end)..end];
            start = end;
            face
        })
    }

    /// Smallest and largest coordinate over all vertices, or `None` for no vertices.
    pub fn bounding_box(&self) -> Option<([f64; 3], [f64; 3])> {
        let mut it = self.positions.chunks_exact(3);
        let first = it.next()?;
        let mut lo = [first[0], first[1], first[2]];
        let mut hi = lo;
        for p in it {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        Some((lo, hi))
    }
}
