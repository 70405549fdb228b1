//! The characteristic map of a scheme at valence n and the curvature of its μ
//! eigenfunctions, sampled over the characteristic ring.
//!
//! Definitions (`research/literature.md` §2.3, §5.1, §7):
//! * the characteristic map is the limit surface of the 2-ring control net whose
//!   points are the real frequency-1 λ-eigenvectors (x = cosine mode, y = sine mode);
//! * the characteristic ring is its image over the annulus [0, 1]² ∖ [0, ½)² of each
//!   quad at the EV, evaluated from the level-2 net ([`super::annulus`]: exact for every
//!   scheme of 2-ring reach, checked against the evaluator), sampled on a
//!   `SAMPLES × SAMPLES` grid of each of its 12 level-2 quads per sector;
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

use super::annulus::AnnulusPoint;
use super::RingSampler;
use super::{analyze, Analysis};
use crate::mesh::Topology;
use crate::refine::gather;
use crate::scheme::{Reach, Scheme};
use crate::{Error, Result};
use std::f64::consts::PI;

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
    let summary = match sample_ring(scheme, n, &fields)? {
        Ring::All(samples) => summarise(n, &samples),
        Ring::Turned(first) => summarise_turned(n, &first),
    };
    Ok(Characteristic {
        ring_shape,
        ..summary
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
                    let v = &a.spectrum.right(k);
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
        // A Fourier spectrum knows each eigenvector's frequency, so only candidates of
        // frequency ±m are expanded; a dense one is searched in order.
        let could_be = |k: usize, m: usize| {
            a.spectrum
                .frequency(k)
                .is_none_or(|f| f == m % n || f == (n - m % n) % n)
        };
        let first = |m: usize| {
            (3..size - 1)
                .filter(|&k| could_be(k, m) || could_be(k + 1, m))
                .find_map(|k| frequency(&space(k..k + 2), n, m))
        };
        let (cup, _) = first(0).ok_or_else(|| missing("frequency-0 (cup)"))?;
        let (s1, s2) = first(2).ok_or_else(|| missing("frequency-2 (saddle)"))?;
        let (s1, s2) = canonical_pair(s1, s2);
        Ok(Modes {
            x,
            y,
            cup,
            saddles: [s1, s2],
        })
    }
}

/// The rotation of a saddle pair (any basis of the frequency-2 eigenspace) whose first
/// member is largest at e_0 and whose second vanishes there: the saddle symmetric
/// about the spoke and the one antisymmetric about it. Without it the pair's basis is
/// whatever the eigensolver returned for the triple eigenvalue μ, and the reported
/// curvature ratios would change with it.
fn canonical_pair(c: Vec<f64>, s: Vec<f64>) -> (Vec<f64>, Vec<f64>) {
    let (a, b) = (c[1], s[1]);
    let r = a.hypot(b);
    if r < 1e-300 {
        return (c, s);
    }
    let (cos, sin) = (a / r, b / r);
    let first = c.iter().zip(&s).map(|(x, y)| cos * x + sin * y).collect();
    let second = c.iter().zip(&s).map(|(x, y)| -sin * x + cos * y).collect();
    (first, second)
}

fn missing(what: &str) -> Error {
    Error::Unsupported(format!(
        "no {what} eigenvector among the leading eigenvalues: the scheme's spectrum does not \
         have the shape the characteristic-map analysis assumes"
    ))
}

