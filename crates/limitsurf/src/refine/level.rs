//! The topology of the next level: every face of k corners becomes k quads.
//!
//! Child vertices are numbered as in OpenSubdiv: the face points first (one per parent
//! face), then the edge points (one per parent edge), then the vertex points (one per
//! parent vertex). Child face `c` is the quad at parent corner `c`:
//! (vertex point, point of the corner's outgoing edge, face point, point of its incoming
//! edge), which keeps the parent's orientation; its corner 0 is the parent corner.

use super::layout::ChildLayout;
use crate::mesh::Topology;
use crate::Result;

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

#[cfg(test)]
mod ring_tests {
    use super::super::layout::ChildLayout;
    use super::super::level_rings::child_rings;
    use super::child_topology_walked;
    use crate::mesh::Topology;

    /// The derived rings equal the walked ones, up to the start of each interior ring.
    #[test]
    fn derived_rings_match_walked_rings_on_the_asset_suite() {
        for (name, mesh) in crate::shapes::asset_suite() {
            let mut parent = Topology::new(&mesh).unwrap();
            for level in 0..3 {
                let walked = child_topology_walked(&parent).unwrap();
                let derived = child_rings(&parent, &ChildLayout::of(&parent)).unwrap();
                let expected = walked.ring_arrays();
                assert_eq!(derived.offsets, expected.offsets, "{name} level {level}");
                assert_eq!(derived.boundary, expected.boundary, "{name} level {level}");
                for v in 0..walked.vertex_count() {
                    let (a, b) = (derived.offsets[v] as usize, derived.offsets[v + 1] as usize);
                    let rot = rotation(&derived.faces[a..b], &expected.faces[a..b])
                        .unwrap_or_else(|| panic!("{name} level {level} vertex {v}"));
                    for arr in [
                        (&derived.edges, &expected.edges),
                        (&derived.faces, &expected.faces),
                        (&derived.corners, &expected.corners),
                    ] {
                        let n = b - a;
                        for i in 0..n {
                            assert_eq!(arr.0[a + (i + rot) % n], arr.1[a + i], "{name} v{v}");
                        }
                    }
                }
                parent = walked;
            }
        }
    }

    fn rotation(a: &[u32], b: &[u32]) -> Option<usize> {
        let n = a.len();
        (0..n.max(1)).find(|&r| (0..n).all(|i| a[(i + r) % n] == b[i]))
    }
}
