//! The tuner over `bounded-2ring`: per valence, the λ whose designed cup has the most
//! uniform Gaussian curvature over the characteristic ring, and the largest λ whose
//! cup is still convex (the family's frontier).
//!
//! Objective: max |K| / min |K| of the cup over the ring
//! ([`crate::analysis::characteristic`], exact for this family), infinite where K changes
//! sign or the design fails. Search: a grid over [`GRID`], golden section around the
//! best grid point to 1e-3; the frontier by bisection between the last convex and the
//! first non-convex grid point, to 1e-3. Each evaluation designs the valence afresh
//! (about a second), so a valence takes 20 to 40 s.

use super::BoundedTwoRing;
use crate::analysis::characteristic;
use crate::Result;

/// The λ grid searched.
pub const GRID: [f64; 9] = [
    0.55,
    0.6,
    0.65,
    0.7,
    0.75,
    0.8,
    0.85,
    0.9,
    crate::scheme::MAX_LAMBDA,
];

/// The tuner's result at one valence.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TwoRingTuned {
    /// Valence.
    pub valence: usize,
    /// The λ with the most uniform cup curvature.
    pub lambda: f64,
    /// Its cup max/min |K|.
    pub cup_ratio: f64,
    /// The largest λ (to 1e-3) with a convex cup, if any grid point has one.
    pub largest_convex_lambda: Option<f64>,
}

/// Cup max/min |K| of the family at (n, λ); infinite when not convex or not buildable.
pub fn cup_ratio(n: usize, lambda: f64) -> Result<f64> {
    let scheme = BoundedTwoRing::new(lambda)?;
    match characteristic(&scheme, n) {
        Ok(c) if c.injective && c.cup.one_sign && c.cup.k_min > 0.0 => Ok(c.cup.ratio),
        Ok(_) | Err(crate::Error::Unsupported(_)) => Ok(f64::INFINITY),
        Err(e) => Err(e),
    }
}

/// Tune valence `n`.
pub fn tune_two_ring(n: usize) -> Result<TwoRingTuned> {
    let values: Vec<f64> = GRID
        .iter()
        .map(|&l| cup_ratio(n, l))
        .collect::<Result<_>>()?;
    let best = (0..GRID.len())
        .min_by(|&a, &b| values[a].total_cmp(&values[b]))
        .unwrap_or(0);
    let (lambda, ratio) = if values[best].is_finite() {
        let a = GRID[best.saturating_sub(1)];
        let b = GRID[(best + 1).min(GRID.len() - 1)];
        golden(n, a, b)?
    } else {
        (GRID[best], values[best])
    };
    let last = (0..GRID.len()).rev().find(|&k| values[k].is_finite());
    let largest_convex_lambda = match last {
        Some(k) if k + 1 < GRID.len() => Some(bisect(n, GRID[k], GRID[k + 1])?),
        Some(k) => Some(GRID[k]),
        None => None,
    };
    Ok(TwoRingTuned {
        valence: n,
        lambda,
        cup_ratio: ratio,
        largest_convex_lambda,
    })
}

fn golden(n: usize, mut a: f64, mut b: f64) -> Result<(f64, f64)> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (cup_ratio(n, c)?, cup_ratio(n, d)?);
    while b - a > 1e-3 {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - g * (b - a);
            fc = cup_ratio(n, c)?;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + g * (b - a);
            fd = cup_ratio(n, d)?;
        }
    }
    let l = (a + b) / 2.0;
    Ok((l, cup_ratio(n, l)?))
}

/// Largest convex λ in [a, b], a convex and b not.
fn bisect(n: usize, mut a: f64, mut b: f64) -> Result<f64> {
    while b - a > 1e-3 {
        let m = (a + b) / 2.0;
        if cup_ratio(n, m)?.is_finite() {
            a = m;
        } else {
            b = m;
        }
    }
    Ok(a)
}
