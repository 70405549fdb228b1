//! Texture coordinates of a polygonization: every triangle corner takes the limit of
//! the cage's face-varying values at its (face, u, v), evaluated exactly on the value
//! mesh ([`crate::refine::ValueMesh`]) by the same evaluator as positions; a vertex
//! whose corners get different values (it lies on a seam) is copied, one copy per
//! value, so that seams stay seams.
//!
//! (Under [`crate::mesh::FvarInterpolation::All`], bilinear: [`TextureEvaluator`].) For `uniform`, whose positions are refined points rather than limit points, the
//! texture coordinates are still the limit's at each vertex's (face, u, v).

use super::TriMesh;
use crate::eval::TextureEvaluator;
use crate::mesh::{PolyMesh, Topology};
use crate::refine::RefineOptions;
use crate::scheme::Scheme;
use crate::Result;
use rayon::prelude::*;
use std::collections::HashMap;

/// Fill `out.uvs` from `mesh`'s texture coordinates (nothing when it has none),
/// splitting vertices along seams.
pub(crate) fn attach(
    out: &mut TriMesh,
    mesh: &PolyMesh,
    topology: &Topology,
    scheme: &dyn Scheme,
    rules: &RefineOptions,
) -> Result<()> {
    let Some(evaluator) = TextureEvaluator::new(mesh, topology, scheme, rules)? else {
        return Ok(());
    };
    // One evaluation per (vertex, face): a vertex inside a face has one, one on a face
    // edge has one per face around it.
    let mut keys: HashMap<(u32, u32), usize> = HashMap::new();
    let mut points = Vec::new();
    for (t, tri) in out.triangles.iter().enumerate() {
        for (k, &v) in tri.iter().enumerate() {
            let face = out.triangle_face[t];
            keys.entry((v, face)).or_insert_with(|| {
                let (u, w) = out.triangle_uv[t][k];
                points.push((face as usize, u, w));
                points.len() - 1
            });
        }
    }
    let samples = evaluator.evaluate_many(&points);
    let uv: Vec<[f64; 2]> = samples
        .into_par_iter()
        .map(|s| s.map(|s| s.uv))
        .collect::<Result<_>>()?;
    split(out, &keys, &uv);
    Ok(())
}

/// Give each vertex the value of its first corner, and a copy of itself for each other
/// value its corners get (more than rounding apart: a seam).
fn split(out: &mut TriMesh, keys: &HashMap<(u32, u32), usize>, uv: &[[f64; 2]]) {
    let scale = uv.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
    let same =
        |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs().max((a[1] - b[1]).abs()) <= 1e-9 * scale;
    let n = out.vertex_count();
    let mut assigned: Vec<Option<[f64; 2]>> = vec![None; n];
    // Per vertex, the copies made so far: (value, copy index).
    let mut copies: HashMap<u32, Vec<([f64; 2], u32)>> = HashMap::new();
    let mut uvs = Vec::with_capacity(2 * n);
    for t in 0..out.triangles.len() {
        for k in 0..3 {
            let v = out.triangles[t][k];
            let value = uv[keys[&(v, out.triangle_face[t])]];
            match assigned[v as usize] {
                None => assigned[v as usize] = Some(value),
                Some(first) if same(first, value) => {}
                Some(_) => {
                    let list = copies.entry(v).or_default();
                    let copy = match list.iter().find(|(w, _)| same(*w, value)) {
                        Some(&(_, c)) => c,
                        None => {
                            let c = copy_vertex(out, v as usize);
                            list.push((value, c));
                            assigned.push(Some(value));
                            c
                        }
                    };
                    out.triangles[t][k] = copy;
                }
            }
        }
    }
    for a in &assigned {
        uvs.extend_from_slice(&a.unwrap_or([f64::NAN; 2]));
    }
    out.uvs = Some(uvs);
}

/// Append a copy of vertex `v` (same position, normal, provenance, same point).
fn copy_vertex(out: &mut TriMesh, v: usize) -> u32 {
    let c = out.vertex_count() as u32;
    out.positions.extend_from_within(3 * v..3 * v + 3);
    out.normals.extend_from_within(3 * v..3 * v + 3);
    out.provenance.push(out.provenance[v]);
    out.same_point.push(out.same_point[v]);
    c
}
