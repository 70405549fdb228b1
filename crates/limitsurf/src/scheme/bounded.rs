//! The bounded-curvature family: Catmull-Clark whose rules at an interior extraordinary
//! vertex (EV) are synthesised, frequency by frequency, from eigenvalue targets.
//!
//! At valence n ≠ 4 the new EV point and the n new spoke edge points get stencils over
//! the 1-ring whose local subdivision matrix has the spectrum
//! 1, λ (×2), μ = λ² (×3: the cup at frequency 0 and both saddles at frequency ±2; at
//! n = 3, where 2 ≡ −1, the frequency-1 pair is (λ, μ)), and every other eigenvalue
//! below μ. Everything else — face points, other vertices, boundaries — keeps
//! Catmull-Clark's rules. This is the constructive family of
//! `research/literature.md` §2.2, not the (unpublished here) stencils of Augsdörfer et
//! al. 2006.
//!
//! Construction, per frequency k with θ_k = 2πk/n and the spoke rule's symbols
//! B_k = Σ_j b_j cos(jθ_k), C_k = Σ_j c_j cos((j+½)θ_k):
//! * the 2 × 2 block [[B_k, C_k], [cos(θ_k/2)/2, ¼]] gets eigenvalues (p, q) by
//!   B_k = p + q − ¼ and C_k = (B_k/4 − pq)/(cos(θ_k/2)/2): (λ, σ₁) at k = 1, (μ, σ₂) at
//!   k = 2, Catmull-Clark's own pair (its larger member capped at 0.8 μ) for
//!   3 ≤ k < n/2; σ₁, σ₂ are Catmull-Clark's smaller eigenvalues of those blocks;
//! * k = n/2 (even n) keeps B = ¼ and the face rule's ¼;
//! * frequency 0 keeps the spoke rule's (a, B₀, C₀) = (3/8, 1/2, 1/8) and places μ and
//!   Catmull-Clark's smaller frequency-0 eigenvalue ν₀ with the vertex stencil
//!   α = ¼ + μ + ν₀, β = (1 − 16 μ ν₀)/(2n), γ = (1 − α − nβ)/n;
//! * the stencil weights are the inverse DFT of the symbols.
//!
//! Fed Catmull-Clark's own eigenvalues, the construction returns Catmull-Clark exactly
//! (a test). Limit and tangent masks are closed forms: the left eigenvectors of the
//! frequency-0 and frequency-1 blocks.
//!
//! Which targets can be met: the 2-ring's regular eigenvalues (⅛ and below) and, for
//! even n, the ¼ of frequency n/2 must stay below μ, and the capped pairs too; so
//! λ ∈ (1/√8, 1) for odd n and λ ∈ (½, 1) for even n. Anything else is refused with
//! the reason, before any refinement.

use super::catmull_clark::{frequency_pair, CatmullClark};
use super::{LimitMask, LimitMasks, NeighbourhoodRules, Reach, Scheme, VertexConfig, VertexRule};
use crate::{Error, Result};
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::{Arc, Mutex};

/// Upper bound of the eigenvalues that are neither 1, λ nor μ, as a fraction of μ.
pub const CAP: f64 = 0.8;

/// The built-in λ table of `--scheme bounded`: the tuner's result
/// (`limitsurf scheme tune --valences 3-16`, see [`crate::analysis::tune`]); a test
/// re-runs the tuner and checks these values.
pub const TUNED_LAMBDA: [(usize, f64); 13] = [
    (3, 0.422880),
    (5, 0.546092),
    (6, 0.574731),
    (7, 0.593143),
    (8, 0.603028),
    (9, 0.611602),
    (10, 0.617881),
    (11, 0.622616),
    (12, 0.626279),
    (13, 0.629187),
    (14, 0.631488),
    (15, 0.633406),
    (16, 0.634932),
];

/// Which λ each valence gets.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Lambda {
    Fixed(f64),
    Table,
}

/// The bounded-curvature scheme: one λ at every EV, or the tuned table.
#[derive(Debug)]
pub struct Bounded {
    lambda: Lambda,
    by_valence: Mutex<HashMap<usize, Arc<BoundedValence>>>,
}

/// Rules and limit masks of one valence.
#[derive(Debug, Clone)]
pub struct BoundedValence {
    /// The EV rules (1-ring reach).
    pub rules: Arc<NeighbourhoodRules>,
    /// Limit position and tangent masks at the EV.
    pub limit: LimitMasks,
}

impl Bounded {
    /// The family with subdominant eigenvalue `lambda` at every EV. Errors when λ is not
    /// in (1/√8, [`super::MAX_LAMBDA`]]; valence-specific limits are checked when a
    /// valence is first used ([`Bounded::check_valence`]).
    pub fn new(lambda: f64) -> Result<Self> {
        super::check_lambda(
            "bounded",
            lambda,
            0.125f64.sqrt(),
            "above 1/√8, so that λ² stays above the 2-ring's regular eigenvalue 1/8",
        )?;
        Ok(Bounded {
            lambda: Lambda::Fixed(lambda),
            by_valence: Mutex::new(HashMap::new()),
        })
    }

