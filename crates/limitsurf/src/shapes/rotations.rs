//! Tori and grids with rotated edges: clusters of close extraordinary vertices on a regular cage,
//! the configuration that needs several isolation levels.

use super::{grid, torus};
use crate::mesh::PolyMesh;

/// `torus(n, n)` with the shared edge of quads (i, j) and (i + 1, j) rotated for every
/// i, j that are multiples of `spacing`: each rotation makes four EVs within one edge of
/// each other (valences 3, 3, 5, 5). `n` must be a multiple of `spacing` and at least
/// 3; `spacing` at least 3, so that rotations do not share faces.
///
/// Quads (i, j) and (i + 1, j) are [h0 h1 h4 h5] and [h1 h2 h3 h4] for the hexagon
/// h = (i, j), (i + 1, j), (i + 2, j), (i + 2, j + 1), (i + 1, j + 1), (i, j + 1) of
/// torus vertices; rotated, they become [h0 h1 h2 h5] and [h2 h3 h4 h5].
pub fn rotated_torus(n: usize, spacing: usize) -> PolyMesh {
    assert!(
        n >= 3 && spacing >= 3 && n % spacing == 0,
        "rotated_torus({n}, {spacing})"
    );
    let mut mesh = torus(n, n);
    let vertex = |i: usize, j: usize| ((i % n) * n + j % n) as u32;
    // The torus numbers face (i, j) as i · n + j.
    let face = |i: usize, j: usize| (i % n) * n + j;
    for i in (0..n).step_by(spacing) {
        for j in (0..n).step_by(spacing) {
            rotate(&mut mesh, vertex, face, i, j);
        }
    }
    mesh
}

/// `grid(n, n)` with the shared edge of quads (i, j) and (i + 1, j) rotated at each
/// (i, j) of `at` (i + 2 ≤ n, j < n; rotations must not share faces): close EVs
/// anywhere, on the border included.
pub fn rotated_grid(n: usize, at: &[(usize, usize)]) -> PolyMesh {
    let mut mesh = grid(n, n);
    let vertex = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let face = |i: usize, j: usize| j * n + i;
    for &(i, j) in at {
        assert!(
            i + 2 <= n && j < n,
            "rotated_grid({n}): rotation at ({i}, {j})"
        );
        rotate(&mut mesh, vertex, face, i, j);
    }
    mesh
}

/// Rotate the edge shared by quads (i, j) and (i + 1, j), given the lattice's vertex
/// and face numbering.
fn rotate(
    mesh: &mut PolyMesh,
    vertex: impl Fn(usize, usize) -> u32,
    face: impl Fn(usize, usize) -> usize,
    i: usize,
    j: usize,
) {
    let h = [
        vertex(i, j),
        vertex(i + 1, j),
        vertex(i + 2, j),
        vertex(i + 2, j + 1),
        vertex(i + 1, j + 1),
        vertex(i, j + 1),
    ];
    let (fa, fb) = (face(i, j), face(i + 1, j));
    debug_assert_eq!(
        mesh.face_vertices[4 * fa..4 * fa + 4],
        [h[0], h[1], h[4], h[5]]
    );
    debug_assert_eq!(
        mesh.face_vertices[4 * fb..4 * fb + 4],
        [h[1], h[2], h[3], h[4]]
    );
    mesh.face_vertices[4 * fa..4 * fa + 4].copy_from_slice(&[h[0], h[1], h[2], h[5]]);
    mesh.face_vertices[4 * fb..4 * fb + 4].copy_from_slice(&[h[2], h[3], h[4], h[5]]);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Topology;

    #[test]
    fn four_evs_per_rotation_on_a_closed_quad_cage() {
        let mesh = rotated_torus(40, 20);
        let t = Topology::new(&mesh).unwrap();
        assert!(t.is_closed() && t.is_all_quads());
        let mut valences: Vec<usize> = (0..t.vertex_count())
            .map(|v| t.valence(v))
            .filter(|&n| n != 4)
            .collect();
        valences.sort_unstable();
        assert_eq!(valences, [vec![3; 8], vec![5; 8]].concat());
    }

    #[test]
    fn rotated_grids_stay_valid() {
        let mesh = rotated_grid(8, &[(0, 0), (3, 4), (6, 7)]);
        let t = Topology::new(&mesh).unwrap();
        assert!(t.is_all_quads() && !t.is_closed());
        let interior_evs = (0..t.vertex_count())
            .filter(|&v| !t.is_boundary_vertex(v) && t.valence(v) != 4)
            .count();
        assert!(interior_evs >= 4, "{interior_evs}");
    }
}
