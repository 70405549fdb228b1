//! Exact evaluation of the limit surface at any (face, u, v), for any scheme.
//!
//! Parameters follow DESIGN.md §3: a quad's corners, in its own vertex order, sit at
//! (0,0), (1,0), (1,1), (0,1); an n-gon (n ≠ 4) uses OpenSubdiv Bfr's quad sub-faces
//! (sub-face i, the quad at the face's vertex i, is the half-tile [a, a + ½] × [b, b + ½]
//! of tile (a, b) = (i mod d, i div d), d = 2 for n < 5, 3 for n < 10, 1 + ⌊√(n−1)⌋
//! beyond). Derivatives are with respect to these (u, v).
//!
//! ## How
//!
//! [`Evaluator::new`] refines the mesh with the scheme until its irregular vertices
//! (interior valence ≠ 4, boundary vertices with other than two faces, and one-face
//! corners under the edge-only rule) each see nothing but regular quads within five
//! rings. On an untagged cage the refinement is feature-adaptive (`eval/adaptive.rs`):
//! each level refines only the faces at the vertices still too close to others (and,
//! under tuned rules, within three rings of them), so a quad far from every feature
//! stays a patch of the base cage; with sharpness (the edge-and-corner rule's corners
//! included), holes, the boundary rule `none` or smooth triangles the whole cage is
//! refined uniformly ([`Isolation`]). Every face of every level is then either a bicubic B-spline patch of its own 4 × 4 net (with
//! phantom points beyond a boundary), or lies within two rings of one irregular
//! vertex, where a precomputed template (Stam 1998, derived from the scheme's own
//! refinement code; the source file `eval/template.rs` explains it) takes
//! the point down level by level, k = ⌊min(−log₂ u, −log₂ v)⌋ + O(1) steps of a sparse matrix on the 2-ring net,
//! until it lands in a regular quad. The iteration runs on offsets from the limit point,
//! re-centred after every step and rescaled by powers of two, so nothing cancels and
//! nothing underflows at any depth.
//!
//! ## Exactness contract (each sentence is a test in `tests/eval.rs` or, against
//! OpenSubdiv, `tests/osd_eval.rs`)
//!
//! * **Positions** are the limit surface's to rounding, at every point of every face,
//!   for every scheme the refinement supports (Catmull-Clark, the bounded family,
//!   custom stencil files with rules reaching at most two rings), at any depth:
//!   u, v down to the smallest subnormal and exactly 0. "Exact" means the sequence of
//!   refinements converges to this point: there is no approximating patch anywhere.
//!   For Catmull-Clark they agree with OpenSubdiv to 1e-12 wherever OpenSubdiv is exact.
//!   (A parameter near 1 has only absolute precision 2⁻⁵³, so the depth below 2⁻⁵³ is
//!   reached only towards a face's corner (0, 0); the evaluation is exact for the
//!   (u, v) as represented.)
//! * **At an irregular vertex** (u = v = 0 at its corner) the position is the scheme's
//!   limit stencil applied to the vertex's neighbourhood, and the normal is the cross
//!   product of its two tangent stencils. `du` and `dv` are returned there as the unit
//!   tangents of the face's two edges ([`LimitSample::at_irregular_vertex`] is set),
//!   because the derivatives themselves vanish (λ < ½) or diverge (λ > ½); second
//!   derivatives are returned as zero.
//! * **Normals** near an irregular vertex come from derivatives of the offsets, never
//!   from differences of nearly equal points: they converge to the tangent-stencil
//!   normal and stay finite and unit down to u = v = 2⁻¹⁰⁰⁰.
//! * **Derivatives** are exact everywhere else; near a vertex with λ > ½ their size
//!   grows like (2λ)^k and becomes infinite only where it exceeds f64's range.
//! * **Boundaries**: both boundary rules; boundary irregular vertices and corners get
//!   templates like interior ones, so they are exact too.
//! * **Sharp features**: infinitely sharp creases and corners are exact (a face whose
//!   corners are regular on its side of a crease is a B-spline patch with phantom points
//!   across it, `sectors.rs`; every other configuration, darts included, gets a
//!   template of its own, sharp edges in its key, `tagged_region.rs`); semi-sharp ones
//!   are refined uniformly until their sharpness has run out, then the same. At a
//!   crease or corner vertex the normal is the face's own side's. Holes, and boundary
//!   faces under `none`, have no surface (an error naming the face). For Catmull-Clark
//!   they agree with OpenSubdiv's patch table (`tests/osd_creases.rs`).
//! * **First derivatives only** ([`Derivatives::First`]): position, `du`, `dv`, the
//!   normal and the depth are the same bits as under [`Derivatives::Second`]; the
//!   second derivatives are NaN, not computed (`tests/eval_derivatives.rs`).
//! * **Both isolations give the same surface**, to rounding (a patch evaluated one
//!   level higher rounds differently): `tests/adaptive_isolation.rs` compares them on
//!   the asset suite under Catmull-Clark and both bounded families.
//! * **Cost**: building refines around each feature a bounded patch of faces per level
//!   (feature-adaptive), or the whole cage ×4 per level (uniform), and builds one
//!   template per distinct configuration; a query is O(1) on regular faces and
//!   O(depth) near an irregular vertex, shared between points of the same vertex in
//!   [`Evaluator::evaluate_many`].

mod adaptive;
mod batch;
mod bspline;
mod characteristic;
mod edge_tangents;
mod evaluator;
mod face_point;
mod isolation;
mod iteration;
mod layer;
mod locate;
mod net;
mod options;
mod param;
mod sample;
mod sampling;
mod sectors;
mod tagged_region;
mod template;
mod texture;

pub use evaluator::{Evaluator, MAX_DEPTH, MAX_ISOLATION_LEVELS};
pub use face_point::{Coord, FacePoint};
pub use options::{Derivatives, EvalOptions, Isolation};
pub use sample::LimitSample;
pub use texture::{TextureEvaluator, TextureSample};

use crate::mesh::PolyMesh;
use crate::scheme::Scheme;
use crate::Result;

/// One-shot evaluation: build an [`Evaluator`] for `mesh` and evaluate every
/// (face, u, v) of `points`; the first bad point is an error.
pub fn evaluate(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    options: &EvalOptions,
    points: &[(usize, f64, f64)],
) -> Result<Vec<LimitSample>> {
    Evaluator::new(mesh, scheme, options)?
        .evaluate_many(points)
        .into_iter()
        .collect()
}
