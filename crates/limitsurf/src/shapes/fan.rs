//! Fans of quad sectors around one extraordinary vertex, open or closed.
//!
//! Sector `s` is an `m × m` grid of quads spanned by the spoke directions `d_s` and
//! `d_{s+1}`; neighbouring sectors share their spokes, so every vertex but the centre has
//! valence 4 inside the fan.

use crate::mesh::PolyMesh;
use std::collections::HashMap;
use std::f64::consts::PI;

/// Grid points of the sectors, numbered once: the centre, then the points of each
/// sector not on its first spoke (they belong to the previous sector), keyed by
/// (sector, a, b).
struct FanGrid {
    index: HashMap<(usize, usize, usize), u32>,
    planar: Vec<[f64; 2]>,
    ring: Vec<usize>,
}

fn fan_grid(sectors: usize, m: usize, angle: f64, closed: bool) -> FanGrid {
    let dir = |s: usize| {
        let a = angle * s as f64 / sectors as f64;
        [a.cos(), a.sin()]
    };
    let mut g = FanGrid {
        index: HashMap::new(),
        planar: vec![[0.0, 0.0]],
        ring: vec![0],
    };
    for s in 0..sectors {
        let (d0, d1) = (dir(s), dir(s + 1));
        for a in 0..=m {
            for b in 0..=m {
                let key = canonical(s, a, b, sectors, closed);
                if a + b == 0 || g.index.contains_key(&key) {
                    continue;
                }
                g.index.insert(key, g.planar.len() as u32);
                let (fa, fb) = (a as f64 / m as f64, b as f64 / m as f64);
                g.planar
                    .push([fa * d0[0] + fb * d1[0], fa * d0[1] + fb * d1[1]]);
                g.ring.push(a.max(b));
            }
        }
    }
    g
}

/// Point (a, b) of sector s; a point on the second spoke (a = 0) is point (b, 0) of
/// the next sector, and the centre is shared by all.
fn canonical(s: usize, a: usize, b: usize, sectors: usize, closed: bool) -> (usize, usize, usize) {
    if a == 0 && b == 0 {
        return (0, 0, 0);
    }
    if a == 0 && (closed || s + 1 < sectors) {
        return ((s + 1) % sectors, b, 0);
    }
    (s, a, b)
}

fn lookup(g: &FanGrid, s: usize, a: usize, b: usize, sectors: usize, closed: bool) -> u32 {
    if a == 0 && b == 0 {
        return 0;
    }
    g.index[&canonical(s, a, b, sectors, closed)]
}

fn fan_faces(g: &FanGrid, sectors: usize, m: usize, closed: bool) -> Vec<Vec<u32>> {
    let mut faces = Vec::with_capacity(sectors * m * m);
    for s in 0..sectors {
        for a in 0..m {
            for b in 0..m {
                let q = |a, b| lookup(g, s, a, b, sectors, closed);
                faces.push(vec![q(a, b), q(a + 1, b), q(a + 1, b + 1), q(a, b + 1)]);
            }
        }
    }
    faces
}

/// An open disc of `n` sectors of `m × m` quads around a valence-`n` vertex, lifted onto
/// the elliptic paraboloid z = x² + ½ y² (the shape of TR-689's Figure 1).
pub fn fan(n: usize, m: usize) -> PolyMesh {
    let (n, m) = (n.max(3), m.max(1));
    let g = fan_grid(n, m, 2.0 * PI, true);
    let p: Vec<[f64; 3]> = g
        .planar
        .iter()
        .map(|&[x, y]| [x, y, x * x + 0.5 * y * y])
        .collect();
    PolyMesh::from_faces(&p, &fan_faces(&g, n, m, true))
}

/// TR-689's Figure-1 shape, round: the quads of [`fan`] moved onto a polar grid (ring
/// `r` of `m` at radius r/m, the points of a ring evenly spaced in angle) and lifted onto
/// z = x² + ½ y², so that the outline is a circle rather than a star and the EV region
/// at every level is surrounded by regular rings.
pub fn figure_one(n: usize, m: usize) -> PolyMesh {
    let (n, m) = (n.max(3), m.max(1));
    let g = fan_grid(n, m, 2.0 * PI, true);
    let mut p = vec![[0.0, 0.0, 0.0]; g.planar.len()];
    for (&(s, a, b), &i) in &g.index {
        let ring = a.max(b);
        // Position along the ring within the sector: from spoke s (b = 0) up to the
        // sector's far corner (a = b = ring) and on to spoke s + 1 (a = 0).
        let along = if b <= a {
            b as f64
        } else {
            (2 * ring - a) as f64
        };
        let theta = 2.0 * PI * (s as f64 + along / (2 * ring) as f64) / n as f64;
        let r = ring as f64 / m as f64;
        let (x, y) = (r * theta.cos(), r * theta.sin());
        p[i as usize] = [x, y, x * x + 0.5 * y * y];
    }
    PolyMesh::from_faces(&p, &fan_faces(&g, n, m, true))
}

/// A half disc of `k` sectors around a boundary vertex with `k` faces.
pub fn boundary_fan(k: usize, m: usize) -> PolyMesh {
    let (k, m) = (k.max(1), m.max(1));
    // One sector spans a right angle; more share a half turn.
    let span = if k == 1 { PI / 2.0 } else { PI };
    let g = fan_grid(k, m, span, false);
    let p: Vec<[f64; 3]> = g
        .planar
        .iter()
        .map(|&[x, y]| [x, y, 0.3 * x * x - 0.2 * y * y + 0.1 * x * y])
        .collect();
    PolyMesh::from_faces(&p, &fan_faces(&g, k, m, false))
}

/// A closed sphere-like cage with two valence-`n` poles: two fans of `n` sectors of
/// `m × m` quads, joined by a band of quads along their rims. The rim vertices at sector
/// corners get valence 3; every other vertex has valence 4.
pub fn pole(n: usize, m: usize) -> PolyMesh {
    let (n, m) = (n.max(3), m.max(1));
    let g = fan_grid(n, m, 2.0 * PI, true);
    let count = g.planar.len() as u32;
    let mut p = Vec::with_capacity(2 * g.planar.len());
    for side in [1.0, -1.0] {
        for (i, &[x, y]) in g.planar.iter().enumerate() {
            p.push(sphere_point(x, y, g.ring[i], m, side));
        }
    }
    let top = fan_faces(&g, n, m, true);
    let bottom: Vec<Vec<u32>> = top
        .iter()
        .map(|f| f.iter().rev().map(|&v| v + count).collect())
        .collect();
    let mut rim: Vec<u32> = (0..count).filter(|&i| g.ring[i as usize] == m).collect();
    let angle = |i: u32| {
        let [x, y] = g.planar[i as usize];
        y.atan2(x)
    };
    rim.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)));
    let mut faces = top;
    faces.extend(bottom);
    for k in 0..rim.len() {
        let (a, b) = (rim[k], rim[(k + 1) % rim.len()]);
        faces.push(vec![b, a, a + count, b + count]);
    }
    PolyMesh::from_faces(&p, &faces)
}

/// Map a fan point on ring `ring` of `m` onto a squashed sphere, leaving a band at the
/// equator for the rim joint.
fn sphere_point(x: f64, y: f64, ring: usize, m: usize, side: f64) -> [f64; 3] {
    let t = ring as f64 / m as f64 * 0.4 * PI;
    let a = y.atan2(x);
    let r = t.sin();
    [r * a.cos(), 0.8 * r * a.sin(), side * 0.9 * t.cos()]
}
