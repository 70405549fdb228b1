//! The topology of the next level: every face of k corners becomes k quads.
//!
//! Child vertices are numbered as in OpenSubdiv: the face points first (one per parent
//! face), then the edge points (one per parent edge), then the vertex points (one per
//! parent vertex). Child face `c` is the quad at parent corner `c`:
//! (vertex point, point of the corner's outgoing edge, face point, point of its incoming
//! edge), which keeps the parent's orientation; its corner 0 is the parent corner.

use crate::mesh::Topology;
use crate::Result;

/// Index ranges of the three kinds of child vertices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChildLayout {
    /// Number of face points (first in the numbering).
    pub faces: usize,
    /// Number of edge points (after the face points).
    pub edges: usize,
    /// Number of vertex points (last).
    pub vertices: usize,
}

impl ChildLayout {
    /// The layout of the child of `parent`.
    pub fn of(parent: &Topology) -> Self {
        ChildLayout {
            faces: parent.face_count(),
            edges: parent.edge_count(),
            vertices: parent.vertex_count(),
        }
    }
    /// Child index of the point of parent face `f`.
    pub fn face_point(&self, f: usize) -> u32 {
        f as u32
    }
    /// Child index of the point of parent edge `e`.
    pub fn edge_point(&self, e: usize) -> u32 {
        (self.faces + e) as u32
    }
    /// Child index of the point of parent vertex `v`.
    pub fn vertex_point(&self, v: usize) -> u32 {
        (self.faces + self.edges + v) as u32
    }
    /// Total number of child vertices.
    pub fn total(&self) -> usize {
        self.faces + self.edges + self.vertices
    }
}

/// Build the child topology of `parent` (valid by construction: no validation pass).
pub fn child_topology(parent: &Topology) -> Result<Topology> {
    let layout = ChildLayout::of(parent);
    let rings = super::level_rings::child_rings(parent, &layout)?;
    Topology::assemble_with_rings(child_arrays(parent), layout.total(), rings)
}

/// As [`child_topology`], with the rings found by walking (the reference the derived
/// rings are tested against).
#[cfg(test)]
pub(crate) fn child_topology_walked(parent: &Topology) -> Result<Topology> {
    let (offsets, fv, fe, edges) = child_arrays(parent);
    Topology::assemble(ChildLayout::of(parent).total(), offsets, fv, fe, edges)
}

/// Face offsets, face vertices, face edges and edges of the child level.
#[allow(clippy::type_complexity)]
fn child_arrays(parent: &Topology) -> (Vec<u32>, Vec<u32>, Vec<u32>, Vec<[u32; 2]>) {
    let layout = ChildLayout::of(parent);
    let corners = parent.corner_count();
    let ne = parent.edge_count();
    let mut face_vertices = Vec::with_capacity(4 * corners);
    let mut face_edges = Vec::with_capacity(4 * corners);
    let offsets = parent.face_offsets();
    for (f, &base) in offsets[..parent.face_count()].iter().enumerate() {
        let verts = parent.face(f);
        let edges = parent.face_edges(f);
        let k = verts.len();
        let base = base as usize;
        for i in 0..k {
            let prev = (i + k - 1) % k;
            let (v, e_out, e_in) = (verts[i], edges[i] as usize, edges[prev] as usize);
            face_vertices.extend_from_slice(&[
                layout.vertex_point(v as usize),
                layout.edge_point(e_out),
                layout.face_point(f),
                layout.edge_point(e_in),
            ]);
            face_edges.extend_from_slice(&[
                half_edge(parent, e_out, v),
                (2 * ne + base + i) as u32,
                (2 * ne + base + prev) as u32,
                half_edge(parent, e_in, v),
            ]);
        }
    }
    let edges = child_edges(parent, &layout);
    let child_offsets: Vec<u32> = (0..=corners as u32).map(|c| 4 * c).collect();
    (child_offsets, face_vertices, face_edges, edges)
}

/// The child edge covering the half of parent edge `e` that touches vertex `v`.
fn half_edge(parent: &Topology, e: usize, v: u32) -> u32 {
    if parent.edge(e)[0] == v {
        2 * e as u32
    } else {
        2 * e as u32 + 1
    }
}

/// Child edges: two halves per parent edge, then one per parent corner (edge point to
/// face point).
fn child_edges(parent: &Topology, layout: &ChildLayout) -> Vec<[u32; 2]> {
    let mut edges = Vec::with_capacity(2 * parent.edge_count() + parent.corner_count());
    for (e, &[a, b]) in parent.edges().iter().enumerate() {
        let mid = layout.edge_point(e);
        edges.push([layout.vertex_point(a as usize), mid]);
        edges.push([mid, layout.vertex_point(b as usize)]);
    }
    for f in 0..parent.face_count() {
        for &e in parent.face_edges(f) {
            edges.push([layout.edge_point(e as usize), layout.face_point(f)]);
        }
    }
    edges
}
