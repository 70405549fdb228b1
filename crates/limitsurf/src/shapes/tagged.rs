//! Cages with sharp features, for the pictures and the command line's `shape`.

use super::{cube, torus};
use crate::mesh::{Corner, Crease, PolyMesh, SubdivisionTags};

/// The cube of [`cube`] with its top face's loop infinitely sharp, the vertical edge
/// from vertex 1 to 5 semi-sharp (2.5), and its bottom corner 2 infinitely sharp: an
/// infinitely sharp crease with corners where it meets the smooth sides, a crease that
/// softens along the way, and a spike.
pub fn creased_cube() -> PolyMesh {
    let mut mesh = cube();
    let top = [4u32, 5, 7, 6];
    let mut creases: Vec<Crease> = (0..4)
        .map(|i| Crease {
            vertices: [top[i], top[(i + 1) % 4]],
            sharpness: 10.0,
        })
        .collect();
    creases.push(Crease {
        vertices: [1, 5],
        sharpness: 2.5,
    });
    mesh.tags = SubdivisionTags {
        creases,
        corners: vec![Corner {
            vertex: 2,
            sharpness: 10.0,
        }],
        ..Default::default()
    };
    mesh
}

/// The torus of [`torus`] (`major` × `minor` quads) with a crease loop around the tube
/// at every 20th ring of faces, infinitely sharp and of sharpness 2.5 by turns: a
/// production-sized tagged cage for timings.
pub fn creased_torus(major: usize, minor: usize) -> PolyMesh {
    let (major, minor) = (major.max(3), minor.max(3));
    let mut mesh = torus(major, minor);
    let idx = |i: usize, j: usize| ((i % major) * minor + j % minor) as u32;
    for (k, i) in (0..major).step_by(20).enumerate() {
        let sharpness = if k % 2 == 0 { 10.0 } else { 2.5 };
        for j in 0..minor {
            mesh.tags.creases.push(Crease {
                vertices: [idx(i, j), idx(i, j + 1)],
                sharpness,
            });
        }
    }
    mesh
}

/// The named cages with tags (apart from [`super::asset_suite`], whose meshes are
/// untagged).
pub fn tagged_suite() -> Vec<(String, PolyMesh)> {
    vec![("creased-cube".to_string(), creased_cube())]
}
