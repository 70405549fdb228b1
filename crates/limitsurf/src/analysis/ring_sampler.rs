//! The characteristic annulus of any field on an EV's 2-ring, from the composed
//! stencils of its level-2 net.
//!
//! [`super::annulus`] evaluates the annulus from a mesh refined twice. That is exact but
//! refines the whole fan for every field. The annulus nets' points are linear in the
//! old 2-ring, so their stencils over it are composed once per scheme and valence
//! (two steps of the scheme's own stencils, nothing approximated); a field is then
//! sampled by a few thousand multiply-adds per sector. For a rotation-symmetric
//! scheme one sector's stencils serve every sector, with the field's columns rotated,
//! so the sampler of a valence-360 scheme is as small as that of valence 8.
//!
//! The samples are those of [`super::annulus`], in its order: per sector the 12 annulus
//! quads of `QUADS`, SAMPLES² cell centres each, values and derivatives
//! `[f, f_s, f_t, f_ss, f_st, f_tt]` in sector coordinates.

use super::annulus::{Annulus, QUADS, SAMPLES};
use super::patch::basis;
use super::RealMode;
use crate::mesh::Topology;
use crate::refine::{gather, ChildLayout, RefineOptions, RefinementPlan};
use crate::scheme::{Reach, Scheme};
use crate::{Error, Result};
use faer::c64;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// The cubic B-spline basis and its two derivatives at the SAMPLES cell centres of a
/// level-2 quad side, scaled to sector coordinates (a level-2 quad is a quarter of the
/// sector's side, so each derivative order gains a factor 4): `[sample][order][i]`.
type SideWeights = [[[f64; 4]; 3]; SAMPLES];

/// The annulus stencils of one sector: 12 nets of indices into `rows`, each row a
/// stencil over the old 2-ring (indices in the order of [`Reach::TwoRing`]).
#[derive(Debug, Clone)]
struct SectorStencils {
    nets: Vec<[usize; 16]>,
    rows: Vec<Vec<(u32, f64)>>,
}

/// Samples the characteristic annulus of 2-ring fields for one scheme and valence.
#[derive(Debug)]
pub struct RingSampler {
    valence: usize,
    side: SideWeights,
    stencils: Stencils,
    /// Per frequency k, sector 0's stencil rows contracted against the phases of k
    /// (symmetric schemes only; filled on first use of k).
    contracted: Mutex<HashMap<usize, Arc<Vec<Vec<c64>>>>>,
}

#[derive(Debug)]
enum Stencils {
    /// Sector 0's stencils; sector s reads the field rotated by s sectors.
    Symmetric(SectorStencils),
    /// A scheme that is not rotation-symmetric: the plan, composed per sector on use
    /// (memory stays that of the plan, whatever the valence).
    General(Box<General>),
}

#[derive(Debug)]
struct General {
    plan: RefinementPlan,
    annulus: Annulus,
    columns: HashMap<u32, u32>,
}

type Cache = Mutex<HashMap<(String, usize), Arc<RingSampler>>>;