/// The cosine and sine projections onto frequency `m` of the best vector of `space`:
/// c + i s = Σ_k e^{imkθ} R^k w over the rotations R^k by k sectors. Per point class b
/// (e, f, and the 2-ring's four) this is e^{imθt} W_b(m) at sector t, with W_b the
/// class's discrete Fourier transform, so it costs O(6n) per vector, not O(n²).
fn frequency(space: &[Vec<f64>], n: usize, m: usize) -> Option<(Vec<f64>, Vec<f64>)> {
    let theta = 2.0 * PI / n as f64;
    let classes = |len: usize| (len - 1) / n;
    let index = |b: usize, t: usize| match b {
        0 => 1 + t,
        1 => 1 + n + t,
        b => 1 + 2 * n + 4 * t + (b - 2),
    };
    let transform = |w: &[f64], b: usize| -> (f64, f64) {
        (0..n).fold((0.0, 0.0), |(re, im), t| {
            let a = -(((m * t) % n) as f64) * theta;
            let x = w[index(b, t)];
            (re + x * a.cos(), im + x * a.sin())
        })
    };
    let score = |w: &[f64]| -> f64 {
        let per_class: f64 = (0..classes(w.len()))
            .map(|b| {
                let (re, im) = transform(w, b);
                re * re + im * im
            })
            .sum();
        let ev = if m % n == 0 {
            (n as f64 * w[0]).powi(2)
        } else {
            0.0
        };
        n as f64 * per_class + ev
    };
    let (norm, w) = space
        .iter()
        .map(|w| (score(w), w))
        .max_by(|a, b| a.0.total_cmp(&b.0))?;
    // Eigenvectors come unit-normalised; a matching frequency projects with norm ~ n².
    if norm <= 1e-6 * (n * n) as f64 {
        return None;
    }
    let project = |w: &[f64]| -> (Vec<f64>, Vec<f64>) {
        let len = w.len();
        let (mut c, mut s) = (vec![0.0; len], vec![0.0; len]);
        if m % n == 0 {
            c[0] = n as f64 * w[0];
        }
        for b in 0..classes(len) {
            let (re, im) = transform(w, b);
            for t in 0..n {
                let a = ((m * t) % n) as f64 * theta;
                let (ca, sa) = (a.cos(), a.sin());
                c[index(b, t)] = ca * re - sa * im;
                s[index(b, t)] = sa * re + ca * im;
            }
        }
        (c, s)
    };
    let (c, mut s) = project(w);
    // Where m ≡ −m (frequency 2 at valence 4) a real vector's sine part vanishes and
    // the second member of the pair is another eigenvector's cosine part.
    let size = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>();
    if m % n != 0 && size(&s) < 1e-12 * size(&c) {
        let cc = size(&c);
        let independent = space.iter().map(|v| {
            let (c2, _) = project(v);
            let d = c2.iter().zip(&c).map(|(a, b)| a * b).sum::<f64>() / cc;
            c2.iter()
                .zip(&c)
                .map(|(a, b)| a - d * b)
                .collect::<Vec<f64>>()
        });
        if let Some(o) = independent.max_by(|a, b| size(a).total_cmp(&size(b))) {
            if size(&o) > 1e-8 * cc {
                s = o;
            }
        }
    }
    Some((c, s))
}

/// Per sample: the five fields' values and derivatives [f, f_s, f_t, f_ss, f_st, f_tt]
/// with respect to sector coordinates, with where it lies.
struct Sample {
    at: AnnulusPoint,
    f: [[f64; 6]; 5],
}

/// The fan the ring is sampled on: [`crate::shapes::fan`]`(n, 3)`, whose EV (vertex 0)
/// has a regular 2-ring and a third ring beyond it.
pub const RING_FAN_SIZE: usize = 3;

/// [`crate::shapes::fan`]`(n, 3)` with `fields` (weights over the EV's 2-ring in the
/// order of [`Reach::TwoRing`]) as its x, y and z coordinates on the 2-ring and zero
/// beyond: the control net whose limit over the EV's quads is the eigenfunctions' (the
/// third ring does not reach those quads).
pub fn eigen_fan(n: usize, fields: [&[f64]; 3]) -> Result<crate::mesh::PolyMesh> {
    let mut mesh = crate::shapes::fan(n, RING_FAN_SIZE);
    let parent = Topology::with_options(&mesh, &fan_options(n))?;
    let hood = gather(&parent, 0, Reach::TwoRing).ok_or_else(|| missing("2-ring"))?;
    mesh.positions.iter_mut().for_each(|p| *p = 0.0);
    for (k, &p) in hood.points.iter().enumerate() {
        for (d, field) in fields.iter().enumerate() {
            mesh.positions[3 * p as usize + d] = field[k];
        }
    }
    Ok(mesh)
}

