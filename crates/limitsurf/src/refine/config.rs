//! The configuration of each vertex, as schemes see it, read off the topology.

use crate::mesh::Topology;
use crate::scheme::{BoundaryInterpolation, VertexConfig, VertexRule};

/// Rule, valence and face kinds of vertex `v` under the boundary rule `boundary`.
pub fn vertex_config(
    topology: &Topology,
    v: usize,
    boundary: BoundaryInterpolation,
) -> VertexConfig {
    config_with(topology, v, boundary, false)
}

/// As [`vertex_config`]; `known_quads` skips the face-size scan on all-quad levels.
fn config_with(
    topology: &Topology,
    v: usize,
    boundary: BoundaryInterpolation,
    known_quads: bool,
) -> VertexConfig {
    let ring = topology.ring(v);
    let all_quads = known_quads
        || ring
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

/// Configurations of the vertices of one level, with the masks a scheme returned for
/// each distinct configuration. A level has only a handful of distinct configurations,
/// so a linear scan beats hashing.
pub(crate) struct ConfigCache<'a, T> {
    topology: &'a Topology,
    boundary: BoundaryInterpolation,
    all_quads: bool,
    entries: Vec<(VertexConfig, T)>,
}

impl<'a, T> ConfigCache<'a, T> {
    pub(crate) fn new(topology: &'a Topology, boundary: BoundaryInterpolation) -> Self {
        Self::with_quads(topology, boundary, topology.is_all_quads())
    }

    /// As [`ConfigCache::new`], when the caller already knows whether every face of the
    /// level is a quad (parallel blocks each build their own cache).
    pub(crate) fn with_quads(
        topology: &'a Topology,
        boundary: BoundaryInterpolation,
        all_quads: bool,
    ) -> Self {
        ConfigCache {
            topology,
            boundary,
            all_quads,
            entries: Vec::new(),
        }
    }

    /// The configuration of vertex `v`.
    pub(crate) fn config(&self, v: usize) -> VertexConfig {
        config_with(self.topology, v, self.boundary, self.all_quads)
    }

    /// The cached value for vertex `v`'s configuration, computed by `make` on first use.
    pub(crate) fn get(
        &mut self,
        v: usize,
        make: impl FnOnce(&VertexConfig) -> crate::Result<T>,
    ) -> crate::Result<&T> {
        let config = self.config(v);
        let at = match self.entries.iter().position(|(c, _)| *c == config) {
            Some(i) => i,
            None => {
                let value = make(&config)?;
                self.entries.push((config, value));
                self.entries.len() - 1
            }
        };
        Ok(&self.entries[at].1)
    }
}
