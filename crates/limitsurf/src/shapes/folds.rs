//! Cages with folds: interior vertices of valence 2, whose two faces share both of the
//! vertex's edges (OpenSubdiv accepts them; the limit surface creases there).

use crate::mesh::PolyMesh;

/// An open 3 × 3 grid whose centre quad (a, b, c, d) is split through a new vertex m
/// below its centre into (a, b, c, m) and (a, m, c, d): m is an interior valence-2
/// vertex, and a and c become valence 5.
pub fn folded_grid() -> PolyMesh {
    let mut p: Vec<[f64; 3]> = Vec::new();
    for j in 0..4 {
        for i in 0..4 {
            p.push([i as f64, j as f64, 0.05 * (i * j) as f64]);
        }
    }
    let m = p.len() as u32;
    p.push([1.5, 1.5, -0.5]);
    let idx = |i: u32, j: u32| j * 4 + i;
    let mut faces = Vec::new();
    for j in 0..3 {
        for i in 0..3 {
            if (i, j) != (1, 1) {
                faces.push(vec![
                    idx(i, j),
                    idx(i + 1, j),
                    idx(i + 1, j + 1),
                    idx(i, j + 1),
                ]);
            }
        }
    }
    let (a, b, c, d) = (idx(1, 1), idx(2, 1), idx(2, 2), idx(1, 2));
    faces.push(vec![a, b, c, m]);
    faces.push(vec![a, m, c, d]);
    PolyMesh::from_faces(&p, &faces)
}

/// The cube of [`super::cube`] with its top face split the same way, through a vertex
/// just above the face's centre: a closed cage with one interior valence-2 vertex.
pub fn folded_cube() -> PolyMesh {
    let mut mesh = super::cube();
    let m = mesh.vertex_count() as u32;
    mesh.positions.extend_from_slice(&[0.0, 0.0, 1.3]);
    // The top face is [4, 5, 7, 6]: split along its diagonal 4–7 through m.
    let faces: Vec<Vec<u32>> = mesh
        .faces()
        .flat_map(|f| {
            if f == [4, 5, 7, 6] {
                vec![vec![4, 5, 7, m], vec![4, m, 7, 6]]
            } else {
                vec![f.to_vec()]
            }
        })
        .collect();
    let positions: Vec<[f64; 3]> = mesh
        .positions
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    PolyMesh::from_faces(&positions, &faces)
}
