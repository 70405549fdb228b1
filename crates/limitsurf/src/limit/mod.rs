//! Limit positions, tangents and normals of the vertices of a level.
//!
//! Exact: the masks are the left eigenvectors of the scheme's local subdivision matrix
//! (closed forms for Catmull-Clark, see [`crate::scheme::CatmullClark`]), so the results
//! are the limit surface's points and tangent planes at the vertices, to rounding.
//! Limit masks need quads around a vertex; where a level still has other faces (a base
//! mesh with triangles or n-gons), or where a tuned scheme's EVs are not yet isolated
//! enough for its rules to apply, the plan takes refinement steps first (at most
//! [`MAX_PRE_STEPS`]) and applies the masks to each vertex's descendant vertex point,
//! whose limit is the same point. A tuned EV whose rules carry their own limit stencils
//! ([`crate::scheme::NeighbourhoodRules::limit`]) gets those.
//!
//! Sharp features (creases, corners, darts, semi-sharp sharpness not yet run out) are
//! exact too: `sharp.rs` refines a copy of each such vertex's neighbourhood with the
//! plan's own rules until its sharpness is decided, then applies the mask of the rule
//! it ends with, and at darts the dominant eigenvectors of the dart's own step.
//! [`LimitPlan::new`] reads a tagged base mesh's tags; a refined level of a tagged cage
//! needs [`LimitPlan::for_level`], which knows the level's sharpness. At a crease
//! vertex the tangents are those of the counter-clockwise side between its two sharp
//! edges (OpenSubdiv's choice): the other side has its own tangent plane.

mod cage;
mod frame_stencils;
mod plan;
mod sharp;
mod unit_normal;

pub use cage::refine_cage;
pub use plan::{limit_points, LimitFrame, LimitPlan, MAX_PRE_STEPS};
pub(crate) use unit_normal::{pow2, power_scaled, unit_cross};
