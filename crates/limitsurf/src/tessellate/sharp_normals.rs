//! Normals that stay sharp along infinitely sharp creases and at corners.
//!
//! The limit surface has one tangent plane per side of an infinitely sharp edge (and
//! per face at a sharp vertex), so a single normal per vertex would shade a crease
//! round. A vertex on such a feature gets one copy per base face whose triangles use
//! it: the copies sit at the same position (bit for bit), each with the exact limit
//! normal of its own face's side, and [`TriMesh::same_point`] ties them together, so
//! that counting edges still sees one watertight surface.

use super::builder::ParamMesh;
use super::domain::{Domains, PointKey};
use super::TriMesh;
use crate::eval::Evaluator;
use crate::mesh::Topology;
use crate::refine::internal::{is_infinite, LevelSharpness};
use crate::Result;
use std::collections::{HashMap, HashSet};

/// The base mesh's infinitely sharp features other than its boundary.
pub(super) struct SharpFeatures {
    edges: HashSet<(u32, u32)>,
    vertices: Vec<bool>,
}

impl SharpFeatures {
    /// The features of `topology` (sharpness `state`), or `None` when there are none.
    pub(super) fn of(topology: &Topology, state: &LevelSharpness) -> Option<Self> {
        let mut edges = HashSet::new();
        let mut vertices = vec![false; topology.vertex_count()];
        for e in 0..topology.edge_count() {
            if is_infinite(state.edges[e]) && !topology.is_boundary_edge(e) {
                let [a, b] = topology.edge(e);
                edges.insert((a.min(b), a.max(b)));
                vertices[a as usize] = true;
                vertices[b as usize] = true;
            }
        }
        for (v, sharp) in vertices.iter_mut().enumerate() {
            let ring = topology.ring(v);
            // A corner inside the surface, or one the boundary does not already make.
            if is_infinite(state.vertices[v]) && !(ring.boundary && ring.face_count() == 1) {
                *sharp = true;
            }
        }
        (!edges.is_empty() || vertices.contains(&true)).then_some(SharpFeatures { edges, vertices })
    }

    fn holds(&self, key: PointKey) -> bool {
        match key {
            PointKey::Vertex(v) => self.vertices[v as usize],
            PointKey::Edge { lo, hi, .. } => self.edges.contains(&(lo, hi)),
            _ => false,
        }
    }
}

/// Split the vertices of `mesh` on `features` by base face (module docs).
pub(super) fn split(
    mesh: &mut TriMesh,
    domains: &Domains,
    param: &ParamMesh,
    features: &SharpFeatures,
    evaluator: &Evaluator,
) -> Result<()> {
    let on_feature: Vec<bool> = param
        .vertices
        .iter()
        .map(|v| features.holds(domains.list[v.domain as usize].key(v.domain, v.a, v.b)))
        .collect();
    // (vertex, base face) of every corner that needs its own copy, in triangle order.
    let mut copies: HashMap<(u32, u32), u32> = HashMap::new();
    let mut wanted: Vec<(usize, usize, u32, u32)> = Vec::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let face = mesh.triangle_face[t];
        for (k, &i) in tri.iter().enumerate() {
            if !on_feature[i as usize] || mesh.provenance[i as usize].face == face {
                continue;
            }
            let next = (mesh.vertex_count() + copies.len()) as u32;
            if let std::collections::hash_map::Entry::Vacant(slot) = copies.entry((i, face)) {
                slot.insert(next);
                wanted.push((t, k, i, face));
            }
        }
    }
    if wanted.is_empty() {
        return Ok(());
    }
    let points: Vec<(usize, f64, f64)> = wanted
        .iter()
        .map(|&(t, k, _, face)| {
            let (u, v) = mesh.triangle_uv[t][k];
            (face as usize, u, v)
        })
        .collect();
    let samples = evaluator.evaluate_many(&points);
    for (&(t, k, i, face), sample) in wanted.iter().zip(samples) {
        let sample = sample?;
        let p = mesh.position(i as usize);
        mesh.positions.extend_from_slice(&p);
        mesh.normals.extend_from_slice(&sample.normal);
        let (u, v) = mesh.triangle_uv[t][k];
        mesh.provenance.push(super::Provenance { face, u, v });
        mesh.same_point.push(mesh.same_point[i as usize]);
    }
    for (t, tri) in mesh.triangles.iter_mut().enumerate() {
        let face = mesh.triangle_face[t];
        for i in tri.iter_mut() {
            if let Some(&copy) = copies.get(&(*i, face)) {
                *i = copy;
            }
        }
    }
    Ok(())
}
