//! The characteristic map of a scheme at valence n and the curvature of its μ
//! eigenfunctions, sampled over the characteristic ring.
//!
//! Definitions (`research/literature.md` §2.3, §5.1, §7):
//! * the characteristic map is the limit surface of the 2-ring control net whose
//!   points are the real frequency-1 λ-eigenvectors (x = cosine mode, y = sine mode);
//! * the characteristic ring is its image over the 3n regular bicubic patches that one
//!   step of subdivision creates around the EV (three per sector), sampled on a
//!   `SAMPLES × SAMPLES` grid of each patch;
//! * regular: the Jacobian det ∂(x, y)/∂(u, v) has one sign at every sample;
//!   winding: the loop through the sector centres (centre of the middle patch of each
//!   sector) winds once around the EV; injective = regular and winding ±1 (a check on
//!   samples, not a proof);
//! * for each μ-eigenfunction z — the cup (frequency 0) and the two saddles
//!   (frequency ±2) — the Gaussian curvature K = det Hess_{x,y} z over the ring:
//!   its extremes, whether it keeps one sign, and max/min of |K| when it does.
//!   For a bounded-curvature scheme (μ = λ²) these values are the curvature the limit
//!   surface has at the EV for data that excite that mode; they do not depend on the
//!   ring (level) chosen.

use super::patch::{control_grid, evaluate};
use super::{analyze, Analysis};
use crate::mesh::Topology;
use crate::refine::{gather, RefineOptions, RefinementPlan};
use crate::scheme::{Reach, Scheme};
use crate::{Error, Result};
use std::f64::consts::PI;

/// Samples per patch side.
pub const SAMPLES: usize = 9;

/// The curvature of one eigenfunction over the characteristic ring.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Curvature {
    /// Smallest Gaussian curvature seen.
    pub k_min: f64,
    /// Largest Gaussian curvature seen.
    pub k_max: f64,
    /// True when K keeps one strict sign over the ring.
    pub one_sign: bool,
    /// max |K| / min |K| when K keeps one sign, else infinity.
    pub ratio: f64,
}

/// Regularity of the characteristic map and curvature of the μ eigenfunctions.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Characteristic {
    /// Valence.
    pub valence: usize,
    /// Smallest and largest Jacobian over the ring, scaled by the largest |Jacobian|.
    pub jacobian_range: [f64; 2],
    /// The Jacobian keeps one strict sign.
    pub regular: bool,
    /// Winding number of the loop through the sector centres.
    pub winding: i32,
    /// Regular and winding once.
    pub injective: bool,
    /// The cup (frequency-0 μ eigenfunction).
    pub cup: Curvature,
    /// The two saddles (frequency ±2 μ eigenfunctions).
    pub saddles: [Curvature; 2],
    /// The 1-ring's shape in the characteristic map: the mean distance of the face
    /// points f_i from the centre over that of the edge points e_i (exact: from the λ
    /// eigenvectors). √2 on the regular grid, 1.28 for Catmull-Clark at valence 8.
    /// Below 1 the new ring is a star, its face points inside its edge points, and the
    /// map's Jacobian varies strongly within each level: 0.71 for `bounded:lambda=0.9`
    /// at valence 8, whose surface ripples.
    pub ring_shape: f64,
}

/// Analyse the characteristic map of `scheme` at valence `n`.
pub fn characteristic(scheme: &dyn Scheme, n: usize) -> Result<Characteristic> {
    characteristic_of(scheme, &*analyze(scheme, n, Reach::TwoRing)?)
}

/// As [`characteristic`], from an analysis of `scheme` over the 2-ring already made.
pub fn characteristic_of(scheme: &dyn Scheme, a: &Analysis) -> Result<Characteristic> {
    let n = a.valence;
    let modes = Modes::of(a)?;
    let fields = [
        modes.x,
        modes.y,
        modes.cup,
        modes.saddles[0].clone(),
        modes.saddles[1].clone(),
    ];
    let ring_shape = ring_shape(n, &fields[0], &fields[1]);
    let samples = sample_ring(scheme, n, &fields)?;
    Ok(Characteristic {
        ring_shape,
        ..summarise(n, &samples)
    })
}

/// Mean |χ(f_i) − χ(v)| over mean |χ(e_i) − χ(v)| ([`Characteristic::ring_shape`]).
fn ring_shape(n: usize, x: &[f64], y: &[f64]) -> f64 {
    let r = |k: usize| (x[k] - x[0]).hypot(y[k] - y[0]);
    let edges: f64 = (1..=n).map(r).sum();
    let faces: f64 = (n + 1..=2 * n).map(r).sum();
    if edges > 0.0 {
        faces / edges
    } else {
        f64::NAN
    }
}