    /// The family with the tuned λ of [`TUNED_LAMBDA`] at each valence.
    pub fn tuned() -> Self {
        Bounded {
            lambda: Lambda::Table,
            by_valence: Mutex::new(HashMap::new()),
        }
    }

    /// The λ used at valence `n`.
    pub fn lambda_at(&self, n: usize) -> Result<f64> {
        match self.lambda {
            Lambda::Fixed(l) => Ok(l),
            Lambda::Table => TUNED_LAMBDA
                .iter()
                .find(|(v, _)| *v == n)
                .map(|(_, l)| *l)
                .ok_or_else(|| {
                    Error::Unsupported(format!(
                        "scheme 'bounded': the tuned lambda table covers valences 3 and 5-16, \
                         not {n}; give lambda explicitly (bounded:lambda=X) or tune that \
                         valence with `limitsurf scheme tune --valences {n}`"
                    ))
                }),
        }
    }

    /// The construction at valence `n`, or the reason it cannot be built.
    pub fn valence(&self, n: usize) -> Result<Arc<BoundedValence>> {
        if let Some(v) = self.by_valence.lock().ok().and_then(|m| m.get(&n).cloned()) {
            return Ok(v);
        }
        let built = Arc::new(build(n, self.lambda_at(n)?)?);
        if let Ok(mut m) = self.by_valence.lock() {
            m.insert(n, built.clone());
        }
        Ok(built)
    }

    /// Refuse early (before refinement) a valence the construction cannot serve.
    pub fn check_valence(&self, n: usize) -> Result<()> {
        if n == 4 || n < 3 {
            return Ok(());
        }
        self.valence(n).map(|_| ())
    }
}

impl Scheme for Bounded {
    fn name(&self) -> String {
        match self.lambda {
            Lambda::Fixed(l) => format!("bounded:lambda={l}"),
            Lambda::Table => "bounded".into(),
        }
    }
    fn neighbourhood_rules(&self, valence: usize) -> Result<Option<Arc<NeighbourhoodRules>>> {
        if valence < 3 || valence == 4 {
            return Ok(None);
        }
        Ok(Some(self.valence(valence)?.rules.clone()))
    }
    fn limit_masks(&self, config: &VertexConfig) -> Result<LimitMasks> {
        if config.rule == VertexRule::Smooth
            && config.all_quads
            && config.edges >= 3
            && config.edges != 4
        {
            return Ok(self.valence(config.edges)?.limit.clone());
        }
        CatmullClark.limit_masks(config)
    }
}

/// Symbols of the spoke rule per frequency |k| = 0..=n/2, and the vertex stencil.
struct Symbols {
    b: Vec<f64>,
    c: Vec<f64>,
    vertex: [f64; 3],
}

fn build(n: usize, lambda: f64) -> Result<BoundedValence> {
    let symbols = symbols(n, lambda)?;
    let (b, c) = (
        inverse_dft(&symbols.b, n, 0.0),
        inverse_dft(&symbols.c, n, 0.5),
    );
    let len = 2 * n + 1;
    let spokes = (0..n)
        .map(|i| {
            let mut w = vec![0.0; len];
            w[0] = 1.0 - b.iter().sum::<f64>() - c.iter().sum::<f64>();
            for j in 0..n {
                w[1 + (i + j) % n] = b[j];
                w[1 + n + (i + j) % n] = c[j];
            }
            w
        })
        .collect();
    let [alpha, beta, gamma] = symbols.vertex;
    let mut vertex = vec![beta; len];
    vertex[0] = alpha;
    vertex[1 + n..].fill(gamma);
    let limit = limit_masks(n, lambda, &symbols);
    let rules = NeighbourhoodRules {
        vertex: Some(vertex),
        spoke_edges: Some(spokes),
        ..NeighbourhoodRules::standard(n, Reach::OneRing)
    };
    Ok(BoundedValence {
        rules: Arc::new(rules),
        limit,
    })
}

fn theta(k: usize, n: usize) -> f64 {
    2.0 * PI * k as f64 / n as f64
}

