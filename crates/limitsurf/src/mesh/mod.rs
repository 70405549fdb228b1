//! Polygon meshes: the flat-array [`PolyMesh`], its validation, and the adjacency
//! [`Topology`] that refinement and evaluation walk.
//!
//! A `PolyMesh` is only data; [`Topology::new`] validates it (indices, degenerate and
//! duplicate faces, non-finite coordinates, manifoldness, orientation, valence limits) and
//! builds the adjacency once. Everything downstream takes a `Topology`, so nothing
//! downstream needs to re-check the mesh.

mod face_varying;
mod info;
mod non_manifold;
mod polymesh;
mod region;
mod ring;
mod rings;
mod tag_arrays;
mod tags;
mod topology;
mod unglue;
mod validate;

pub use face_varying::{FaceVarying, FvarInterpolation};
pub use info::MeshInfo;
pub use non_manifold::NonManifoldReport;
pub use polymesh::PolyMesh;
pub(crate) use region::Region;
pub use ring::VertexRing;
pub(crate) use rings::Rings as RingArrays;
pub use tag_arrays::TagArrays;
pub use tags::{
    BoundaryInterpolation, Corner, Crease, CreaseMethod, FileRules, SubdivisionTags,
    TriangleSubdivision, INFINITELY_SHARP,
};
pub use topology::{Topology, TopologyOptions, INVALID};
pub use unglue::{manifold_topology, unglue, Unglued};