pub(crate) fn fan_options(n: usize) -> crate::mesh::TopologyOptions {
    crate::mesh::TopologyOptions::default().with_max_valence(n.max(4))
}

/// One sample of the characteristic ring, addressed as the evaluator addresses points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingSample {
    /// Base face of [`crate::shapes::fan`]`(n, 3)` (the EV quad of the sample's sector).
    pub face: usize,
    /// The sector (0 … n − 1, counter-clockwise from the EV's first edge).
    pub sector: usize,
    /// Parameters in that face (DESIGN.md §3).
    pub u: f64,
    /// Parameters in that face.
    pub v: f64,
    /// Values of the five eigenfunctions: χ_x, χ_y, the cup, the two saddles.
    pub values: [f64; 5],
}

/// Every sample of the characteristic ring of `scheme` at valence `n`, with the
/// eigenfunctions' values there. The eigenvectors are those of
/// [`characteristic_fields`]; put on the 2-ring by [`eigen_fan`], their limit surface at
/// (face, u, v) is these values.
pub fn ring_samples(scheme: &dyn Scheme, n: usize) -> Result<Vec<RingSample>> {
    let fields = characteristic_fields(scheme, n)?;
    let samples = sample_ring(scheme, n, &fields)?.all(n);
    let points = ring_points(n)?;
    Ok(samples
        .iter()
        .zip(points)
        .map(|(s, p)| RingSample {
            values: s.f.map(|f| f[0]),
            ..p
        })
        .collect())
}

/// Where the samples of the characteristic ring lie at valence `n`, as (face, u, v) of
/// [`crate::shapes::fan`]`(n, 3)` (values zero): the order of [`ring_samples`], without
/// any analysis.
pub fn ring_points(n: usize) -> Result<Vec<RingSample>> {
    let mesh = crate::shapes::fan(n, RING_FAN_SIZE);
    let parent = Topology::with_options(&mesh, &fan_options(n))?;
    let ring = parent.ring(0);
    Ok(super::annulus::points(ring.valence())
        .into_iter()
        .map(|at| {
            let sector = at.sector;
            let face = ring.faces[sector] as usize;
            let corner = ring.corners[sector] as usize;
            let spoke = parent.other_end(ring.edges[sector] as usize, 0);
            let (u, v) = face_parameters(parent.face(face), corner, spoke, at.st);
            RingSample {
                face,
                sector,
                u,
                v,
                values: [0.0; 5],
            }
        })
        .collect())
}

/// The five real eigenvectors the characteristic analysis uses (over the 2-ring, in the
/// order of [`Reach::TwoRing`]): χ_x, χ_y (frequency 1, λ), the cup (frequency 0, μ)
/// and the two saddles (frequency 2, μ).
pub fn characteristic_fields(scheme: &dyn Scheme, n: usize) -> Result<[Vec<f64>; 5]> {
    let modes = Modes::of(&*analyze(scheme, n, Reach::TwoRing)?)?;
    let [s1, s2] = modes.saddles;
    Ok([modes.x, modes.y, modes.cup, s1, s2])
}

/// Face (u, v) of sector coordinates `st` in a quad whose corner `corner` is the EV and
/// one of whose neighbours of that corner is `spoke` (the sector's first spoke end).
fn face_parameters(face: &[u32], corner: usize, spoke: u32, st: [f64; 2]) -> (f64, f64) {
    const UV: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let (next, prev) = ((corner + 1) % 4, (corner + 3) % 4);
    let (a, b) = if face[next] == spoke {
        (next, prev)
    } else {
        (prev, next)
    };
    let o = UV[corner];
    let along = |k: usize, d: usize| UV[k][d] - o[d];
    (
        o[0] + st[0] * along(a, 0) + st[1] * along(b, 0),
        o[1] + st[0] * along(a, 1) + st[1] * along(b, 1),
    )
}

