//! The spectrum of a rotation-symmetric local subdivision matrix, frequency by
//! frequency.
//!
//! A scheme whose rules are the same in every sector has a local matrix that commutes
//! with the rotation by one sector. In the basis of the discrete Fourier transform it is
//! block-diagonal: for each frequency k = 0 … n − 1 a block over the point classes of one
//! sector (2 classes for the 1-ring, e and f; 6 for the 2-ring), with the EV joining the
//! block of frequency 0. A vector of frequency k takes the value w_c e^{2πiks/n} at the
//! point of class c in sector s, and the block B_k[a][b] = Σ_s A[a(0)][b(s)] e^{2πiks/n}
//! maps the w of such a vector to the w of its image. So n eigendecompositions of 2 × 2
//! to 7 × 7 replace one of (6n + 1) × (6n + 1): valence 360 takes milliseconds instead
//! of half a minute. Left eigenvectors follow from the blocks' transposes with the
//! conjugate phase. The result is the same [`Spectrum`] as the dense path's, to rounding.

use super::spectrum::{sorted_order, Eigenvalue, Spectrum};
use super::LocalMatrix;
use crate::scheme::Reach;
use crate::{Error, Result};
use faer::{c64, Mat};
use std::f64::consts::PI;

/// An eigenvalue with one of its vectors.
type Pair = (Eigenvalue, Mode);
/// An eigenvalue with its right and left vectors.
type Triple = (Eigenvalue, Mode, Mode);

/// A vector of one frequency, stored as its class amplitudes: w_c e^{2πiks/n} at the
/// point of class c in sector s (and `amplitudes[classes]` at the EV, for k = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Valence n.
    pub valence: usize,
    /// Point classes per sector (2 for the 1-ring, 6 for the 2-ring).
    pub classes: usize,
    /// Frequency k (0 … n − 1).
    pub frequency: usize,
    /// Class amplitudes, unnormalised.
    amplitudes: Vec<c64>,
}

impl Mode {
    /// The full vector (1 + classes · n entries), unit length.
    pub fn expand(&self) -> Vec<(f64, f64)> {
        let (n, c, k) = (self.valence, self.classes, self.frequency);
        let w = &self.amplitudes;
        let mut norm2: f64 = n as f64 * w[..c].iter().map(|z| z.norm_sqr()).sum::<f64>();
        if k == 0 {
            norm2 += w[c].norm_sqr();
        }
        let scale = if norm2 > 0.0 {
            norm2.sqrt().recip()
        } else {
            1.0
        };
        let mut v = vec![(0.0, 0.0); 1 + c * n];
        for s in 0..n {
            let a = 2.0 * PI * ((k * s) % n) as f64 / n as f64;
            let p = c64::new(a.cos(), a.sin()) * scale;
            for (cls, wc) in w.iter().enumerate().take(c) {
                let z = *wc * p;
                v[index(n, cls, s)] = (z.re, z.im);
            }
        }
        if k == 0 {
            v[0] = (w[c].re * scale, w[c].im * scale);
        }
        v
    }
}

/// Point classes of one sector: e, f, then (2-ring) r_0 … r_3.
pub(super) fn classes(reach: Reach) -> usize {
    match reach {
        Reach::OneRing => 2,
        Reach::TwoRing => 6,
    }
}

/// Index of the point of class `c` in sector `s`.
pub(super) fn index(n: usize, c: usize, s: usize) -> usize {
    match c {
        0 => 1 + s,
        1 => 1 + n + s,
        c => 1 + 2 * n + 4 * s + (c - 2),
    }
}

/// The inverse of [`index`]: point `p`'s class (`c` for the EV) and sector.
pub(super) fn class_and_sector(n: usize, c: usize, p: usize) -> (usize, usize) {
    match p {
        0 => (c, 0),
        p if p <= n => (0, p - 1),
        p if p <= 2 * n => (1, p - 1 - n),
        p => (2 + (p - 1 - 2 * n) % 4, (p - 1 - 2 * n) / 4),
    }
}

/// True when `m` commutes with the rotation by one sector (to `1e-13` of its largest
/// entry). Each stored entry is compared with its rotated image and each entry of the
/// image row with its preimage, so a weight present on one side only is caught too.
pub fn is_rotation_symmetric(m: &LocalMatrix) -> bool {
    let n = m.valence;
    if n < 3 || m.size != m.reach.len(n) {
        return false;
    }
    let tolerance = 1e-13 * m.max_abs().max(f64::MIN_POSITIVE);
    let rotated: Vec<usize> = (0..m.size).map(|p| Reach::rotate(p, n)).collect();
    let mut inverse = vec![0usize; m.size];
    for (p, &q) in rotated.iter().enumerate() {
        inverse[q] = p;
    }
    let maps = |from: usize, to: usize, map: &[usize]| {
        let (columns, values) = m.row(from);
        columns
            .iter()
            .zip(values)
            .all(|(&j, &x)| (m.get(to, map[j as usize]) - x).abs() <= tolerance)
    };
    (0..m.size).all(|i| maps(i, rotated[i], &rotated) && maps(rotated[i], i, &inverse))
}

