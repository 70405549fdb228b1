//! The PLY body: values of every type and encoding, and the vertex and face records.

use super::header::{at_line, face_list, find, Element, Kind, Scalar};
use super::PlyEncoding;
use crate::mesh::PolyMesh;
use crate::{Error, Result};

/// An error message without its location, which the caller adds.
pub(super) type Msg<T> = std::result::Result<T, String>;

/// A cursor over the body; values of every type are returned as `f64`, which holds all
/// PLY integer types exactly.
pub(super) struct Body<'a> {
    pub(super) data: &'a [u8],
    pub(super) pos: usize,
    pub(super) encoding: PlyEncoding,
}

impl<'a> Body<'a> {
    fn value(&mut self, ty: Scalar) -> Msg<f64> {
        if self.encoding == PlyEncoding::Ascii {
            return self.ascii_value(ty);
        }
        let bytes = self.take(ty.size)?;
        // Gather the bytes most significant first into the low bits of a u64.
        let big = self.encoding == PlyEncoding::BinaryBigEndian;
        let fold = |acc: u64, &b: &u8| (acc << 8) | u64::from(b);
        let raw = match big {
            true => bytes.iter().fold(0, fold),
            false => bytes.iter().rev().fold(0, fold),
        };
        let shift = 64 - 8 * ty.size as u32;
        Ok(match (ty.float, ty.size) {
            (true, 4) => f64::from(f32::from_bits(raw as u32)),
            (true, _) => f64::from_bits(raw),
            // Sign-extend by moving the top bit of the value to bit 63 and back.
            (false, _) if ty.signed => (((raw << shift) as i64) >> shift) as f64,
            (false, _) => raw as f64,
        })
    }

    fn take(&mut self, len: usize) -> Msg<&'a [u8]> {
        let data: &'a [u8] = self.data;
        let end = self.pos.checked_add(len);
        let Some(bytes) = end.and_then(|end| data.get(self.pos..end)) else {
            let (pos, size) = (self.pos, data.len());
            return Err(format!(
                "the data is truncated: a value at byte offset {pos} runs past the end of the \
                 file ({size} bytes)"
            ));
        };
        self.pos += len;
        Ok(bytes)
    }

    fn ascii_value(&mut self, ty: Scalar) -> Msg<f64> {
        let rest = self.data.get(self.pos..).unwrap_or(&[]);
        let start = rest.iter().position(|b| !b.is_ascii_whitespace());
        let Some(start) = start else {
            return Err("the data ends too early: more values expected".to_string());
        };
        let tail = rest.get(start..).unwrap_or(&[]);
        let len = tail
            .iter()
            .position(u8::is_ascii_whitespace)
            .unwrap_or(tail.len());
        self.pos += start + len;
        let token = String::from_utf8_lossy(tail.get(..len).unwrap_or(&[]));
        if ty.float {
            return token
                .parse()
                .map_err(|_| format!("'{token}' is not a number"));
        }
        // i64 holds every PLY integer type; its conversion to f64 is exact for them.
        let v: i64 = token
            .parse()
            .map_err(|_| format!("'{token}' is not an integer"))?;
        Ok(v as f64)
    }

    /// Skip `n` values of type `ty`: by size in binary, one token at a time in ASCII.
    fn skip(&mut self, ty: Scalar, n: u64) -> Msg<()> {
        if self.encoding == PlyEncoding::Ascii {
            // Each token takes at least one byte, so a huge `n` fails at the end of data.
            let any = Scalar { float: true, ..ty };
            return (0..n).try_for_each(|_| self.ascii_value(any).map(drop));
        }
        let len = usize::try_from(n).ok().and_then(|n| n.checked_mul(ty.size));
        self.take(len.unwrap_or(usize::MAX)).map(drop)
    }

    /// A list length: a non-negative integer.
    fn list_len(&mut self, ty: Scalar) -> Msg<u64> {
        let v = self.value(ty)?;
        if v < 0.0 {
            return Err(format!("list length {v} is negative"));
        }
        Ok(v as u64)
    }

    fn skip_property(&mut self, kind: &Kind) -> Msg<()> {
        match *kind {
            Kind::Scalar(ty) => self.skip(ty, 1),
            Kind::List(count, item) => {
                let n = self.list_len(count)?;
                self.skip(item, n)
            }
        }
    }
}

pub(super) fn record_error(element: &Element, index: u64) -> impl Fn(String) -> Error + '_ {
    move |msg| Error::invalid(format!("{} {index}", element.name), msg)
}

