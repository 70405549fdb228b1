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
    /// Per level: the glued vertex of each vertex of the manifold copy, and the glued
    /// vertex count.
    glue: Vec<(Vec<u32>, usize)>,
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
        let mut glue = vec![(u.origin, mesh.vertex_count())];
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
        let (origin, count) = &self.glue[0];
        if base.len() != 3 * count {
            return Err(Error::invalid(
                "positions",
                format!("{} values given, the cage has {count} vertices", base.len()),
            ));
        }
        let copy: Vec<f64> = origin
            .iter()
            .flat_map(|&v| base[3 * v as usize..3 * v as usize + 3].iter().copied())
            .collect();
        let levels = self.plan.refine_all(&copy)?;
        Ok(levels
            .iter()
            .zip(&self.glue)
            .map(|(positions, (glue, count))| {
                let mut out = vec![0.0; 3 * count];
                for (u, &g) in glue.iter().enumerate() {
                    out[3 * g as usize..3 * g as usize + 3]
                        .copy_from_slice(&positions[3 * u..3 * u + 3]);
                }
                out
            })
            .collect())
    }

    /// The faces of `level` over its glued vertices, holes included (see
    /// [`GluedPlan::holes`]).
    pub fn faces(&self, level: usize) -> Vec<Vec<u32>> {
        let t = self.plan.topology(level);
        let glue = &self.glue[level].0;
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

/// The glue of the child of `parent` from the parent's glue: face points stay (faces are
/// never copied), edge points glue by their glued end points, vertex points by their
/// parent's glued vertex. Glued numbering: face points, edge points (in first-seen
/// order), vertex points.
fn glue_child(parent: &Topology, (glue, count): &(Vec<u32>, usize)) -> (Vec<u32>, usize) {
    let layout = ChildLayout::of(parent);
    let mut edge_ids: HashMap<(u32, u32), u32> = HashMap::new();
    let mut edge_of = Vec::with_capacity(parent.edge_count());
    for e in 0..parent.edge_count() {
        let [a, b] = parent.edge(e).map(|v| glue[v as usize]);
        let next = edge_ids.len() as u32;
        edge_of.push(*edge_ids.entry((a.min(b), a.max(b))).or_insert(next));
    }
    let (nf, ne) = (layout.faces as u32, edge_ids.len() as u32);
    let mut child = vec![0u32; layout.total()];
    for f in 0..layout.faces {
        child[layout.face_point(f) as usize] = f as u32;
    }
    for (e, &id) in edge_of.iter().enumerate() {
        child[layout.edge_point(e) as usize] = nf + id;
    }
    for v in 0..layout.vertices {
        child[layout.vertex_point(v) as usize] = nf + ne + glue[v];
    }
    (child, (nf + ne) as usize + count)
}
