//! Stanford PLY 1.0 in all three encodings.
//!
//! Read: the `vertex` element's `x y z` (and `nx ny nz` when all three are present), of
//! any scalar type, and the `face` element's `vertex_indices` (or `vertex_index`) list,
//! of any integer count and index types. Ignored: `comment` and `obj_info` lines, every
//! other property and every other element (skipped record by record in ASCII, by size in
//! binary). Written: `double` coordinates (and normals), any extra per-vertex
//! properties the caller gives ([`VertexProperty`], e.g. a tessellation's provenance
//! `face u v`), and a `uchar` (or `uint`, for faces of more than 255 corners) count
//! with `uint` indices.
//!
//! Tags (OpenSubdiv's creases, corners and holes; `mesh::SubdivisionTags`): a `vertex`
//! property `sharpness` (any scalar type; > 0 makes the vertex a corner), a `face`
//! property `hole` (any scalar type; nonzero makes the face a hole), and an element
//! `crease` with scalar properties `vertex1`, `vertex2` (0-based vertex indices) and
//! `sharpness`. Sharpness is read as an `f32`, as OpenSubdiv stores it. The rules are
//! header comments: `comment limitsurf interpolateboundary 0|1|2`, `comment limitsurf
//! creasemethod normal|chaikin`, `comment limitsurf smoothtriangles catmark|smooth`
//! (the values of the OBJ tags, `io/obj_tags.rs`). The writer writes them back the same
//! way (sharpness as `double`, holes as `uchar`).
//!
//! Hostile headers: before anything is reserved, the element counts are checked against
//! the bytes that follow the header, using each element's smallest possible record.
//!
//! Texture coordinates: read from a `face` list property `texcoord` (u, v per corner, as
//! MeshLab writes it; corners of one vertex with the same (u, v) share a value) or from
//! `vertex` properties `s t` (or `texture_u texture_v`); written as `texcoord` lists of
//! `double` for a mesh with [`PolyMesh::uvs`]. A tessellation writes them per vertex,
//! as `s t` (`TriMesh::write`).

mod body;
mod header;
mod write;

use crate::mesh::PolyMesh;
use crate::Result;
use body::{
    check_face_indices, read_creases, read_faces, read_vertices, skip_element, texture_coordinates,
    Body,
};
use header::{check_sizes, parse_header};
pub use write::{write_ply, write_ply_with};

/// How a PLY body is encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlyEncoding {
    /// Whitespace-separated text.
    Ascii,
    /// Binary, least significant byte first.
    BinaryLittleEndian,
    /// Binary, most significant byte first.
    BinaryBigEndian,
}

/// Parse a PLY file. Errors name the header line, the element and record index
/// (`face 12: ...`), or the byte offset where binary data ran out.
pub fn read_ply(bytes: &[u8]) -> Result<PolyMesh> {
    let header = parse_header(bytes)?;
    check_sizes(&header, bytes.len().saturating_sub(header.body_start))?;
    let mut body = Body {
        data: bytes,
        pos: header.body_start,
        encoding: header.encoding,
    };
    let mut mesh = PolyMesh::default();
    let mut corner_uvs = None;
    for element in &header.elements {
        match element.name.as_str() {
            "vertex" => read_vertices(&mut body, element, &mut mesh)?,
            "face" => corner_uvs = read_faces(&mut body, element, &mut mesh)?,
            "crease" => read_creases(&mut body, element, &mut mesh)?,
            _ => skip_element(&mut body, element)?,
        }
    }
    check_face_indices(&mesh)?;
    texture_coordinates(&mut mesh, corner_uvs);
    mesh.tags.rules = rules(&header.rules)?;
    Ok(mesh)
}

/// An extra per-vertex property to write after the coordinates (and normals): its name
/// and one value per vertex. A property whose length is not the vertex count is not
/// written.
#[derive(Debug, Clone, Copy)]
pub struct VertexProperty<'a> {
    pub name: &'a str,
    pub values: PropertyValues<'a>,
}

/// The values of a [`VertexProperty`], written as PLY `uint` or `double`.
#[derive(Debug, Clone, Copy)]
pub enum PropertyValues<'a> {
    Uint(&'a [u32]),
    Double(&'a [f64]),
}

impl PropertyValues<'_> {
    fn len(&self) -> usize {
        match self {
            PropertyValues::Uint(v) => v.len(),
            PropertyValues::Double(v) => v.len(),
        }
    }
}

/// The rules of `comment limitsurf interpolateboundary|creasemethod|smoothtriangles V`
/// lines, with the values of the OBJ tags (`io/obj_tags.rs`).
fn rules(lines: &[(usize, Vec<String>)]) -> Result<crate::mesh::FileRules> {
    let mut tags = crate::mesh::SubdivisionTags::default();
    for (n, words) in lines {
        let counts = match words.first().map(String::as_str) {
            Some("interpolateboundary") => "1/0/0",
            Some("creasemethod" | "smoothtriangles") => "0/0/1",
            _ => {
                return Err(crate::Error::invalid(
                    format!("line {n}"),
                    format!(
                        "unknown limitsurf comment '{}'; expected interpolateboundary, \
                         creasemethod or smoothtriangles",
                        words.join(" ")
                    ),
                ))
            }
        };
        let tokens = std::iter::once(words[0].as_str())
            .chain(std::iter::once(counts))
            .chain(words[1..].iter().map(String::as_str));
        super::obj_tags::read_tag(*n, tokens, &mut tags)?;
    }
    Ok(tags.rules)
}