/// The spectrum of a rotation-symmetric `m` (check with [`is_rotation_symmetric`]).
pub fn symmetric_spectrum(m: &LocalMatrix) -> Result<Spectrum> {
    let n = m.valence;
    let c = classes(m.reach);
    let roots = Roots::new(n);
    let rows = SectorRows::of(m, c);
    let mode = |k: usize, w: Vec<c64>| Mode {
        valence: n,
        classes: c,
        frequency: k,
        amplitudes: w,
    };
    // A real matrix's block at n − k is the conjugate of its block at k, and so are its
    // eigenpairs: only k ≤ n/2 are decomposed, in parallel (hundreds of small blocks
    // at large valences).
    use rayon::prelude::*;
    let halves: Vec<Vec<Triple>> = (0..=n / 2)
        .into_par_iter()
        .map(|k| frequency_pairs(&rows, &roots, k, n, c))
        .collect::<Result<_>>()?;
    let mut by_frequency: Vec<Vec<Triple>> = vec![Vec::new(); n];
    for (k, pairs) in halves.into_iter().enumerate() {
        let dual = (n - k) % n;
        if k != dual {
            by_frequency[dual] = pairs
                .iter()
                .map(|(z, r, l)| {
                    (
                        Eigenvalue {
                            re: z.re,
                            im: -z.im,
                        },
                        mode(dual, r.amplitudes.iter().map(|a| a.conj()).collect()),
                        mode(k, l.amplitudes.iter().map(|a| a.conj()).collect()),
                    )
                })
                .collect();
        }
        by_frequency[k] = pairs;
    }
    let triples: Vec<Triple> = by_frequency.into_iter().flatten().collect();
    let values: Vec<Eigenvalue> = triples.iter().map(|t| t.0).collect();
    let order = sorted_order(&values);
    let mut slots: Vec<Option<Triple>> = triples.into_iter().map(Some).collect();
    let (mut values, mut right, mut left) = (Vec::new(), Vec::new(), Vec::new());
    for k in order {
        let (z, r, l) = slots[k].take().expect("each index once");
        values.push(z);
        right.push(r);
        left.push(l);
    }
    Ok(Spectrum::fourier(values, right, left))
}

/// The eigentriples (value, right, left) of frequency `k`'s block.
fn frequency_pairs(
    rows: &SectorRows,
    roots: &Roots,
    k: usize,
    n: usize,
    c: usize,
) -> Result<Vec<Triple>> {
    let mode = |k: usize, w: Vec<c64>| Mode {
        valence: n,
        classes: c,
        frequency: k,
        amplitudes: w,
    };
    // Left eigenvectors of frequency k's right ones are right eigenvectors of Aᵀ of
    // frequency −k: only those pair with frequency k under lᵀ r.
    let dual = (n - k) % n;
    let b = rows.block(roots, k);
    let rights: Vec<Pair> = decompose(&b)?
        .into_iter()
        .map(|(z, w)| (z, mode(k, w)))
        .collect();
    let mut lefts: Vec<Option<Pair>> = decompose(&dual_block(&b, n, c))?
        .into_iter()
        .map(|(z, y)| Some((z, mode(dual, y))))
        .collect();
    // Pair right and left vectors within the block: a left vector of another
    // frequency with the same eigenvalue would not be dual to this right vector.
    let mut out = Vec::with_capacity(rights.len());
    for (z, r) in rights {
        let best = (0..lefts.len())
            .filter(|&i| lefts[i].is_some())
            .min_by(|&a, &b| {
                let d = |i: usize| {
                    lefts[i]
                        .as_ref()
                        .map_or(f64::INFINITY, |l| distance(&z, &l.0))
                };
                d(a).total_cmp(&d(b))
            })
            .ok_or_else(|| Error::Internal("Fourier block pairing ran out".into()))?;
        let (_, l) = lefts[best].take().expect("unused left vector");
        out.push((z, r, l));
    }
    Ok(out)
}

fn distance(a: &Eigenvalue, b: &Eigenvalue) -> f64 {
    (a.re - b.re).hypot(a.im - b.im)
}

/// The rows of sector 0's points (and the EV's) by column class, nonzeros only: the
/// block of frequency k sums them against the phases, and most rows of a local scheme
/// reach a few sectors, so building all n blocks costs O(n) rather than O(n²).
pub(super) struct SectorRows {
    classes: usize,
    /// `entries[a * (c + 1) + b]`: (sector, weight) of A[row a][point of class b in
    /// sector s]; row and column class c is the EV (sector 0 only).
    entries: Vec<Vec<(usize, f64)>>,
}