impl RingSampler {
    /// The sampler of `scheme` at valence `n` (cached per scheme name and valence).
    pub fn of(scheme: &dyn Scheme, n: usize) -> Result<Arc<RingSampler>> {
        static CACHE: OnceLock<Cache> = OnceLock::new();
        let key = (scheme.name(), n);
        let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
        if let Some(s) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return Ok(s);
        }
        let sampler = Arc::new(RingSampler::new(scheme, n)?);
        if let Ok(mut c) = cache.lock() {
            c.insert(key, sampler.clone());
        }
        Ok(sampler)
    }

    /// Build the sampler of `scheme` at valence `n` (no cache).
    pub fn new(scheme: &dyn Scheme, n: usize) -> Result<RingSampler> {
        // The twice-refined fan and the 2-ring analysis do not depend on each other:
        // built side by side (each takes about 15 ms at valence 360).
        let (general, analysis) = rayon::join(
            || General::of(scheme, n),
            || super::analyze(scheme, n, Reach::TwoRing),
        );
        let general = general?;
        // The spectrum was computed by symmetry exactly when the matrix is symmetric.
        let symmetric = analysis
            .map(|a| a.spectrum.frequency(0).is_some())
            .unwrap_or(false);
        let stencils = if symmetric {
            Stencils::Symmetric(general.compose(0)?)
        } else {
            Stencils::General(Box::new(general))
        };
        Ok(RingSampler {
            valence: n,
            side: side_weights(),
            stencils,
            contracted: Mutex::new(HashMap::new()),
        })
    }

    /// True when the scheme is rotation-symmetric (one sector's stencils serve all).
    pub fn is_symmetric(&self) -> bool {
        matches!(self.stencils, Stencils::Symmetric(_))
    }

    /// The valence.
    pub fn valence(&self) -> usize {
        self.valence
    }

    /// Samples of each field (values over the old 2-ring, in the order of
    /// [`Reach::TwoRing`]) in `sector`: `out[field]` has 12 · SAMPLES² entries.
    pub fn sample(&self, fields: &[&[f64]], sector: usize) -> Result<Vec<Vec<[f64; 6]>>> {
        let n = self.valence;
        let len = Reach::TwoRing.len(n);
        if let Some(bad) = fields.iter().find(|f| f.len() != len) {
            return Err(Error::invalid(
                "field",
                format!("{} values; the valence-{n} 2-ring has {len}", bad.len()),
            ));
        }
        match &self.stencils {
            Stencils::Symmetric(st) => Ok(fields
                .iter()
                .map(|f| self.evaluate(st, f, sector % n))
                .collect()),
            Stencils::General(g) => {
                let st = g.compose(sector % n)?;
                Ok(fields.iter().map(|f| self.evaluate(&st, f, 0)).collect())
            }
        }
    }

    /// Sector 0's samples of Re M and Im M for one complex mode of a 2-ring field.
    /// For a symmetric scheme each stencil row is contracted once per frequency into
    /// one weight per class, so a mode costs a few multiply-adds per row, whatever the
    /// valence; otherwise the mode is expanded and sampled as a field.
    pub fn sample_mode(&self, mode: &RealMode) -> Result<[Vec<[f64; 6]>; 2]> {
        let n = self.valence;
        let c = 6;
        if mode.valence != n || mode.classes != c || mode.frequency >= n {
            return Err(Error::invalid(
                "mode",
                format!(
                    "frequency {} of a valence-{} field with {} classes; the sampler is \
                     valence {n}, 2-ring ({c} classes)",
                    mode.frequency, mode.valence, mode.classes
                ),
            ));
        }
        let Stencils::Symmetric(st) = &self.stencils else {
            let (re, im) = (mode.re(), mode.im());
            let mut s = self.sample(&[&re, &im], 0)?;
            let im = s.pop().unwrap_or_default();
            return Ok([s.pop().unwrap_or_default(), im]);
        };
        let rows = self.contracted_rows(st, mode.frequency);
        let w: Vec<c64> = mode
            .amplitudes
            .iter()
            .map(|&(a, b)| c64::new(a, b))
            .collect();
        let values: Vec<c64> = rows
            .iter()
            .map(|r| r.iter().zip(&w).map(|(a, b)| a * b).sum())
            .collect();
        let mut out = [Vec::new(), Vec::new()];
        for (slot, part) in out.iter_mut().zip([|z: c64| z.re, |z: c64| z.im]) {
            slot.reserve(st.nets.len() * SAMPLES * SAMPLES);
            for net in &st.nets {
                self.evaluate_net(&net.map(|r| part(values[r])), slot);
            }
        }
        Ok(out)
    }

    /// Sector 0's rows contracted for frequency `k`: row r's weight per class c is
    /// Σ over its points p of class c of w_p e^{2πik s(p)/n} (the EV as class 6, at
    /// k = 0 only).
    fn contracted_rows(&self, st: &SectorStencils, k: usize) -> Arc<Vec<Vec<c64>>> {
        if let Some(r) = self.contracted.lock().ok().and_then(|m| m.get(&k).cloned()) {
            return r;
        }
        let n = self.valence;
        let roots = super::fourier::Roots::new(n);
        let rows: Vec<Vec<c64>> = st
            .rows
            .iter()
            .map(|row| {
                let mut out = vec![c64::new(0.0, 0.0); 7];
                for &(p, w) in row {
                    let (class, sector) = super::fourier::class_and_sector(n, 6, p as usize);
                    if class < 6 {
                        out[class] += roots.phase(k, sector) * w;
                    } else if k == 0 {
                        out[6] += c64::new(w, 0.0);
                    }
                }
                out
            })
            .collect();
        let rows = Arc::new(rows);
        if let Ok(mut m) = self.contracted.lock() {
            m.insert(k, rows.clone());
        }
        rows
    }

    /// The samples of `field` from `st`, its columns rotated by `shift` sectors.
    fn evaluate(&self, st: &SectorStencils, field: &[f64], shift: usize) -> Vec<[f64; 6]> {
        let rotated = rotate(field, self.valence, shift);
        let values: Vec<f64> = st
            .rows
            .iter()
            .map(|row| row.iter().map(|&(p, w)| w * rotated[p as usize]).sum())
            .collect();
        let mut out = Vec::with_capacity(st.nets.len() * SAMPLES * SAMPLES);
        for net in &st.nets {
            self.evaluate_net(&net.map(|r| values[r]), &mut out);
        }
        out
    }

    /// The SAMPLES² samples of one net (stored row by row, grid[b][a]), tensor product
    /// style: along u for every row first, then along v.
    fn evaluate_net(&self, net: &[f64; 16], out: &mut Vec<[f64; 6]>) {
        // along[a][du][j]: row j's u-derivative of order du at sample a.
        let mut along = [[[0.0; 4]; 3]; SAMPLES];
        for (a, weights) in self.side.iter().enumerate() {
            for (du, w) in weights.iter().enumerate() {
                for j in 0..4 {
                    let row = &net[4 * j..4 * j + 4];
                    along[a][du][j] = w[0] * row[0] + w[1] * row[1] + w[2] * row[2] + w[3] * row[3];
                }
            }
        }
        const ORDERS: [(usize, usize); 6] = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];
        for wv in &self.side {
            for at in &along {
                out.push(ORDERS.map(|(du, dv)| {
                    let (w, t) = (&wv[dv], &at[du]);
                    w[0] * t[0] + w[1] * t[1] + w[2] * t[2] + w[3] * t[3]
                }));
            }
        }
    }
}

