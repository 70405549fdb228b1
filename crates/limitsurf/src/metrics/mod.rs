//! Fidelity of a polygonization against the exact limit surface (DESIGN.md §6).
//!
//! Everything is measured against [`crate::eval::Evaluator`] on the same surface:
//! * **normal deviation**: the angle between each triangle's own normal and the exact
//!   limit normal at the parameters of its centroid (the mean of its vertices' (u, v),
//!   which lie in one face); max and RMS over all triangles, over the triangles in the
//!   regions of extraordinary vertices (the level-n faces around them), and over the rest;
//! * **distance**: |point of the triangle − limit point at the same parameters| at each
//!   centroid and edge midpoint. This is the *parametric* distance (an upper bound of the
//!   closest-point distance); max and RMS;
//! * **longest-edge ratio**: the longest triangle edge in the EV regions over the
//!   median edge elsewhere (1 or less: no long spokes);
//! * counts, watertightness (edges used by one triangle, or by more than two or twice
//!   the same way), and the seconds the polygonization took (given by the caller).
//!
//! Also: Gaussian and mean curvature along rays from an EV, from exact evaluation
//! ([`curvature_along_ray`]), and the spoke/edge ratio of uniform refinement level by
//! level ([`spoke_ratios`]), the polar artifact's cause.

mod data_curvature;
mod rays;
mod scheme_report;
mod spokes;
mod tune_report;

pub use data_curvature::{
    data_curvature, data_curvature_evaluated, data_curvature_table, DataCurvature, FanLayout,
    Quadratic, RingCurvature,
};
pub use rays::{curvature_along_ray, RayDirection, RaySample};
pub use scheme_report::{data_sign, scheme_report, SchemeReport, DATA_RINGS};
pub use spokes::{spoke_ratios, SpokeRatio};
pub use tune_report::{bounded_json, parse_valences, ring_rules_json, two_ring_family_json};

use crate::eval::Evaluator;
use crate::tessellate::TriMesh;
use crate::Result;
use rayon::prelude::*;
use serde::Serialize;

/// The fidelity of one polygonization.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fidelity {
    pub method: String,
    pub triangles: usize,
    pub vertices: usize,
    pub max_normal_deviation_deg: f64,
    pub rms_normal_deviation_deg: f64,
    /// Within the regions of extraordinary vertices.
    pub max_normal_deviation_near_deg: f64,
    pub rms_normal_deviation_near_deg: f64,
    /// Everywhere else.
    pub max_normal_deviation_regular_deg: f64,
    pub rms_normal_deviation_regular_deg: f64,
    /// Parametric distance to the limit surface at centroids and edge midpoints.
    pub max_distance: f64,
    pub rms_distance: f64,
    pub longest_edge_ratio: f64,
    pub triangles_near: usize,
    pub boundary_edges: usize,
    pub bad_edges: usize,
    /// No bad edges, and no boundary edges unless the base mesh has a boundary
    /// (`expected_boundary` in [`measure`]).
    pub watertight: bool,
    pub seconds: f64,
}

/// Measure `mesh` (made by `method` in `seconds`) against `surface`.
/// `expected_boundary`: whether the base mesh is open.
pub fn measure(
    mesh: &TriMesh,
    surface: &Evaluator,
    method: &str,
    seconds: f64,
    expected_boundary: bool,
) -> Result<Fidelity> {
    let per_triangle = per_triangle(mesh, surface)?;
    let mut all = Stats::default();
    let mut near = Stats::default();
    let mut regular = Stats::default();
    let mut distance = Stats::default();
    let mut near_edge = 0.0f64;
    let mut regular_edges = Vec::new();
    for (f, &is_near) in per_triangle.iter().zip(&mesh.near_ev) {
        all.add(f.deviation);
        if is_near {
            near.add(f.deviation);
            near_edge = near_edge.max(f.longest_edge);
        } else {
            regular.add(f.deviation);
            regular_edges.push(f.median_edge);
        }
        f.distances.iter().for_each(|&d| distance.add(d));
    }
    let median_regular = median(&mut regular_edges);
    let edges = mesh.edge_counts();
    Ok(Fidelity {
        method: method.to_string(),
        triangles: mesh.triangles.len(),
        vertices: mesh.vertex_count(),
        max_normal_deviation_deg: all.max.to_degrees(),
        rms_normal_deviation_deg: all.rms().to_degrees(),
        max_normal_deviation_near_deg: near.max.to_degrees(),
        rms_normal_deviation_near_deg: near.rms().to_degrees(),
        max_normal_deviation_regular_deg: regular.max.to_degrees(),
        rms_normal_deviation_regular_deg: regular.rms().to_degrees(),
        max_distance: distance.max,
        rms_distance: distance.rms(),
        longest_edge_ratio: if median_regular > 0.0 {
            near_edge / median_regular
        } else {
            0.0
        },
        triangles_near: near.count,
        boundary_edges: edges.boundary,
        bad_edges: edges.bad,
        watertight: edges.bad == 0 && (expected_boundary || edges.boundary == 0),
        seconds,
    })
}

