//! The annulus of an eigenvector, before any matrix exists.
//!
//! If A x = ν x for a scheme whose tuned rules map the old 2-ring to the new 2-ring
//! (Catmull-Clark's rules elsewhere), the net two levels down is fixed by (x, ν) alone:
//! the 2-ring is ν x after one step and ν² x after two, and every other point of the
//! annulus's nets (`analysis/annulus.rs`) comes from Catmull-Clark's rules. So the
//! eigenfunction's limit over the annulus can be evaluated exactly for a candidate
//! eigenvector, which is what lets the eigenvectors be designed first and the matrix
//! built afterwards.

use crate::analysis::annulus::Annulus;
use crate::mesh::{Topology, TopologyOptions};
use crate::refine::{gather, ChildLayout, RefineOptions, RefinementPlan};
use crate::scheme::{CatmullClark, Reach};
use crate::{Error, Result};

/// Catmull-Clark's two steps on the canonical fan, with the 2-ring of each level known.
pub(crate) struct EigenNet {
    steps: [RefinementPlan; 2],
    /// The EV's 2-ring at levels 0, 1 and 2.
    rings: [Vec<u32>; 3],
    annulus: Annulus,
    base_len: usize,
}

impl EigenNet {
    /// The net of valence `n`.
    pub(crate) fn new(n: usize) -> Result<Self> {
        let fan = crate::shapes::fan(n, crate::analysis::RING_FAN_SIZE);
        let topology =
            Topology::with_options(&fan, &TopologyOptions::default().with_max_valence(n.max(4)))?;
        let options = RefineOptions::default();
        let first = RefinementPlan::new(&topology, &CatmullClark, 1, &options)?;
        let second = RefinementPlan::new(first.topology(1), &CatmullClark, 1, &options)?;
        let ev1 = ChildLayout::of(&topology).vertex_point(0);
        let ev2 = ChildLayout::of(first.topology(1)).vertex_point(ev1 as usize);
        let shape = || Error::Internal("the canonical fan has no regular 2-ring".into());
        let ring = |t: &Topology, v: u32| {
            gather(t, v as usize, Reach::TwoRing)
                .map(|h| h.points)
                .ok_or_else(shape)
        };
        let rings = [
            ring(&topology, 0)?,
            ring(first.topology(1), ev1)?,
            ring(second.topology(1), ev2)?,
        ];
        let annulus = Annulus::around(second.topology(1), ev2).ok_or_else(shape)?;
        Ok(EigenNet {
            base_len: 3 * topology.vertex_count(),
            steps: [first, second],
            rings,
            annulus,
        })
    }

    /// The annulus samples of sector 0 (value and derivatives in sector coordinates) of
    /// three eigenvectors of eigenvalue `nu`, given over the 2-ring.
    pub(crate) fn sector_samples(
        &self,
        fields: [&[f64]; 3],
        nu: f64,
    ) -> Result<[Vec<[f64; 6]>; 3]> {
        let mut level = vec![0.0; self.base_len];
        let mut scale = 1.0;
        put(&mut level, &self.rings[0], fields, scale);
        for (k, step) in self.steps.iter().enumerate() {
            level = step.refine_positions(&level)?;
            scale *= nu;
            put(&mut level, &self.rings[k + 1], fields, scale);
        }
        Ok([0, 1, 2].map(|d| self.annulus.sample(1, |p| level[3 * p as usize + d])))
    }
}

/// Set the 2-ring of a level to `scale` times the fields.
fn put(level: &mut [f64], ring: &[u32], fields: [&[f64]; 3], scale: f64) {
    for (k, &p) in ring.iter().enumerate() {
        for (d, f) in fields.iter().enumerate() {
            level[3 * p as usize + d] = scale * f[k];
        }
    }
}
