//! Sharpness level by level: the sharpness of every edge and vertex, the rule of every
//! vertex and the hole flag of every face, at the base and after each step, following
//! OpenSubdiv's `Vtr` exactly (boundary and tagged edges, corner sharpening under
//! edge-and-corner, boundary faces made holes under `none`, decay per level, and the
//! reclassification of vertices whose semi-sharp features run out).

use super::creasing::{self, is_infinite, is_semi_sharp, is_sharp, Rule};
use super::ChildLayout;
use crate::mesh::{BoundaryInterpolation, CreaseMethod, Topology, INFINITELY_SHARP};

/// The sharpness state of one level.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LevelSharpness {
    /// Per edge (boundary edges infinitely sharp).
    pub(crate) edges: Vec<f32>,
    /// Per vertex.
    pub(crate) vertices: Vec<f32>,
    /// The rule of each vertex.
    pub(crate) rules: Vec<Rule>,
    /// Per vertex: some incident edge was semi-sharp when the vertex was classified
    /// (OpenSubdiv's `_semiSharpEdges` tag, which decides when a rule is revisited).
    semi_edges: Vec<bool>,
    /// Per face: a hole.
    pub(crate) holes: Vec<bool>,
}

impl LevelSharpness {
    /// The base level's state from its tags and the boundary rule.
    pub(crate) fn base(topology: &Topology, boundary: BoundaryInterpolation) -> Self {
        let tags = topology.tags();
        let tagged_edge = |e: usize| tags.map_or(0.0, |t| t.edge_sharpness[e]);
        let mut holes =
            tags.map_or_else(|| vec![false; topology.face_count()], |t| t.holes.clone());
        if boundary == BoundaryInterpolation::None {
            // Before boundary edges are sharpened: a boundary vertex keeps its faces only
            // when every boundary edge there was tagged infinitely sharp.
            for v in 0..topology.vertex_count() {
                let ring = topology.ring(v);
                if !ring.boundary {
                    continue;
                }
                let exclude = ring.edges.iter().any(|&e| {
                    topology.is_boundary_edge(e as usize) && !is_infinite(tagged_edge(e as usize))
                });
                if exclude {
                    for &f in ring.faces {
                        holes[f as usize] = true;
                    }
                }
            }
        }
        let edges: Vec<f32> = (0..topology.edge_count())
            .map(|e| {
                if topology.is_boundary_edge(e) {
                    INFINITELY_SHARP
                } else {
                    tagged_edge(e)
                }
            })
            .collect();
        let mut vertices: Vec<f32> = tags.map_or_else(
            || vec![0.0; topology.vertex_count()],
            |t| t.vertex_sharpness.clone(),
        );
        let (mut rules, mut semi_edges) = (Vec::new(), Vec::new());
        for (v, sharpness) in vertices.iter_mut().enumerate() {
            let ring = topology.ring(v);
            if boundary == BoundaryInterpolation::EdgeAndCorner
                && ring.face_count() == 1
                && ring.valence() == 2
            {
                *sharpness = INFINITELY_SHARP;
            }
            let around = ring.edges.iter().map(|&e| edges[e as usize]);
            let sharp = around.clone().filter(|&s| is_sharp(s)).count();
            semi_edges.push(around.clone().any(is_semi_sharp));
            rules.push(if ring.is_isolated() {
                Rule::Corner
            } else {
                creasing::rule(*sharpness, sharp)
            });
        }
        LevelSharpness {
            edges,
            vertices,
            rules,
            semi_edges,
            holes,
        }
    }

    /// True when nothing but the boundary is sharp and nothing is a hole: the plain
    /// rules apply everywhere.
    pub(crate) fn is_plain(&self, topology: &Topology) -> bool {
        !self.holes.contains(&true)
            && self.vertices.iter().all(|&s| !is_sharp(s))
            && self
                .edges
                .iter()
                .enumerate()
                .all(|(e, &s)| !is_sharp(s) || topology.is_boundary_edge(e))
    }

