//! The vertex rings of a child level, read off the parent's without walking.
//!
//! Numbering as in `level.rs`: child face `c` is the quad at parent corner `c`,
//! (V(vᵢ), E(eᵢ), F(f), E(eᵢ₋₁)); child edges are the two halves of each parent edge
//! (2e towards `edge(e)[0]`, 2e + 1 towards `edge(e)[1]`) and then one edge E(eᵢ)–F(f)
//! per parent corner, I(c) = 2·edges + c. Counter-clockwise order around:
//! * a face point: the child faces of its parent face in corner order;
//! * an edge point: (g, j+1), (g, j), then the same in the face across, where `j` is
//!   the corner of face `g` whose outgoing edge is the parent edge;
//! * a vertex point: the parent's ring, face for face.
//!
//! `tests` compare these rings with the generic walk of `mesh/rings.rs`.

use super::layout::ChildLayout;
use crate::mesh::{RingArrays, Topology, INVALID};
use crate::{Error, Result};

/// Rings of every vertex of the child of `parent`.
pub(crate) fn child_rings(parent: &Topology, layout: &ChildLayout) -> Result<RingArrays> {
    let corners = parent.corner_count();
    let ne = parent.edge_count() as u32;
    let total = 4 * corners + 4 * parent.edge_count() + parent.vertex_count() * 5;
    let mut r = RingArrays {
        offsets: Vec::with_capacity(layout.total() + 1),
        edges: Vec::with_capacity(total),
        faces: Vec::with_capacity(total),
        corners: Vec::with_capacity(total),
        boundary: Vec::with_capacity(layout.total()),
    };
    r.offsets.push(0);
    let inner = |c: u32| 2 * ne + c;
    for f in 0..parent.face_count() {
        let off = parent.face_offsets()[f];
        let k = parent.face(f).len() as u32;
        for i in 0..k {
            push(&mut r, inner(off + (i + k - 1) % k), off + i, 2);
        }
        close(&mut r, false, None);
    }
    let edge_corners = edge_corners(parent)?;
    for (e, pair) in edge_corners.iter().enumerate() {
        let boundary = pair[1] == INVALID;
        for &c in pair.iter().filter(|&&c| c != INVALID) {
            let (next, v_next) = next_corner(parent, c);
            let v_here = parent.face_vertices()[c as usize];
            push(&mut r, half(parent, e, v_next), next, 3);
            push(&mut r, inner(c), c, 1);
            if boundary {
                close(&mut r, true, Some(half(parent, e, v_here)));
            }
        }
        if !boundary {
            close(&mut r, false, None);
        }
    }
    for v in 0..parent.vertex_count() {
        let ring = parent.ring(v);
        for ((&e, &f), &c) in ring.edges.iter().zip(ring.faces).zip(ring.corners) {
            let child_face = parent.face_offsets()[f as usize] + c;
            push(&mut r, half(parent, e as usize, v as u32), child_face, 0);
        }
        let last = ring
            .boundary
            .then(|| half(parent, *ring.edges.last().unwrap_or(&0) as usize, v as u32));
        close(&mut r, ring.boundary, last);
    }
    Ok(r)
}

fn push(r: &mut RingArrays, edge: u32, face: u32, corner: u32) {
    r.edges.push(edge);
    r.faces.push(face);
    r.corners.push(corner);
}

/// End a vertex's ring; a boundary ring gets its last (incoming boundary) edge.
fn close(r: &mut RingArrays, boundary: bool, last_edge: Option<u32>) {
    if let Some(e) = last_edge {
        r.edges.push(e);
        r.faces.push(INVALID);
        r.corners.push(INVALID);
    }
    r.boundary.push(boundary);
    r.offsets.push(r.edges.len() as u32);
}

/// The child edge covering the half of parent edge `e` at vertex `v`.
fn half(parent: &Topology, e: usize, v: u32) -> u32 {
    if parent.edge(e)[0] == v {
        2 * e as u32
    } else {
        2 * e as u32 + 1
    }
}

/// The corner after corner `c` in its face, and its vertex.
fn next_corner(parent: &Topology, c: u32) -> (u32, u32) {
    let offsets = parent.face_offsets();
    let f = offsets.partition_point(|&o| o <= c) - 1;
    let (a, b) = (offsets[f], offsets[f + 1]);
    let next = if c + 1 == b { a } else { c + 1 };
    (next, parent.face_vertices()[next as usize])
}

/// For each parent edge, the one or two corners whose outgoing edge it is.
fn edge_corners(parent: &Topology) -> Result<Vec<[u32; 2]>> {
    let mut out = vec![[INVALID; 2]; parent.edge_count()];
    for f in 0..parent.face_count() {
        let off = parent.face_offsets()[f];
        for (i, &e) in parent.face_edges(f).iter().enumerate() {
            let slot = &mut out[e as usize];
            let c = off + i as u32;
            if slot[0] == INVALID {
                slot[0] = c;
            } else if slot[1] == INVALID {
                slot[1] = c;
            } else {
                return Err(Error::Internal(format!("edge {e} has three faces")));
            }
        }
    }
    Ok(out)
}
