//! Uniform refinement with any [`Scheme`], and limit points of the refined vertices.
//!
//! Two shapes, as everywhere in limitsurf: a one-shot function ([`refine`],
//! [`limit_points`]) and a reusable plan ([`RefinementPlan`], [`LimitPlan`]) whose
//! topology and stencils are computed once and re-applied to new positions.
//!
//! Exactness: for [`crate::scheme::CatmullClark`] the refined positions are those of
//! OpenSubdiv 3.5 `SCHEME_CATMARK` to rounding (the tests check 1e-12 relative against
//! OpenSubdiv itself on the asset suite), and so are the limit positions. Vertex order
//! follows OpenSubdiv's: face points, then edge points, then vertex points; the edge
//! numbering (and hence the order of the edge points) may differ from OpenSubdiv's.

mod config;
mod level;
mod limit;
mod override_rules;
mod plan;
mod stencil;

pub use config::{one_ring, vertex_config};
pub use level::{child_topology, ChildLayout};
pub use limit::{limit_points, LimitFrame, LimitPlan};
pub use plan::RefinementPlan;
pub use stencil::StencilTable;

use crate::mesh::{PolyMesh, Topology};
use crate::scheme::{BoundaryInterpolation, Scheme};
use crate::Result;

/// Options of refinement and limit evaluation.
#[derive(Debug, Clone, Default, PartialEq)]
#[non_exhaustive]
pub struct RefineOptions {
    /// Boundary rule. Default: [`BoundaryInterpolation::EdgeOnly`] (OpenSubdiv's default).
    pub boundary: BoundaryInterpolation,
}

impl RefineOptions {
    /// Most uniform levels a plan accepts; 32-bit indices overflow long before.
    pub const MAX_LEVELS: usize = 16;

    /// Set [`RefineOptions::boundary`].
    pub fn with_boundary(mut self, boundary: BoundaryInterpolation) -> Self {
        self.boundary = boundary;
        self
    }
}

/// Validate `mesh`, refine it `levels` times with `scheme`, and return the last level.
pub fn refine(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    levels: usize,
    options: &RefineOptions,
) -> Result<PolyMesh> {
    let topology = Topology::new(mesh)?;
    RefinementPlan::new(&topology, scheme, levels, options)?.refine(&mesh.positions)
}
