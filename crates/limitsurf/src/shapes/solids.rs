//! Small closed solids, a torus and an open grid.

use crate::mesh::PolyMesh;
use std::f64::consts::PI;

/// The unit cube [−1, 1]³: 8 valence-3 vertices, 6 quads.
pub fn cube() -> PolyMesh {
    let mut p = Vec::new();
    for i in 0..8u32 {
        let c = |bit: u32| if i & bit != 0 { 1.0 } else { -1.0 };
        p.push([c(1), c(2), c(4)]);
    }
    let faces = vec![
        vec![0, 2, 3, 1], // z = -1
        vec![4, 5, 7, 6], // z = +1
        vec![0, 1, 5, 4], // y = -1
        vec![2, 6, 7, 3], // y = +1
        vec![0, 4, 6, 2], // x = -1
        vec![1, 3, 7, 5], // x = +1
    ];
    PolyMesh::from_faces(&p, &faces)
}

/// A regular tetrahedron: 4 valence-3 vertices, 4 triangles.
pub fn tetrahedron() -> PolyMesh {
    let p = [
        [1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
    ];
    let faces = vec![vec![0, 1, 2], vec![0, 3, 1], vec![0, 2, 3], vec![1, 3, 2]];
    PolyMesh::from_faces(&p, &faces)
}

/// A regular octahedron: 6 valence-4 vertices, 8 triangles.
pub fn octahedron() -> PolyMesh {
    let p = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    let faces = vec![
        vec![0, 2, 4],
        vec![2, 1, 4],
        vec![1, 3, 4],
        vec![3, 0, 4],
        vec![2, 0, 5],
        vec![1, 2, 5],
        vec![3, 1, 5],
        vec![0, 3, 5],
    ];
    PolyMesh::from_faces(&p, &faces)
}

/// A torus of `major × minor` quads (radii 1 and 0.4), all vertices regular.
pub fn torus(major: usize, minor: usize) -> PolyMesh {
    let (major, minor) = (major.max(3), minor.max(3));
    let mut p = Vec::with_capacity(major * minor);
    for i in 0..major {
        let a = 2.0 * PI * i as f64 / major as f64;
        for j in 0..minor {
            let b = 2.0 * PI * j as f64 / minor as f64;
            let r = 1.0 + 0.4 * b.cos();
            p.push([r * a.cos(), r * a.sin(), 0.4 * b.sin()]);
        }
    }
    let idx = |i: usize, j: usize| ((i % major) * minor + j % minor) as u32;
    let mut faces = Vec::with_capacity(major * minor);
    for i in 0..major {
        for j in 0..minor {
            faces.push(vec![
                idx(i, j),
                idx(i + 1, j),
                idx(i + 1, j + 1),
                idx(i, j + 1),
            ]);
        }
    }
    PolyMesh::from_faces(&p, &faces)
}

/// An open `nx × ny` grid of quads over [0, nx] × [0, ny], gently curved, facing +z.
/// Its four corners are boundary vertices with a single face.
pub fn grid(nx: usize, ny: usize) -> PolyMesh {
    let (nx, ny) = (nx.max(1), ny.max(1));
    let mut p = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let (x, y) = (i as f64, j as f64);
            p.push([x, y, 0.1 * (x * 1.3).sin() * (y * 0.7).cos() + 0.02 * x * y]);
        }
    }
    let idx = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    let mut faces = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            faces.push(vec![
                idx(i, j),
                idx(i + 1, j),
                idx(i + 1, j + 1),
                idx(i, j + 1),
            ]);
        }
    }
    PolyMesh::from_faces(&p, &faces)
}

/// A closed prism over a regular `n`-gon: two n-gon caps and `n` quads.
pub fn prism(n: usize) -> PolyMesh {
    let n = n.max(3);
    let mut p = Vec::new();
    for z in [-0.5, 0.5] {
        for i in 0..n {
            let a = 2.0 * PI * i as f64 / n as f64;
            p.push([a.cos(), a.sin(), z + 0.1 * (3.0 * a).sin()]);
        }
    }
    let n32 = n as u32;
    let mut faces = vec![(0..n32).rev().collect::<Vec<_>>(), (n32..2 * n32).collect()];
    for i in 0..n32 {
        let j = (i + 1) % n32;
        faces.push(vec![i, j, j + n32, i + n32]);
    }
    PolyMesh::from_faces(&p, &faces)
}

/// A closed pyramid: an `n`-gon base and `n` triangles meeting at a valence-`n` apex.
pub fn pyramid(n: usize) -> PolyMesh {
    let n = n.max(3);
    let mut p: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let a = 2.0 * PI * i as f64 / n as f64;
            [a.cos(), 0.8 * a.sin(), 0.0]
        })
        .collect();
    p.push([0.1, 0.0, 1.2]);
    let (n32, apex) = (n as u32, n as u32);
    let mut faces = vec![(0..n32).rev().collect::<Vec<_>>()];
    for i in 0..n32 {
        faces.push(vec![i, (i + 1) % n32, apex]);
    }
    PolyMesh::from_faces(&p, &faces)
}