/// The fields' limit over the annulus ([`super::annulus`], exact for every scheme of
/// 2-ring reach), every sector, through the [`RingSampler`].
///
/// For a rotation-symmetric scheme the fields are Fourier modes (χ a frequency-1 pair,
/// the cup frequency 0, the saddles a frequency-2 pair), so sector σ's samples are
/// sector 0's with each pair turned by mθσ. That is checked on sector 1 against direct
/// sampling before it is used for the rest.
fn sample_ring(scheme: &dyn Scheme, n: usize, fields: &[Vec<f64>; 5]) -> Result<Ring> {
    let sampler = RingSampler::of(scheme, n)?;
    let refs: Vec<&[f64]> = fields.iter().map(|f| f.as_slice()).collect();
    let first = sampler.sample(&refs, 0)?;
    if sampler.is_symmetric()
        && n > 4
        && close(&turn_modes(&first, n, 1), &sampler.sample(&refs, 1)?)
    {
        return Ok(Ring::Turned(first));
    }
    let sampled = (0..n)
        .map(|s| sampler.sample(&refs, s))
        .collect::<Result<Vec<_>>>()?;
    Ok(Ring::All(gathered(n, &sampled)))
}

/// The sampled ring: every sector's samples, or sector 0's alone where the others are
/// its turns ([`turn_modes`]).
enum Ring {
    All(Vec<Sample>),
    Turned(Vec<Vec<[f64; 6]>>),
}

impl Ring {
    /// Every sector's samples.
    fn all(self, n: usize) -> Vec<Sample> {
        match self {
            Ring::All(samples) => samples,
            Ring::Turned(first) => {
                let sampled: Vec<_> = (0..n).map(|s| turn_modes(&first, n, s)).collect();
                gathered(n, &sampled)
            }
        }
    }
}

/// Samples with their points from per-sector, per-field sample lists.
fn gathered(n: usize, sampled: &[Vec<Vec<[f64; 6]>>]) -> Vec<Sample> {
    let points = super::annulus::points(n);
    let per_sector = points.len() / n;
    let mut out = Vec::with_capacity(points.len());
    for (s, fields) in sampled.iter().enumerate() {
        for (k, &at) in points[s * per_sector..(s + 1) * per_sector]
            .iter()
            .enumerate()
        {
            out.push(Sample {
                at,
                f: [0, 1, 2, 3, 4].map(|f| fields[f][k]),
            });
        }
    }
    out
}

/// Sector 0's samples of [χ_x, χ_y, cup, saddle, saddle'] turned to sector `sector`:
/// a pair (c, s) of frequency m reads c(t + σ) = cos(mθσ) c(t) − sin(mθσ) s(t) and
/// s(t + σ) = sin(mθσ) c(t) + cos(mθσ) s(t).
fn turn_modes(first: &[Vec<[f64; 6]>], n: usize, sector: usize) -> Vec<Vec<[f64; 6]>> {
    let turn = |c: &[[f64; 6]], s: &[[f64; 6]], m: usize| {
        let a = 2.0 * PI * ((m * sector) % n) as f64 / n as f64;
        let (cos, sin) = (a.cos(), a.sin());
        let mix = |p: f64, q: f64| {
            move |(x, y): (&[f64; 6], &[f64; 6])| std::array::from_fn(|d| p * x[d] + q * y[d])
        };
        let first: Vec<[f64; 6]> = c.iter().zip(s).map(mix(cos, -sin)).collect();
        let second: Vec<[f64; 6]> = c.iter().zip(s).map(mix(sin, cos)).collect();
        [first, second]
    };
    let [x, y] = turn(&first[0], &first[1], 1);
    let [s1, s2] = turn(&first[3], &first[4], 2);
    vec![x, y, first[2].clone(), s1, s2]
}

