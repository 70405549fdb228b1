//! Uniform refinement with any [`Scheme`].
//!
//! Two shapes, as everywhere in limitsurf: a one-shot function ([`refine`]) and a
//! reusable plan ([`RefinementPlan`]) whose topology and stencils are computed once and
//! re-applied to new positions ([`RefinementPlan::refine_into`] without allocating).
//! Limit points of the refined vertices live one layer up, in [`crate::limit`].
//!
//! Exactness: for [`crate::scheme::CatmullClark`] the refined positions are those of
//! OpenSubdiv 3.5 `SCHEME_CATMARK` to rounding (the tests check 1e-12 relative against
//! OpenSubdiv itself on the asset suite). Vertex order
//! is face points, then edge points, then vertex points, each in the parent's element
//! order. That is *not* OpenSubdiv's: its default puts the vertex points first, and its
//! faces-first option differs from the second level on, because the two number a
//! level's edges differently. Compare the two libraries by position, not by index (the
//! oracle tests do).
//!
//! Sharp features ([`crate::mesh::SubdivisionTags`]: creases, corners, holes; the
//! boundary rules, [`CreaseMethod`] and [`TriangleSubdivision`] of [`RefineOptions`]) follow
//! OpenSubdiv's `Sdc::Crease` and `Vtr` rules exactly, in `f32` sharpness arithmetic as
//! OpenSubdiv's (`creasing.rs`, `sharpness.rs`, `sharp_stencils.rs`); `tests/osd_creases.rs`
//! checks 15 tagged cages to 1e-12 against OpenSubdiv. A plan without any sharp feature
//! takes the plain path, unchanged. Tuned schemes keep their rules only at EVs whose whole
//! neighbourhood is smooth; at sharp or crease EVs the rules are Catmull-Clark's. Hole
//! faces are refined (their points shape the neighbours) and left out of
//! [`RefinementPlan::refine`]'s mesh.

mod config;
mod creasing;
mod face_varying;
mod glued;
mod layout;
mod level;
mod level_rings;
mod neighbourhood;
mod override_rules;
mod plan;
mod sharp_stencils;
mod sharpness;
mod stencil;

pub use config::vertex_config;
pub use creasing::Rule as SharpRule;
pub use face_varying::ValueMesh;
pub use glued::GluedPlan;
pub use layout::ChildLayout;
pub use level::child_topology;
pub use neighbourhood::{gather, Neighbourhood};
pub use plan::{RefineBuffers, RefinementPlan};
pub use stencil::{Source, StencilTable};

/// What the limit layer needs of a refinement step (crate-internal).
pub(crate) mod internal {
    pub(crate) use super::config::ConfigCache;
    pub(crate) use super::creasing::{is_infinite, is_semi_sharp, is_sharp, Rule};
    pub(crate) use super::override_rules::{has_conflicts, tuned_evs};
    pub(crate) use super::plan::{level_stencils, mesh_of, LevelStencils};
    pub(crate) use super::sharpness::LevelSharpness;
}

use crate::mesh::{CreaseMethod, FvarInterpolation, PolyMesh, Topology, TriangleSubdivision};
use crate::scheme::{BoundaryInterpolation, Scheme};
use crate::Result;

/// Options of refinement and limit evaluation.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct RefineOptions {
    /// Boundary rule. Default: [`BoundaryInterpolation::EdgeOnly`]. (OpenSubdiv's own
    /// default, in `Sdc::Options`, is [`BoundaryInterpolation::None`]; its regression
    /// shapes use edge-only where a file names no rule.)
    pub boundary: BoundaryInterpolation,
    /// How semi-sharp creases decay. Default: [`CreaseMethod::Uniform`].
    pub crease_method: CreaseMethod,
    /// The edge rule next to triangles. Default: [`TriangleSubdivision::CatmullClark`].
    pub triangles: TriangleSubdivision,
    /// How face-varying values (texture coordinates) are interpolated along seams,
    /// UV corners and boundaries. Default: [`FvarInterpolation::Boundaries`], as in
    /// OpenSubdiv's `Sdc::Options`.
    pub fvar: FvarInterpolation,
    /// Largest number of faces a plan may produce at its last level, checked before any
    /// work starts so that an absurd level count fails at once instead of exhausting
    /// memory. Default: [`RefineOptions::DEFAULT_MAX_FACES`].
    pub max_faces: u64,
}

impl Default for RefineOptions {
    fn default() -> Self {
        RefineOptions {
            boundary: BoundaryInterpolation::default(),
            crease_method: CreaseMethod::default(),
            triangles: TriangleSubdivision::default(),
            fvar: FvarInterpolation::default(),
            max_faces: Self::DEFAULT_MAX_FACES,
        }
    }
}

impl RefineOptions {
    /// Most uniform levels a plan accepts; 32-bit indices overflow long before.
    pub const MAX_LEVELS: usize = 16;
    /// Default for [`RefineOptions::max_faces`]: 2²⁴ ≈ 16.8 million faces, about 5 GB
    /// of topology, stencils and positions over all levels.
    pub const DEFAULT_MAX_FACES: u64 = 1 << 24;

    /// Set [`RefineOptions::max_faces`].
    pub fn with_max_faces(mut self, max_faces: u64) -> Self {
        self.max_faces = max_faces;
        self
    }

    /// Set [`RefineOptions::boundary`].
    pub fn with_boundary(mut self, boundary: BoundaryInterpolation) -> Self {
        self.boundary = boundary;
        self
    }

    /// Set [`RefineOptions::crease_method`].
    pub fn with_crease_method(mut self, method: CreaseMethod) -> Self {
        self.crease_method = method;
        self
    }

    /// Set [`RefineOptions::triangles`].
    pub fn with_triangles(mut self, triangles: TriangleSubdivision) -> Self {
        self.triangles = triangles;
        self
    }

    /// These options with face-varying rule `fvar`.
    pub fn with_fvar(mut self, fvar: FvarInterpolation) -> Self {
        self.fvar = fvar;
        self
    }

    /// These options with the rules `mesh`'s file names taking the place of the
    /// defaults: what a caller wants when the command line named none.
    pub fn with_file_rules(mut self, rules: &crate::mesh::FileRules) -> Self {
        if let Some(b) = rules.boundary {
            self.boundary = b;
        }
        if let Some(m) = rules.crease_method {
            self.crease_method = m;
        }
        if let Some(t) = rules.triangles {
            self.triangles = t;
        }
        if let Some(f) = rules.fvar {
            self.fvar = f;
        }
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
