//! What is drawn: triangles, optional per-vertex normals, the polygon edges to overlay,
//! and optional scalar values for a colour map.

use crate::RenderError;

/// Scalar values shown through the colour map.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Values {
    /// No colour map: the surface has one base colour.
    #[default]
    None,
    /// One value per vertex, interpolated across each triangle.
    PerVertex(Vec<f64>),
    /// One value per triangle.
    PerTriangle(Vec<f64>),
}

/// A triangle mesh to render.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scene {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Triangles (any orientation: shading is two-sided).
    pub triangles: Vec<[u32; 3]>,
    /// Per-vertex normals for smooth shading; without them smooth shading averages the
    /// triangle normals around each vertex.
    pub normals: Option<Vec<[f64; 3]>>,
    /// Edges drawn over the surface when edges are on: the mesh's own polygons (e.g. the
    /// quads of a subdivided mesh, not the diagonals that split them for rendering).
    pub edges: Vec<[u32; 2]>,
    /// Values for the colour map.
    pub values: Values,
}

impl Scene {
    /// A scene of triangles with positions only.
    pub fn new(positions: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> Self {
        Scene {
            positions,
            triangles,
            ..Default::default()
        }
    }

    /// A polygon mesh (faces of any size, given as `face_sizes` and concatenated
    /// `face_vertices`): each face becomes a fan of triangles, and the face boundaries
    /// are the edges. Faces with fewer than three corners are skipped.
    pub fn from_polygons(
        positions: Vec<[f64; 3]>,
        face_sizes: &[u32],
        face_vertices: &[u32],
    ) -> Self {
        let mut triangles = Vec::new();
        let mut edges = Vec::new();
        let mut at = 0usize;
        for &k in face_sizes {
            let k = k as usize;
            let Some(face) = face_vertices.get(at..at + k) else {
                break;
            };
            at += k;
            if k < 3 {
                continue;
            }
            for i in 1..k - 1 {
                triangles.push([face[0], face[i], face[i + 1]]);
            }
            for i in 0..k {
                let (a, b) = (face[i], face[(i + 1) % k]);
                edges.push([a.min(b), a.max(b)]);
            }
        }
        edges.sort_unstable();
        edges.dedup();
        Scene {
            positions,
            triangles,
            edges,
            ..Default::default()
        }
    }

    /// Check indices, lengths and finiteness; errors name the first culprit.
    pub fn validate(&self) -> Result<(), RenderError> {
        let n = self.positions.len();
        if self.triangles.is_empty() {
            return Err(RenderError::Scene("no triangles to render".into()));
        }
        if let Some(v) = self
            .positions
            .iter()
            .position(|p| p.iter().any(|x| !x.is_finite()))
        {
            return Err(RenderError::Scene(format!(
                "vertex {v} has a non-finite coordinate {:?}",
                self.positions[v]
            )));
        }
        for (t, tri) in self.triangles.iter().enumerate() {
            if let Some(&i) = tri.iter().find(|&&i| i as usize >= n) {
                return Err(RenderError::Scene(format!(
                    "triangle {t} names vertex {i}, but there are {n} vertices"
                )));
            }
        }
        for (e, edge) in self.edges.iter().enumerate() {
            if let Some(&i) = edge.iter().find(|&&i| i as usize >= n) {
                return Err(RenderError::Scene(format!(
                    "edge {e} names vertex {i}, but there are {n} vertices"
                )));
            }
        }
        if let Some(normals) = &self.normals {
            if normals.len() != n {
                return Err(RenderError::Scene(format!(
                    "{} normals for {n} vertices",
                    normals.len()
                )));
            }
        }
        let (what, values, expected) = match &self.values {
            Values::None => return Ok(()),
            Values::PerVertex(v) => ("vertex", v, n),
            Values::PerTriangle(v) => ("triangle", v, self.triangles.len()),
        };
        if values.len() != expected {
            return Err(RenderError::Scene(format!(
                "{} {what} values for {expected} {what}s",
                values.len()
            )));
        }
        Ok(())
    }

    /// Centre and radius of the bounding sphere of the vertices (the box's centre and
    /// half diagonal).
    pub fn bounds(&self) -> ([f64; 3], f64) {
        bounds_of(&self.positions)
    }
}

/// The lower and upper corners of the points' bounding box (infinite when empty).
pub(crate) fn bounding_box(positions: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in positions {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// [`Scene::bounds`] of any points.
pub fn bounds_of(positions: &[[f64; 3]]) -> ([f64; 3], f64) {
    let (lo, hi) = bounding_box(positions);
    let centre = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
    let r = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>().sqrt() * 0.5;
    (centre, r.max(1e-12))
}
