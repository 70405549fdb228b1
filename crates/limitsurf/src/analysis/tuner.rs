//! The tuner: per valence, the λ of the bounded family ([`crate::scheme::Bounded`]) that
//! minimises the variation of the limit's Gaussian curvature near the EV.
//!
//! Objective (ours; the 2006 paper's exact definition could not be obtained): the
//! ratio max |K| / min |K| of the Gaussian curvature of the cup eigenfunction over the
//! characteristic ring ([`super::characteristic`]), infinite where K changes sign (the
//! cup is then not convex). The search is a grid over [`TUNE_RANGE`] in steps of 0.01,
//! refined by golden-section search around the best grid point to 1e-4. The saddles'
//! ratios at the optimum and the largest λ whose cup is still convex are reported too.
//!
//! What it finds for the 1-ring family (see the README's table): optima close to
//! Catmull-Clark's own λ, and no convex cup above λ ≈ 0.71 — the family's stencils only
//! touch the EV's 1-ring, which is not enough freedom for the large λ TR-689 wants.

use super::{analyze_uncached, characteristic_of};
use crate::scheme::{Bounded, Reach};
use crate::Result;

/// The λ interval searched (its lower end is raised to ½ for even valences, where the
/// family needs λ > ½).
pub const TUNE_RANGE: (f64, f64) = (0.36, crate::scheme::MAX_LAMBDA);

/// The tuner's result at one valence.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Tuned {
    /// Valence.
    pub valence: usize,
    /// The best λ found.
    pub lambda: f64,
    /// The objective there: max/min |K| of the cup (infinite: no convex cup anywhere).
    pub cup_ratio: f64,
    /// max/min |K| of each saddle at the best λ (infinite where K changes sign).
    pub saddle_ratios: [f64; 2],
    /// The characteristic map is regular and injective at the best λ.
    pub regular: bool,
    /// The largest λ on the grid whose cup is convex, if any.
    pub largest_convex_lambda: Option<f64>,
}

/// The objective at (n, λ), with the characteristic-map verdict and saddle ratios.
/// Targets the construction cannot meet at this valence count as infinitely bad.
fn objective(n: usize, lambda: f64) -> Result<(f64, bool, [f64; 2])> {
    let scheme = Bounded::new(lambda)?;
    if scheme.check_valence(n).is_err() {
        return Ok((f64::INFINITY, false, [f64::INFINITY; 2]));
    }
    // A spectrum too degenerate to analyse (eigenvalues colliding near the edge of the
    // feasible range) is a point the tuner should not choose either.
    let analysed =
        analyze_uncached(&scheme, n, Reach::TwoRing).and_then(|a| characteristic_of(&scheme, &a));
    match analysed {
        Ok(c) => Ok((
            c.cup.ratio,
            c.injective,
            [c.saddles[0].ratio, c.saddles[1].ratio],
        )),
        Err(crate::Error::Unsupported(_)) => Ok((f64::INFINITY, false, [f64::INFINITY; 2])),
        Err(e) => Err(e),
    }
}

/// Tune valence `n` (3 or more, not 4).
pub fn tune(n: usize) -> Result<Tuned> {
    let lo = if n % 2 == 0 {
        0.501f64.max(TUNE_RANGE.0)
    } else {
        TUNE_RANGE.0
    };
    let steps = ((TUNE_RANGE.1 - lo) / 0.01).floor() as usize;
    let grid: Vec<f64> = (0..=steps).map(|k| lo + 0.01 * k as f64).collect();
    let mut values = Vec::with_capacity(grid.len());
    for &l in &grid {
        values.push(objective(n, l)?.0);
    }
    let best = (0..grid.len())
        .min_by(|&a, &b| values[a].total_cmp(&values[b]))
        .unwrap_or(0);
    let largest_convex_lambda = grid
        .iter()
        .zip(&values)
        .rfind(|(_, v)| v.is_finite())
        .map(|(l, _)| *l);
    let lambda = if values[best].is_finite() {
        let a = grid[best.saturating_sub(1)];
        let b = grid[(best + 1).min(grid.len() - 1)];
        golden_section(n, a, b)?
    } else {
        grid[best]
    };
    let (cup_ratio, regular, saddle_ratios) = objective(n, lambda)?;
    Ok(Tuned {
        valence: n,
        lambda,
        cup_ratio,
        saddle_ratios,
        regular,
        largest_convex_lambda,
    })
}

/// Minimise the objective on [a, b] to 1e-4.
fn golden_section(n: usize, mut a: f64, mut b: f64) -> Result<f64> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (objective(n, c)?.0, objective(n, d)?.0);
    while b - a > 1e-4 {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - g * (b - a);
            fc = objective(n, c)?.0;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + g * (b - a);
            fd = objective(n, d)?.0;
        }
    }
    Ok((a + b) / 2.0)
}
