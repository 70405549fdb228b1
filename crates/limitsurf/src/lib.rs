//! # limitsurf
//!
//! Tuned Catmull-Clark subdivision surfaces, their exact limit surfaces, and
//! polygonizations free of the polar artifact of Augsdörfer, Dodgson and Sabin,
//! *Removing polar rendering artifacts in subdivision surfaces* (Cambridge TR-689, 2007).
//!
//! ## Pipeline
//!
//! ```text
//! file ─io→ PolyMesh ─Topology::new (validate)→ Topology ─┐
//!                                                        ├─ refine (Scheme) → PolyMesh (level n)
//!                                  Scheme (trait) ───────┘      └─ limit → limit points and normals
//! ```
//!
//! Every weight the refinement applies comes from a [`scheme::Scheme`]; standard
//! Catmull-Clark ([`scheme::CatmullClark`]) reproduces OpenSubdiv 3.5's `SCHEME_CATMARK`
//! to rounding.
//!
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
//! ```

pub mod analysis;
pub mod error;
pub mod io;
pub mod limit;
pub mod mesh;
pub mod refine;
pub mod scheme;
pub mod shapes;

pub use error::{Error, Result};
