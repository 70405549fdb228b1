//! A polygon mesh as one glTF triangle primitive: polygons fanned into triangles, and
//! vertices split where the texture coordinates do.

use super::attributes::{cross, rounded, sub, texcoords, unit_normals, VERTEX};
use super::document::{Attribute, Primitive, MAX_VERTICES};
use crate::mesh::PolyMesh;
use crate::{Error, Result};
use std::collections::HashMap;

/// How many corners [`fan_corner`] tries as the fan's apex: enough for every polygon a
/// cage has, and a bound on the work for an n-gon of thousands of corners.
const APICES_TRIED: usize = 16;

/// The primitive of `mesh`: its positions, its normals when it has one per vertex, its
/// texture coordinates when it has them, and its polygons as triangle fans.
pub(super) fn primitive(mesh: &PolyMesh) -> Result<Primitive> {
    check_faces(mesh)?;
    let corners = corner_vertices(mesh)?;
    let mut indices = Vec::new();
    let mut start = 0;
    for &size in &mesh.face_sizes {
        let face = &mesh.face_vertices[start..start + size as usize];
        let apex = fan_corner(mesh, face);
        for i in 1..face.len() - 1 {
            for k in [0, i, i + 1] {
                indices.push(corners.of_corner[start + (apex + k) % face.len()]);
            }
        }
        start += size as usize;
    }
    let source = &corners.source;
    // Rounded in the mesh's own order, so that an error names the mesh's vertex (or
    // texture value), then picked for each glTF vertex.
    let all = rounded("POSITION", VERTEX, 3, mesh.positions.iter().copied())?;
    let mut attributes = vec![pick(all, source)];
    if let Some(normals) = super::super::usable_normals(mesh) {
        let picked = |values: &[f64]| -> Vec<f64> {
            let at = |v: u32| &values[3 * v as usize..3 * v as usize + 3];
            source.iter().flat_map(|&v| at(v)).copied().collect()
        };
        let positions = picked(&mesh.positions);
        attributes.push(unit_normals(&picked(normals), &positions, &indices)?);
    }
    if let (Some(uvs), Some(values)) = (&mesh.uvs, &corners.value) {
        let all = texcoords(
            "texture value",
            uvs.values.chunks_exact(2).map(|c| [c[0], c[1]]),
        )?;
        attributes.push(pick(all, values));
    }
    Ok(Primitive {
        vertex_count: source.len(),
        attributes,
        indices,
        extras: serde_json::Value::Null,
    })
}

/// The values of `attribute` (one item per mesh vertex or texture value) for each glTF
/// vertex, `items` naming the item each one takes.
fn pick(attribute: Attribute, items: &[u32]) -> Attribute {
    let w = attribute.width;
    let values = items
        .iter()
        .flat_map(|&i| &attribute.values[w * i as usize..w * i as usize + w])
        .copied()
        .collect();
    Attribute {
        values,
        ..attribute
    }
}

/// Face sizes that add up to the corner list, at least three corners per face, and
/// vertex indices in range: what the fans below index without checking.
fn check_faces(mesh: &PolyMesh) -> Result<()> {
    let corners: u64 = mesh.face_sizes.iter().map(|&n| u64::from(n)).sum();
    if corners != mesh.face_vertices.len() as u64 {
        return Err(Error::invalid(
            "mesh",
            format!(
                "face sizes add up to {corners} corners but {} are listed",
                mesh.face_vertices.len()
            ),
        ));
    }
    if let Some(f) = mesh.face_sizes.iter().position(|&n| n < 3) {
        return Err(Error::invalid(
            format!("face {f}"),
            format!(
                "has {} corners; glTF triangles need at least 3",
                mesh.face_sizes[f]
            ),
        ));
    }
    let n = mesh.vertex_count();
    if let Some(c) = mesh.face_vertices.iter().position(|&v| v as usize >= n) {
        return Err(Error::invalid(
            format!("face corner {c}"),
            format!(
                "names vertex {} but the mesh has {n}",
                mesh.face_vertices[c]
            ),
        ));
    }
    Ok(())
}

/// The glTF vertices: which mesh vertex (and which texture value) each one is, and the
/// glTF vertex of each face corner.
struct Corners {
    source: Vec<u32>,
    value: Option<Vec<u32>>,
    of_corner: Vec<u32>,
}

