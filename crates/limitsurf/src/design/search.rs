//! Designing the eigenvectors: the characteristic map by Nelder–Mead over its five free
//! sector-0 numbers, and for each candidate map the cup and saddles by least squares
//! on their Hessians ([`super::fit`]).

use super::eigen_net::EigenNet;
use super::fit::{least_squares, spectral, Frame};
use super::modes::{symmetric, PARAMETERS};
use crate::analysis::nelder_mead::nelder_mead;
use crate::Result;
use std::f64::consts::PI;

/// Smallest accepted min/max of the characteristic map's Jacobian over the annulus.
pub const MIN_JACOBIAN_RATIO: f64 = 0.05;

/// Evaluations per Nelder–Mead start.
const BUDGET: usize = 1500;

/// The designed eigenvectors of one (valence, λ), as sector-0 parameters of
/// [`symmetric`] vectors (the cup's `[4]` is zero: it is mirror-symmetric and real).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Eigenvectors {
    /// Characteristic map (frequency 1, eigenvalue λ); `chi[0]` = 1.
    pub chi: [f64; PARAMETERS],
    /// Cup (frequency 0, eigenvalue μ), without its EV value.
    pub cup: [f64; PARAMETERS],
    /// Saddles (frequency 2, eigenvalue μ): the real and imaginary parts.
    pub saddle: [f64; PARAMETERS],
    /// Largest spectral distance of Hₓ/2 from its target over the annulus (below 1: the
    /// cup is convex and the saddles hyperbolic there).
    pub deviation: f64,
}

/// Annulus samples of every basis vector (sector 0).
struct Bases {
    /// χ's six basis vectors: (x, y) samples.
    chi: Vec<[Vec<[f64; 6]>; 2]>,
    /// The cup's five basis vectors (parameters 0, 1, 2, 3, 5).
    cup: Vec<Vec<[f64; 6]>>,
    /// The saddle's six basis vectors: (real part, imaginary part) samples.
    saddle: Vec<[Vec<[f64; 6]>; 2]>,
}

const CUP_PARAMETERS: [usize; 5] = [0, 1, 2, 3, 5];

impl Bases {
    fn new(n: usize, lambda: f64) -> Result<Self> {
        let net = EigenNet::new(n)?;
        let mu = lambda * lambda;
        let unit = |k: usize| -> [f64; PARAMETERS] {
            std::array::from_fn(|i| f64::from(u8::from(i == k)))
        };
        let mut chi = Vec::new();
        let mut saddle = Vec::new();
        for k in 0..PARAMETERS {
            let [re, im] = symmetric(n, 1, &unit(k), 0.0);
            let [x, y, _] = net.sector_samples([&re, &im, &re], lambda)?;
            chi.push([x, y]);
            let [re, im] = symmetric(n, 2, &unit(k), 0.0);
            let [a, b, _] = net.sector_samples([&re, &im, &re], mu)?;
            saddle.push([a, b]);
        }
        let cup_fields: Vec<Vec<f64>> = CUP_PARAMETERS
            .iter()
            .map(|&k| symmetric(n, 0, &unit(k), 0.0)[0].clone())
            .collect();
        let mut cup = Vec::new();
        for group in cup_fields.chunks(3) {
            let pick = |i: usize| group[i.min(group.len() - 1)].as_slice();
            let s = net.sector_samples([pick(0), pick(1), pick(2)], mu)?;
            cup.extend(s.into_iter().take(group.len()));
        }
        Ok(Bases { chi, cup, saddle })
    }

    fn samples(&self) -> usize {
        self.chi[0][0].len()
    }

    /// χ's frames for parameters `p` (p[0] = 1), with min/max det J over them
    /// (negative when the map folds).
    fn frames(&self, p: &[f64; PARAMETERS]) -> (Vec<Frame>, f64) {
        let mut frames = Vec::with_capacity(self.samples());
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in 0..self.samples() {
            let field = |d: usize| -> [f64; 6] {
                std::array::from_fn(|e| (0..PARAMETERS).map(|k| p[k] * self.chi[k][d][s][e]).sum())
            };
            let f = Frame::new(&field(0), &field(1));
            lo = lo.min(f.det);
            hi = hi.max(f.det);
            frames.push(f);
        }
        let ratio = if lo > 0.0 {
            lo / hi
        } else {
            lo / hi.abs().max(f64::MIN_POSITIVE)
        };
        (frames, ratio)
    }

