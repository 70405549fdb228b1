//! Scenes shared by the golden tests and the benchmark.

use limitsurf_render::Scene;

/// An `n × n` grid of quads on the saddle z = (x² − y²)/2 over [−1, 1]².
pub fn saddle(n: usize) -> Scene {
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (
                2.0 * i as f64 / n as f64 - 1.0,
                2.0 * j as f64 / n as f64 - 1.0,
            );
            p.push([x, y, 0.5 * (x * x - y * y)]);
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..n {
            faces.extend([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Scene::from_polygons(p, &vec![4; n * n], &faces)
}
