//! Cages with sharp features, for the pictures and the command line's `shape`.

use super::cube;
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

/// The named cages with tags (apart from [`super::asset_suite`], whose meshes are
/// untagged).
pub fn tagged_suite() -> Vec<(String, PolyMesh)> {
    vec![("creased-cube".to_string(), creased_cube())]
}
