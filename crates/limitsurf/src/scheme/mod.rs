//! Subdivision schemes: every weight the refinement applies comes from a [`Scheme`].
//!
//! A scheme is pure: it is told the configuration of a vertex ([`VertexConfig`]: rule,
//! valence, face count) and returns masks laid out over the vertex's ordered
//! neighbourhood ([`mask`]); it never sees topology (as OpenSubdiv's `Sdc`). The
//! refinement gathers the neighbours and applies the masks.
//!
//! Standard rules apply everywhere; a scheme may replace them around interior
//! extraordinary vertices through [`Scheme::neighbourhood_rules`] — the seam tuned schemes
//! use to change the local subdivision matrix (new EV point, spoke edge points, face
//! points of the EV's quads) without touching the refinement code.
//!
//! [`CatmullClark`] reproduces OpenSubdiv 3.5's `SCHEME_CATMARK` (`CREASE_UNIFORM`,
//! `TRI_SUB_CATMARK`) exactly, up to floating-point rounding.

pub mod bounded;
pub mod bounded_ring;
mod catmull_clark;
mod config;
pub mod custom;
mod lambda_range;
pub mod mask;

pub use bounded::Bounded;
pub use bounded_ring::BoundedRing;
pub use catmull_clark::{
    boundary_subdominant as catmull_clark_boundary_subdominant,
    interior_subdominant as catmull_clark_subdominant, CatmullClark,
};
pub use config::{BoundaryInterpolation, VertexConfig, VertexRule};
pub use custom::{CustomScheme, SchemeFile, ValenceRules};
pub use lambda_range::{check_lambda, MAX_LAMBDA};
pub use mask::{
    EdgeMask, LimitMask, LimitMasks, NeighbourhoodLimit, NeighbourhoodRules, Reach, VertexMask,
};

use crate::Result;
use std::sync::Arc;

/// A subdivision scheme for quad-dominant meshes (Catmull-Clark and its tunings).
pub trait Scheme: Send + Sync + std::fmt::Debug {
    /// The scheme's name as the CLI spells it (`catmull-clark`, `bounded:lambda=0.9`, ...).
    fn name(&self) -> String;

    /// Weights of a new face point over the face's `size` corners, in face order.
    /// Default: Catmull-Clark's (tuned schemes change the rules near EVs only).
    fn face_mask(&self, size: usize) -> Vec<f64> {
        CatmullClark.face_mask(size)
    }

    /// Weights of a new edge point; `boundary` when the edge has a single face.
    /// Default: Catmull-Clark's.
    fn edge_mask(&self, boundary: bool) -> EdgeMask {
        CatmullClark.edge_mask(boundary)
    }

    /// Weights of the new vertex point of a vertex in configuration `config`.
    /// Default: Catmull-Clark's.
    fn vertex_mask(&self, config: &VertexConfig) -> Result<VertexMask> {
        CatmullClark.vertex_mask(config)
    }

    /// Rules replacing the standard ones around an interior vertex of valence `valence`
    /// surrounded by quads, or `None` to keep the standard rules (the default).
    /// Errors when the scheme cannot be built at this valence.
    fn neighbourhood_rules(&self, valence: usize) -> Result<Option<Arc<NeighbourhoodRules>>> {
        let _ = valence;
        Ok(None)
    }

    /// Limit position and tangent masks of a vertex surrounded by quads
    /// (`config.all_quads` must be true).
    fn limit_masks(&self, config: &VertexConfig) -> Result<LimitMasks>;
}
