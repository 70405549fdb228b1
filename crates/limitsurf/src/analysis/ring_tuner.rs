//! Tuning the 2-ring: for a fixed λ, the parameters of [`BoundedRing`] that make the
//! cup eigenfunction's Gaussian curvature as uniform as possible over the
//! characteristic ring, by Nelder–Mead from [`Bounded`]'s rules (all parameters 0).
//!
//! Objective: max |K| / min |K| of the cup when K keeps one sign; otherwise
//! 10³ + (−K_min / K_max), which rewards shrinking the negative part and ranks every
//! non-convex cup behind every convex one. A candidate whose characteristic map is not
//! regular and injective, whose Jacobian varies by more than 1/[`MIN_JACOBIAN_RATIO`]
//! over the ring (a nearly singular map makes K blow up and would game the objective),
//! or whose 2-ring block would bring an eigenvalue up to μ, scores infinity. The search stops after [`MAX_EVALUATIONS`] evaluations.

use super::nelder_mead::nelder_mead;
use super::{analyze_uncached, characteristic_of, local_matrix};
use crate::scheme::bounded_ring::{RingStencils, RING_PARAMETERS};
use crate::scheme::{Bounded, BoundedRing, CatmullClark, Reach};
use crate::Result;
use std::collections::HashMap;

/// Default evaluation budget of one search.
pub const MAX_EVALUATIONS: usize = 600;

/// Smallest accepted min/max of the characteristic map's Jacobian over the ring.
pub const MIN_JACOBIAN_RATIO: f64 = 0.05;

/// The best 2-ring parameters found at one (valence, λ).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RingTuned {
    /// Valence.
    pub valence: usize,
    /// The fixed λ.
    pub lambda: f64,
    /// The best parameters (see [`crate::scheme::bounded_ring`]).
    pub params: [f64; RING_PARAMETERS],
    /// Cup max/min |K| there (infinite when the cup is not convex).
    pub cup_ratio: f64,
    /// The objective of the 1-ring family (all parameters 0), for comparison.
    pub objective_one_ring: f64,
    /// The objective value reached.
    pub objective: f64,
    /// Largest eigenvalue modulus after 1, λ, λ, μ, μ, μ.
    pub largest_other: f64,
}

/// Catmull-Clark's stencils over the 2-ring of the neighbours' new vertex points and of
/// the new points of the 1-ring's outer edges (rows of the 2-ring matrix: the new
/// r_{i,0} and r_{i,2} are e_i's and f_i's vertex points, r_{i,1} and r_{i,3} the edge
/// points of e_i f_i and f_i e_{i+1}).
pub fn standard_ring_stencils(n: usize) -> Result<RingStencils> {
    let m = local_matrix(&CatmullClark, n, Reach::TwoRing)?;
    let row = |i: usize| m.dense_row(i);
    let outer = |i: usize, k: usize| row(1 + 2 * n + 4 * i + k);
    let mut vertices: Vec<Vec<f64>> = (0..n).map(|i| outer(i, 0)).collect();
    vertices.extend((0..n).map(|i| outer(i, 2)));
    let edges = (0..n).flat_map(|i| [outer(i, 1), outer(i, 3)]).collect();
    Ok((vertices, edges))
}

/// The [`BoundedRing`] scheme at valence `n` (other valences: [`Bounded`]).
pub fn bounded_ring(lambda: f64, params: [f64; RING_PARAMETERS], n: usize) -> Result<BoundedRing> {
    let mut standard = HashMap::new();
    standard.insert(n, standard_ring_stencils(n)?);
    BoundedRing::new(lambda, params, standard)
}

/// Objective and diagnostics of one candidate.
fn evaluate(n: usize, lambda: f64, params: [f64; RING_PARAMETERS]) -> Result<(f64, f64, f64)> {
    let scheme = bounded_ring(lambda, params, n)?;
    let a = match analyze_uncached(&scheme, n, Reach::TwoRing) {
        Ok(a) => a,
        Err(crate::Error::Unsupported(_)) => return Ok((f64::INFINITY, f64::INFINITY, 1.0)),
        Err(e) => return Err(e),
    };
    let mu = lambda * lambda;
    let other = a.spectrum.values[6].modulus();
    if other >= mu * (1.0 - 1e-9) {
        return Ok((f64::INFINITY, f64::INFINITY, other));
    }
    let c = match characteristic_of(&scheme, &a) {
        Ok(c) => c,
        Err(crate::Error::Unsupported(_)) => return Ok((f64::INFINITY, f64::INFINITY, other)),
        Err(e) => return Err(e),
    };
    // A nearly singular characteristic map makes K blow up somewhere, which would game
    // the objective: require the Jacobian to stay within a factor 20 over the ring.
    let [j0, j1] = c.jacobian_range;
    if !c.injective || j0.abs().min(j1.abs()) < MIN_JACOBIAN_RATIO {
        return Ok((f64::INFINITY, f64::INFINITY, other));
    }
    let cup = c.cup;
    let objective = if cup.one_sign {
        cup.ratio
    } else if cup.k_max > 0.0 {
        1e3 + (-cup.k_min / cup.k_max)
    } else {
        1e3 + (-cup.k_max / cup.k_min)
    };
    Ok((objective, cup.ratio, other))
}

/// Search the 2-ring parameters at valence `n` for a fixed `lambda`, with the default
/// budget of [`MAX_EVALUATIONS`] evaluations.
pub fn tune_ring(n: usize, lambda: f64) -> Result<RingTuned> {
    tune_ring_with(n, lambda, MAX_EVALUATIONS)
}

/// As [`tune_ring`], with `budget` objective evaluations.
pub fn tune_ring_with(n: usize, lambda: f64, budget: usize) -> Result<RingTuned> {
    tune_ring_reporting(n, lambda, budget, &|| {})
}

/// [`tune_ring_with`], calling `on_evaluation` before each objective evaluation (a
/// progress count; a search takes about `budget` of them, plus two).
pub fn tune_ring_reporting(
    n: usize,
    lambda: f64,
    budget: usize,
    on_evaluation: &dyn Fn(),
) -> Result<RingTuned> {
    Bounded::new(lambda)?.check_valence(n)?;
    let f = |p: &[f64; RING_PARAMETERS]| {
        on_evaluation();
        evaluate(n, lambda, *p).map(|r| r.0)
    };
    let start = [0.0; RING_PARAMETERS];
    let (params, objective) = nelder_mead(f, start, 0.05, budget.max(RING_PARAMETERS + 1))?;
    let (_, cup_ratio, largest_other) = evaluate(n, lambda, params)?;
    let (objective_one_ring, _, _) = evaluate(n, lambda, start)?;
    Ok(RingTuned {
        valence: n,
        lambda,
        params,
        cup_ratio,
        objective_one_ring,
        objective,
        largest_other,
    })
}
