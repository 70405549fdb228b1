//! `bounded-2ring`: the bounded-curvature family whose rules reach the EV's 2-ring,
//! designed eigenvector-first.
//!
//! Per valence n ≠ 4, on first use: the eigenvectors are designed
//! ([`super::design_eigenvectors`]), the 2-ring matrix is completed with the smallest
//! change from Catmull-Clark's ([`super::completion`]), its spectrum is checked
//! (1, λ, λ, μ = λ² three times, every other eigenvalue below μ), and its rows become
//! the rules for every new point within two rings of the EV: the new EV, the spoke
//! and face points, the 1-ring's vertex points and the points of its outer edges.
//! The limit and tangent stencils are the matrix's left eigenvectors (over the 2-ring).
//! Everything else is Catmull-Clark's. The result is cached per valence.

use super::completion::complete;
use super::modes::symmetric;
use super::reproduction::shares;
use super::search::{design_eigenvectors, Eigenvectors};
use crate::analysis::{eigen_stencils, spectrum, Eigenvalue};
use crate::scheme::{
    CatmullClark, LimitMasks, NeighbourhoodLimit, NeighbourhoodRules, Reach, Scheme, VertexConfig,
};
use crate::{Error, Result};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// What was built for one valence, with the figures that say how good it is.
#[derive(Debug, Clone)]
pub struct TwoRingDesign {
    /// Valence.
    pub valence: usize,
    /// Subdominant eigenvalue λ (μ = λ²).
    pub lambda: f64,
    /// The designed eigenvectors.
    pub eigenvectors: Eigenvectors,
    /// The leading eigenvalues of the completed matrix (eight of them).
    pub leading: Vec<Eigenvalue>,
    /// Largest modulus after 1, λ, λ, μ, μ, μ.
    pub next_eigenvalue: f64,
    /// max |A − A_CC|.
    pub max_change: f64,
    /// ‖A − A_CC‖_F.
    pub change_norm: f64,
    /// The most negative weight of any rule.
    pub min_weight: f64,
    /// The cup's share of |χ|² sampled at the characteristic map's control points (1:
    /// quadratic data keeps its curvature at the EV; see `design/reproduction.rs`).
    pub cup_share: f64,
    /// The first saddle's share of x² − y² on the same layout.
    pub saddle_share: f64,
    /// The rules.
    pub rules: Arc<NeighbourhoodRules>,
}

/// Which λ each valence gets.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Lambda {
    Fixed(f64),
    Table,
}

/// Which limit stencil the completed matrix has (its left eigenvector of 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LimitChoice {
    /// Whatever the smallest change from Catmull-Clark's matrix gives, with the cup's
    /// EV value chosen to make that change smallest (the default). Not a convex
    /// combination: the EV's weight is 1.30 at valence 8, λ = 0.9, and the limit of
    /// quadratic data is about 9 times as curved at the EV as the data.
    #[default]
    MinimalChange,
    /// Catmull-Clark's limit stencil (convex), imposed by the smallest further change;
    /// it fixes the cup's EV value. The curvature at the EV comes close to the data's,
    /// but the first ring of faces ripples more (`design/completion.rs` says by how
    /// much, and how to measure it). CLI: `bounded-2ring:lambda=X,limit=catmull-clark`.
    CatmullClark,
}

/// The eigenvector-designed 2-ring family (module docs).
#[derive(Debug)]
pub struct BoundedTwoRing {
    lambda: Lambda,
    limit: LimitChoice,
    designs: Mutex<HashMap<usize, Arc<TwoRingDesign>>>,
}

/// The λ table of `bounded-2ring`: the tuner's optimum (`limitsurf scheme tune
/// --family bounded-2ring --valences 3-16`, to 1e-3), the λ whose cup has the most
/// uniform curvature. A test checks that each entry it samples is a local minimum.
pub const TUNED_LAMBDA_2RING: [(usize, f64); 13] = [
    (3, 0.558),
    (5, 0.578),
    (6, 0.583),
    (7, 0.654),
    (8, 0.665),
    (9, 0.669),
    (10, 0.712),
    (11, 0.712),
    (12, 0.730),
    (13, 0.742),
    (14, 0.762),
    (15, 0.765),
    (16, 0.786),
];