pub(super) fn skip_element(body: &mut Body, element: &Element) -> Result<()> {
    if element.props.is_empty() {
        return Ok(()); // Records without properties take no bytes: nothing to loop over.
    }
    for i in 0..element.count {
        for p in &element.props {
            body.skip_property(&p.kind)
                .map_err(record_error(element, i))?;
        }
    }
    Ok(())
}

/// What each vertex property feeds: a coordinate slot 0..3, a normal slot 3..6, or none.
/// What each vertex property feeds: a coordinate slot 0..3, a normal slot 3..6, the
/// sharpness (slot 6), or none.
pub(super) fn vertex_slots(element: &Element) -> (Vec<Option<usize>>, bool) {
    // Texture coordinates (slots 7 and 8) under either of their common names.
    let names = ["x", "y", "z", "nx", "ny", "nz", "sharpness", "s", "t"];
    fn alias(n: &str) -> &str {
        match n {
            "s" => "texture_u",
            "t" => "texture_v",
            other => other,
        }
    }
    let has = |n: &str| find(element, n).is_some() || find(element, alias(n)).is_some();
    let has_normals = names[3..6].iter().all(|n| has(n));
    let has_uvs = has("s") && has("t");
    let slot = |i| {
        names.iter().position(|&n| {
            find(element, n)
                .or_else(|| find(element, alias(n)))
                .is_some_and(|(j, _)| j == i)
        })
    };
    let slots = (0..element.props.len()).map(|i| {
        slot(i).filter(|&s| s < 3 || s == 6 || (s < 6 && has_normals) || (s > 6 && has_uvs))
    });
    (slots.collect(), has_normals)
}

pub(super) fn read_vertices(body: &mut Body, element: &Element, mesh: &mut PolyMesh) -> Result<()> {
    if u32::try_from(element.count).is_err() {
        return Err(at_line(
            element.line,
            "more vertices than 32-bit indices can address",
        ));
    }
    // `check_sizes` bounded the count by the file size, so these reservations are too.
    let count = usize::try_from(element.count).unwrap_or(0);
    let (slots, has_normals) = vertex_slots(element);
    mesh.positions = Vec::with_capacity(count.saturating_mul(3));
    let mut normals = Vec::with_capacity(if has_normals {
        count.saturating_mul(3)
    } else {
        0
    });
    let has_uvs = slots.contains(&Some(7)) && slots.contains(&Some(8));
    let mut uvs = Vec::new();
    for i in 0..element.count {
        let mut record = [0.0f64; 9];
        for (p, slot) in element.props.iter().zip(&slots) {
            let err = record_error(element, i);
            match (slot.and_then(|s| record.get_mut(s)), &p.kind) {
                (Some(value), Kind::Scalar(ty)) => *value = body.value(*ty).map_err(err)?,
                _ => body.skip_property(&p.kind).map_err(err)?,
            }
        }
        mesh.positions.extend_from_slice(&record[..3]);
        if has_normals {
            normals.extend_from_slice(&record[3..6]);
        }
        if has_uvs {
            uvs.extend_from_slice(&record[7..9]);
        }
        let sharpness = record[6] as f32;
        if sharpness > 0.0 || sharpness.is_nan() {
            // NaN is kept, for the topology's check to name the vertex.
            mesh.tags.corners.push(crate::mesh::Corner {
                vertex: i as u32,
                sharpness,
            });
        }
    }
    mesh.normals = has_normals.then_some(normals);
    // Per-vertex texture coordinates: their corners are filled in once the faces are
    // read (`texture_from_vertices`), unless the faces carry their own.
    mesh.uvs = has_uvs.then_some(crate::mesh::FaceVarying {
        values: uvs,
        indices: Vec::new(),
    });
    Ok(())
}

/// The face element's `texcoord` lists, u, v per corner, in face order.
pub(super) type CornerUvs = Vec<f64>;

/// Texture coordinates once everything is read: per-corner lists from the faces (a
/// value per vertex and distinct (u, v), so that corners which agree share it), else
/// the vertices' own, else none.
pub(super) fn texture_coordinates(mesh: &mut PolyMesh, corners: Option<CornerUvs>) {
    if let Some(corners) = corners {
        let mut key_to_value: std::collections::HashMap<(u32, u64, u64), u32> = Default::default();
        let mut values = Vec::new();
        let indices = mesh
            .face_vertices
            .iter()
            .zip(corners.chunks_exact(2))
            .map(|(&v, uv)| {
                let next = key_to_value.len() as u32;
                *key_to_value
                    .entry((v, uv[0].to_bits(), uv[1].to_bits()))
                    .or_insert_with(|| {
                        values.extend_from_slice(uv);
                        next
                    })
            })
            .collect();
        mesh.uvs = Some(crate::mesh::FaceVarying { values, indices });
    } else if let Some(uvs) = mesh.uvs.as_mut() {
        uvs.indices = mesh.face_vertices.clone();
    }
}