/// True when two sample sets agree to 1e-9 of their largest value.
fn close(a: &[Vec<[f64; 6]>], b: &[Vec<[f64; 6]>]) -> bool {
    let scale = b
        .iter()
        .flatten()
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter()
        .flatten()
        .flatten()
        .zip(b.iter().flatten().flatten())
        .all(|(x, y)| (x - y).abs() <= 1e-9 * scale)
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

/// The smallest and largest Jacobian, as fractions of the largest |Jacobian|.
fn jacobian_range(jac: impl Iterator<Item = f64>) -> [f64; 2] {
    let (lo, hi, big) = jac.fold(
        (f64::INFINITY, f64::NEG_INFINITY, f64::MIN_POSITIVE),
        |(a, b, m), j| (a.min(j), b.max(j), m.max(j.abs())),
    );
    [lo / big, hi / big]
}

fn summarise(n: usize, samples: &[Sample]) -> Characteristic {
    let [jmin, jmax] = jacobian_range(
        samples
            .iter()
            .map(|s| s.f[0][1] * s.f[1][2] - s.f[0][2] * s.f[1][1]),
    );
    let regular = jmin > 0.0 || jmax < 0.0;
    let mut centres: Vec<(usize, f64, f64)> = samples
        .iter()
        .filter(|s| s.at.centre)
        .map(|s| (s.at.sector, s.f[0][0], s.f[1][0]))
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
        jacobian_range: [jmin, jmax],
        regular,
        winding,
        injective: regular && winding.abs() == 1,
        cup: k(2),
        saddles: [k(3), k(4)],
        ring_shape: f64::NAN,
    }
}

/// [`summarise`] of a ring whose sector σ is sector 0 turned by θσ (`first`: sector
/// 0's samples of the five fields). The Jacobian of χ and every curvature of a graph
/// over the χ plane are unchanged by turning the plane, so sector 0's χ serves every
/// sector; only the saddle pair mixes, by 2θσ.
fn summarise_turned(n: usize, first: &[Vec<[f64; 6]>]) -> Characteristic {
    let (x, y) = (&first[0], &first[1]);
    let [jmin, jmax] = jacobian_range(x.iter().zip(y).map(|(a, b)| a[1] * b[2] - a[2] * b[1]));
    let regular = jmin > 0.0 || jmax < 0.0;
    let points = super::annulus::points(1);
    let centre = points.iter().position(|p| p.centre).unwrap_or(0);
    let (cx, cy) = (x[centre][0], y[centre][0]);
    let centres: Vec<(usize, f64, f64)> = (0..n)
        .map(|s| {
            let a = 2.0 * PI * s as f64 / n as f64;
            (s, a.cos() * cx - a.sin() * cy, a.sin() * cx + a.cos() * cy)
        })
        .collect();
    let winding = winding_number(&centres);
    let cup = curvature(
        x.iter()
            .zip(y)
            .zip(&first[2])
            .map(|((a, b), c)| gaussian(a, b, c)),
    );
    let saddle = |which: usize| {
        curvature((0..n).flat_map(move |sector| {
            let a = 2.0 * PI * ((2 * sector) % n) as f64 / n as f64;
            let (cos, sin) = (a.cos(), a.sin());
            let (p, q) = if which == 0 { (cos, -sin) } else { (sin, cos) };
            x.iter()
                .zip(y)
                .zip(first[3].iter().zip(&first[4]))
                .map(move |((a, b), (s1, s2))| {
                    let z: [f64; 6] = std::array::from_fn(|d| p * s1[d] + q * s2[d]);
                    gaussian(a, b, &z)
                })
        }))
    };
    Characteristic {
        valence: n,
        jacobian_range: [jmin, jmax],
        regular,
        winding,
        injective: regular && winding.abs() == 1,
        cup,
        saddles: [saddle(0), saddle(1)],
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
