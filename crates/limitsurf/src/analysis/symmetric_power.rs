//! Repeated subdivision of data on an EV's neighbourhood, frequency by frequency.
//!
//! For a rotation-symmetric local matrix A (see `analysis/fourier.rs`) a field on the
//! neighbourhood splits into its discrete Fourier components over the sectors, and A
//! maps each component by its small frequency block. So A^k v costs O(n) per step for
//! each frequency the field carries, not O(n²): quadratic data on a symmetric fan
//! carries frequencies 0, ±1 and ±2 only, and valence 360 is as cheap as valence 8.
//! Components whose amplitudes are below 1e-15 of the field's largest value are zero to
//! rounding and dropped; nothing else is approximated.

use super::fourier::{classes, index, Roots, SectorRows};
use super::LocalMatrix;
use crate::{Error, Result};
use faer::{c64, Mat};

/// Real fields on a neighbourhood, held as their Fourier components, stepped by a
/// rotation-symmetric local matrix.
pub struct SymmetricPower {
    classes: usize,
    roots: Roots,
    /// The frequencies present and their blocks.
    blocks: Vec<(usize, Mat<c64>)>,
    /// Per field, per entry of `blocks`: the class amplitudes (the EV's last at k = 0).
    amplitudes: Vec<Vec<Vec<c64>>>,
    /// With [`SymmetricPower::recentred`]: the limit stencil's weight per class of sector
    /// 0 (the EV's last), and the block index of frequency 0.
    limit: Option<(Vec<f64>, usize)>,
}

impl SymmetricPower {
    /// The fields (each over the neighbourhood of `m`, in the order of its reach),
    /// ready to be stepped by `m`. An error when `m` is not rotation-symmetric or a
    /// field has the wrong length.
    pub fn new(m: &LocalMatrix, fields: &[&[f64]]) -> Result<Self> {
        if !super::is_rotation_symmetric(m) {
            return Err(Error::Unsupported(
                "stepping by frequency needs a rotation-symmetric local matrix".into(),
            ));
        }
        Self::new_symmetric(m, fields)
    }

    /// As [`SymmetricPower::new`], for a matrix already known to be symmetric.
    pub(crate) fn new_symmetric(m: &LocalMatrix, fields: &[&[f64]]) -> Result<Self> {
        let n = m.valence;
        let c = classes(m.reach);
        if let Some(f) = fields.iter().find(|f| f.len() != m.size) {
            return Err(Error::invalid(
                "field",
                format!("{} values for a neighbourhood of {}", f.len(), m.size),
            ));
        }
        let roots = Roots::new(n);
        let largest = fields
            .iter()
            .flat_map(|f| f.iter())
            .fold(0.0f64, |a, x| a.max(x.abs()));
        // Smooth data carries the lowest frequencies only: try 0, ±1, ±2 first (O(n)),
        // and transform in full (O(n²)) only when they do not rebuild the fields.
        let mut low: Vec<usize> = [0, 1, n - 1, 2, n - 2].into_iter().map(|k| k % n).collect();
        low.sort_unstable();
        low.dedup();
        let found = components(&roots, c, &low, fields, largest);
        let (present, amplitudes) = if rebuilds(&roots, c, &found, fields, largest) {
            found
        } else {
            let all: Vec<usize> = (0..n).collect();
            components(&roots, c, &all, fields, largest)
        };
        let rows = SectorRows::of(m, c);
        let blocks = present
            .iter()
            .map(|&k| (k, rows.block(&roots, k)))
            .collect();
        Ok(SymmetricPower {
            classes: c,
            roots,
            blocks,
            amplitudes,
            limit: None,
        })
    }

