//! The shape a scheme gives real data near an EV: a fan carrying a quadratic, its exact
//! limit's Gaussian curvature ring by ring.
//!
//! The mesh is [`crate::shapes::fan`]`(n, 3)` (the regular star of sectors around a
//! valence-n EV) or its polar twin [`crate::shapes::figure_one`]`(n, 3)`, with z
//! replaced by the quadratic at every control point. Ring k is the
//! characteristic annulus scaled by 2⁻ᵏ: the samples of
//! [`crate::analysis::ring_points`] (12 · SAMPLES² per sector), moved to
//! (u, v)·2⁻ᵏ of their face. K comes from [`crate::eval::LimitSample::curvatures`]
//! (exact evaluation, any depth). Above [`MAX_SECTORS`] sectors, evenly spaced sectors
//! are sampled. For a bounded-curvature scheme max |K| per ring
//! settles to a finite value; for Catmull-Clark above valence 4 it grows with k.
//!
//! Two exact routes give the same numbers (the tests hold them to 1e-9 relative):
//! [`data_curvature_evaluated`] asks the [`Evaluator`] at every sample; for a
//! rotation-symmetric scheme [`data_curvature`] instead steps the fan's 2-ring k times
//! frequency by frequency ([`crate::analysis::SymmetricPower`]) and samples the
//! annulus of the level-k 2-ring ([`crate::analysis::RingSampler`]), which is the same
//! limit surface scaled by 2ᵏ in parameter, at a cost independent of the valence.

use crate::analysis::{RealMode, RingSampler, SymmetricPower};
use crate::eval::{EvalOptions, Evaluator};
use crate::mesh::Topology;
use crate::refine::gather;
use crate::scheme::Reach;
use crate::scheme::Scheme;
use crate::{Error, Result};
use serde::Serialize;

/// Most sectors sampled; at higher valences every ⌈n / 16⌉-th sector is (the cost stays
/// bounded, and neighbouring sectors of a high-valence fan differ little).
pub const MAX_SECTORS: usize = 16;

/// Quadratic data z = a x² + b y².
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quadratic {
    /// Coefficient of x².
    pub a: f64,
    /// Coefficient of y².
    pub b: f64,
}

impl Quadratic {
    /// The data sets the tests and `scheme analyze` use: x² + y², x² + ½y², x² − y².
    pub const STANDARD: [Quadratic; 3] = [
        Quadratic { a: 1.0, b: 1.0 },
        Quadratic { a: 1.0, b: 0.5 },
        Quadratic { a: 1.0, b: -1.0 },
    ];

    /// A readable name: `x² + ½y²` as `x^2+0.5y^2`.
    pub fn name(&self) -> String {
        format!("{}x^2{:+}y^2", self.a, self.b)
    }
}

/// Gaussian curvature over one ring.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RingCurvature {
    /// Ring (level) k.
    pub ring: u32,
    /// Smallest K.
    pub k_min: f64,
    /// Largest K.
    pub k_max: f64,
}

/// The layout of the fan's control points in the plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FanLayout {
    /// [`crate::shapes::fan`]: each sector a regular grid between two spokes (a star).
    Star,
    /// [`crate::shapes::figure_one`]: ring r at radius r/3, its points evenly spaced in
    /// angle (TR-689's Figure-1 layout).
    Polar,
}

/// K over rings `rings` of the fan carrying `data`, for `scheme` at valence `n`: by
/// frequency when the scheme is rotation-symmetric, else through the [`Evaluator`].
pub fn data_curvature(
    scheme: &dyn Scheme,
    n: usize,
    layout: FanLayout,
    data: Quadratic,
    rings: std::ops::RangeInclusive<u32>,
) -> Result<Vec<RingCurvature>> {
    Ok(quadratics_curvature(scheme, n, layout, &[data], rings)?
        .pop()
        .unwrap_or_default())
}