/// Real eigenfunctions (over the 2-ring, in the order of [`Reach::TwoRing`]).
struct Modes {
    x: Vec<f64>,
    y: Vec<f64>,
    cup: Vec<f64>,
    saddles: [Vec<f64>; 2],
}

impl Modes {
    fn of(a: &Analysis) -> Result<Self> {
        let n = a.valence;
        let space = |range: std::ops::Range<usize>| -> Vec<Vec<f64>> {
            range
                .flat_map(|k| {
                    let v = &a.spectrum.right[k];
                    [
                        v.iter().map(|z| z.0).collect::<Vec<_>>(),
                        v.iter().map(|z| z.1).collect(),
                    ]
                })
                .collect()
        };
        let (x, y) = frequency(&space(1..3), n, 1).ok_or_else(|| missing("frequency-1 λ"))?;
        // The cup and the saddles are the leading eigenvectors of frequency 0 and 2
        // after the λ pair (for Catmull-Clark at high valence the cup comes later than
        // the saddles; for the bounded family all three share μ).
        let size = a.spectrum.values.len();
        let first = |m: usize| (3..size - 1).find_map(|k| frequency(&space(k..k + 2), n, m));
        let (cup, _) = first(0).ok_or_else(|| missing("frequency-0 (cup)"))?;
        let (s1, s2) = first(2).ok_or_else(|| missing("frequency-2 (saddle)"))?;
        Ok(Modes {
            x,
            y,
            cup,
            saddles: [s1, s2],
        })
    }
}

fn missing(what: &str) -> Error {
    Error::Unsupported(format!(
        "no {what} eigenvector among the leading eigenvalues: the scheme's spectrum does not \
         have the shape the characteristic-map analysis assumes"
    ))
}

/// The cosine and sine projections onto frequency `m` of the best vector of `space`.
fn frequency(space: &[Vec<f64>], n: usize, m: usize) -> Option<(Vec<f64>, Vec<f64>)> {
    let theta = 2.0 * PI / n as f64;
    let mut best: Option<(f64, Vec<f64>, Vec<f64>)> = None;
    for w in space {
        let len = w.len();
        let (mut c, mut s) = (vec![0.0; len], vec![0.0; len]);
        let mut rotated = w.clone();
        for k in 0..n {
            let angle = (m * k) as f64 * theta;
            let (ck, sk) = (angle.cos(), angle.sin());
            for p in 0..len {
                c[p] += ck * rotated[p];
                s[p] += sk * rotated[p];
            }
            let mut next = vec![0.0; len];
            for p in 0..len {
                next[Reach::rotate(p, n)] = rotated[p];
            }
            rotated = next;
        }
        let norm = c.iter().chain(&s).map(|x| x * x).sum::<f64>();
        if best.as_ref().is_none_or(|b| norm > b.0) {
            best = Some((norm, c, s));
        }
    }
    let (norm, c, s) = best?;
    // Eigenvectors come unit-normalised; a matching frequency projects with norm ~ n².
    (norm > 1e-6 * (n * n) as f64).then_some((c, s))
}

/// Per sample: the five fields' values and derivatives [f, f_u, f_v, f_uu, f_uv, f_vv],
/// with the sector it belongs to and whether it is a sector centre.
struct Sample {
    sector: usize,
    centre: bool,
    f: [[f64; 6]; 5],
}

