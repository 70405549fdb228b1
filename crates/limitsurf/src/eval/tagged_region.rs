//! A template region of a level with infinitely sharp features: its sharp edges and
//! corners in canonical terms, as part of its key and as tags of its local mesh.
//!
//! Two regions share a template only if their sharp features sit on the same canonical
//! edges and vertices, and a region is self-similar only if one step reproduces them
//! there (an infinitely sharp edge's halves stay infinitely sharp; the edges inside
//! faces are smooth).

use crate::mesh::{Corner, Crease, PolyMesh, Region, Topology, INFINITELY_SHARP};
use crate::refine::internal::{is_sharp, LevelSharpness};

/// Per canonical face and side (from its first corner), 1 where the edge is sharp; then
/// per canonical vertex, 1 where the vertex is sharp.
pub(super) fn tag_key(region: &Region, t: &Topology, state: &LevelSharpness) -> Vec<u32> {
    let mut key = Vec::with_capacity(5 * region.faces.len() + region.vertices.len());
    for (&f, &rot) in region.faces.iter().zip(&region.face_rot) {
        let edges = t.face_edges(f as usize);
        for c in 0..4 {
            let e = edges[(rot as usize + c) % 4] as usize;
            key.push(u32::from(is_sharp(state.edges[e])));
        }
    }
    key.extend(
        region
            .vertices
            .iter()
            .map(|&v| u32::from(is_sharp(state.vertices[v as usize]))),
    );
    key
}

/// [`Region::local_mesh`] with the level's infinitely sharp edges (those inside the
/// level; its boundary stays the local mesh's boundary) and sharp vertices as tags.
pub(super) fn tagged_local_mesh(
    region: &Region,
    t: &Topology,
    state: &LevelSharpness,
) -> (PolyMesh, Vec<u32>) {
    let (mut mesh, canonical) = region.local_mesh();
    for (phi, (&f, &rot)) in region.faces.iter().zip(&region.face_rot).enumerate() {
        let edges = t.face_edges(f as usize);
        let corners = &mesh.face_vertices[4 * phi..4 * phi + 4];
        for c in 0..4 {
            let e = edges[(rot as usize + c) % 4] as usize;
            if is_sharp(state.edges[e]) && !t.is_boundary_edge(e) {
                mesh.tags.creases.push(Crease {
                    vertices: [corners[c], corners[(c + 1) % 4]],
                    sharpness: INFINITELY_SHARP,
                });
            }
        }
    }
    for (local, &c) in canonical.iter().enumerate() {
        let v = region.vertices[c as usize] as usize;
        if is_sharp(state.vertices[v]) {
            mesh.tags.corners.push(Corner {
                vertex: local as u32,
                sharpness: INFINITELY_SHARP,
            });
        }
    }
    (mesh, canonical)
}
