//! Procedural test cages: every mesh the tests, benchmarks and demos use is generated
//! here, by our own code (no third-party models).
//!
//! All closed shapes are consistently oriented with outward normals (counter-clockwise
//! faces seen from outside); open shapes face +z.

mod by_name;
mod fan;
mod folds;
mod octagons;
mod rotations;
mod solids;
mod tagged;

pub use by_name::{named_shapes, shape};
pub use fan::{boundary_fan, fan, figure_one, pole};
pub use folds::{folded_cube, folded_grid};
pub use octagons::octagon_torus;
pub use rotations::{rotated_grid, rotated_torus};
pub use solids::{cube, grid, octahedron, prism, pyramid, tetrahedron, torus};
pub use tagged::{creased_cube, creased_torus, tagged_suite};

use crate::mesh::PolyMesh;

/// The asset suite: a named mesh for every configuration the tests must cover —
/// closed meshes of quads, triangles and n-gons, valences 3…64, open grids and fans whose
/// boundaries exercise both boundary rules.
pub fn asset_suite() -> Vec<(String, PolyMesh)> {
    let mut out = vec![
        ("cube".to_string(), cube()),
        ("tetrahedron".to_string(), tetrahedron()),
        ("octahedron".to_string(), octahedron()),
        ("torus-12x8".to_string(), torus(12, 8)),
        ("grid-4x3".to_string(), grid(4, 3)),
        ("prism-5".to_string(), prism(5)),
        ("prism-6".to_string(), prism(6)),
        ("pyramid-7".to_string(), pyramid(7)),
        ("fan-8".to_string(), fan(8, 3)),
        ("fan-3".to_string(), fan(3, 3)),
        ("figure-1".to_string(), figure_one(8, 4)),
        ("boundary-fan-1".to_string(), boundary_fan(1, 3)),
        ("boundary-fan-3".to_string(), boundary_fan(3, 3)),
        ("boundary-fan-5".to_string(), boundary_fan(5, 2)),
    ];
    for n in [3, 5, 6, 7, 8, 12] {
        out.push((format!("pole-{n}"), pole(n, 2)));
    }
    out.push(("pole-64".to_string(), pole(64, 1)));
    out.push(("octagon-torus-4x3".to_string(), octagon_torus(4, 3)));
    out
}
