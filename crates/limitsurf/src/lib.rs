//! # limitsurf
//!
//! Tuned Catmull-Clark subdivision surfaces, their exact limit surfaces, and
//! polygonizations free of the polar artifact of Augsdörfer, Dodgson and Sabin,
//! *Removing polar rendering artifacts in subdivision surfaces* (Cambridge TR-689, 2007).
//!
//! ## Pipeline and layers
//!
//! ```text
//! file ─io→ PolyMesh ─Topology::new (validate)→ Topology ─┐
//!                                                        ├─ refine → PolyMesh (level n)
//!                     Scheme (trait: masks, EV rules) ───┘     │
//!                                                              ├─ analysis → spectra, stencils,
//!                                                              │             characteristic map, tuner
//!                                                              ├─ limit → limit points and normals
//!                                                              └─ eval → the limit surface at any
//!                                                                        (face, u, v), exactly
//!                                                                 └─ tessellate → crack-free triangle
//!                                                                        meshes (TR-689's methods)
//!                                                                    └─ metrics → fidelity vs eval
//! ```
//!
//! Layers depend only on those before them: `mesh` → `scheme` → `refine` →
//! `analysis` → `design` → `limit` → `eval` → `tessellate` → `metrics`. `design`
//! builds tuned schemes from their eigenvectors (`design::BoundedTwoRing`,
//! `--scheme bounded-2ring:lambda=X`); they plug into everything after it through the
//! `scheme::Scheme` trait. The analysis comes after refinement (DESIGN.md lists it
//! before): it assembles local subdivision matrices by running the refinement code on a
//! canonical neighbourhood, so that what is analysed is exactly what is refined.
//!
//! Every weight the refinement applies comes from a [`scheme::Scheme`]. Standard
//! Catmull-Clark ([`scheme::CatmullClark`]) reproduces OpenSubdiv 3.5's `SCHEME_CATMARK`
//! to rounding; [`scheme::Bounded`] is the bounded-curvature tuned family (1-ring
//! rules); [`design::BoundedTwoRing`] its eigenvector-designed 2-ring successor;
//! [`scheme::CustomScheme`] reads stencils from a file.

//! ## Example
//!
//! ```
//! use limitsurf::{mesh::Topology, refine, scheme::CatmullClark, shapes};
//!
//! let cube = shapes::cube();
//! let topology = Topology::new(&cube).unwrap();
//! let options = refine::RefineOptions::default();
//! let plan = refine::RefinementPlan::new(&topology, &CatmullClark, 2, &options).unwrap();
//! let refined = plan.refine(&cube.positions).unwrap();
//! assert_eq!(refined.vertex_count(), 98);
//! let limit = limitsurf::limit::limit_points(&refined, &CatmullClark, &options).unwrap();
//! assert_eq!(limit.positions.len(), 98 * 3);
//!
//! // The tuned family of TR-689's example, and its spectrum at valence 8.
//! let tuned = limitsurf::scheme::Bounded::new(0.9).unwrap();
//! let a = limitsurf::analysis::analyze(&tuned, 8, limitsurf::scheme::Reach::OneRing).unwrap();
//! assert!((a.lambda - 0.9).abs() < 1e-10 && (a.mu - 0.81).abs() < 1e-10);
//!
//! // Its exact limit surface, 60 levels from the EV of the Figure-1 fan.
//! use limitsurf::eval::{EvalOptions, Evaluator};
//! let fan = shapes::fan(8, 3);
//! let surface = Evaluator::new(&fan, &tuned, &EvalOptions::default()).unwrap();
//! let at_ev = surface.evaluate(0, 0.0, 0.0).unwrap();
//! let near = surface.evaluate(0, 1e-18, 1e-18).unwrap();
//! assert!(near.depth >= 60 && (near.normal[2] - at_ev.normal[2]).abs() < 1e-2);
//! ```

pub mod analysis;
pub mod catalog;
pub mod design;
pub mod error;
pub mod eval;
pub mod io;
pub mod limit;
pub mod mesh;
pub mod metrics;
pub mod refine;
pub mod scheme;
pub mod shapes;
pub mod tessellate;

pub use error::{Error, Result};
