//! Adjacency of a validated polygon mesh, in flat arrays (OpenSubdiv Vtr style).
//!
//! Conventions: edge `e` of face `f`'s corner `i` runs from corner `i` to corner `i + 1`
//! (`face_edges`); `edge_faces(e)` holds the edge's one or two faces, the second being
//! [`INVALID`] on the boundary. Vertex rings are counter-clockwise ([`VertexRing`]).

use super::validate::{check_arrays, check_duplicate_faces};
use super::{PolyMesh, VertexRing};
use crate::{Error, Result};
use std::collections::HashMap;

/// Marks a missing face (the far side of a boundary edge).
pub const INVALID: u32 = u32::MAX;

/// Limits applied when a mesh is validated.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct TopologyOptions {
    /// Largest vertex valence accepted. Default: [`TopologyOptions::DEFAULT_MAX_VALENCE`].
    /// Higher valences work in refinement, but the per-valence analysis of tuned schemes
    /// (a dense (6n+1)² eigenproblem) becomes slow, so absurd valences are refused early.
    pub max_valence: usize,
}

impl TopologyOptions {
    /// Default for [`TopologyOptions::max_valence`].
    pub const DEFAULT_MAX_VALENCE: usize = 512;

    /// Set [`TopologyOptions::max_valence`].
    pub fn with_max_valence(mut self, max_valence: usize) -> Self {
        self.max_valence = max_valence;
        self
    }
}

impl Default for TopologyOptions {
    fn default() -> Self {
        TopologyOptions {
            max_valence: Self::DEFAULT_MAX_VALENCE,
        }
    }
}

/// Adjacency of a manifold, consistently oriented polygon mesh.
#[derive(Debug, Clone)]
pub struct Topology {
    vertex_count: usize,
    face_offsets: Vec<u32>,
    face_vertices: Vec<u32>,
    face_edges: Vec<u32>,
    edges: Vec<[u32; 2]>,
    edge_faces: Vec<[u32; 2]>,
    ring_offsets: Vec<u32>,
    ring_edges: Vec<u32>,
    ring_faces: Vec<u32>,
    ring_corners: Vec<u32>,
    boundary: Vec<bool>,
    /// The base mesh's tags per element; `None` when it has none (and on refined
    /// levels, whose sharpness the refinement carries).
    tags: Option<std::sync::Arc<super::TagArrays>>,
}

impl Topology {
    /// Validate `mesh` with default options and build its adjacency.
    pub fn new(mesh: &PolyMesh) -> Result<Self> {
        Self::with_options(mesh, &TopologyOptions::default())
    }

    /// Validate `mesh` and build its adjacency.
    ///
    /// Errors name the culprit: out-of-range indices, faces with fewer than 3 or repeated
    /// vertices, duplicate faces (a face and its reverse, back to back, are accepted),
    /// non-finite coordinates, edges shared by more than two
    /// faces, vertices whose faces form several fans, neighbouring faces of opposite
    /// orientation, an empty mesh, and valences above `options.max_valence`.
    pub fn with_options(mesh: &PolyMesh, options: &TopologyOptions) -> Result<Self> {
        check_arrays(mesh)?;
        check_duplicate_faces(mesh)?;
        let face_offsets = offsets(&mesh.face_sizes);
        let (edges, face_edges) = number_edges(&face_offsets, &mesh.face_vertices)?;
        let mut topology = Self::assemble(
            mesh.vertex_count(),
            face_offsets,
            mesh.face_vertices.clone(),
            face_edges,
            edges,
        )?;
        topology.check_valences(options.max_valence)?;
        if !mesh.tags.is_empty() {
            let arrays = super::TagArrays::of(&mesh.tags, &topology)?;
            if !arrays.is_trivial() {
                topology.tags = Some(std::sync::Arc::new(arrays));
            }
        }
        Ok(topology)
    }

    /// Build from arrays whose edge numbering is already known (used by refinement, whose
    /// child levels are valid by construction). Errors still catch broken invariants.
    pub(crate) fn assemble(
        vertex_count: usize,
        face_offsets: Vec<u32>,
        face_vertices: Vec<u32>,
        face_edges: Vec<u32>,
        edges: Vec<[u32; 2]>,
    ) -> Result<Self> {
        let edge_faces = edge_faces(&face_offsets, &face_vertices, &face_edges, &edges)?;
        let mut t = Topology {
            vertex_count,
            face_offsets,
            face_vertices,
            face_edges,
            edges,
            edge_faces,
            ring_offsets: Vec::new(),
            ring_edges: Vec::new(),
            ring_faces: Vec::new(),
            ring_corners: Vec::new(),
            boundary: Vec::new(),
            tags: None,
        };
        t.build_rings()?;
        Ok(t)
    }