/// Each triangle's normal deviation in degrees (as in [`measure`]: against the exact
/// limit normal at its centroid's parameters), in triangle order; for colour maps.
pub fn normal_deviations(mesh: &TriMesh, surface: &Evaluator) -> Result<Vec<f64>> {
    Ok(per_triangle(mesh, surface)?
        .into_iter()
        .map(|f| f.deviation.to_degrees())
        .collect())
}

/// The fidelity of every triangle: the centroid and the three edge midpoints of every
/// triangle evaluated in one batch.
fn per_triangle(mesh: &TriMesh, surface: &Evaluator) -> Result<Vec<TriangleFidelity>> {
    let points: Vec<(usize, f64, f64)> = mesh
        .triangles
        .par_iter()
        .enumerate()
        .flat_map_iter(|(i, _)| sample_points(mesh, i))
        .collect();
    let exact = surface.evaluate_many(&points);
    let exact: Vec<crate::eval::LimitSample> = exact.into_iter().collect::<Result<_>>()?;
    Ok(mesh
        .triangles
        .par_iter()
        .zip(exact.par_chunks_exact(4))
        .map(|(t, e)| triangle_fidelity(mesh, t, e))
        .collect())
}

#[derive(Debug, Default, Clone, Copy)]
struct Stats {
    max: f64,
    sum_sq: f64,
    count: usize,
}

impl Stats {
    fn add(&mut self, x: f64) {
        self.max = self.max.max(x);
        self.sum_sq += x * x;
        self.count += 1;
    }
    fn rms(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            (self.sum_sq / self.count as f64).sqrt()
        }
    }
}

fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let mid = values.len() / 2;
    values.select_nth_unstable_by(mid, f64::total_cmp);
    values[mid]
}

struct TriangleFidelity {
    deviation: f64,
    distances: [f64; 4],
    longest_edge: f64,
    median_edge: f64,
}

/// Parameters of triangle `i`'s centroid and of its edge midpoints, in its face.
fn sample_points(mesh: &TriMesh, i: usize) -> [(usize, f64, f64); 4] {
    let q = mesh.triangle_uv[i];
    let face = mesh.triangle_face[i] as usize;
    let mid = |a: usize, b: usize| (face, 0.5 * (q[a].0 + q[b].0), 0.5 * (q[a].1 + q[b].1));
    [
        (
            face,
            (q[0].0 + q[1].0 + q[2].0) / 3.0,
            (q[0].1 + q[1].1 + q[2].1) / 3.0,
        ),
        mid(0, 1),
        mid(1, 2),
        mid(2, 0),
    ]
}

fn triangle_fidelity(
    mesh: &TriMesh,
    t: &[u32; 3],
    exact: &[crate::eval::LimitSample],
) -> TriangleFidelity {
    let p = t.map(|k| mesh.position(k as usize));
    let normal = unit(cross(sub(p[1], p[0]), sub(p[2], p[0])));
    let deviation = angle(normal, exact[0].normal);
    let centroid = std::array::from_fn(|k| (p[0][k] + p[1][k] + p[2][k]) / 3.0);
    let mut distances = [dist(centroid, exact[0].position), 0.0, 0.0, 0.0];
    let mut lengths = [0.0; 3];
    for e in 0..3 {
        let (a, b) = (e, (e + 1) % 3);
        let mid = std::array::from_fn(|k| 0.5 * (p[a][k] + p[b][k]));
        distances[e + 1] = dist(mid, exact[e + 1].position);
        lengths[e] = dist(p[a], p[b]);
    }
    lengths.sort_by(f64::total_cmp);
    TriangleFidelity {
        deviation,
        distances,
        longest_edge: lengths[2],
        median_edge: lengths[1],
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = dist(a, [0.0; 3]);
    if n > 0.0 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        [0.0; 3]
    }
}

/// Angle between two vectors, accurate for small angles.
fn angle(a: [f64; 3], b: [f64; 3]) -> f64 {
    let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    dist(cross(a, b), [0.0; 3]).atan2(dot)
}