impl General {
    /// The fan of `scheme` at valence `n`, refined twice, with its annulus and 2-ring.
    fn of(scheme: &dyn Scheme, n: usize) -> Result<General> {
        let mesh = crate::shapes::fan(n, super::RING_FAN_SIZE);
        let parent = Topology::with_options(&mesh, &super::characteristic::fan_options(n))?;
        let plan = RefinementPlan::new(&parent, scheme, 2, &RefineOptions::default())?;
        let ev = ChildLayout::of(plan.topology(1))
            .vertex_point(ChildLayout::of(&parent).vertex_point(0) as usize);
        let annulus = Annulus::around(plan.topology(2), ev)
            .ok_or_else(|| Error::Internal("the ring fan has no level-2 annulus".into()))?;
        let hood = gather(&parent, 0, Reach::TwoRing)
            .ok_or_else(|| Error::Internal("the ring fan has no regular 2-ring".into()))?;
        let columns: HashMap<u32, u32> = hood
            .points
            .iter()
            .enumerate()
            .map(|(j, &p)| (p, j as u32))
            .collect();
        Ok(General {
            plan,
            annulus,
            columns,
        })
    }

    /// The stencils of sector `s`'s annulus nets over the old 2-ring.
    fn compose(&self, s: usize) -> Result<SectorStencils> {
        let mut index: HashMap<u32, usize> = HashMap::new();
        let mut rows = Vec::new();
        let mut level1: HashMap<u32, Vec<(u32, f64)>> = HashMap::new();
        // A dense accumulator over the 2-ring: a 2-ring scheme's points near the EV read
        // the whole old 2-ring at each of the two steps, so a composed row can touch
        // (6n + 1)² products.
        let mut acc = vec![0.0; self.columns.len()];
        let mut nets = Vec::with_capacity(QUADS.len());
        for net in self.annulus.sector_nets(s) {
            let mut ids = [0usize; 16];
            for (k, &p) in net.iter().flatten().enumerate() {
                ids[k] = match index.get(&p) {
                    Some(&i) => i,
                    None => {
                        rows.push(self.row(p, &mut level1, &mut acc)?);
                        index.insert(p, rows.len() - 1);
                        rows.len() - 1
                    }
                };
            }
            nets.push(ids);
        }
        Ok(SectorStencils { nets, rows })
    }

    /// The stencil of level-2 point `p` over the old 2-ring (`acc` zero on entry and
    /// on return).
    fn row(
        &self,
        p: u32,
        level1: &mut HashMap<u32, Vec<(u32, f64)>>,
        acc: &mut [f64],
    ) -> Result<Vec<(u32, f64)>> {
        for (q, w) in self.plan.child_row(1, p as usize) {
            let base = match level1.get(&q) {
                Some(row) => row,
                None => {
                    let row = self.over_two_ring(self.plan.child_row(0, q as usize))?;
                    level1.entry(q).or_insert(row)
                }
            };
            for &(j, x) in base {
                acc[j as usize] += w * x;
            }
        }
        let mut row = Vec::new();
        for (j, a) in acc.iter_mut().enumerate() {
            if *a != 0.0 {
                row.push((j as u32, *a));
                *a = 0.0;
            }
        }
        Ok(row)
    }

