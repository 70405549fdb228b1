//! The ordered neighbourhood of one vertex.

/// The faces and edges around a vertex, in counter-clockwise order (seen from outside).
///
/// `edges[i]` and `edges[i + 1]` bound `faces[i]`; `corners[i]` is the position of the
/// vertex within `faces[i]`. An interior vertex has as many edges as faces, and
/// `edges[n]` wraps to `edges[0]`. A boundary vertex has one edge more than faces:
/// `edges[0]` and the last edge are its two boundary edges. An isolated vertex (used by
/// no face) has an empty ring.
#[derive(Debug, Clone, Copy)]
pub struct VertexRing<'a> {
    /// Incident edges, counter-clockwise.
    pub edges: &'a [u32],
    /// Incident faces, counter-clockwise; `faces[i]` lies between `edges[i]` and `edges[i+1]`.
    pub faces: &'a [u32],
    /// Corner index of the vertex within each of `faces`.
    pub corners: &'a [u32],
    /// True when the vertex lies on the mesh boundary.
    pub boundary: bool,
}

impl VertexRing<'_> {
    /// Number of incident edges (the vertex's valence).
    pub fn valence(&self) -> usize {
        self.edges.len()
    }

    /// Number of incident faces.
    pub fn face_count(&self) -> usize {
        self.faces.len()
    }

    /// True when no face uses the vertex.
    pub fn is_isolated(&self) -> bool {
        self.edges.is_empty()
    }
}
