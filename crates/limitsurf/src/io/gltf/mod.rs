//! glTF 2.0 output: `.glb` (the binary container) and `.gltf` (JSON with the buffer
//! embedded as a base64 `data:application/octet-stream;base64,` URI), each one
//! self-contained file. glTF is written, not read.
//!
//! # What is written
//!
//! One scene, one node, one mesh named `limitsurf` with one primitive of triangles
//! (mode 4), no material. Its attributes, every value a little-endian f32 in a buffer
//! view of its own:
//!
//! * `POSITION` (`VEC3`), with the `min` and `max` glTF requires (of the f32 values).
//! * `NORMAL` (`VEC3`) when the mesh has one normal per vertex. Each is scaled to unit
//!   length in f64 and then rounded, so its f32 length is 1 to within 1e-6. A
//!   normal that is zero or not finite is replaced by the area-weighted normal of the
//!   vertex's triangles (what a viewer computes for a mesh without normals), or by +z
//!   for a vertex on no triangle of nonzero area: one bad normal neither makes the file
//!   invalid nor drops the other normals.
//! * `TEXCOORD_0` (`VEC2`) when the mesh has texture coordinates. glTF's v axis points
//!   down, OBJ's (and limitsurf's) up, so (u, 1 − v) is written, the flip done in f64.
//! * For a tessellation ([`write_gltf_trimesh`]), its provenance: `_FACE` (`SCALAR`),
//!   each vertex's base face, and `_UV` (`VEC2`), its (u, v) in that face. `_FACE` is
//!   a `FLOAT`: the Khronos validator (npm `gltf-validator` 2.0.0-dev.3.10) refuses an
//!   `UNSIGNED_INT` attribute (`MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_UNSIGNED_INT`) and a
//!   packed `UNSIGNED_SHORT` one (`MESH_PRIMITIVE_ACCESSOR_UNALIGNED`: vertex attributes
//!   are 4-byte aligned), and 16 bits would stop at 65 536 faces. Every face index up
//!   to 2²⁴ = 16 777 216 is exact in f32; a tessellation naming a larger one is
//!   refused (`tests/gltf.rs` runs the validator on both integer variants). The
//!   mesh's `extras` say what the two attributes mean.
//!
//! Indices are `UNSIGNED_SHORT` for fewer than 65 536 vertices, `UNSIGNED_INT` above
//! (never `UNSIGNED_BYTE`, which some GPU APIs cannot draw from). The all-ones index is
//! glTF's primitive-restart value, so at most 2³² − 1 vertices can be written.
//!
//! A tessellation's vertices and triangles are written in its own order. A polygon
//! mesh's polygons are split into triangle fans with the polygon's orientation: from
//! corner 0, as most exporters do, unless that fan folds (a triangle facing against
//! the polygon's Newell normal: some non-convex polygons); then from the first of its
//! first 16 corners whose fan does not fold. A non-convex quad has one reflex corner
//! and its fan from there never folds, so every quad is split inside its outline.
//! Without texture coordinates a polygon mesh's vertices are its own, in its order;
//! with them, glTF's attributes being per vertex, there is one vertex per distinct
//! (vertex, texture value) pair, in the order of first use, so a vertex on a UV seam
//! becomes one per side (same position and normal) and the seam stays a seam; a
//! vertex no face uses is then left out.
//!
//! # Exactness
//!
//! Rounded to the nearest f32: positions, normals (after the scaling), texture
//! coordinates (after the flip) and `_UV`. Exact: the triangles' vertices (the
//! connectivity) and `_FACE`.
//!
//! # What is refused
//!
//! Errors, never a panic, and (through [`super::write_atomically`]) nothing written:
//! a coordinate, texture coordinate or face parameter that is not finite or too large
//! for f32 ([`Error::InvalidInput`] naming the vertex); more than 2³² − 1 vertices, a
//! mesh without triangles, a polygon of fewer than three corners, an index out of range;
//! a GLB over 4 GiB (its length fields are 32-bit); and a mesh carrying subdivision tags
//! (creases, corners, holes, rules: [`Error::Unsupported`]), which glTF has no place
//! for, as OFF does not. Refined meshes never carry tags (refinement applies them).

mod attributes;
mod document;
mod polygons;
mod trimesh;

use crate::mesh::{PolyMesh, SubdivisionTags};
use crate::tessellate::TriMesh;
use crate::{Error, Result};
use std::io::Write;
use std::path::Path;

/// Which of glTF's two self-contained forms to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GltfForm {
    /// `.glb`: a binary container, JSON chunk then binary chunk.
    Binary,
    /// `.gltf`: JSON, the buffer embedded as a base64 data URI.
    Embedded,
}

/// The bytes of `mesh` as a glTF file (module docs for what is written and refused).
pub fn encode_gltf(mesh: &PolyMesh, form: GltfForm) -> Result<Vec<u8>> {
    if mesh.tags != SubdivisionTags::default() {
        return Err(Error::Unsupported(
            "glTF cannot carry creases, corners, holes or rule tags; write .obj or .ply".into(),
        ));
    }
    document::encode(&polygons::primitive(mesh)?, form)
}

/// The bytes of the tessellation `t` as a glTF file, with its provenance as the
/// attributes `_FACE` and `_UV` (module docs).
pub fn encode_gltf_trimesh(t: &TriMesh, form: GltfForm) -> Result<Vec<u8>> {
    document::encode(&trimesh::primitive(t)?, form)
}

/// Write the tessellation `t` to `path` as `.glb` or `.gltf` by its extension, with its
/// provenance; atomically ([`super::write_atomically`]), and nothing is written if the
/// tessellation is refused.
pub fn write_gltf_trimesh(path: &Path, t: &TriMesh) -> Result<()> {
    let form = gltf_form(path)?;
    let bytes = encode_gltf_trimesh(t, form)?;
    super::write_atomically(path, |w| w.write_all(&bytes))
}

/// The form `path`'s extension names, or [`Error::Unsupported`] for one that is not
/// `.glb` or `.gltf`.
fn gltf_form(path: &Path) -> Result<GltfForm> {
    super::MeshFormat::from_path(path)?
        .gltf_form()
        .ok_or_else(|| {
            Error::Unsupported(format!(
                "'{}' is not a glTF path; name it .glb or .gltf",
                path.display()
            ))
        })
}
