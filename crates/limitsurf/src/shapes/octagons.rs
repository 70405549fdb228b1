//! A torus on which every face touches a valence-8 vertex.
//!
//! Built from the truncated square tiling (octagons and squares, 4.8.8) on a `p × q`
//! periodic grid: put a vertex at the centre of every tile and replace every edge of the
//! tiling by the quad (edge end, centre of one tile, other edge end, centre of the other
//! tile). Octagon centres get valence 8, square centres valence 4, the tiling's own
//! vertices valence 3; every tiling edge borders an octagon, so every quad touches a
//! valence-8 vertex. Six quads per grid cell.

use crate::mesh::PolyMesh;
use std::f64::consts::PI;

/// Kinds of vertices per cell: octagon centre, square centre, and the four tiling
/// vertices (two on the x = i + ½ line, two on the y = j + ½ line).
const PER_CELL: u32 = 6;
const OCT: u32 = 0;
const SQ: u32 = 1;
const H_LO: u32 = 2;
const H_HI: u32 = 3;
const V_LO: u32 = 4;
const V_HI: u32 = 5;

/// The octagon torus with `p × q` cells (`6 p q` quads, `p q` valence-8 vertices).
pub fn octagon_torus(p: usize, q: usize) -> PolyMesh {
    let (p, q) = (p.max(3), q.max(3));
    let t = 0.5 * (PI / 8.0).tan();
    let id = |i: usize, j: usize, kind: u32| ((j % q) * p + i % p) as u32 * PER_CELL + kind;
    let mut planar = vec![[0.0f64; 2]; p * q * PER_CELL as usize];
    for j in 0..q {
        for i in 0..p {
            let (x, y) = (i as f64, j as f64);
            let at = |k: u32| id(i, j, k) as usize;
            planar[at(OCT)] = [x, y];
            planar[at(SQ)] = [x + 0.5, y + 0.5];
            planar[at(H_LO)] = [x + 0.5, y - t];
            planar[at(H_HI)] = [x + 0.5, y + t];
            planar[at(V_LO)] = [x - t, y + 0.5];
            planar[at(V_HI)] = [x + t, y + 0.5];
        }
    }
    let mut faces = Vec::with_capacity(6 * p * q);
    for j in 0..q {
        for i in 0..p {
            // Edges between octagons: across x = i + ½ and across y = j + ½.
            faces.push([
                id(i, j, H_LO),
                id(i + 1, j, OCT),
                id(i, j, H_HI),
                id(i, j, OCT),
            ]);
            faces.push([
                id(i, j, V_LO),
                id(i, j, OCT),
                id(i, j, V_HI),
                id(i, j + 1, OCT),
            ]);
            // The square's four edges, each against one octagon.
            let (s, a, b) = (id(i, j, SQ), id(i, j, H_HI), id(i + 1, j, V_LO));
            let (c, d) = (id(i, j + 1, H_LO), id(i, j, V_HI));
            faces.push([a, id(i + 1, j, OCT), b, s]);
            faces.push([b, id(i + 1, j + 1, OCT), c, s]);
            faces.push([c, id(i, j + 1, OCT), d, s]);
            faces.push([d, id(i, j, OCT), a, s]);
        }
    }
    let unwrapped = |f: &[u32; 4]| -> [[f64; 2]; 4] {
        let origin = planar[f[0] as usize];
        f.map(|v| {
            let [x, y] = planar[v as usize];
            [
                nearest(x, origin[0], p as f64),
                nearest(y, origin[1], q as f64),
            ]
        })
    };
    let oriented: Vec<Vec<u32>> = faces
        .iter()
        .map(|f| {
            if signed_area(&unwrapped(f)) < 0.0 {
                f.iter().rev().copied().collect()
            } else {
                f.to_vec()
            }
        })
        .collect();
    let positions: Vec<[f64; 3]> = planar
        .iter()
        .map(|&[x, y]| on_torus(x / p as f64, y / q as f64))
        .collect();
    PolyMesh::from_faces(&positions, &oriented)
}

/// The periodic copy of `x` closest to `origin`.
fn nearest(x: f64, origin: f64, period: f64) -> f64 {
    x - ((x - origin) / period).round() * period
}

fn signed_area(p: &[[f64; 2]; 4]) -> f64 {
    (0..4)
        .map(|k| {
            let (a, b) = (p[k], p[(k + 1) % 4]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum()
}

/// (s, t) in [0, 1)² onto a torus of radii 1 and 0.4, outward for counter-clockwise
/// faces in the (s, t) plane.
fn on_torus(s: f64, t: f64) -> [f64; 3] {
    let (a, b) = (2.0 * PI * s, 2.0 * PI * t);
    let r = 1.0 + 0.4 * b.cos();
    [r * a.cos(), r * a.sin(), 0.4 * b.sin()]
}
