//! Checks on a [`PolyMesh`] that need no adjacency: sizes, indices, coordinates, repeated
//! and duplicate faces. Manifoldness and orientation are checked while the adjacency is
//! built (`topology.rs`), where the information is at hand.

use super::PolyMesh;
use crate::{Error, Result};
use std::collections::HashMap;

/// Check array lengths, face sizes, indices, repeated corners and coordinates.
pub(super) fn check_arrays(mesh: &PolyMesh) -> Result<()> {
    if mesh.positions.len() % 3 != 0 {
        return Err(Error::invalid(
            "",
            format!(
                "positions hold {} values, not a multiple of 3",
                mesh.positions.len()
            ),
        ));
    }
    if mesh.face_sizes.is_empty() || mesh.vertex_count() == 0 {
        return Err(Error::invalid(
            "",
            format!(
                "the mesh is empty ({} vertices, {} faces); it needs at least one face",
                mesh.vertex_count(),
                mesh.face_count()
            ),
        ));
    }
    let corners: u64 = mesh.face_sizes.iter().map(|&n| n as u64).sum();
    if corners != mesh.face_vertices.len() as u64 {
        return Err(Error::invalid(
            "",
            format!(
                "face sizes add up to {corners} corners but {} face vertex indices are given",
                mesh.face_vertices.len()
            ),
        ));
    }
    if corners >= u32::MAX as u64 / 4 {
        return Err(Error::Unsupported(format!(
            "{corners} face corners; limitsurf supports fewer than {}",
            u32::MAX / 4
        )));
    }
    check_coordinates(mesh)?;
    for (f, face) in mesh.faces().enumerate() {
        check_face(f, face, mesh.vertex_count())?;
    }
    Ok(())
}

fn check_coordinates(mesh: &PolyMesh) -> Result<()> {
    for (v, p) in mesh.positions.chunks_exact(3).enumerate() {
        if let Some(c) = p.iter().find(|c| !c.is_finite()) {
            return Err(Error::invalid(
                format!("vertex {v}"),
                format!(
                    "coordinate {c} is not finite (position {} {} {})",
                    p[0], p[1], p[2]
                ),
            ));
        }
    }
    Ok(())
}

fn check_face(f: usize, face: &[u32], vertex_count: usize) -> Result<()> {
    if face.len() < 3 {
        return Err(Error::invalid(
            format!("face {f}"),
            format!("has {} vertices; a face needs at least 3", face.len()),
        ));
    }
    for (i, &v) in face.iter().enumerate() {
        if v as usize >= vertex_count {
            return Err(Error::invalid(
                format!("face {f}"),
                format!(
                    "corner {i} refers to vertex {v}, but the mesh has {vertex_count} vertices"
                ),
            ));
        }
        if face[..i].contains(&v) {
            return Err(Error::invalid(
                format!("face {f}"),
                format!("vertex {v} appears twice in the face (a degenerate face)"),
            ));
        }
    }
    Ok(())
}

/// Refuse two faces over the same set of vertices, unless they are one face and its
/// reverse (two faces back to back, which OpenSubdiv accepts: every edge then has two
/// faces of opposite orientation, and the pair is a closed manifold).
pub(super) fn check_duplicate_faces(mesh: &PolyMesh) -> Result<()> {
    let mut seen: HashMap<Vec<u32>, (usize, Vec<u32>, bool)> =
        HashMap::with_capacity(mesh.face_count());
    for (f, face) in mesh.faces().enumerate() {
        let mut key = face.to_vec();
        key.sort_unstable();
        match seen.get_mut(&key) {
            None => {
                seen.insert(key, (f, face.to_vec(), false));
            }
            Some((g, first, paired)) => {
                if *paired || !reversed(first, face) {
                    return Err(Error::invalid(
                        format!("face {f}"),
                        format!("duplicates face {g} (same vertices {face:?})"),
                    ));
                }
                *paired = true;
            }
        }
    }
    Ok(())
}

/// True when `b` runs through the same cycle as `a` the other way round.
fn reversed(a: &[u32], b: &[u32]) -> bool {
    let n = a.len();
    if n != b.len() {
        return false;
    }
    let Some(start) = b.iter().position(|&v| v == a[0]) else {
        return false;
    };
    (0..n).all(|i| a[i] == b[(start + n - i) % n])
}
