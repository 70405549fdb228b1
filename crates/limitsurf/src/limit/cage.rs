//! One call for a whole refinement of a cage, manifold or not, at a level or at the
//! limit: what `limitsurf refine` does and the Python package's `Mesh.refine` calls.

use super::LimitPlan;
use crate::mesh::{PolyMesh, Topology};
use crate::refine::{GluedPlan, RefineOptions, RefinementPlan, ValueMesh};
use crate::scheme::Scheme;
use crate::{Error, Result};

/// `mesh` refined `levels` times under `scheme`; with `at_limit`, its vertices pushed to
/// the limit surface, with the limit normals. A non-manifold cage is refined through its
/// manifold copy (its non-manifold edges and vertices infinitely sharp), as OpenSubdiv
/// does; one that has none is refused with the topology's error.
///
/// Texture coordinates ([`PolyMesh::uvs`]) are refined with the face-varying rules of
/// `options.fvar` ([`crate::refine::ValueMesh`]), and with `at_limit` pushed to their
/// limit too. (Not yet on non-manifold cages, which are refused when they carry them.)
pub fn refine_cage(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    levels: usize,
    options: &RefineOptions,
    at_limit: bool,
) -> Result<PolyMesh> {
    let topology = match Topology::new(mesh) {
        Ok(t) => t,
        Err(e) if mesh.uvs.is_some() && GluedPlan::new(mesh, scheme, 0, options)?.is_some() => {
            return Err(Error::Unsupported(format!(
                "texture coordinates on a non-manifold cage ({e}); refine it without them"
            )))
        }
        Err(e) => {
            return match GluedPlan::new(mesh, scheme, levels, options)? {
                Some(plan) if at_limit => plan.limit(&mesh.positions, scheme, options),
                Some(plan) => plan.refine(&mesh.positions),
                None => Err(e),
            }
        }
    };
    let plan = RefinementPlan::new(&topology, scheme, levels, options)?;
    let mut out = plan.refine(&mesh.positions)?;
    if at_limit {
        let frame = LimitPlan::for_level(&plan, plan.levels(), scheme, options)?
            .apply(&plan.refine_positions(&mesh.positions)?)?;
        out.positions = frame.positions;
        out.normals = Some(frame.normals);
    }
    if let Some(values) = ValueMesh::new(mesh, &topology, options)? {
        out.uvs = Some(values.refine(scheme, levels, at_limit)?);
    }
    Ok(out)
}