    /// The fields as offsets from their limit point, re-centred after every step, as the
    /// evaluator does: the component of eigenvalue 1 does not decay while the rest
    /// shrink like λᵏ, so without this its rounding would swamp the shape of deep
    /// levels (K of real data loses a digit every few rings). `limit` is the
    /// rotation-invariant limit stencil over the neighbourhood.
    pub fn recentred(mut self, limit: &[f64]) -> Result<Self> {
        let (n, c) = (self.roots.len(), self.classes);
        if limit.len() != 1 + c * n {
            return Err(Error::invalid(
                "limit stencil",
                format!(
                    "{} weights for a neighbourhood of {}",
                    limit.len(),
                    1 + c * n
                ),
            ));
        }
        let mut per_class: Vec<f64> = (0..c).map(|cls| limit[index(n, cls, 0)]).collect();
        per_class.push(limit[0]);
        // Without a frequency-0 part every field's limit is exactly zero.
        let Some(zero) = self.blocks.iter().position(|b| b.0 == 0) else {
            return Ok(self);
        };
        self.limit = Some((per_class, zero));
        self.remove_limit();
        Ok(self)
    }

    /// Subtract each field's limit point (a constant, so frequency 0 only).
    fn remove_limit(&mut self) {
        let Some((weights, zero)) = &self.limit else {
            return;
        };
        let n = self.roots.len() as f64;
        let c = self.classes;
        for field in &mut self.amplitudes {
            let w = &mut field[*zero];
            // Σ over every point: n points per class, each the class amplitude.
            let value: c64 =
                (0..c).map(|k| w[k] * (n * weights[k])).sum::<c64>() + w[c] * weights[c];
            w.iter_mut().for_each(|a| *a -= value);
        }
    }

    /// The frequencies the fields carry.
    pub fn frequencies(&self) -> Vec<usize> {
        self.blocks.iter().map(|b| b.0).collect()
    }

    /// One subdivision step of every field (re-centred when [`SymmetricPower::recentred`]).
    pub fn step(&mut self) {
        for field in &mut self.amplitudes {
            for ((_, b), w) in self.blocks.iter().zip(field.iter_mut()) {
                *w = (0..b.nrows())
                    .map(|i| (0..b.ncols()).map(|j| b[(i, j)] * w[j]).sum())
                    .collect();
            }
        }
        self.remove_limit();
    }

    /// Each field as a sum of real parts of complex modes, Σ_k Re M_k, one per frequency
    /// k ≤ n/2 it carries (k and n − k merged: a real field's amplitudes there are
    /// conjugate), each M_k held as its class amplitudes. Read s sectors on, Re M_k
    /// becomes cos(2πks/n) Re M_k − sin(2πks/n) Im M_k, which is how a
    /// rotation-symmetric sampler serves every sector from sector 0. `None` when the
    /// frequencies are not closed under k ↦ n − k.
    pub fn real_modes(&self) -> Option<Vec<Vec<RealMode>>> {
        let n = self.roots.len();
        let frequencies = self.frequencies();
        let has = |k: usize| frequencies.contains(&k);
        if frequencies.iter().any(|&k| !has((n - k) % n)) {
            return None;
        }
        Some(
            self.amplitudes
                .iter()
                .map(|field| {
                    frequencies
                        .iter()
                        .zip(field)
                        .filter(|(&k, _)| 2 * k <= n)
                        .map(|(&k, w)| {
                            let twice = k != 0 && 2 * k != n;
                            let scale = if twice { 2.0 } else { 1.0 };
                            RealMode {
                                frequency: k,
                                valence: n,
                                classes: self.classes,
                                amplitudes: w
                                    .iter()
                                    .map(|z| (z.re * scale, z.im * scale))
                                    .collect(),
                            }
                        })
                        .collect()
                })
                .collect(),
        )
    }

    /// The fields as values over the neighbourhood.
    pub fn fields(&self) -> Vec<Vec<f64>> {
        let frequencies = self.frequencies();
        self.amplitudes
            .iter()
            .map(|field| synthesise(&self.roots, self.classes, &frequencies, field))
            .collect()
    }
}

/// One complex mode of a real field ([`SymmetricPower::real_modes`]): M_k has the value
/// w_c e^{2πiks/n} at the point of class c in sector s (and w_c at the EV, c = the
/// class count, for k = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct RealMode {
    /// Its frequency k (0 ≤ k ≤ n/2).
    pub frequency: usize,
    /// The valence n.
    pub valence: usize,
    /// Point classes per sector (2 for the 1-ring, 6 for the 2-ring).
    pub classes: usize,
    /// The class amplitudes w_c as (re, im); the EV's last at k = 0.
    pub amplitudes: Vec<(f64, f64)>,
}