impl SectorRows {
    pub(super) fn of(m: &LocalMatrix, c: usize) -> Self {
        let n = m.valence;
        let row = |a: usize| if a == c { 0 } else { index(n, a, 0) };
        let mut entries = vec![Vec::new(); (c + 1) * (c + 1)];
        for a in 0..=c {
            let (columns, values) = m.row(row(a));
            for (&j, &w) in columns.iter().zip(values) {
                let (b, s) = class_and_sector(n, c, j as usize);
                entries[a * (c + 1) + b].push((s, w));
            }
        }
        SectorRows {
            classes: c,
            entries,
        }
    }

    /// The Fourier block of frequency `k`; the EV joins frequency 0 as the last row and
    /// column.
    pub(super) fn block(&self, roots: &Roots, k: usize) -> Mat<c64> {
        let c = self.classes;
        let size = if k == 0 { c + 1 } else { c };
        Mat::<c64>::from_fn(size, size, |a, b| {
            self.entries[a * (c + 1) + b]
                .iter()
                .map(|&(s, w)| roots.phase(k, s) * w)
                .sum()
        })
    }
}

/// The block of Aᵀ at the dual frequency n − k, from A's block `b` at k: its transpose,
/// except that at k = 0 the EV's row is n times and its column 1/n times the
/// transpose's (the EV is one point, every other class n).
fn dual_block(b: &Mat<c64>, n: usize, c: usize) -> Mat<c64> {
    let size = b.nrows();
    let scale = |i: usize| if i == c { n as f64 } else { 1.0 };
    Mat::<c64>::from_fn(size, size, |i, j| b[(j, i)] * (scale(i) / scale(j)))
}

/// The n-th roots of unity (the blocks of a valence-360 spectrum need about 10⁷ phases).
pub(super) struct Roots(Vec<c64>);

impl Roots {
    pub(super) fn new(n: usize) -> Self {
        Roots(
            (0..n)
                .map(|j| {
                    let a = 2.0 * PI * j as f64 / n as f64;
                    c64::new(a.cos(), a.sin())
                })
                .collect(),
        )
    }

    /// The valence n.
    pub(super) fn len(&self) -> usize {
        self.0.len()
    }

    /// e^{2πiks/n}.
    pub(super) fn phase(&self, k: usize, s: usize) -> c64 {
        self.0[(k * s) % self.0.len()]
    }
}

/// Eigenpairs of a small complex matrix, each vector refined by one step of inverse
/// iteration (the blocks are tiny, and the limit stencil is read off these vectors to
/// 1e-13).
fn decompose(a: &Mat<c64>) -> Result<Vec<(Eigenvalue, Vec<c64>)>> {
    let evd = a.eigen().map_err(|e| {
        Error::Internal(format!(
            "eigendecomposition of a Fourier block failed: {e:?}"
        ))
    })?;
    let (s, u) = (evd.S(), evd.U());
    let n = a.nrows();
    let scale = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .fold(0.0f64, |m, (i, j)| m.max(a[(i, j)].norm()))
        .max(f64::MIN_POSITIVE);
    Ok((0..n)
        .map(|k| {
            let z = s.column_vector()[k];
            let v: Vec<c64> = (0..n).map(|i| u[(i, k)]).collect();
            let v = refine(a, z, v, 1e-9 * scale);
            (Eigenvalue { re: z.re, im: z.im }, v)
        })
        .collect())
}

/// One step of inverse iteration: solve (A − (z + δ)I) x = v, normalised; `v` unchanged
/// where the solve fails.
fn refine(a: &Mat<c64>, z: c64, v: Vec<c64>, delta: f64) -> Vec<c64> {
    let n = v.len();
    let shift = z + c64::new(delta, 0.0);
    let mut m: Vec<Vec<c64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| a[(i, j)] - if i == j { shift } else { c64::new(0.0, 0.0) })
                .collect()
        })
        .collect();
    let mut x = v.clone();
    for col in 0..n {
        let Some(p) = (col..n).max_by(|&i, &j| m[i][col].norm().total_cmp(&m[j][col].norm()))
        else {
            return v;
        };
        if m[p][col].norm() < 1e-300 {
            return v;
        }
        m.swap(col, p);
        x.swap(col, p);
        for row in col + 1..n {
            let f = m[row][col] / m[col][col];
            let top = m[col].clone();
            for (e, t) in m[row][col..].iter_mut().zip(&top[col..]) {
                *e -= f * *t;
            }
            let xc = x[col];
            x[row] -= f * xc;
        }
    }
    for row in (0..n).rev() {
        let mut acc = x[row];
        for k in row + 1..n {
            acc -= m[row][k] * x[k];
        }
        x[row] = acc / m[row][row];
    }
    let norm = x.iter().map(|c| c.norm().powi(2)).sum::<f64>().sqrt();
    if norm.is_finite() && norm > 0.0 {
        x.iter().map(|c| *c / norm).collect()
    } else {
        v
    }
}
