//! The reader targets: OBJ, PLY and OFF bytes.

use crate::checks::{assert_round_trips, assert_well_formed};
use limitsurf::io::{read_mesh_bytes, MeshFormat};

/// OBJ bytes: read, and on success check the mesh and its round trips.
pub fn obj(data: &[u8]) {
    read_and_check(data, MeshFormat::Obj);
}

/// PLY bytes (any encoding): read, and on success check the mesh and its round trips.
pub fn ply(data: &[u8]) {
    read_and_check(data, MeshFormat::Ply);
}

/// OFF bytes: read, and on success check the mesh and its round trips.
pub fn off(data: &[u8]) {
    read_and_check(data, MeshFormat::Off);
}

fn read_and_check(data: &[u8], format: MeshFormat) {
    let Ok(mesh) = read_mesh_bytes(data, format) else {
        return;
    };
    assert_well_formed(&mesh, &format!("{format:?} reader"));
    assert_round_trips(&mesh);
    // Validation (with the manifold copy the commands fall back on) of whatever a
    // reader accepts must not panic either.
    if mesh.face_vertices.len() <= 1 << 16 {
        let _ = limitsurf::mesh::manifold_topology(&mesh);
    }
}