/// Without texture coordinates, the mesh's own vertices, in its order. With them, one
/// vertex per distinct (vertex, value) pair in the order of the corners that first use
/// it: a vertex on a seam is split into one per side, and a vertex no face uses is
/// left out.
fn corner_vertices(mesh: &PolyMesh) -> Result<Corners> {
    let Some(uvs) = &mesh.uvs else {
        if mesh.vertex_count() > MAX_VERTICES {
            return Err(too_many(mesh.vertex_count()));
        }
        return Ok(Corners {
            source: (0..mesh.vertex_count() as u32).collect(),
            value: None,
            of_corner: mesh.face_vertices.clone(),
        });
    };
    if uvs.indices.len() != mesh.face_vertices.len() || uvs.values.len() % 2 != 0 {
        return Err(Error::invalid(
            "texture coordinates",
            format!(
                "{} indices and {} numbers for {} face corners; want one index per corner \
                 and two numbers per value",
                uvs.indices.len(),
                uvs.values.len(),
                mesh.face_vertices.len()
            ),
        ));
    }
    let mut first_use: HashMap<(u32, u32), u32> = HashMap::new();
    let (mut source, mut value) = (Vec::new(), Vec::new());
    let mut of_corner = Vec::with_capacity(mesh.face_vertices.len());
    for (c, (&v, &t)) in mesh.face_vertices.iter().zip(&uvs.indices).enumerate() {
        if t as usize >= uvs.value_count() {
            return Err(Error::invalid(
                format!("face corner {c}"),
                format!(
                    "names texture coordinate {t} but there are {}",
                    uvs.value_count()
                ),
            ));
        }
        let next = source.len();
        let id = *first_use.entry((v, t)).or_insert_with(|| {
            source.push(v);
            value.push(t);
            next as u32
        });
        if source.len() > MAX_VERTICES {
            return Err(too_many(source.len()));
        }
        of_corner.push(id);
    }
    Ok(Corners {
        source,
        value: Some(value),
        of_corner,
    })
}

pub(super) fn too_many(count: usize) -> Error {
    Error::invalid(
        "mesh",
        format!("{count} vertices; glTF indices are 32-bit, so at most {MAX_VERTICES} vertices"),
    )
}

/// The corner to fan `face` from: corner 0, as most exporters do, unless that fan has
/// a triangle facing against the polygon (a non-convex polygon whose reflex corner is
/// not corner 0); then the first of the first [`APICES_TRIED`] corners whose fan has
/// none. A polygon without a valid fan among those (or without a direction: all its
/// corners on a line) is fanned from corner 0.
fn fan_corner(mesh: &PolyMesh, face: &[u32]) -> usize {
    let n = face.len();
    if n == 3 {
        return 0;
    }
    let p = |k: usize| mesh.position(face[k % n] as usize);
    // Newell's normal: the polygon's area vector, for planar and non-planar faces alike.
    let mut normal = [0.0; 3];
    for k in 0..n {
        let (a, b) = (p(k), p(k + 1));
        normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
        normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
        normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    let faces_along = |apex: usize| {
        (1..n - 1).all(|i| {
            let t = cross(sub(p(apex + i), p(apex)), sub(p(apex + i + 1), p(apex)));
            t[0] * normal[0] + t[1] * normal[1] + t[2] * normal[2] > 0.0
        })
    };
    (0..n.min(APICES_TRIED))
        .find(|&k| faces_along(k))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quad in the plane z = 0.
    fn quad(corners: [[f64; 2]; 4]) -> PolyMesh {
        let positions = corners.map(|[x, y]| [x, y, 0.0]);
        PolyMesh::from_faces(&positions, &[vec![0, 1, 2, 3]])
    }

    #[test]
    fn a_dart_is_fanned_from_its_reflex_corner() {
        // Corner 1 is reflex: a fan from corner 0 would fold over it.
        let dart = quad([[0.0, 0.0], [1.0, 0.3], [2.0, 0.0], [1.0, 1.0]]);
        assert_eq!(fan_corner(&dart, &dart.face_vertices), 1);
        let p = primitive(&dart).unwrap();
        assert_eq!(p.indices, vec![1, 2, 3, 1, 3, 0]);
        let square = quad([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        assert_eq!(fan_corner(&square, &square.face_vertices), 0);
    }

    #[test]
    fn broken_faces_are_errors_not_panics() {
        let p = [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let cases = [
            (PolyMesh::from_faces(&p, &[vec![0, 1, 3]]), "vertex 3"),
            (PolyMesh::from_faces(&p, &[vec![0, 1]]), "2 corners"),
        ];
        for (mesh, want) in cases {
            let msg = primitive(&mesh).err().map(|e| e.to_string());
            assert!(msg.clone().unwrap_or_default().contains(want), "{msg:?}");
        }
        let mut short = PolyMesh::from_faces(&p, &[vec![0, 1, 2]]);
        short.face_sizes = vec![4];
        assert!(primitive(&short).is_err());
        let mut uvs = PolyMesh::from_faces(&p, &[vec![0, 1, 2]]);
        uvs.uvs = Some(crate::mesh::FaceVarying {
            values: vec![0.0, 0.0],
            indices: vec![0, 0, 1],
        });
        let msg = primitive(&uvs).err().map(|e| e.to_string());
        assert!(msg.unwrap_or_default().contains("texture coordinate 1"));
    }
}
