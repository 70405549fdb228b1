//! The numbering of a child level's vertices: face points, then edge points, then
//! vertex points.

use crate::mesh::Topology;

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