    /// True when vertex `v` of `topology` (whose state this is) is touched by a sharp
    /// feature the plain rules do not know: a sharp incident edge other than a boundary
    /// edge, or sharpness of its own beyond the corner that the edge-and-corner rule
    /// makes of a one-face boundary vertex.
    pub(crate) fn is_sharp_at(
        &self,
        topology: &Topology,
        v: usize,
        boundary: BoundaryInterpolation,
    ) -> bool {
        let ring = topology.ring(v);
        let automatic_corner = boundary == BoundaryInterpolation::EdgeAndCorner
            && ring.boundary
            && ring.face_count() == 1
            && ring.valence() == 2;
        let sharp_vertex = is_sharp(self.vertices[v]) && !automatic_corner;
        sharp_vertex
            || ring.edges.iter().any(|&e| {
                !topology.is_boundary_edge(e as usize) && is_sharp(self.edges[e as usize])
            })
    }

    /// Vertex `local` of this state takes over vertex `global` of `from`: its sharpness,
    /// rule and history (a local copy of a level's neighbourhood keeps the level's own
    /// classification of its centre, which may date from an earlier level).
    pub(crate) fn adopt_vertex(&mut self, local: usize, from: &LevelSharpness, global: usize) {
        self.vertices[local] = from.vertices[global];
        self.rules[local] = from.rules[global];
        self.semi_edges[local] = from.semi_edges[global];
    }

    /// The sharpness of the edges of `parent`'s vertex `v`, in ring order.
    pub(crate) fn ring_edges(&self, parent: &Topology, v: usize) -> Vec<f32> {
        parent
            .ring(v)
            .edges
            .iter()
            .map(|&e| self.edges[e as usize])
            .collect()
    }

    /// The state of the child of `parent` (whose state is `self`) under `method`.
    pub(crate) fn child(&self, parent: &Topology, method: CreaseMethod) -> Self {
        let layout = ChildLayout::of(parent);
        let ne = parent.edge_count();
        // Child edges 2e and 2e + 1 are the halves of parent edge e at its first and
        // second end; the edges inside parent faces are smooth.
        let mut edges = vec![0.0f32; 2 * ne + parent.corner_count()];
        for v in 0..parent.vertex_count() {
            let ring = parent.ring(v);
            let around = self.ring_edges(parent, v);
            let halves = creasing::child_edges_at_vertex(&around, method);
            for (&e, s) in ring.edges.iter().zip(halves) {
                edges[half_edge(parent, e as usize, v as u32)] = s;
            }
        }
        let mut vertices = vec![0.0f32; layout.total()];
        let mut rules = vec![Rule::Smooth; layout.total()];
        let mut semi_edges = vec![false; layout.total()];
        for e in 0..ne {
            let s = self.edges[e];
            let at = layout.edge_point(e) as usize;
            if is_infinite(s) {
                rules[at] = Rule::Crease;
            } else if is_semi_sharp(s) {
                let sharp = [edges[2 * e], edges[2 * e + 1]]
                    .iter()
                    .filter(|&&c| is_sharp(c))
                    .count();
                semi_edges[at] = sharp > 0;
                rules[at] = creasing::rule(0.0, sharp);
            }
        }
        for v in 0..parent.vertex_count() {
            let at = layout.vertex_point(v) as usize;
            let (p, c) = (self.vertices[v], creasing::decrement(self.vertices[v]));
            vertices[at] = c;
            rules[at] = self.rules[v];
            semi_edges[at] = self.semi_edges[v];
            let decayed = is_semi_sharp(p) && !is_semi_sharp(c);
            if self.semi_edges[v] || decayed {
                let halves: Vec<f32> = parent
                    .ring(v)
                    .edges
                    .iter()
                    .map(|&e| edges[half_edge(parent, e as usize, v as u32)])
                    .collect();
                semi_edges[at] = halves.iter().any(|&s| is_semi_sharp(s));
                if !is_sharp(c) {
                    let sharp = halves.iter().filter(|&&s| is_sharp(s)).count();
                    rules[at] = creasing::rule(0.0, sharp);
                }
            }
        }
        let mut holes = Vec::with_capacity(parent.corner_count());
        for f in 0..parent.face_count() {
            holes.extend(std::iter::repeat_n(self.holes[f], parent.face(f).len()));
        }
        LevelSharpness {
            edges,
            vertices,
            rules,
            semi_edges,
            holes,
        }
    }
}

/// The child edge covering the half of parent edge `e` that touches vertex `v`.
fn half_edge(parent: &Topology, e: usize, v: u32) -> usize {
    if parent.edge(e)[0] == v {
        2 * e
    } else {
        2 * e + 1
    }
}
