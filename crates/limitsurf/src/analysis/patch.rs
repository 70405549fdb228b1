//! Regular bicubic B-spline patches of a quad mesh: gathering the 4 × 4 control grid of
//! a quad whose corners are all regular, and evaluating the patch with derivatives.

use crate::mesh::Topology;

/// The 16 control points of the patch of face `f`, row-major with `grid[j][i]` at
/// (u, v) = (i − 1, j − 1) in units of the face; face corner 0 at (1, 1), corner 1 at
/// (2, 1), corner 3 at (1, 2). `None` unless every corner of `f` is an interior
/// valence-4 vertex surrounded by quads.
pub fn control_grid(t: &Topology, f: usize) -> Option<[[u32; 4]; 4]> {
    let face = t.face(f);
    if face.len() != 4 {
        return None;
    }
    // Grid position and local axes (towards the next corner, towards the previous one).
    type Frame = ((i32, i32), (i32, i32), (i32, i32));
    const FRAMES: [Frame; 4] = [
        ((1, 1), (1, 0), (0, 1)),
        ((2, 1), (0, 1), (-1, 0)),
        ((2, 2), (-1, 0), (0, -1)),
        ((1, 2), (0, -1), (1, 0)),
    ];
    let mut grid = [[u32::MAX; 4]; 4];
    for (k, &(g, a, b)) in FRAMES.iter().enumerate() {
        let v = face[k];
        let ring = t.ring(v as usize);
        if ring.boundary || ring.valence() != 4 {
            return None;
        }
        let j = ring.faces.iter().position(|&x| x as usize == f)?;
        let at = |d: (i32, i32)| ((g.0 + d.0) as usize, (g.1 + d.1) as usize);
        let far_end = |m: usize| t.other_end(ring.edges[(j + m) % 4] as usize, v);
        let far_corner = |m: usize| {
            let q = t.face(ring.faces[(j + m) % 4] as usize);
            (q.len() == 4).then(|| q[(ring.corners[(j + m) % 4] as usize + 2) % 4])
        };
        let set = |grid: &mut [[u32; 4]; 4], (i, jj): (usize, usize), p: u32| grid[jj][i] = p;
        set(&mut grid, at((0, 0)), v);
        set(&mut grid, at(a), far_end(0));
        set(&mut grid, at(b), far_end(1));
        set(&mut grid, at((-a.0, -a.1)), far_end(2));
        set(&mut grid, at((-b.0, -b.1)), far_end(3));
        set(&mut grid, at((b.0 - a.0, b.1 - a.1)), far_corner(1)?);
        set(&mut grid, at((-a.0 - b.0, -a.1 - b.1)), far_corner(2)?);
        set(&mut grid, at((a.0 - b.0, a.1 - b.1)), far_corner(3)?);
    }
    grid.iter()
        .flatten()
        .all(|&p| p != u32::MAX)
        .then_some(grid)
}

/// Uniform cubic B-spline basis at `t` and its first two derivatives.
pub(crate) fn basis(t: f64) -> [[f64; 4]; 3] {
    let s = 1.0 - t;
    [
        [
            s * s * s / 6.0,
            (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0,
            (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0,
            t * t * t / 6.0,
        ],
        [
            -s * s / 2.0,
            (3.0 * t * t - 4.0 * t) / 2.0,
            (-3.0 * t * t + 2.0 * t + 1.0) / 2.0,
            t * t / 2.0,
        ],
        [s, 3.0 * t - 2.0, -3.0 * t + 1.0, t],
    ]
}

/// Value and derivatives of a scalar bicubic patch at (u, v):
/// `[f, f_u, f_v, f_uu, f_uv, f_vv]`.
pub fn evaluate(values: &[[f64; 4]; 4], u: f64, v: f64) -> [f64; 6] {
    let (bu, bv) = (basis(u), basis(v));
    let mut out = [0.0; 6];
    let orders = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];
    for (k, &(du, dv)) in orders.iter().enumerate() {
        let mut acc = 0.0;
        for (j, row) in values.iter().enumerate() {
            for (i, &x) in row.iter().enumerate() {
                acc += bu[du][i] * bv[dv][j] * x;
            }
        }
        out[k] = acc;
    }
    out
}
