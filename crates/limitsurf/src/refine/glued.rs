//! Refinement of non-manifold cages: the manifold copy of [`crate::mesh::unglue`] is
//! refined, and every level is glued back, the copies of a point becoming one vertex
//! again, so the result is OpenSubdiv's (same points and faces; vertices numbered face
//! points, edge points, vertex points, as everywhere in limitsurf).

use super::{ChildLayout, RefineOptions, RefinementPlan};
use crate::mesh::{unglue, PolyMesh, Topology};
use crate::scheme::Scheme;
use crate::{Error, Result};
use std::collections::HashMap;

/// A refinement plan over a non-manifold cage.
#[derive(Debug, Clone)]
pub struct GluedPlan {
    plan: RefinementPlan,
    /// Per level, how the manifold copy glues back.
    glue: Vec<Glue>,
}

/// The glued vertex of each vertex of the manifold copy, and the glued edge of each
/// edge (edges are glued by what they came from, not by their end points: OpenSubdiv
/// keeps apart edges that join the same two vertices, as the children of a degenerate
/// edge do).
#[derive(Debug, Clone)]
struct Glue {
    vertex: Vec<u32>,
    vertices: usize,
    edge: Vec<u32>,
}

impl GluedPlan {
    /// Plan `levels` steps of `scheme` on `mesh`, or `None` when `mesh` is manifold (use
    /// [`RefinementPlan`]). Errors as [`Topology::new`] on the manifold copy.
    pub fn new(
        mesh: &PolyMesh,
        scheme: &dyn Scheme,
        levels: usize,
        options: &RefineOptions,
    ) -> Result<Option<Self>> {
        let Some(u) = unglue(mesh) else {
            return Ok(None);
        };
        let topology = Topology::new(&u.mesh)?;
        let plan = RefinementPlan::new(&topology, scheme, levels, options)?;
        let mut glue = vec![base_glue(&topology, u.origin, mesh.vertex_count())];
        for level in 0..levels {
            let next = glue_child(plan.topology(level), &glue[level]);
            glue.push(next);
        }
        Ok(Some(GluedPlan { plan, glue }))
    }

    /// Number of refinement steps.
    pub fn levels(&self) -> usize {
        self.plan.levels()
    }

    /// Positions of every level (xyz per glued vertex), from the cage's positions.
    pub fn refine_all(&self, base: &[f64]) -> Result<Vec<Vec<f64>>> {
        let levels = self.plan.refine_all(&self.copy_positions(base)?)?;
        Ok(levels
            .iter()
            .zip(&self.glue)
            .map(|(positions, glue)| {
                let mut out = vec![0.0; 3 * glue.vertices];
                for (u, &g) in glue.vertex.iter().enumerate() {
                    out[3 * g as usize..3 * g as usize + 3]
                        .copy_from_slice(&positions[3 * u..3 * u + 3]);
                }
                out
            })
            .collect())
    }

    /// The manifold copy's base positions from the cage's.
    fn copy_positions(&self, base: &[f64]) -> Result<Vec<f64>> {
        let (origin, count) = (&self.glue[0].vertex, self.glue[0].vertices);
        if base.len() != 3 * count {
            return Err(Error::invalid(
                "positions",
                format!("{} values given, the cage has {count} vertices", base.len()),
            ));
        }
        Ok(origin
            .iter()
            .flat_map(|&v| base[3 * v as usize..3 * v as usize + 3].iter().copied())
            .collect())
    }

    /// The faces of `level` over its glued vertices, holes included (see
    /// [`GluedPlan::holes`]).
    pub fn faces(&self, level: usize) -> Vec<Vec<u32>> {
        let t = self.plan.topology(level);
        let glue = &self.glue[level].vertex;
        (0..t.face_count())
            .map(|f| t.face(f).iter().map(|&u| glue[u as usize]).collect())
            .collect()
    }

    /// The faces of `level` that are holes, when any is.
    pub fn holes(&self, level: usize) -> Option<&[bool]> {
        self.plan.holes(level)
    }

    /// The glued mesh of the last level, holes left out.
    pub fn refine(&self, base: &[f64]) -> Result<PolyMesh> {
        let level = self.levels();
        let positions = self.refine_all(base)?.pop().unwrap_or_default();
        let holes = self.holes(level);
        let mut mesh = PolyMesh {
            positions,
            ..PolyMesh::default()
        };
        for (f, face) in self.faces(level).into_iter().enumerate() {
            if holes.is_some_and(|h| h[f]) {
                continue;
            }
            mesh.face_sizes.push(face.len() as u32);
            mesh.face_vertices.extend(face);
        }
        Ok(mesh)
    }
}

