//! A tessellation as one glTF triangle primitive, with its provenance as the custom
//! attributes `_FACE` and `_UV`.

use super::attributes::{rounded, texcoords, unit_normals, VERTEX};
use super::document::{Primitive, MAX_VERTICES};
use crate::tessellate::TriMesh;
use crate::{Error, Result};
use serde_json::json;

/// The largest base face `_FACE` holds exactly: every integer up to 2²⁴ is an f32.
pub(super) const MAX_FACE: u32 = 1 << 24;

/// The primitive of `t`: positions, normals (when one per vertex), texture coordinates
/// (when `t.uvs` is set), and each vertex's base face and (u, v) in it. Vertex `i` of
/// the file is vertex `i` of `t`, and its triangles keep their order.
pub(super) fn primitive(t: &TriMesh) -> Result<Primitive> {
    let n = t.vertex_count();
    if n > MAX_VERTICES {
        return Err(super::polygons::too_many(n));
    }
    if t.positions.len() != 3 * n {
        return Err(Error::invalid(
            "tessellation",
            format!("{} coordinates for {n} vertices", t.positions.len()),
        ));
    }
    if let Some((k, &i)) = t
        .triangles
        .iter()
        .flatten()
        .enumerate()
        .find(|(_, &i)| i as usize >= n)
    {
        return Err(Error::invalid(
            format!("triangle {}", k / 3),
            format!("names vertex {i} but the tessellation has {n}"),
        ));
    }
    let indices: Vec<u32> = t.triangles.iter().flatten().copied().collect();
    let mut attributes = vec![rounded("POSITION", VERTEX, 3, t.positions.iter().copied())?];
    if t.normals.len() == 3 * n {
        attributes.push(unit_normals(&t.normals, &t.positions, &indices)?);
    }
    if let Some(uvs) = &t.uvs {
        if uvs.len() != 2 * n {
            return Err(Error::invalid(
                "tessellation",
                format!("{} texture coordinates for {n} vertices", uvs.len()),
            ));
        }
        attributes.push(texcoords(
            "vertex",
            uvs.chunks_exact(2).map(|c| [c[0], c[1]]),
        )?);
    }
    if let Some((i, p)) = t
        .provenance
        .iter()
        .enumerate()
        .find(|(_, p)| p.face > MAX_FACE)
    {
        return Err(Error::Unsupported(format!(
            "vertex {i} is on base face {}; glTF's _FACE attribute is a float (custom \
             attributes cannot be 32-bit integers), exact only up to {MAX_FACE}",
            p.face
        )));
    }
    let faces = t.provenance.iter().map(|p| f64::from(p.face));
    attributes.push(rounded("_FACE", ("vertex", "base face"), 1, faces)?);
    let face_uv = t.provenance.iter().flat_map(|p| [p.u, p.v]);
    attributes.push(rounded("_UV", ("vertex", "face parameter"), 2, face_uv)?);
    Ok(Primitive {
        vertex_count: n,
        attributes,
        indices,
        extras: json!({
            "_FACE": "the base (control-mesh) face of each vertex, an integer",
            "_UV": "each vertex's (u, v) in its base face, OpenSubdiv Bfr's parameterization",
        }),
    })
}