impl BoundedTwoRing {
    /// λ at every EV; it must lie in (½, [`crate::scheme::MAX_LAMBDA`]]. Whether a
    /// valence can meet it is found when the valence is first used.
    pub fn new(lambda: f64) -> Result<Self> {
        crate::scheme::check_lambda(
            "bounded-2ring",
            lambda,
            0.5,
            "above ½, the lower end of its design",
        )?;
        Ok(BoundedTwoRing {
            lambda: Lambda::Fixed(lambda),
            limit: LimitChoice::default(),
            designs: Mutex::new(HashMap::new()),
        })
    }

    /// The same family with limit stencil `limit` (default
    /// [`LimitChoice::MinimalChange`]).
    pub fn with_limit(mut self, limit: LimitChoice) -> Self {
        self.limit = limit;
        self.designs = Mutex::new(HashMap::new());
        self
    }

    /// The family with the tuned λ table.
    pub fn tuned() -> Self {
        BoundedTwoRing {
            lambda: Lambda::Table,
            limit: LimitChoice::default(),
            designs: Mutex::new(HashMap::new()),
        }
    }

    /// λ at valence `n`.
    pub fn lambda_at(&self, n: usize) -> Result<f64> {
        match self.lambda {
            Lambda::Fixed(l) => Ok(l),
            Lambda::Table => TUNED_LAMBDA_2RING
                .iter()
                .find(|(v, _)| *v == n)
                .map(|(_, l)| *l)
                .ok_or_else(|| {
                    Error::Unsupported(format!(
                        "bounded-2ring has no tuned lambda for valence {n}; use \
                         bounded-2ring:lambda=X"
                    ))
                }),
        }
    }

    /// The design of valence `n` (built on first use, then cached).
    pub fn design(&self, n: usize) -> Result<Arc<TwoRingDesign>> {
        if let Some(d) = self.designs.lock().ok().and_then(|c| c.get(&n).cloned()) {
            return Ok(d);
        }
        let built = Arc::new(build(n, self.lambda_at(n)?, self.limit)?);
        if let Ok(mut c) = self.designs.lock() {
            c.insert(n, built.clone());
        }
        Ok(built)
    }
}