    /// A level-1 point's stencil with base vertices replaced by 2-ring indices; an error
    /// when it reads a point beyond the 2-ring.
    fn over_two_ring(&self, row: Vec<(u32, f64)>) -> Result<Vec<(u32, f64)>> {
        let mut out = Vec::with_capacity(row.len());
        for (b, x) in row {
            match self.columns.get(&b) {
                Some(&j) => out.push((j, x)),
                None if x.abs() > 1e-15 => {
                    return Err(Error::Unsupported(
                        "the scheme's annulus depends on points beyond the EV's 2-ring".into(),
                    ))
                }
                None => {}
            }
        }
        Ok(out)
    }
}

/// The field seen from sector `s`: `out[p]` is the value at the point of p's class s
/// sectors further on (the EV fixed), so sector 0's stencils read sector s's points.
/// One sector is [`Reach::rotate`]'s step; the class blocks are rotated as slices.
fn rotate(field: &[f64], n: usize, s: usize) -> std::borrow::Cow<'_, [f64]> {
    if s == 0 {
        return std::borrow::Cow::Borrowed(field);
    }
    let mut out = field.to_vec();
    out[1..=n].rotate_left(s);
    out[1 + n..=2 * n].rotate_left(s);
    out[1 + 2 * n..].rotate_left(4 * s);
    std::borrow::Cow::Owned(out)
}

/// [`SideWeights`] from the basis at the cell centres.
fn side_weights() -> SideWeights {
    let mut out = [[[0.0; 4]; 3]; SAMPLES];
    for (a, slot) in out.iter_mut().enumerate() {
        let (t, _) = super::annulus::local(a, 0);
        let b = basis(t);
        for (order, scale) in [1.0, 4.0, 16.0].into_iter().enumerate() {
            slot[order] = b[order].map(|x| scale * x);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The symmetric shortcut (one sector's stencils, the field rotated) equals
    /// composing every sector's own stencils.
    #[test]
    fn rotated_stencils_equal_each_sectors_own() {
        let n = 5;
        let scheme = crate::scheme::Bounded::new(0.8).unwrap();
        let sampler = RingSampler::new(&scheme, n).unwrap();
        assert!(sampler.is_symmetric());
        let general = General::of(&scheme, n).unwrap();
        let field: Vec<f64> = (0..Reach::TwoRing.len(n))
            .map(|p| ((p * 37 + 5) % 23) as f64 - 11.0)
            .collect();
        for s in 0..n {
            let own = sampler.evaluate(&general.compose(s).unwrap(), &field, 0);
            let shared = sampler.sample(&[&field], s).unwrap().remove(0);
            for (a, b) in own.iter().flatten().zip(shared.iter().flatten()) {
                assert!(
                    (a - b).abs() < 1e-11 * a.abs().max(1.0),
                    "sector {s}: {a} vs {b}"
                );
            }
        }
    }

    /// A mode sampled through the contracted rows equals the expanded mode sampled as a
    /// field, for every frequency class (0, 1, 2 and n/2).
    #[test]
    fn contracted_modes_equal_expanded_fields() {
        let n = 6;
        let scheme = crate::scheme::Bounded::new(0.8).unwrap();
        let sampler = RingSampler::new(&scheme, n).unwrap();
        for k in [0, 1, 2, 3] {
            let count = if k == 0 { 7 } else { 6 };
            let mode = RealMode {
                frequency: k,
                valence: n,
                classes: 6,
                amplitudes: (0..count)
                    .map(|c| (c as f64 * 0.3 - 0.7, 0.2 * c as f64 - 0.4))
                    .collect(),
            };
            let [re, im] = sampler.sample_mode(&mode).unwrap();
            let fields = sampler.sample(&[&mode.re(), &mode.im()], 0).unwrap();
            for (ours, theirs) in [(&re, &fields[0]), (&im, &fields[1])] {
                for (a, b) in ours.iter().flatten().zip(theirs.iter().flatten()) {
                    assert!(
                        (a - b).abs() < 1e-12 * a.abs().max(1.0),
                        "k = {k}: {a} vs {b}"
                    );
                }
            }
        }
        let wrong = RealMode {
            frequency: 1,
            valence: n + 1,
            classes: 6,
            amplitudes: vec![(0.0, 0.0); 6],
        };
        assert!(sampler.sample_mode(&wrong).is_err());
    }
}