fn sample_ring(scheme: &dyn Scheme, n: usize, fields: &[Vec<f64>; 5]) -> Result<Vec<Sample>> {
    let mesh = crate::shapes::fan(n, 2);
    let options = crate::mesh::TopologyOptions::default().with_max_valence(n.max(4));
    let parent = Topology::with_options(&mesh, &options)?;
    let plan = RefinementPlan::new(&parent, scheme, 1, &RefineOptions::default())?;
    let hood = gather(&parent, 0, Reach::TwoRing).ok_or_else(|| missing("2-ring"))?;
    let mut levels = Vec::new();
    for chunk in [[0, 1, 2], [3, 4, 2]] {
        let mut pos = vec![0.0; 3 * parent.vertex_count()];
        for (k, &p) in hood.points.iter().enumerate() {
            for (d, &field) in chunk.iter().enumerate() {
                pos[3 * p as usize + d] = fields[field][k];
            }
        }
        levels.push(plan.refine_positions(&pos)?);
    }
    let child = plan.topology(1);
    let ring = parent.ring(0);
    let mut out = Vec::new();
    for (sector, (&f, &c)) in ring.faces.iter().zip(ring.corners).enumerate() {
        let base = parent.face_offsets()[f as usize];
        for step in 1..4u32 {
            let q = (base + (c + step) % 4) as usize;
            let grid = control_grid(child, q).ok_or_else(|| missing("regular ring patch"))?;
            let values =
                |level: &Vec<f64>, d: usize| grid.map(|row| row.map(|p| level[3 * p as usize + d]));
            let grids = [
                values(&levels[0], 0),
                values(&levels[0], 1),
                values(&levels[0], 2),
                values(&levels[1], 0),
                values(&levels[1], 1),
            ];
            for j in 0..SAMPLES {
                for i in 0..SAMPLES {
                    let (u, v) = (
                        (i as f64 + 0.5) / SAMPLES as f64,
                        (j as f64 + 0.5) / SAMPLES as f64,
                    );
                    out.push(Sample {
                        sector,
                        centre: step == 2 && i == SAMPLES / 2 && j == SAMPLES / 2,
                        f: grids.map(|g| evaluate(&g, u, v)),
                    });
                }
            }
        }
    }
    Ok(out)
}

/// Gaussian curvature det Hess_{x,y} z from (u, v) derivatives.
fn gaussian(x: &[f64; 6], y: &[f64; 6], z: &[f64; 6]) -> f64 {
    let (xu, xv, yu, yv) = (x[1], x[2], y[1], y[2]);
    let det = xu * yv - xv * yu;
    // Gradient of z in (x, y): M^T (z_x, z_y) = (z_u, z_v), M = [[xu, xv], [yu, yv]].
    let zx = (yv * z[1] - yu * z[2]) / det;
    let zy = (-xv * z[1] + xu * z[2]) / det;
    let h = |k: usize| z[k] - zx * x[k] - zy * y[k];
    let (huu, huv, hvv) = (h(3), h(4), h(5));
    // Hess_xy = M^{-T} H_uv M^{-1}; its determinant is det(H_uv) / det(M)².
    (huu * hvv - huv * huv) / (det * det)
}

fn curvature(values: impl Iterator<Item = f64>) -> Curvature {
    let (mut lo, mut hi, mut amin, mut amax) =
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, 0.0f64);
    for k in values {
        lo = lo.min(k);
        hi = hi.max(k);
        amin = amin.min(k.abs());
        amax = amax.max(k.abs());
    }
    let one_sign = lo > 0.0 || hi < 0.0;
    Curvature {
        k_min: lo,
        k_max: hi,
        one_sign,
        ratio: if one_sign { amax / amin } else { f64::INFINITY },
    }
}

fn summarise(n: usize, samples: &[Sample]) -> Characteristic {
    let jac: Vec<f64> = samples
        .iter()
        .map(|s| s.f[0][1] * s.f[1][2] - s.f[0][2] * s.f[1][1])
        .collect();
    let scale = jac
        .iter()
        .fold(0.0f64, |m, j| m.max(j.abs()))
        .max(f64::MIN_POSITIVE);
    let (jmin, jmax) = jac
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &j| {
            (a.min(j), b.max(j))
        });
    let regular = jmin > 0.0 || jmax < 0.0;
    let mut centres: Vec<(usize, f64, f64)> = samples
        .iter()
        .filter(|s| s.centre)
        .map(|s| (s.sector, s.f[0][0], s.f[1][0]))
        .collect();
    centres.sort_by_key(|c| c.0);
    let winding = winding_number(&centres);
    let k = |field: usize| {
        curvature(
            samples
                .iter()
                .map(|s| gaussian(&s.f[0], &s.f[1], &s.f[field])),
        )
    };
    Characteristic {
        valence: n,
        jacobian_range: [jmin / scale, jmax / scale],
        regular,
        winding,
        injective: regular && winding.abs() == 1,
        cup: k(2),
        saddles: [k(3), k(4)],
        ring_shape: f64::NAN,
    }
}

fn winding_number(points: &[(usize, f64, f64)]) -> i32 {
    let mut total = 0.0;
    for k in 0..points.len() {
        let (a, b) = (points[k], points[(k + 1) % points.len()]);
        let mut d = b.2.atan2(b.1) - a.2.atan2(a.1);
        while d > PI {
            d -= 2.0 * PI;
        }
        while d < -PI {
            d += 2.0 * PI;
        }
        total += d;
    }
    (total / (2.0 * PI)).round() as i32
}
