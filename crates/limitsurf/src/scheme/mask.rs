//! Masks: the weights a scheme returns, laid out over a vertex's ordered neighbourhood.
//!
//! Orderings (counter-clockwise, as in [`crate::mesh::VertexRing`]):
//! * `edges[i]` weighs the far end of ring edge `i`;
//! * `faces[i]` weighs ring face `i` — its new face point in refinement masks
//!   ([`VertexMask`]), its corner opposite the vertex in limit masks ([`LimitMask`],
//!   which therefore need quads around the vertex).

/// Weights of a new vertex point over its old neighbourhood (refinement).
#[derive(Debug, Clone, PartialEq)]
pub struct VertexMask {
    /// Weight of the old vertex itself.
    pub vertex: f64,
    /// Weights of the far ends of the incident edges.
    pub edges: Vec<f64>,
    /// Weights of the new face points of the incident faces.
    pub faces: Vec<f64>,
}

/// Weights of a new edge point: the edge's two end points and the new face points of
/// its one or two faces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeMask {
    /// Weights of the edge's end points.
    pub ends: [f64; 2],
    /// Weights of the new face points of the edge's faces (the second is 0 on the boundary).
    pub faces: [f64; 2],
}

/// Weights over the old vertex, the far ends of its edges and the far corners of its
/// quads: a limit position or a limit tangent.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitMask {
    /// Weight of the vertex.
    pub vertex: f64,
    /// Weights of the far ends of the incident edges.
    pub edges: Vec<f64>,
    /// Weights of the corners opposite the vertex in each incident quad.
    pub faces: Vec<f64>,
}

impl LimitMask {
    /// A mask of zeros for `edges` edges and `faces` faces.
    pub fn zeros(edges: usize, faces: usize) -> Self {
        LimitMask {
            vertex: 0.0,
            edges: vec![0.0; edges],
            faces: vec![0.0; faces],
        }
    }

    /// Sum of all weights (1 for positions, 0 for tangents).
    pub fn sum(&self) -> f64 {
        self.vertex + self.edges.iter().sum::<f64>() + self.faces.iter().sum::<f64>()
    }
}

impl VertexMask {
    /// Sum of all weights (1 for an affine-invariant rule).
    pub fn sum(&self) -> f64 {
        self.vertex + self.edges.iter().sum::<f64>() + self.faces.iter().sum::<f64>()
    }
}

/// The limit position and the two limit tangents of a vertex. `tangents[0] ×
/// tangents[1]` points outwards (to the side from which faces look counter-clockwise).
#[derive(Debug, Clone, PartialEq)]
pub struct LimitMasks {
    /// The limit position.
    pub position: LimitMask,
    /// Two tangents spanning the limit tangent plane (their lengths carry no meaning).
    pub tangents: [LimitMask; 2],
}

/// Rules that replace the scheme's standard ones around an interior extraordinary
/// vertex (EV) of valence `n` whose faces are all quads: the seam through which tuned
/// schemes (issue 3) change the subdivision matrix.
///
/// Every stencil is a weight list over the old **1-ring** in the order
/// `[v, e_0 … e_{n-1}, f_0 … f_{n-1}]` (2n + 1 weights): the EV, the far ends of its
/// edges, the far corners of its quads, counter-clockwise, `f_i` between `e_i` and
/// `e_{i+1}`. `None` keeps the standard rule for that group of points.
#[derive(Debug, Clone, PartialEq)]
pub struct NeighbourhoodRules {
    /// Valence of the EV.
    pub valence: usize,
    /// The new EV point.
    pub vertex: Option<Vec<f64>>,
    /// The new points on the n spoke edges; entry `i` is the point on edge `i`.
    pub spoke_edges: Option<Vec<Vec<f64>>>,
    /// The new face points of the n quads; entry `i` is the point of face `i`.
    pub faces: Option<Vec<Vec<f64>>>,
}

impl NeighbourhoodRules {
    /// Length every stencil must have: 2n + 1.
    pub fn stencil_len(&self) -> usize {
        2 * self.valence + 1
    }
}
