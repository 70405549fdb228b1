//! Gathering the old points around an EV in the orders of [`Reach`], and the ring
//! elements (edges, faces, neighbours) whose new points tuned rules may replace.

use crate::mesh::Topology;
use crate::scheme::Reach;

/// The elements around an interior EV of valence n whose faces are all quads.
#[derive(Debug, Clone, PartialEq)]
pub struct Neighbourhood {
    /// Old points in the order of the reach (2n + 1 or 6n + 1 vertex indices).
    pub points: Vec<u32>,
    /// The spoke edges `v e_i`.
    pub spokes: Vec<u32>,
    /// The quads `v e_i f_i e_{i+1}`.
    pub faces: Vec<u32>,
    /// For [`Reach::TwoRing`]: the outer edges of the 1-ring, `e_i f_i` at `2i` and
    /// `f_i e_{i+1}` at `2i + 1`; empty for the 1-ring.
    pub ring_edges: Vec<u32>,
}

/// The neighbourhood of `v` with the given reach, or `None` when it does not have the
/// required shape (a boundary or non-quad face in the 1-ring; for the 2-ring also a
/// 1-ring neighbour that is not an interior valence-4 vertex of quads).
pub fn gather(topology: &Topology, v: usize, reach: Reach) -> Option<Neighbourhood> {
    let ring = topology.ring(v);
    if ring.boundary || ring.is_isolated() {
        return None;
    }
    let n = ring.valence();
    let mut points = Vec::with_capacity(reach.len(n));
    points.push(v as u32);
    points.extend(
        ring.edges
            .iter()
            .map(|&e| topology.other_end(e as usize, v as u32)),
    );
    for (&f, &c) in ring.faces.iter().zip(ring.corners) {
        let face = topology.face(f as usize);
        if face.len() != 4 {
            return None;
        }
        points.push(face[(c as usize + 2) % 4]);
    }
    let mut hood = Neighbourhood {
        points,
        spokes: ring.edges.to_vec(),
        faces: ring.faces.to_vec(),
        ring_edges: Vec::new(),
    };
    if reach == Reach::TwoRing {
        gather_outer(topology, &mut hood, n)?;
    }
    Some(hood)
}

/// Position of `target` among the far ends of `u`'s ring edges.
fn edge_to(topology: &Topology, u: u32, target: u32) -> Option<usize> {
    let ring = topology.ring(u as usize);
    ring.edges
        .iter()
        .position(|&e| topology.other_end(e as usize, u) == target)
}

/// A valence-4 interior vertex surrounded by quads.
fn regular(topology: &Topology, u: u32) -> bool {
    let ring = topology.ring(u as usize);
    !ring.boundary
        && ring.valence() == 4
        && ring
            .faces
            .iter()
            .all(|&f| topology.face(f as usize).len() == 4)
}

/// Far corner of ring face `k` of `u`.
fn opposite(topology: &Topology, u: u32, k: usize) -> u32 {
    let ring = topology.ring(u as usize);
    let face = topology.face(ring.faces[k] as usize);
    face[(ring.corners[k] as usize + 2) % 4]
}

fn far_end(topology: &Topology, u: u32, k: usize) -> u32 {
    topology.other_end(topology.ring(u as usize).edges[k] as usize, u)
}

/// Append the four outer points of every sector and the 1-ring's outer edges.
fn gather_outer(topology: &Topology, hood: &mut Neighbourhood, n: usize) -> Option<()> {
    let v = hood.points[0];
    let (e, f) = (
        |i: usize| hood.points[1 + i % n],
        |i: usize| hood.points[1 + n + i % n],
    );
    let mut outer = Vec::with_capacity(4 * n);
    let mut ring_edges = Vec::with_capacity(2 * n);
    for i in 0..n {
        let (ei, fi) = (e(i), f(i));
        if !regular(topology, ei) || !regular(topology, fi) {
            return None;
        }
        // Around e_i (counter-clockwise): edges to v, f_{i-1}, r_{i,0}, f_i.
        let j = edge_to(topology, ei, v)?;
        let r0 = far_end(topology, ei, (j + 2) % 4);
        let r1 = opposite(topology, ei, (j + 2) % 4);
        // Around f_i: edges to e_i, r_{i,1}, r_{i,3}, e_{i+1}.
        let k = edge_to(topology, fi, ei)?;
        if far_end(topology, fi, (k + 1) % 4) != r1
            || far_end(topology, fi, (k + 3) % 4) != e(i + 1)
        {
            return None;
        }
        let r2 = opposite(topology, fi, (k + 1) % 4);
        let r3 = far_end(topology, fi, (k + 2) % 4);
        outer.extend_from_slice(&[r0, r1, r2, r3]);
        let ring = topology.ring(fi as usize);
        ring_edges.push(ring.edges[k]);
        ring_edges.push(ring.edges[(k + 3) % 4]);
    }
    let mut all: Vec<u32> = hood.points.iter().chain(&outer).copied().collect();
    all.sort_unstable();
    all.dedup();
    if all.len() != 6 * n + 1 {
        // The 2-ring folds onto itself (a small closed mesh): not a disc.
        return None;
    }
    hood.points.extend_from_slice(&outer);
    hood.ring_edges = ring_edges;
    Some(())
}
