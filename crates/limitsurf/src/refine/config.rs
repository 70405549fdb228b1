//! The configuration of each vertex, as schemes see it, read off the topology.

use crate::mesh::Topology;
use crate::scheme::{BoundaryInterpolation, VertexConfig, VertexRule};

/// Rule, valence and face kinds of vertex `v` under the boundary rule `boundary`.
pub fn vertex_config(
    topology: &Topology,
    v: usize,
    boundary: BoundaryInterpolation,
) -> VertexConfig {
    let ring = topology.ring(v);
    let all_quads = ring
        .faces
        .iter()
        .all(|&f| topology.face(f as usize).len() == 4);
    let rule = if ring.is_isolated() {
        VertexRule::Corner
    } else if !ring.boundary {
        VertexRule::Smooth
    } else if boundary == BoundaryInterpolation::EdgeAndCorner && ring.face_count() == 1 {
        VertexRule::Corner
    } else {
        VertexRule::Crease
    };
    VertexConfig {
        rule,
        edges: ring.valence(),
        faces: ring.face_count(),
        all_quads,
    }
}

/// The 1-ring of an interior vertex surrounded by quads, in the order of
/// [`crate::scheme::NeighbourhoodRules`]: `[v, e_0 … e_{n-1}, f_0 … f_{n-1}]`.
pub fn one_ring(topology: &Topology, v: usize) -> Vec<u32> {
    let ring = topology.ring(v);
    let mut out = Vec::with_capacity(2 * ring.valence() + 1);
    out.push(v as u32);
    out.extend(
        ring.edges
            .iter()
            .map(|&e| topology.other_end(e as usize, v as u32)),
    );
    out.extend(ring.faces.iter().zip(ring.corners).map(|(&f, &c)| {
        let face = topology.face(f as usize);
        face[(c as usize + 2) % face.len()]
    }));
    out
}
