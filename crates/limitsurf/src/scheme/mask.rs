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

    /// The weights as one list in 1-ring order: `[v, e_0 … e_{n−1}, f_0 … f_{n−1}]`.
    pub fn flat(&self) -> Vec<f64> {
        let mut w = Vec::with_capacity(1 + self.edges.len() + self.faces.len());
        w.push(self.vertex);
        w.extend(&self.edges);
        w.extend(&self.faces);
        w
    }

    /// The inverse of [`LimitMask::flat`] for an interior vertex of valence `n` (weights
    /// past the 1-ring are ignored).
    pub fn from_flat(w: &[f64], n: usize) -> Self {
        LimitMask {
            vertex: w[0],
            edges: w[1..=n].to_vec(),
            faces: w[n + 1..2 * n + 1].to_vec(),
        }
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

/// Which old points a [`NeighbourhoodRules`] stencil weighs, and in which order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Reach {
    /// The 1-ring, 2n + 1 points: `[v, e_0 … e_{n-1}, f_0 … f_{n-1}]`.
    OneRing,
    /// The 2-ring, 6n + 1 points: the 1-ring, then four points per sector `i`,
    /// `[r_{i,0}, r_{i,1}, r_{i,2}, r_{i,3}]` at index `1 + 2n + 4i + k`:
    /// `r_{i,0}` continues spoke `e_i` outwards, `r_{i,1}` is the far corner of the quad
    /// outside edge `e_i f_i`, `r_{i,2}` the corner diagonally opposite `f_i`, and
    /// `r_{i,3}` the corner next to `f_i` in the quad outside edge `f_i e_{i+1}`.
    /// Needs a regular 2-ring: `e_i` and `f_i` interior, valence 4, all faces quads.
    TwoRing,
}

impl Reach {
    /// Number of old points for valence `n`.
    pub fn len(self, n: usize) -> usize {
        match self {
            Reach::OneRing => 2 * n + 1,
            Reach::TwoRing => 6 * n + 1,
        }
    }

    /// Index of neighbourhood point `p` (either ordering) after rotating by one sector
    /// counter-clockwise: `e_i → e_{i+1}`, `f_i → f_{i+1}`, `r_{i,k} → r_{i+1,k}`.
    pub fn rotate(p: usize, n: usize) -> usize {
        match p {
            0 => 0,
            p if p <= n => 1 + p % n,
            p if p <= 2 * n => 1 + n + (p - n) % n,
            p => {
                let (i, k) = ((p - 1 - 2 * n) / 4, (p - 1 - 2 * n) % 4);
                1 + 2 * n + 4 * ((i + 1) % n) + k
            }
        }
    }
}

/// Limit stencils of an EV over its neighbourhood (in the order of a [`Reach`]).
#[derive(Debug, Clone, PartialEq)]
pub struct NeighbourhoodLimit {
    /// Limit position weights (sum 1).
    pub position: Vec<f64>,
    /// Two tangent weight lists (sum 0); `tangents[0] × tangents[1]` points outwards.
    pub tangents: [Vec<f64>; 2],
}

/// Rules that replace the scheme's standard ones around an interior extraordinary
/// vertex (EV) of valence `n` whose faces are all quads: the seam through which tuned
/// schemes change the local subdivision matrix without touching the refinement code.
///
/// Every stencil is a weight list over the old neighbourhood in the order of `reach`:
/// the EV `v`, the far ends `e_i` of its edges and the far corners `f_i` of its quads,
/// counter-clockwise, `f_i` between `e_i` and `e_{i+1}` (then, for
/// [`Reach::TwoRing`], the outer points). `None` keeps the standard rule for that group.
///
/// Where two EVs would override the same new point (EVs closer than their reach allows),
/// neither gets these rules at that level; uniform refinement separates them.
#[derive(Debug, Clone, PartialEq)]
pub struct NeighbourhoodRules {
    /// Valence of the EV.
    pub valence: usize,
    /// The old points the stencils weigh.
    pub reach: Reach,
    /// The new EV point.
    pub vertex: Option<Vec<f64>>,
    /// The new points on the n spoke edges; entry `i` is the point on edge `v e_i`.
    pub spoke_edges: Option<Vec<Vec<f64>>>,
    /// The new face points of the n quads; entry `i` is the point of quad `v e_i f_i e_{i+1}`.
    pub faces: Option<Vec<Vec<f64>>>,
    /// The new vertex points of the 1-ring: entries `0..n` for `e_i`, `n..2n` for `f_i`.
    pub ring_vertices: Option<Vec<Vec<f64>>>,
    /// The new edge points of the 1-ring's outer edges: entry `2i` on `e_i f_i`, entry
    /// `2i + 1` on `f_i e_{i+1}`.
    pub ring_edges: Option<Vec<Vec<f64>>>,
    /// Limit stencils of the EV, when they differ from [`crate::scheme::Scheme::limit_masks`]
    /// (needed when the rules make the new 1-ring depend on points outside the old one).
    pub limit: Option<NeighbourhoodLimit>,
}

impl NeighbourhoodRules {
    /// Rules of reach `reach` at valence `n` that keep every standard rule.
    pub fn standard(n: usize, reach: Reach) -> Self {
        NeighbourhoodRules {
            valence: n,
            reach,
            vertex: None,
            spoke_edges: None,
            faces: None,
            ring_vertices: None,
            ring_edges: None,
            limit: None,
        }
    }

    /// Length every stencil must have: 2n + 1 or 6n + 1.
    pub fn stencil_len(&self) -> usize {
        self.reach.len(self.valence)
    }
}
