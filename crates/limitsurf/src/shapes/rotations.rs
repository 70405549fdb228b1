//! Tori with rotated edges: clusters of close extraordinary vertices on a regular cage,
//! the configuration that needs several isolation levels.

use super::torus;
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
    let base = torus(n, n);
    let mut faces: Vec<Vec<u32>> = base.faces().map(<[u32]>::to_vec).collect();
    let vertex = |i: usize, j: usize| ((i % n) * n + j % n) as u32;
    for i in (0..n).step_by(spacing) {
        for j in (0..n).step_by(spacing) {
            let h = [
                vertex(i, j),
                vertex(i + 1, j),
                vertex(i + 2, j),
                vertex(i + 2, j + 1),
                vertex(i + 1, j + 1),
                vertex(i, j + 1),
            ];
            // The torus numbers face (i, j) as i · n + j, corners as above.
            let (fa, fb) = (i * n + j, ((i + 1) % n) * n + j);
            debug_assert_eq!(faces[fa], [h[0], h[1], h[4], h[5]]);
            debug_assert_eq!(faces[fb], [h[1], h[2], h[3], h[4]]);
            faces[fa] = vec![h[0], h[1], h[2], h[5]];
            faces[fb] = vec![h[2], h[3], h[4], h[5]];
        }
    }
    let positions: Vec<[f64; 3]> = (0..base.vertex_count()).map(|v| base.position(v)).collect();
    PolyMesh::from_faces(&positions, &faces)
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
}