impl RealMode {
    /// Re M_k over the neighbourhood.
    pub fn re(&self) -> Vec<f64> {
        self.expanded(|z| z.re)
    }

    /// Im M_k over the neighbourhood.
    pub fn im(&self) -> Vec<f64> {
        self.expanded(|z| z.im)
    }

    fn expanded(&self, part: impl Fn(c64) -> f64) -> Vec<f64> {
        let w: Vec<c64> = self
            .amplitudes
            .iter()
            .map(|&(a, b)| c64::new(a, b))
            .collect();
        expand(
            &Roots::new(self.valence),
            self.classes,
            self.frequency,
            &w,
            part,
        )
    }
}

/// `part` of the complex vector of frequency `k` with class amplitudes `w`.
fn expand(roots: &Roots, c: usize, k: usize, w: &[c64], part: impl Fn(c64) -> f64) -> Vec<f64> {
    let n = roots.len();
    let mut v = vec![0.0; 1 + c * n];
    for s in 0..n {
        let p = roots.phase(k, s);
        for (cls, wc) in w.iter().enumerate().take(c) {
            v[index(n, cls, s)] = part(*wc * p);
        }
    }
    if k == 0 {
        v[0] = part(w[c]);
    }
    v
}

/// Amplitudes per field of the frequencies `candidates` that carry anything (above
/// 1e-15 of `largest`): the frequencies kept and, per field, their amplitudes.
type Components = (Vec<usize>, Vec<Vec<Vec<c64>>>);

fn components(
    roots: &Roots,
    c: usize,
    candidates: &[usize],
    fields: &[&[f64]],
    largest: f64,
) -> Components {
    let all: Vec<Vec<Vec<c64>>> = fields
        .iter()
        .map(|f| {
            candidates
                .iter()
                .map(|&k| transform(roots, c, k, f))
                .collect()
        })
        .collect();
    let keep: Vec<usize> = (0..candidates.len())
        .filter(|&i| {
            all.iter()
                .any(|f| f[i].iter().any(|z| z.norm() > 1e-15 * largest))
        })
        .collect();
    let present = keep.iter().map(|&i| candidates[i]).collect();
    let amplitudes = all
        .into_iter()
        .map(|f| keep.iter().map(|&i| f[i].clone()).collect())
        .collect();
    (present, amplitudes)
}

/// True when the components give back every field to 1e-13 of `largest`.
fn rebuilds(roots: &Roots, c: usize, found: &Components, fields: &[&[f64]], largest: f64) -> bool {
    let (present, amplitudes) = found;
    fields.iter().zip(amplitudes).all(|(f, w)| {
        synthesise(roots, c, present, w)
            .iter()
            .zip(f.iter())
            .all(|(a, b)| (a - b).abs() <= 1e-13 * largest)
    })
}

/// The real field with the given amplitudes per frequency.
fn synthesise(roots: &Roots, c: usize, frequencies: &[usize], field: &[Vec<c64>]) -> Vec<f64> {
    let n = roots.len();
    let mut v = vec![0.0; 1 + c * n];
    for (&k, w) in frequencies.iter().zip(field) {
        for s in 0..n {
            let p = roots.phase(k, s);
            for (cls, wc) in w.iter().enumerate().take(c) {
                v[index(n, cls, s)] += (*wc * p).re;
            }
        }
        if k == 0 {
            v[0] += w[c].re;
        }
    }
    v
}

/// The class amplitudes of frequency `k` of `field`: (1/n) Σ_s v(c, s) e^{−2πiks/n},
/// and at k = 0 the EV's value last.
fn transform(roots: &Roots, c: usize, k: usize, field: &[f64]) -> Vec<c64> {
    let n = roots.len();
    let dual = (n - k) % n;
    let mut w: Vec<c64> = (0..c)
        .map(|cls| {
            // The phase index walks by `dual` modulo n (no division per term).
            let (mut acc, mut at) = (c64::new(0.0, 0.0), 0usize);
            for s in 0..n {
                acc += roots.phase(1, at) * field[index(n, cls, s)];
                at += dual;
                if at >= n {
                    at -= n;
                }
            }
            acc / n as f64
        })
        .collect();
    if k == 0 {
        w.push(c64::new(field[0], 0.0));
    }
    w
}