/// [`data_curvature`] of several data sets on one layout. By linearity the surfaces of
/// every a x² + b y² share their x and y, and their z is a Z₁ + b Z₂ with Z₁ and Z₂ the
/// limits of x² and y²: four fields are stepped and sampled, whatever the count.
fn quadratics_curvature(
    scheme: &dyn Scheme,
    n: usize,
    layout: FanLayout,
    data: &[Quadratic],
    rings: std::ops::RangeInclusive<u32>,
) -> Result<Vec<Vec<RingCurvature>>> {
    let analysis = crate::analysis::analyze(scheme, n, Reach::TwoRing)?;
    // The spectrum was computed by symmetry exactly when the matrix is symmetric.
    if analysis.spectrum.frequency(0).is_none() {
        return data
            .iter()
            .map(|&q| data_curvature_evaluated(scheme, n, layout, q, rings.clone()))
            .collect();
    }
    let mesh = data_fan(n, layout, Quadratic { a: 0.0, b: 0.0 });
    let topology = Topology::with_options(
        &mesh,
        &crate::mesh::TopologyOptions::default().with_max_valence(n.max(4)),
    )?;
    let hood = gather(&topology, 0, Reach::TwoRing)
        .ok_or_else(|| Error::Internal("the data fan has no regular 2-ring".into()))?;
    let field = |f: &dyn Fn(f64, f64) -> f64| -> Vec<f64> {
        hood.points
            .iter()
            .map(|&p| {
                let q = &mesh.positions[3 * p as usize..3 * p as usize + 2];
                f(q[0], q[1])
            })
            .collect()
    };
    let base = [
        field(&|x, _| x),
        field(&|_, y| y),
        field(&|x, _| x * x),
        field(&|_, y| y * y),
    ];
    let refs: Vec<&[f64]> = base.iter().map(|f| f.as_slice()).collect();
    let mut power = SymmetricPower::new_symmetric(&analysis.matrix, &refs)?
        .recentred(&analysis.stencils.limit)?;
    let sampler = RingSampler::of(scheme, n)?;
    let sectors: Vec<usize> = (0..n).step_by(n.div_ceil(MAX_SECTORS)).collect();
    let mut out: Vec<Vec<RingCurvature>> = vec![Vec::new(); data.len()];
    let mut level = 0;
    for k in rings {
        while level < k {
            power.step();
            level += 1;
        }
        let samples = match power.real_modes() {
            Some(modes) => turned_samples(&sampler, &modes, n, &sectors)?,
            None => {
                let fields = power.fields();
                let refs: Vec<&[f64]> = fields.iter().map(|f| f.as_slice()).collect();
                sectors
                    .iter()
                    .map(|&s| sampler.sample(&refs, s))
                    .collect::<Result<_>>()?
            }
        };
        for (q, rows) in data.iter().zip(out.iter_mut()) {
            let values = samples.iter().flat_map(|s| {
                s[0].iter()
                    .zip(&s[1])
                    .zip(&s[2])
                    .zip(&s[3])
                    .map(|(((x, y), z1), z2)| {
                        let z: [f64; 6] = std::array::from_fn(|d| q.a * z1[d] + q.b * z2[d]);
                        Ok(gaussian(x, y, &z))
                    })
            });
            rows.push(ring_range(k, n, values)?);
        }
    }
    Ok(out)
}

/// One row of [`data_curvature_table`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DataCurvature {
    /// The fan's layout.
    pub layout: FanLayout,
    /// The data it carries.
    pub data: Quadratic,
    /// K per ring.
    pub rings: Vec<RingCurvature>,
}

/// [`data_curvature`] for both layouts and every [`Quadratic::STANDARD`] data set (the
/// table `scheme analyze` prints), the two layouts in parallel.
pub fn data_curvature_table(
    scheme: &dyn Scheme,
    n: usize,
    rings: std::ops::RangeInclusive<u32>,
) -> Result<Vec<DataCurvature>> {
    use rayon::prelude::*;
    // The shared analysis and sampler are built once, before the parallel part.
    if crate::analysis::analyze(scheme, n, Reach::TwoRing)?
        .spectrum
        .frequency(0)
        .is_some()
    {
        RingSampler::of(scheme, n)?;
    }
    let layouts = [FanLayout::Star, FanLayout::Polar];
    let per_layout: Vec<Vec<Vec<RingCurvature>>> = layouts
        .into_par_iter()
        .map(|layout| quadratics_curvature(scheme, n, layout, &Quadratic::STANDARD, rings.clone()))
        .collect::<Result<_>>()?;
    Ok(layouts
        .into_iter()
        .zip(per_layout)
        .flat_map(|(layout, sets)| {
            Quadratic::STANDARD
                .into_iter()
                .zip(sets)
                .map(move |(data, rings)| DataCurvature {
                    layout,
                    data,
                    rings,
                })
        })
        .collect())
}

/// As [`data_curvature`], always through the [`Evaluator`] (any scheme).
pub fn data_curvature_evaluated(
    scheme: &dyn Scheme,
    n: usize,
    layout: FanLayout,
    data: Quadratic,
    rings: std::ops::RangeInclusive<u32>,
) -> Result<Vec<RingCurvature>> {
    let mesh = data_fan(n, layout, data);
    let eval = Evaluator::new(&mesh, scheme, &EvalOptions::default())?;
    // Only the sample positions of the ring are needed (the same for every scheme).
    let stride = n.div_ceil(MAX_SECTORS);
    let base: Vec<_> = crate::analysis::ring_points(n)?
        .into_iter()
        .filter(|s| s.sector % stride == 0)
        .collect();
    let mut out = Vec::new();
    for k in rings {
        let scale = 0.5f64.powi(k as i32);
        let points: Vec<(usize, f64, f64)> = base
            .iter()
            .map(|s| (s.face, s.u * scale, s.v * scale))
            .collect();
        let values = eval
            .evaluate_many(&points)
            .into_iter()
            .map(|sample| Ok(sample?.curvatures().0));
        out.push(ring_range(k, n, values)?);
    }
    Ok(out)
}

