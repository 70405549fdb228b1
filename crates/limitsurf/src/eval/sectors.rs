//! The sector of a face at one of its corners, on a level with infinitely sharp edges:
//! the faces around the vertex reachable from the face without crossing a sharp edge.
//!
//! An infinitely sharp crease separates the surface on its two sides completely (its
//! points follow the crease curve's rules, and nothing on one side reads a point on the
//! other side beyond the crease), so each side is a surface with a boundary there. A
//! corner of a face is then regular, the corner of a bicubic B-spline patch with
//! phantom points across the sharp edges, exactly when the vertex is a smooth valence-4
//! vertex, a crease vertex whose sector has two faces, or a corner whose sector has one
//! face: the three configurations a B-spline patch with boundary reproduces.

use crate::mesh::Topology;
use crate::refine::internal::{is_sharp, LevelSharpness, Rule};

/// The faces and edges of a sector, as offsets from the face it was taken from (the
/// face at offset 0 lies between the edges at offsets 0 and 1, as in ring order) paired
/// with their ring indices.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Sector {
    pub faces: Vec<(i32, usize)>,
    pub edges: Vec<(i32, usize)>,
    /// True when sharp edges bound it (false for a whole ring without sharp edges).
    pub bounded: bool,
}

/// The sector of ring face `j` of vertex `v`.
pub(crate) fn sector(t: &Topology, state: &LevelSharpness, v: usize, j: usize) -> Sector {
    let ring = t.ring(v);
    let (nf, ne) = (ring.face_count() as i32, ring.valence() as i32);
    let edge_at = |o: i32| (j as i32 + o).rem_euclid(ne) as usize;
    let face_at = |o: i32| (j as i32 + o).rem_euclid(nf) as usize;
    // Boundary edges are infinitely sharp in `state`, so a boundary ring never wraps.
    let sharp = |o: i32| is_sharp(state.edges[ring.edges[edge_at(o)] as usize]);
    // Face at offset o lies between the edges at offsets o and o + 1.
    let (mut lo, mut hi) = (0i32, 0i32);
    let mut bounded = false;
    while hi - lo + 1 < nf {
        if sharp(hi + 1) {
            bounded = true;
            break;
        }
        hi += 1;
    }
    while hi - lo + 1 < nf {
        if sharp(lo) {
            bounded = true;
            break;
        }
        lo -= 1;
    }
    if hi - lo + 1 == nf && !bounded {
        // Around the whole ring: bounded only by a single sharp edge (a dart).
        bounded = sharp(lo);
    }
    let last_edge = if bounded { hi + 1 } else { hi };
    Sector {
        faces: (lo..=hi).map(|o| (o, face_at(o))).collect(),
        edges: (lo..=last_edge).map(|o| (o, edge_at(o))).collect(),
        bounded,
    }
}

/// True when corner `v` of ring face `j` is a regular patch corner (module docs).
pub(crate) fn regular_corner(t: &Topology, state: &LevelSharpness, v: usize, j: usize) -> bool {
    let ring = t.ring(v);
    if ring.faces.iter().any(|&f| t.face(f as usize).len() != 4) {
        return false;
    }
    let s = sector(t, state, v, j);
    match state.rules[v] {
        Rule::Smooth => !s.bounded && s.faces.len() == 4 && !ring.boundary,
        Rule::Crease => s.bounded && s.faces.len() == 2,
        Rule::Corner => s.bounded && s.faces.len() == 1,
        Rule::Dart => false,
    }
}

/// True when some face at `v` does not have a regular corner there: the vertex needs a
/// template.
pub(crate) fn is_irregular(t: &Topology, state: &LevelSharpness, v: usize) -> bool {
    let ring = t.ring(v);
    if ring.is_isolated() {
        return false;
    }
    (0..ring.face_count()).any(|j| !regular_corner(t, state, v, j))
}