pub(super) fn read_faces(
    body: &mut Body,
    element: &Element,
    mesh: &mut PolyMesh,
) -> Result<Option<CornerUvs>> {
    let list = face_list(element).map(|(j, _)| j);
    let hole = find(element, "hole").map(|(j, _)| j);
    let texcoord = find(element, "texcoord").map(|(j, _)| j);
    let mut corners = texcoord.map(|_| CornerUvs::new());
    mesh.face_sizes = Vec::with_capacity(usize::try_from(element.count).unwrap_or(0));
    for i in 0..element.count {
        let err = record_error(element, i);
        for (j, p) in element.props.iter().enumerate() {
            match &p.kind {
                Kind::List(count, item) if Some(j) == list => {
                    read_face(body, *count, *item, mesh).map_err(&err)?;
                }
                Kind::List(count, item) if Some(j) == texcoord => {
                    let out = corners.as_mut().expect("texcoord is declared");
                    let n = body.list_len(*count).map_err(&err)?;
                    // No reservation from `n`: every value read consumes input.
                    for _ in 0..n {
                        out.push(body.value(*item).map_err(&err)?);
                    }
                }
                Kind::Scalar(ty) if Some(j) == hole => {
                    if body.value(*ty).map_err(&err)? != 0.0 {
                        mesh.tags.holes.push(i as u32);
                    }
                }
                kind => body.skip_property(kind).map_err(&err)?,
            }
        }
        if let Some(out) = corners.as_ref() {
            let expected = 2 * mesh.face_vertices.len();
            if out.len() != expected {
                let size = mesh.face_sizes.last().copied().unwrap_or(0);
                return Err(err(format!(
                    "texcoord lists {} numbers so far where its {size} corners and the faces \
                     before it need {expected} (u, v per corner)",
                    out.len()
                )));
            }
        }
    }
    Ok(corners)
}

/// The `crease` element: scalar `vertex1`, `vertex2` (vertex indices) and `sharpness`.
pub(super) fn read_creases(body: &mut Body, element: &Element, mesh: &mut PolyMesh) -> Result<()> {
    let slot = |name| find(element, name).map(|(j, _)| j);
    let slots = [slot("vertex1"), slot("vertex2"), slot("sharpness")];
    for i in 0..element.count {
        let err = record_error(element, i);
        let mut record = [0.0f64; 3];
        for (j, p) in element.props.iter().enumerate() {
            match (slots.iter().position(|&s| s == Some(j)), &p.kind) {
                (Some(k), Kind::Scalar(ty)) => record[k] = body.value(*ty).map_err(&err)?,
                (_, kind) => body.skip_property(kind).map_err(&err)?,
            }
        }
        let index = |x: f64| -> Result<u32> {
            if x >= 0.0 && x <= f64::from(u32::MAX) && x.fract() == 0.0 {
                Ok(x as u32)
            } else {
                Err(err(format!("vertex index {x} is not a valid index")))
            }
        };
        mesh.tags.creases.push(crate::mesh::Crease {
            vertices: [index(record[0])?, index(record[1])?],
            sharpness: record[2] as f32,
        });
    }
    Ok(())
}

pub(super) fn read_face(
    body: &mut Body,
    count: Scalar,
    item: Scalar,
    mesh: &mut PolyMesh,
) -> Msg<()> {
    let n = body.list_len(count)?;
    if n < 3 {
        return Err(format!("face has {n} vertices; a face needs at least 3"));
    }
    // No reservation from `n`: every index read consumes input, so growth is bounded.
    for _ in 0..n {
        let v = body.value(item)?;
        if v < 0.0 {
            return Err(format!("vertex index {v} is negative"));
        }
        if v > f64::from(u32::MAX) {
            return Err(format!("vertex index {v} does not fit in 32 bits"));
        }
        mesh.face_vertices.push(v as u32);
    }
    // A list count type is at most 32 bits wide, so `n` fits in u32.
    mesh.face_sizes.push(u32::try_from(n).unwrap_or(u32::MAX));
    Ok(())
}

/// Faces may precede vertices in a PLY file, so indices are checked once both are read.
pub(super) fn check_face_indices(mesh: &PolyMesh) -> Result<()> {
    let vertex_count = mesh.vertex_count();
    for (f, face) in mesh.faces().enumerate() {
        if let Some(&v) = face.iter().find(|&&v| v as usize >= vertex_count) {
            return Err(Error::invalid(
                format!("face {f}"),
                format!("vertex index {v} out of range (the file has {vertex_count} vertices)"),
            ));
        }
    }
    Ok(())
}
