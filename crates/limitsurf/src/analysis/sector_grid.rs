//! The regular grids of the sectors around an interior extraordinary vertex.
//!
//! Sector `s` spans the EV's edges `s` and `s + 1` (counter-clockwise, as in
//! [`crate::mesh::VertexRing`]); its grid point (i, j) lies i steps along spoke s and j
//! steps along spoke s + 1, so (0, 0) is the EV, (1, 0) = e_s, (1, 1) = f_s and
//! (0, j) of sector s is (j, 0) of sector s + 1. The grid is found by walking the
//! topology (straight on through valence-4 vertices, across quads to their opposite
//! corner), so it works on any level of any mesh whose EV is surrounded by enough
//! regular quads.

use crate::mesh::Topology;

/// The (size + 1)² grid points of every sector around `ev`: `grids[s][i * (size + 1) + j]`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SectorGrids {
    size: usize,
    grids: Vec<Vec<u32>>,
}

impl SectorGrids {
    /// Walk the grids of points (i, j), 0 ≤ i, j ≤ `size`, around `ev`. `None` when the
    /// EV is on the boundary, a face nearby is not a quad or a grid point other than the
    /// EV is not an interior valence-4 vertex where the walk must pass through it.
    pub(crate) fn walk(t: &Topology, ev: u32, size: usize) -> Option<Self> {
        let ring = t.ring(ev as usize);
        let n = ring.valence();
        if ring.boundary || n < 3 || ring.face_count() != n {
            return None;
        }
        let side = size + 1;
        let mut grids = Vec::with_capacity(n);
        for s in 0..n {
            let mut g = vec![u32::MAX; side * side];
            g[0] = ev;
            g[side] = t.other_end(ring.edges[s] as usize, ev);
            g[1] = t.other_end(ring.edges[(s + 1) % n] as usize, ev);
            for k in 1..size {
                g[(k + 1) * side] = straight(t, g[(k - 1) * side], g[k * side])?;
                g[k + 1] = straight(t, g[k - 1], g[k])?;
            }
            for i in 0..size {
                for j in 0..size {
                    let at = |i: usize, j: usize| g[i * side + j];
                    g[(i + 1) * side + j + 1] = complete(t, at(i, j), at(i + 1, j), at(i, j + 1))?;
                }
            }
            grids.push(g);
        }
        Some(SectorGrids { size, grids })
    }

    /// Number of sectors (the valence).
    pub(crate) fn sectors(&self) -> usize {
        self.grids.len()
    }

    /// Point (i, j) of sector `s`, for −1 ≤ i, j ≤ size with at most one of them −1 and
    /// the other at least 1: (i, −1) of sector s is (1, i) of sector s − 1, and (−1, j)
    /// is (j, 1) of sector s + 1.
    pub(crate) fn point(&self, s: usize, i: i32, j: i32) -> u32 {
        let n = self.grids.len();
        let side = self.size + 1;
        let (s, i, j) = match (i, j) {
            (i, -1) => ((s + n - 1) % n, 1, i as usize),
            (-1, j) => ((s + 1) % n, j as usize, 1),
            (i, j) => (s, i as usize, j as usize),
        };
        self.grids[s][i * side + j]
    }
}

/// The vertex after `b` on the line from `a` through `b` (b interior, valence 4).
fn straight(t: &Topology, a: u32, b: u32) -> Option<u32> {
    let ring = t.ring(b as usize);
    if ring.boundary || ring.valence() != 4 {
        return None;
    }
    let k = ring
        .edges
        .iter()
        .position(|&e| t.other_end(e as usize, b) == a)?;
    Some(t.other_end(ring.edges[(k + 2) % 4] as usize, b))
}

/// The fourth corner of the quad with corners `a`, its neighbours `b` and `c`.
fn complete(t: &Topology, a: u32, b: u32, c: u32) -> Option<u32> {
    let ring = t.ring(a as usize);
    ring.faces
        .iter()
        .zip(ring.corners)
        .find_map(|(&f, &corner)| {
            let face = t.face(f as usize);
            (face.len() == 4 && face.contains(&b) && face.contains(&c))
                .then(|| face[(corner as usize + 2) % 4])
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    #[test]
    fn fan_grids_follow_the_fan_layout() {
        // fan(n, m) lies in the plane z = paraboloid over a planar grid whose sector s
        // point (a, b) is a d_s + b d_{s+1} scaled by 1/m: check positions.
        for n in [3, 5, 8] {
            let mesh = shapes::fan(n, 3);
            let t = Topology::new(&mesh).unwrap();
            let g = SectorGrids::walk(&t, 0, 3).unwrap();
            assert_eq!(g.sectors(), n);
            for s in 0..n {
                let d = |k: usize| {
                    let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
                    [a.cos(), a.sin()]
                };
                for i in 0..=3 {
                    for j in 0..=3 {
                        let p = mesh.position(g.point(s, i, j) as usize);
                        let (a, b) = (i as f64 / 3.0, j as f64 / 3.0);
                        let x = a * d(s)[0] + b * d(s + 1)[0];
                        let y = a * d(s)[1] + b * d(s + 1)[1];
                        assert!((p[0] - x).abs() < 1e-12 && (p[1] - y).abs() < 1e-12);
                    }
                }
                assert_eq!(g.point(s, 2, -1), g.point((s + n - 1) % n, 1, 2));
                assert_eq!(g.point(s, -1, 2), g.point((s + 1) % n, 2, 1));
            }
            // The boundary stops the walk.
            assert!(SectorGrids::walk(&t, 0, 4).is_none());
        }
    }
}