/// Per sector of `sectors`, the samples of each field, from sector 0's samples of its
/// modes turned by kθσ (the sampler is linear and rotation-symmetric): about five
/// evaluations per field instead of one per sector.
fn turned_samples(
    sampler: &RingSampler,
    modes: &[Vec<RealMode>],
    n: usize,
    sectors: &[usize],
) -> Result<Vec<Vec<Vec<[f64; 6]>>>> {
    // base[f][m] = (k, samples of Re M_k, samples of Im M_k) at sector 0.
    type ModeSamples = (usize, Vec<[f64; 6]>, Vec<[f64; 6]>);
    let base: Vec<Vec<ModeSamples>> = modes
        .iter()
        .map(|field| {
            field
                .iter()
                .map(|m| {
                    let [re, im] = sampler.sample_mode(m)?;
                    Ok((m.frequency, re, im))
                })
                .collect::<Result<_>>()
        })
        .collect::<Result<_>>()?;
    Ok(sectors
        .iter()
        .map(|&sigma| {
            base.iter()
                .map(|field| {
                    let len = field.first().map_or(0, |m| m.1.len());
                    let mut out = vec![[0.0; 6]; len];
                    for (k, re, im) in field {
                        let turn = (k * sigma) % n;
                        if turn == 0 {
                            // Unturned (frequency 0, or sector 0): the real part as it is.
                            for (o, r) in out.iter_mut().zip(re) {
                                for d in 0..6 {
                                    o[d] += r[d];
                                }
                            }
                            continue;
                        }
                        let a = 2.0 * std::f64::consts::PI * turn as f64 / n as f64;
                        let (cos, sin) = (a.cos(), a.sin());
                        for ((o, r), i) in out.iter_mut().zip(re).zip(im) {
                            for d in 0..6 {
                                o[d] += cos * r[d] - sin * i[d];
                            }
                        }
                    }
                    out
                })
                .collect()
        })
        .collect())
}

/// The fan of `layout` at valence `n` with z replaced by `data`.
fn data_fan(n: usize, layout: FanLayout, data: Quadratic) -> crate::mesh::PolyMesh {
    let size = crate::analysis::RING_FAN_SIZE;
    let mut mesh = match layout {
        FanLayout::Star => crate::shapes::fan(n, size),
        FanLayout::Polar => crate::shapes::figure_one(n, size),
    };
    for p in mesh.positions.chunks_mut(3) {
        p[2] = data.a * p[0] * p[0] + data.b * p[1] * p[1];
    }
    mesh
}

/// The range of K over ring `k`'s samples; an error at the first sample that failed or
/// whose K is not finite.
fn ring_range(
    k: u32,
    n: usize,
    values: impl Iterator<Item = Result<f64>>,
) -> Result<RingCurvature> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for kg in values {
        let kg = kg?;
        if !kg.is_finite() {
            return Err(not_finite(k, n));
        }
        lo = lo.min(kg);
        hi = hi.max(kg);
    }
    Ok(RingCurvature {
        ring: k,
        k_min: lo,
        k_max: hi,
    })
}

fn not_finite(k: u32, n: usize) -> Error {
    Error::Internal(format!(
        "curvature not finite in ring {k} of the valence-{n} fan"
    ))
}

/// Gaussian curvature of the surface (x, y, z), each `[f, f_s, f_t, f_ss, f_st, f_tt]`.
fn gaussian(x: &[f64; 6], y: &[f64; 6], z: &[f64; 6]) -> f64 {
    let d = |k: usize| [x[k], y[k], z[k]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let (du, dv) = (d(1), d(2));
    let normal = [
        du[1] * dv[2] - du[2] * dv[1],
        du[2] * dv[0] - du[0] * dv[2],
        du[0] * dv[1] - du[1] * dv[0],
    ];
    let area2 = dot(normal, normal);
    // With N unnormalised, L N − M² picks up |N|² and EG − F² = |N|².
    let (l, m, nn) = (dot(d(3), normal), dot(d(4), normal), dot(d(5), normal));
    (l * nn - m * m) / (area2 * area2)
}