    /// Build from arrays whose rings are known too (refinement derives a child level's
    /// rings from its parent's without walking). Edge faces are still derived and
    /// checked.
    pub(crate) fn assemble_with_rings(
        arrays: (Vec<u32>, Vec<u32>, Vec<u32>, Vec<[u32; 2]>),
        vertex_count: usize,
        rings: super::RingArrays,
    ) -> Result<Self> {
        let (face_offsets, face_vertices, face_edges, edges) = arrays;
        let edge_faces = edge_faces(&face_offsets, &face_vertices, &face_edges, &edges)?;
        Ok(Topology {
            vertex_count,
            face_offsets,
            face_vertices,
            face_edges,
            edges,
            edge_faces,
            ring_offsets: rings.offsets,
            ring_edges: rings.edges,
            ring_faces: rings.faces,
            ring_corners: rings.corners,
            boundary: rings.boundary,
            tags: None,
        })
    }

    /// The rings in CSR form (what [`Topology::assemble_with_rings`] takes).
    #[cfg(test)]
    pub(crate) fn ring_arrays(&self) -> super::RingArrays {
        super::RingArrays {
            offsets: self.ring_offsets.clone(),
            edges: self.ring_edges.clone(),
            faces: self.ring_faces.clone(),
            corners: self.ring_corners.clone(),
            boundary: self.boundary.clone(),
        }
    }

    /// The base mesh's creases, corners and holes per element, when it has any.
    pub fn tags(&self) -> Option<&super::TagArrays> {
        self.tags.as_deref()
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.vertex_count
    }
    /// Number of faces.
    pub fn face_count(&self) -> usize {
        self.face_offsets.len() - 1
    }
    /// Number of edges.
    pub fn edge_count(&self) -> usize {
        self.edges.len()
    }
    /// Total number of face corners.
    pub fn corner_count(&self) -> usize {
        self.face_vertices.len()
    }
    /// Start of each face's corners in the corner arrays (`face_count() + 1` entries).
    pub fn face_offsets(&self) -> &[u32] {
        &self.face_offsets
    }
    /// The vertices of face `f`, counter-clockwise.
    pub fn face(&self, f: usize) -> &[u32] {
        let (a, b) = self.face_range(f);
        &self.face_vertices[a..b]
    }
    /// The edges of face `f`: entry `i` joins corners `i` and `i + 1`.
    pub fn face_edges(&self, f: usize) -> &[u32] {
        let (a, b) = self.face_range(f);
        &self.face_edges[a..b]
    }
    /// All face vertices, concatenated.
    pub fn face_vertices(&self) -> &[u32] {
        &self.face_vertices
    }
    /// End points of edge `e`.
    pub fn edge(&self, e: usize) -> [u32; 2] {
        self.edges[e]
    }
    /// All edges.
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }
    /// The one or two faces of edge `e` (second is [`INVALID`] on the boundary).
    pub fn edge_faces(&self, e: usize) -> [u32; 2] {
        self.edge_faces[e]
    }
    /// True when edge `e` has one face.
    pub fn is_boundary_edge(&self, e: usize) -> bool {
        self.edge_faces[e][1] == INVALID
    }
    /// True when vertex `v` lies on the boundary.
    pub fn is_boundary_vertex(&self, v: usize) -> bool {
        self.boundary[v]
    }
    /// The counter-clockwise neighbourhood of vertex `v`.
    pub fn ring(&self, v: usize) -> VertexRing<'_> {
        let a = self.ring_offsets[v] as usize;
        let b = self.ring_offsets[v + 1] as usize;
        let faces_end = if self.boundary[v] { b - 1 } else { b };
        VertexRing {
            edges: &self.ring_edges[a..b],
            faces: &self.ring_faces[a..faces_end],
            corners: &self.ring_corners[a..faces_end],
            boundary: self.boundary[v],
        }
    }
    /// Valence (number of incident edges) of vertex `v`.
    pub fn valence(&self, v: usize) -> usize {
        (self.ring_offsets[v + 1] - self.ring_offsets[v]) as usize
    }
    /// The vertex at the other end of edge `e` from `v`.
    pub fn other_end(&self, e: usize, v: u32) -> u32 {
        let [a, b] = self.edges[e];
        if a == v {
            b
        } else {
            a
        }
    }
    /// Number of boundary edges.
    pub fn boundary_edge_count(&self) -> usize {
        self.edge_faces.iter().filter(|f| f[1] == INVALID).count()
    }
    /// True when the mesh has no boundary.
    pub fn is_closed(&self) -> bool {
        self.boundary_edge_count() == 0
    }
    /// V − E + F.
    pub fn euler_characteristic(&self) -> i64 {
        self.vertex_count as i64 - self.edges.len() as i64 + self.face_count() as i64
    }
    /// True when every face has four corners.
    pub fn is_all_quads(&self) -> bool {
        self.face_offsets.windows(2).all(|w| w[1] - w[0] == 4)
    }

    fn face_range(&self, f: usize) -> (usize, usize) {
        (
            self.face_offsets[f] as usize,
            self.face_offsets[f + 1] as usize,
        )
    }

    fn check_valences(&self, max_valence: usize) -> Result<()> {
        for v in 0..self.vertex_count {
            let n = self.valence(v);
            if n > max_valence {
                return Err(Error::Unsupported(format!(
                    "vertex {v} has valence {n}; the largest valence accepted is {max_valence}"
                )));
            }
        }
        Ok(())
    }

    /// Order the faces around every vertex counter-clockwise (see `rings.rs`).
    fn build_rings(&mut self) -> Result<()> {
        let rings = super::rings::build(&super::rings::Incidence {
            vertex_count: self.vertex_count,
            face_offsets: &self.face_offsets,
            face_vertices: &self.face_vertices,
            face_edges: &self.face_edges,
            edge_faces: &self.edge_faces,
        })?;
        self.ring_offsets = rings.offsets;
        self.ring_edges = rings.edges;
        self.ring_faces = rings.faces;
        self.ring_corners = rings.corners;
        self.boundary = rings.boundary;
        Ok(())
    }
}