/// Design, complete and check valence `n` at `lambda`, with limit stencil `limit`.
fn build(n: usize, lambda: f64, limit: LimitChoice) -> Result<TwoRingDesign> {
    if n < 3 || n == 4 {
        return Err(Error::Internal(format!(
            "bounded-2ring: valence {n} has no EV rules"
        )));
    }
    let mu = lambda * lambda;
    let e = design_eigenvectors(n, lambda)?;
    let [cx, cy] = symmetric(n, 1, &e.chi, 0.0);
    let [cup, _] = symmetric(n, 0, &e.cup, 0.0);
    let [sr, si] = symmetric(n, 2, &e.saddle, 0.0);
    let imposed = match limit {
        LimitChoice::MinimalChange => None,
        LimitChoice::CatmullClark => Some(catmull_clark_limit(n)),
    };
    let done = complete(n, lambda, mu, [cx, cy, cup, sr, si], imposed.as_deref())?;
    let spec = spectrum(&done.matrix)?;
    let x = &done.columns;
    let [cup_share, saddle_share] =
        shares(&spec, n, [&x[1], &x[2]], [&x[3], &x[4], &x[5]]).unwrap_or([f64::NAN; 2]);
    let next = spec.values.get(6).map_or(0.0, Eigenvalue::modulus);
    let cannot = |why: String| {
        Error::Unsupported(format!(
            "bounded-2ring cannot meet lambda = {lambda} at valence {n}: {why}"
        ))
    };
    let targets = [1.0, lambda, lambda, mu, mu, mu];
    for (z, t) in spec.values.iter().zip(targets) {
        if (z.modulus() - t).abs() > 1e-8 || z.im.abs() > 1e-8 {
            return Err(cannot(format!(
                "the completed matrix has eigenvalue {} {:+}i where {t} was designed",
                z.re, z.im
            )));
        }
    }
    if next >= mu * (1.0 - 1e-9) {
        return Err(cannot(format!(
            "another eigenvalue ({next:.4}) reaches mu = {mu:.4}"
        )));
    }
    let stencils = eigen_stencils(&spec, &done.matrix, n, Reach::TwoRing)?;
    let m = &done.matrix;
    let row = |i: usize| m.dense_row(i);
    let outer = |k: usize| {
        (0..n)
            .map(|i| row(1 + 2 * n + 4 * i + k))
            .collect::<Vec<_>>()
    };
    let mut ring_vertices = outer(0);
    ring_vertices.extend(outer(2));
    let ring_edges = outer(1)
        .into_iter()
        .zip(outer(3))
        .flat_map(|(a, b)| [a, b])
        .collect();
    let rules = NeighbourhoodRules {
        vertex: Some(row(0)),
        spoke_edges: Some((1..=n).map(row).collect()),
        faces: Some((n + 1..=2 * n).map(row).collect()),
        ring_vertices: Some(ring_vertices),
        ring_edges: Some(ring_edges),
        limit: Some(NeighbourhoodLimit {
            position: stencils.limit,
            tangents: stencils.tangents,
        }),
        ..NeighbourhoodRules::standard(n, Reach::TwoRing)
    };
    Ok(TwoRingDesign {
        valence: n,
        lambda,
        eigenvectors: e,
        leading: spec.values.iter().take(8).copied().collect(),
        next_eigenvalue: next,
        max_change: done.max_change,
        change_norm: done.change_norm,
        cup_share,
        saddle_share,
        min_weight: m.to_dense().into_iter().fold(f64::INFINITY, f64::min),
        rules: Arc::new(rules),
    })
}

/// Catmull-Clark's limit stencil at valence `n`, over the 2-ring (the outer ring's
/// weights zero): n² for the EV, 4 for each edge neighbour and 1 for each face
/// neighbour, over n(n + 5).
fn catmull_clark_limit(n: usize) -> Vec<f64> {
    let nf = n as f64;
    let d = nf * (nf + 5.0);
    let mut ell = vec![0.0; Reach::TwoRing.len(n)];
    ell[0] = nf * nf / d;
    for i in 0..n {
        ell[1 + i] = 4.0 / d;
        ell[1 + n + i] = 1.0 / d;
    }
    ell
}

impl Scheme for BoundedTwoRing {
    fn name(&self) -> String {
        let base = match self.lambda {
            Lambda::Fixed(l) => format!("bounded-2ring:lambda={l}"),
            Lambda::Table => "bounded-2ring".into(),
        };
        match (self.limit, self.lambda) {
            (LimitChoice::MinimalChange, _) => base,
            (LimitChoice::CatmullClark, Lambda::Fixed(_)) => format!("{base},limit=catmull-clark"),
            (LimitChoice::CatmullClark, Lambda::Table) => format!("{base}:limit=catmull-clark"),
        }
    }

    fn neighbourhood_rules(&self, valence: usize) -> Result<Option<Arc<NeighbourhoodRules>>> {
        if valence == 4 || valence < 3 {
            return Ok(None);
        }
        Ok(Some(self.design(valence)?.rules.clone()))
    }

    /// Catmull-Clark's 1-ring masks: where this family's rules apply, the refinement
    /// and the evaluator use the 2-ring limit stencils of the rules instead.
    fn limit_masks(&self, config: &VertexConfig) -> Result<LimitMasks> {
        CatmullClark.limit_masks(config)
    }
}