/// Place the eigenvalue targets frequency by frequency; refuse unreachable ones.
fn symbols(n: usize, lambda: f64) -> Result<Symbols> {
    let mu = lambda * lambda;
    let (nf, half) = (n as f64, n / 2);
    let mut b = vec![0.0; half + 1];
    let mut c = vec![0.0; half + 1];
    let mut others: Vec<(String, f64)> = Vec::new();
    (b[0], c[0]) = (0.5, 0.125);
    for k in 1..=half {
        if 2 * k == n {
            (b[k], c[k]) = (0.25, 0.0);
            others.push((format!("frequency {k} (the face rule's 1/4)"), 0.25));
            others.push((format!("frequency {k} (the spoke rule)"), 0.25));
            continue;
        }
        let (cc_hi, cc_lo) = frequency_pair(theta(k, n));
        let (p, q) = match k {
            1 if n == 3 => (lambda, mu),
            1 => {
                others.push(("frequency 1 (second)".into(), cc_lo));
                (lambda, cc_lo)
            }
            2 => {
                others.push(("frequency 2 (second)".into(), cc_lo));
                (mu, cc_lo)
            }
            _ => {
                let p = cc_hi.min(CAP * mu);
                others.push((format!("frequency {k}"), p));
                others.push((format!("frequency {k} (second)"), cc_lo));
                (p, cc_lo)
            }
        };
        b[k] = p + q - 0.25;
        c[k] = (b[k] * 0.25 - p * q) / ((theta(k, n) / 2.0).cos() / 2.0);
    }
    let nu0 = catmull_clark_nu0(n);
    others.push(("frequency 0 (third)".into(), nu0));
    for &x in &[0.125, 0.0625, 0.03125, 0.015625] {
        others.push(("the regular 2-ring block".into(), x));
    }
    if let Some((what, x)) = others.iter().find(|(_, x)| *x >= mu * (1.0 - 1e-9)) {
        return Err(Error::invalid(
            "bounded",
            format!(
                "lambda = {lambda} cannot be built at valence {n}: the eigenvalue {x:.6} of \
                 {what} would reach mu = lambda^2 = {mu:.6}; {}",
                if n % 2 == 0 {
                    "even valences need lambda > 0.5"
                } else {
                    "raise lambda"
                }
            ),
        ));
    }
    let alpha = 0.25 + mu + nu0;
    let beta = (1.0 - 16.0 * mu * nu0) / (2.0 * nf);
    let gamma = (1.0 - alpha - nf * beta) / nf;
    Ok(Symbols {
        b,
        c,
        vertex: [alpha, beta, gamma],
    })
}

/// Catmull-Clark's smaller non-unit frequency-0 eigenvalue: the smaller root of
/// x² − (3n − 7)/(4n) x + (n − 3)/(16n).
fn catmull_clark_nu0(n: usize) -> f64 {
    let nf = n as f64;
    let (s, p) = ((3.0 * nf - 7.0) / (4.0 * nf), (nf - 3.0) / (16.0 * nf));
    (s - (s * s - 4.0 * p).max(0.0).sqrt()) / 2.0
}

/// Weights w_j = (1/n) Σ_k S_{|k|} cos((j + phase) θ_k), k over (−n/2, n/2].
fn inverse_dft(symbols: &[f64], n: usize, phase: f64) -> Vec<f64> {
    let lo = -((n as i64 - 1) / 2);
    let hi = (n / 2) as i64;
    (0..n)
        .map(|j| {
            (lo..=hi)
                .map(|k| {
                    let t = 2.0 * PI * k as f64 / n as f64;
                    symbols[k.unsigned_abs() as usize] * ((j as f64 + phase) * t).cos()
                })
                .sum::<f64>()
                / n as f64
        })
        .collect()
}

/// Limit and tangent masks: left eigenvectors of the frequency-0 block (eigenvalue 1)
/// and of the frequency-1 block (eigenvalue λ).
fn limit_masks(n: usize, lambda: f64, s: &Symbols) -> LimitMasks {
    let nf = n as f64;
    let [alpha, beta, gamma] = s.vertex;
    // Frequency 0 on (v, mean e, mean f): rows are the new points.
    let m = [
        [alpha, nf * beta, nf * gamma],
        [1.0 - s.b[0] - s.c[0], s.b[0], s.c[0]],
        [0.25, 0.5, 0.25],
    ];
    // ℓ (M − I) = 0: ℓ is orthogonal to two columns of M − I.
    let col = |j: usize| {
        [
            m[0][j] - f64::from(j == 0),
            m[1][j] - f64::from(j == 1),
            m[2][j] - f64::from(j == 2),
        ]
    };
    let (c0, c1) = (col(0), col(1));
    let l = [
        c0[1] * c1[2] - c0[2] * c1[1],
        c0[2] * c1[0] - c0[0] * c1[2],
        c0[0] * c1[1] - c0[1] * c1[0],
    ];
    let total = l[0] + l[1] + l[2];
    let position = LimitMask {
        vertex: l[0] / total,
        edges: vec![l[1] / total / nf; n],
        faces: vec![l[2] / total / nf; n],
    };
    let t = theta(1, n);
    let rho = (lambda - s.b[1]) / ((t / 2.0).cos() / 2.0);
    let tangent = |phase: f64| LimitMask {
        vertex: 0.0,
        edges: (0..n).map(|i| (i as f64 * t - phase).cos()).collect(),
        faces: (0..n)
            .map(|i| rho * ((i as f64 + 0.5) * t - phase).cos())
            .collect(),
    };
    LimitMasks {
        position,
        tangents: [tangent(0.0), tangent(PI / 2.0)],
    }
}