impl GluedPlan {
    /// [`GluedPlan::refine`] with every vertex at its limit position and a limit normal:
    /// the manifold copy's limit stencils, glued. The copies of a non-manifold vertex
    /// share its limit point (it is a corner or lies on its infinitely sharp edges'
    /// crease); their normals differ, one per sheet, and the first copy's is kept.
    pub fn limit(
        &self,
        base: &[f64],
        scheme: &dyn Scheme,
        options: &RefineOptions,
    ) -> Result<PolyMesh> {
        let level = self.levels();
        let positions = self.plan.refine_positions(&self.copy_positions(base)?)?;
        let frame = crate::limit::LimitPlan::for_level(&self.plan, level, scheme, options)?
            .apply(&positions)?;
        let mut mesh = self.refine(base)?;
        let glue = &self.glue[level];
        let mut normals = vec![0.0; 3 * glue.vertices];
        let mut done = vec![false; glue.vertices];
        for (u, &g) in glue.vertex.iter().enumerate() {
            let g = g as usize;
            if !done[g] {
                done[g] = true;
                mesh.positions[3 * g..3 * g + 3]
                    .copy_from_slice(&frame.positions[3 * u..3 * u + 3]);
                normals[3 * g..3 * g + 3].copy_from_slice(&frame.normals[3 * u..3 * u + 3]);
            }
        }
        mesh.normals = Some(normals);
        Ok(mesh)
    }
}

/// The base level's glue: each copy to its vertex; edges by their end points, except
/// degenerate ones (a face repeating a vertex), which stay their face's own.
fn base_glue(topology: &Topology, origin: Vec<u32>, vertices: usize) -> Glue {
    let mut ids: HashMap<(u32, u32), u32> = HashMap::new();
    let edge = (0..topology.edge_count())
        .map(|e| {
            let [a, b] = topology.edge(e).map(|v| origin[v as usize]);
            let key = if a == b {
                (u32::MAX, e as u32)
            } else {
                (a.min(b), a.max(b))
            };
            let next = ids.len() as u32;
            *ids.entry(key).or_insert(next)
        })
        .collect();
    Glue {
        vertex: origin,
        vertices,
        edge,
    }
}

/// The glue of the child of `parent`: face points stay (faces are never copied), edge
/// points glue by their parent's glued edge, vertex points by their parent's glued
/// vertex; numbered face points, edge points, vertex points. Child edges: the halves of
/// a parent edge glue by the glued edge and the glued end they touch (by which end, for
/// a degenerate edge, whose two ends are one vertex); the edges inside faces stay.
fn glue_child(parent: &Topology, glue: &Glue) -> Glue {
    let layout = ChildLayout::of(parent);
    let nf = layout.faces as u32;
    let ne = glue.edge.iter().map(|&g| g + 1).max().unwrap_or(0);
    let mut vertex = vec![0u32; layout.total()];
    for f in 0..layout.faces {
        vertex[layout.face_point(f) as usize] = f as u32;
    }
    for (e, &g) in glue.edge.iter().enumerate() {
        vertex[layout.edge_point(e) as usize] = nf + g;
    }
    for v in 0..layout.vertices {
        vertex[layout.vertex_point(v) as usize] = nf + ne + glue.vertex[v];
    }
    let mut ids: HashMap<(u32, u32, u32), u32> = HashMap::new();
    let mut edge = Vec::with_capacity(2 * parent.edge_count() + parent.corner_count());
    let mut id = |key: (u32, u32, u32)| {
        let next = ids.len() as u32;
        *ids.entry(key).or_insert(next)
    };
    for e in 0..parent.edge_count() {
        let ends = parent.edge(e).map(|v| glue.vertex[v as usize]);
        for (k, &end) in ends.iter().enumerate() {
            let by = if ends[0] == ends[1] { k as u32 } else { end };
            edge.push(id((0, glue.edge[e], by)));
        }
    }
    for c in 0..parent.corner_count() {
        edge.push(id((1, c as u32, 0)));
    }
    Glue {
        vertex,
        vertices: (nf + ne) as usize + glue.vertices,
        edge,
    }
}
