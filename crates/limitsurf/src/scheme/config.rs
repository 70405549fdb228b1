//! What a scheme is told about a vertex: its rule and the size of its neighbourhood.

pub use crate::mesh::BoundaryInterpolation;

/// The rule that moves a vertex (OpenSubdiv's `Sdc::Crease::Rule`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VertexRule {
    /// Interior vertex: the smooth rule over all its neighbours.
    Smooth,
    /// Boundary vertex: the curve rule along its two boundary edges.
    Crease,
    /// Fixed vertex: a corner, or a vertex used by no face.
    Corner,
}

/// The local configuration of a vertex, as a scheme sees it. Schemes see no topology:
/// the refinement gathers the neighbours in the documented order and applies the masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct VertexConfig {
    /// The rule that applies.
    pub rule: VertexRule,
    /// Number of incident edges (valence).
    pub edges: usize,
    /// Number of incident faces (`edges` inside, `edges - 1` on the boundary).
    pub faces: usize,
    /// True when every incident face is a quad.
    pub all_quads: bool,
}

impl VertexConfig {
    /// Configuration of an interior vertex of valence `n` surrounded by quads.
    pub fn interior(n: usize) -> Self {
        VertexConfig {
            rule: VertexRule::Smooth,
            edges: n,
            faces: n,
            all_quads: true,
        }
    }

    /// Configuration of a boundary vertex with `faces` quads (crease rule).
    pub fn boundary(faces: usize) -> Self {
        VertexConfig {
            rule: VertexRule::Crease,
            edges: faces + 1,
            faces,
            all_quads: true,
        }
    }

    /// Configuration of a corner with `faces` quads.
    pub fn corner(faces: usize) -> Self {
        VertexConfig {
            rule: VertexRule::Corner,
            edges: if faces == 0 { 0 } else { faces + 1 },
            faces,
            all_quads: true,
        }
    }

    /// True for an interior vertex whose valence differs from 4.
    pub fn is_extraordinary(&self) -> bool {
        self.rule == VertexRule::Smooth && self.edges != 4
    }
}