/// Prefix sums of face sizes.
pub(crate) fn offsets(sizes: &[u32]) -> Vec<u32> {
    let mut out = Vec::with_capacity(sizes.len() + 1);
    let mut acc = 0u32;
    out.push(0);
    for &s in sizes {
        acc += s;
        out.push(acc);
    }
    out
}

/// Number the undirected edges in order of first use, and refuse non-manifold edges.
fn number_edges(face_offsets: &[u32], fv: &[u32]) -> Result<(Vec<[u32; 2]>, Vec<u32>)> {
    let mut index: HashMap<(u32, u32), u32> = HashMap::with_capacity(fv.len());
    let mut edges = Vec::with_capacity(fv.len() / 2 + 1);
    let mut face_edges = vec![0u32; fv.len()];
    let mut uses: Vec<u8> = Vec::with_capacity(fv.len() / 2 + 1);
    for w in face_offsets.windows(2) {
        let (a, b) = (w[0] as usize, w[1] as usize);
        for c in a..b {
            let (p, q) = (fv[c], fv[if c + 1 == b { a } else { c + 1 }]);
            let key = (p.min(q), p.max(q));
            let e = *index.entry(key).or_insert_with(|| {
                edges.push([p, q]);
                uses.push(0);
                (edges.len() - 1) as u32
            });
            uses[e as usize] += 1;
            if uses[e as usize] > 2 {
                return Err(Error::invalid(
                    format!("edge {}-{}", key.0, key.1),
                    "non-manifold edge: it is shared by more than two faces",
                ));
            }
            face_edges[c] = e;
        }
    }
    Ok((edges, face_edges))
}

/// For every edge, the face where it runs forwards and the face where it runs backwards.
fn edge_faces(
    face_offsets: &[u32],
    fv: &[u32],
    face_edges: &[u32],
    edges: &[[u32; 2]],
) -> Result<Vec<[u32; 2]>> {
    let mut out = vec![[INVALID, INVALID]; edges.len()];
    for (f, w) in face_offsets.windows(2).enumerate() {
        let (a, b) = (w[0] as usize, w[1] as usize);
        for c in a..b {
            let e = face_edges[c] as usize;
            let forwards = edges[e][0] == fv[c];
            let slot = if forwards { 0 } else { 1 };
            if out[e][slot] != INVALID {
                return Err(orientation_error(out[e][slot], f as u32, fv[c], edges[e]));
            }
            out[e][slot] = f as u32;
        }
    }
    // A boundary edge seen only backwards keeps its face in slot 0.
    for (e, pair) in out.iter_mut().enumerate() {
        if pair[0] == INVALID {
            if pair[1] == INVALID {
                return Err(Error::Internal(format!("edge {e} has no face")));
            }
            pair.swap(0, 1);
        }
    }
    Ok(out)
}

fn orientation_error(g: u32, f: u32, from: u32, edge: [u32; 2]) -> Error {
    let to = if edge[0] == from { edge[1] } else { edge[0] };
    Error::invalid(
        format!("faces {g} and {f}"),
        format!(
            "inconsistently oriented neighbours: both run along edge {from}->{to} in the same \
             direction; reverse the vertex order of one of them"
        ),
    )
}
