//! The bounded family with tuned 2-ring rules: [`Bounded`]'s EV rules plus symmetric,
//! affine-invariant changes to the new vertex points of the EV's neighbours.
//!
//! The new 1-ring still depends on the old 1-ring only, so the 1-ring block of the
//! subdivision matrix — and with it 1, λ, μ and the limit and tangent masks — is
//! [`Bounded`]'s. What changes is the coupling into the 2-ring, hence the 2-ring part of
//! every eigenvector, hence the shape of the limit near the EV: the freedom
//! `research/literature.md` §2.3 found missing from the 1-ring family.
//!
//! Parameters (each moves weight between points of one ring vertex's stencil; all are
//! zero for [`Bounded`]):
//! * `p[0]`: e_i's new point moves towards the EV: + p₀ (v − e_i);
//! * `p[1]`: e_i's new point moves towards its face neighbours: + p₁ (f_{i−1} + f_i − 2 e_i)/2;
//! * `p[2]`: f_i's new point moves towards the EV: + p₂ (v − f_i);
//! * `p[3]`: f_i's new point moves towards its edge neighbours: + p₃ (e_i + e_{i+1} − 2 f_i)/2;
//! * `p[4]`: the new points of the 1-ring's outer edges (e_i f_i and f_i e_{i+1}) move
//!   towards the EV: + p₄ (v − m), m the edge's midpoint;
//! * `p[5]`: the same points move towards the far corner r_{i,2} of f_i: + p₅ (r_{i,2} − m).

use super::{Bounded, LimitMasks, NeighbourhoodRules, Reach, Scheme, VertexConfig};
use crate::Result;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Standard 2-ring stencils: (ring vertices, ring edges).
pub type RingStencils = (Vec<Vec<f64>>, Vec<Vec<f64>>);

/// Number of 2-ring parameters.
pub const RING_PARAMETERS: usize = 6;

/// [`Bounded`] with tuned vertex rules for the EV's 1-ring neighbours.
#[derive(Debug)]
pub struct BoundedRing {
    inner: Bounded,
    params: [f64; RING_PARAMETERS],
    /// The standard 2-ring stencils per valence: the neighbours' vertex points (2n
    /// stencils of 6n + 1 weights: e_0..e_{n−1}, then f_0..f_{n−1}) and the outer edges'
    /// points (2n: e_i f_i at 2i, f_i e_{i+1} at 2i + 1).
    standard: HashMap<usize, RingStencils>,
    cache: Mutex<HashMap<usize, Arc<NeighbourhoodRules>>>,
}

impl BoundedRing {
    /// `lambda` at every EV, 2-ring parameters `params`; `standard[n]` holds the
    /// Catmull-Clark stencils of the neighbours' vertex points over the 2-ring (the
    /// analysis layer reads them off the local matrix: see
    /// [`crate::analysis::bounded_ring`]). Valences without an entry keep [`Bounded`]'s
    /// rules.
    pub fn new(
        lambda: f64,
        params: [f64; RING_PARAMETERS],
        standard: HashMap<usize, RingStencils>,
    ) -> Result<Self> {
        Ok(BoundedRing {
            inner: Bounded::new(lambda)?,
            params,
            standard,
            cache: Mutex::new(HashMap::new()),
        })
    }

    /// The 2-ring parameters.
    pub fn params(&self) -> [f64; RING_PARAMETERS] {
        self.params
    }

    fn rules(&self, n: usize) -> Result<Option<Arc<NeighbourhoodRules>>> {
        if let Some(r) = self.cache.lock().ok().and_then(|c| c.get(&n).cloned()) {
            return Ok(Some(r));
        }
        let Some(one) = self.inner.neighbourhood_rules(n)? else {
            return Ok(None);
        };
        let Some(standard) = self.standard.get(&n) else {
            return Ok(Some(one));
        };
        let len = Reach::TwoRing.len(n);
        let widen = |w: &Vec<f64>| {
            let mut out = w.clone();
            out.resize(len, 0.0);
            out
        };
        let (mut ring, mut edges) = standard.clone();
        let p = self.params;
        let (e, f) = (|i: usize| 1 + i % n, |i: usize| 1 + n + i % n);
        for i in 0..n {
            let w = &mut ring[i];
            w[0] += p[0];
            w[e(i)] -= p[0] + p[1];
            w[f(i + n - 1)] += p[1] / 2.0;
            w[f(i)] += p[1] / 2.0;
            let w = &mut ring[n + i];
            w[0] += p[2];
            w[f(i)] -= p[2] + p[3];
            w[e(i)] += p[3] / 2.0;
            w[e(i + 1)] += p[3] / 2.0;
            let r2 = 1 + 2 * n + 4 * i + 2;
            for (k, (a, b)) in [(e(i), f(i)), (f(i), e(i + 1))].into_iter().enumerate() {
                let w = &mut edges[2 * i + k];
                w[0] += p[4];
                w[r2] += p[5];
                w[a] -= (p[4] + p[5]) / 2.0;
                w[b] -= (p[4] + p[5]) / 2.0;
            }
        }
        let rules = Arc::new(NeighbourhoodRules {
            vertex: one.vertex.as_ref().map(widen),
            spoke_edges: one
                .spoke_edges
                .as_ref()
                .map(|g| g.iter().map(widen).collect()),
            faces: None,
            ring_vertices: Some(ring),
            ring_edges: Some(edges),
            ..NeighbourhoodRules::standard(n, Reach::TwoRing)
        });
        if let Ok(mut c) = self.cache.lock() {
            c.insert(n, rules.clone());
        }
        Ok(Some(rules))
    }
}

impl Scheme for BoundedRing {
    fn name(&self) -> String {
        format!("{}+ring{:?}", self.inner.name(), self.params)
    }
    fn neighbourhood_rules(&self, valence: usize) -> Result<Option<Arc<NeighbourhoodRules>>> {
        self.rules(valence)
    }
    fn limit_masks(&self, config: &VertexConfig) -> Result<LimitMasks> {
        self.inner.limit_masks(config)
    }
}