    /// Fit the cup and saddles to the frames; returns their parameters and the
    /// deviation.
    fn fit(&self, frames: &[Frame]) -> Option<([f64; PARAMETERS], [f64; PARAMETERS], f64)> {
        let mut cup_rows = Vec::with_capacity(frames.len());
        let mut saddle_rows = Vec::with_capacity(frames.len());
        let mut hessians = Vec::with_capacity(frames.len());
        for (s, f) in frames.iter().enumerate() {
            let w = f.det.abs().sqrt();
            let cup: [[f64; 3]; 5] = std::array::from_fn(|k| f.hessian(&self.cup[k][s]));
            let re: [[f64; 3]; 6] = std::array::from_fn(|k| f.hessian(&self.saddle[k][0][s]));
            let im: [[f64; 3]; 6] = std::array::from_fn(|k| f.hessian(&self.saddle[k][1][s]));
            cup_rows.push((w, vec![(cup, [2.0, 0.0, 2.0])]));
            saddle_rows.push((w, vec![(re, [2.0, 0.0, -2.0]), (im, [0.0, 2.0, 0.0])]));
            hessians.push((cup, re, im));
        }
        let c = least_squares::<5>(&cup_rows)?;
        let u = least_squares::<6>(&saddle_rows)?;
        let combine = |basis: &[[f64; 3]], coef: &[f64]| -> [f64; 3] {
            std::array::from_fn(|e| basis.iter().zip(coef).map(|(h, c)| c * h[e]).sum())
        };
        let mut worst = 0.0f64;
        for (cup, re, im) in &hessians {
            let hc = combine(cup, &c);
            let hr = combine(re, &u);
            let hi = combine(im, &u);
            worst = worst
                .max(spectral([
                    hc[0] / 2.0 - 1.0,
                    hc[1] / 2.0,
                    hc[2] / 2.0 - 1.0,
                ]))
                .max(spectral([
                    hr[0] / 2.0 - 1.0,
                    hr[1] / 2.0,
                    hr[2] / 2.0 + 1.0,
                ]))
                .max(spectral([hi[0] / 2.0, hi[1] / 2.0 - 1.0, hi[2] / 2.0]));
        }
        let mut cup = [0.0; PARAMETERS];
        for (k, &i) in CUP_PARAMETERS.iter().enumerate() {
            cup[i] = c[k];
        }
        Some((cup, u, worst))
    }

    /// The search objective at χ parameters p[1..] (p[0] = 1).
    fn objective(&self, q: &[f64; 5]) -> f64 {
        let p = chi_parameters(q);
        let (frames, ratio) = self.frames(&p);
        if ratio <= 0.0 {
            return 1e6 - ratio;
        }
        if ratio < MIN_JACOBIAN_RATIO {
            return 1e3 + (MIN_JACOBIAN_RATIO - ratio) * 1e3;
        }
        self.fit(&frames).map_or(1e6, |(_, _, worst)| worst)
    }
}

fn chi_parameters(q: &[f64; 5]) -> [f64; PARAMETERS] {
    [1.0, q[0], q[1], q[2], q[3], q[4]]
}

/// Design the eigenvectors of valence `n` at subdominant eigenvalue `lambda`.
pub fn design_eigenvectors(n: usize, lambda: f64) -> Result<Eigenvectors> {
    let bases = Bases::new(n, lambda)?;
    let theta = 2.0 * PI / n as f64;
    let f = |q: &[f64; 5]| Ok(bases.objective(q));
    let mut best: Option<([f64; 5], f64)> = None;
    // Polar starts: ring 1 on the unit circle, ring 2 on a circle of radius r.
    for exponent in [0.6, 1.0, 1.4] {
        let r = lambda.powf(-exponent);
        let start = [1.0, r, r * (theta / 4.0).cos(), r * (theta / 4.0).sin(), r];
        let (p, v) = nelder_mead(f, start, 0.05, BUDGET)?;
        let (p, v) = if v.is_finite() {
            nelder_mead(f, p, 0.01, BUDGET)?
        } else {
            (p, v)
        };
        if best.is_none_or(|b| v < b.1) {
            best = Some((p, v));
        }
    }
    let (q, _) = best.expect("three starts ran");
    let chi = chi_parameters(&q);
    let (frames, ratio) = bases.frames(&chi);
    let fitted = (ratio >= MIN_JACOBIAN_RATIO)
        .then(|| bases.fit(&frames))
        .flatten();
    let Some((cup, saddle, deviation)) = fitted else {
        return Err(crate::Error::Unsupported(format!(
            "bounded-2ring: no regular characteristic map found at valence {n}, lambda {lambda}"
        )));
    };
    Ok(Eigenvectors {
        chi,
        cup,
        saddle,
        deviation,
    })
}
