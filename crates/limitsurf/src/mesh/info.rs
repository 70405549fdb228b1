//! Summary statistics of a validated mesh (what `limitsurf info` prints).

use super::Topology;
use serde::Serialize;
use std::collections::BTreeMap;

/// Counts and classifications of a mesh. Histograms are keyed by the decimal size or
/// valence so that they serialise as JSON objects (`{"4": 12}`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshInfo {
    /// Number of vertices.
    pub vertices: usize,
    /// Number of faces.
    pub faces: usize,
    /// Number of edges.
    pub edges: usize,
    /// Edges with a single face.
    pub boundary_edges: usize,
    /// Vertices on the boundary.
    pub boundary_vertices: usize,
    /// Interior vertices whose valence is not 4.
    pub extraordinary_vertices: usize,
    /// Boundary vertices with a face count other than 2.
    pub irregular_boundary_vertices: usize,
    /// Vertices used by no face.
    pub isolated_vertices: usize,
    /// True when there is no boundary.
    pub closed: bool,
    /// Always true: non-manifold meshes are refused by validation.
    pub manifold: bool,
    /// V − E + F.
    pub euler_characteristic: i64,
    /// Genus, for a closed connected mesh ((2 − χ)/2); `None` otherwise.
    pub genus: Option<i64>,
    /// Number of connected components (by shared edges).
    pub components: usize,
    /// Valence → number of vertices.
    pub valences: BTreeMap<String, usize>,
    /// Face size → number of faces.
    pub face_sizes: BTreeMap<String, usize>,
    /// Largest valence.
    pub max_valence: usize,
    /// Edges tagged sharp (sharpness > 0), infinitely sharp ones included.
    pub sharp_edges: usize,
    /// Edges tagged infinitely sharp (sharpness ≥ 10).
    pub infinitely_sharp_edges: usize,
    /// Vertices tagged sharp (corners).
    pub sharp_vertices: usize,
    /// Faces tagged as holes.
    pub holes: usize,
}

impl MeshInfo {
    /// Gather the statistics of `topology`.
    pub fn of(topology: &Topology) -> Self {
        let mut valence_counts: BTreeMap<usize, usize> = BTreeMap::new();
        let (mut ev, mut irregular_boundary, mut boundary, mut isolated) = (0, 0, 0, 0);
        for v in 0..topology.vertex_count() {
            let ring = topology.ring(v);
            *valence_counts.entry(ring.valence()).or_default() += 1;
            if ring.is_isolated() {
                isolated += 1;
            } else if ring.boundary {
                boundary += 1;
                irregular_boundary += usize::from(ring.face_count() != 2);
            } else if ring.valence() != 4 {
                ev += 1;
            }
        }
        let mut size_counts: BTreeMap<usize, usize> = BTreeMap::new();
        for f in 0..topology.face_count() {
            *size_counts.entry(topology.face(f).len()).or_default() += 1;
        }
        let components = component_count(topology);
        let count = |values: &[f32], min: f32| values.iter().filter(|&&s| s >= min).count();
        let tags = topology.tags();
        let tagged = |f: &dyn Fn(&super::TagArrays) -> usize| tags.map_or(0, f);
        let chi = topology.euler_characteristic();
        let closed = topology.is_closed();
        MeshInfo {
            vertices: topology.vertex_count(),
            faces: topology.face_count(),
            edges: topology.edge_count(),
            boundary_edges: topology.boundary_edge_count(),
            boundary_vertices: boundary,
            extraordinary_vertices: ev,
            irregular_boundary_vertices: irregular_boundary,
            isolated_vertices: isolated,
            closed,
            manifold: true,
            euler_characteristic: chi,
            genus: (closed && components == 1 && isolated == 0).then_some((2 - chi) / 2),
            components,
            max_valence: valence_counts.keys().copied().max().unwrap_or(0),
            valences: keyed(valence_counts),
            face_sizes: keyed(size_counts),
            sharp_edges: tagged(&|t| count(&t.edge_sharpness, f32::MIN_POSITIVE)),
            infinitely_sharp_edges: tagged(&|t| count(&t.edge_sharpness, super::INFINITELY_SHARP)),
            sharp_vertices: tagged(&|t| count(&t.vertex_sharpness, f32::MIN_POSITIVE)),
            holes: tagged(&|t| t.holes.iter().filter(|&&h| h).count()),
        }
    }
}

fn keyed(map: BTreeMap<usize, usize>) -> BTreeMap<String, usize> {
    // Zero-padded keys would sort numerically, but the JSON contract wants plain numbers;
    // BTreeMap<String> then sorts "12" before "3", which JSON consumers do not mind.
    map.into_iter().map(|(k, v)| (k.to_string(), v)).collect()
}

/// Connected components of faces joined by edges (union-find over faces).
fn component_count(topology: &Topology) -> usize {
    let mut parent: Vec<u32> = (0..topology.face_count() as u32).collect();
    fn find(parent: &mut [u32], mut x: u32) -> u32 {
        while parent[x as usize] != x {
            parent[x as usize] = parent[parent[x as usize] as usize];
            x = parent[x as usize];
        }
        x
    }
    for e in 0..topology.edge_count() {
        let [a, b] = topology.edge_faces(e);
        if b != super::INVALID {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            if ra != rb {
                parent[ra as usize] = rb;
            }
        }
    }
    (0..topology.face_count() as u32)
        .filter(|&f| find(&mut parent, f) == f)
        .count()
}
