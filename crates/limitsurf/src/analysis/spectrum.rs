//! The full spectrum of a local subdivision matrix, with right and left eigenvectors,
//! from faer's general (non-symmetric) eigendecomposition.

use super::LocalMatrix;
use crate::{Error, Result};
use faer::Mat;

/// A complex eigenvalue.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Eigenvalue {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Eigenvalue {
    /// |z|.
    pub fn modulus(&self) -> f64 {
        self.re.hypot(self.im)
    }
}

/// A complex vector as (re, im) pairs.
pub type ComplexVector = Vec<(f64, f64)>;

/// Eigenvalues sorted by modulus (descending; ties by real part, then imaginary part),
/// with their right eigenvectors (columns, `S r = z r`) and left eigenvectors
/// (`l S = z l`), both complex, in the same order.
///
/// The vectors are read through [`Spectrum::right`] and [`Spectrum::left`]. A dense
/// decomposition stores them in full; a Fourier one (`analysis/fourier.rs`) stores each as
/// its frequency and a handful of class amplitudes and expands it when asked, so a
/// valence-360 spectrum holds kilobytes rather than 150 MB.
#[derive(Debug, Clone)]
pub struct Spectrum {
    /// The eigenvalues.
    pub values: Vec<Eigenvalue>,
    vectors: Vectors,
}

#[derive(Debug, Clone)]
enum Vectors {
    Dense {
        right: Vec<ComplexVector>,
        left: Vec<ComplexVector>,
    },
    Fourier {
        right: Vec<super::fourier::Mode>,
        left: Vec<super::fourier::Mode>,
    },
}

impl Spectrum {
    /// A spectrum whose vectors are stored in full.
    pub(crate) fn dense(
        values: Vec<Eigenvalue>,
        right: Vec<ComplexVector>,
        left: Vec<ComplexVector>,
    ) -> Self {
        Spectrum {
            values,
            vectors: Vectors::Dense { right, left },
        }
    }

    /// A spectrum whose vectors are Fourier modes.
    pub(crate) fn fourier(
        values: Vec<Eigenvalue>,
        right: Vec<super::fourier::Mode>,
        left: Vec<super::fourier::Mode>,
    ) -> Self {
        Spectrum {
            values,
            vectors: Vectors::Fourier { right, left },
        }
    }

    /// Number of eigenvalues.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True when there are no eigenvalues.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The right eigenvector of `values[k]`, unit length.
    pub fn right(&self, k: usize) -> ComplexVector {
        match &self.vectors {
            Vectors::Dense { right, .. } => right[k].clone(),
            Vectors::Fourier { right, .. } => right[k].expand(),
        }
    }

    /// The left eigenvector of `values[k]`, unit length.
    pub fn left(&self, k: usize) -> ComplexVector {
        match &self.vectors {
            Vectors::Dense { left, .. } => left[k].clone(),
            Vectors::Fourier { left, .. } => left[k].expand(),
        }
    }

    /// The Fourier frequency of `values[k]` (0 … n − 1), when the spectrum was computed
    /// by symmetry.
    pub fn frequency(&self, k: usize) -> Option<usize> {
        match &self.vectors {
            Vectors::Dense { .. } => None,
            Vectors::Fourier { right, .. } => Some(right[k].frequency),
        }
    }
}

/// Eigendecomposition of `m` (right vectors from `m`, left vectors from `mᵀ`). A
/// rotation-symmetric matrix (every symmetric scheme's) is decomposed frequency by
/// frequency (`analysis/fourier.rs`), in O(n) small blocks; any other densely.
pub fn spectrum(m: &LocalMatrix) -> Result<Spectrum> {
    if super::fourier::is_rotation_symmetric(m) {
        return super::fourier::symmetric_spectrum(m);
    }
    dense_spectrum(m)
}

/// [`spectrum`] by one dense eigendecomposition, whatever the matrix.
pub fn dense_spectrum(m: &LocalMatrix) -> Result<Spectrum> {
    let d = m.to_dense();
    let a = Mat::<f64>::from_fn(m.size, m.size, |i, j| d[i * m.size + j]);
    let at = Mat::<f64>::from_fn(m.size, m.size, |i, j| d[j * m.size + i]);
    let (values, right) = decompose(&a)?;
    let (values_t, left) = decompose(&at)?;
    sort_and_pair(values, right, &values_t, left)
}

/// Sort eigenpairs by modulus and pair every eigenvalue with the closest unused
/// eigenvalue of the transpose (whose vectors are the left eigenvectors).
fn sort_and_pair(
    values: Vec<Eigenvalue>,
    right: Vec<Vec<(f64, f64)>>,
    values_t: &[Eigenvalue],
    left: Vec<Vec<(f64, f64)>>,
) -> Result<Spectrum> {
    let order = sorted_order(&values);
    let sorted: Vec<Eigenvalue> = order.iter().map(|&k| values[k]).collect();
    let rights: Vec<ComplexVector> = order.iter().map(|&k| right[k].clone()).collect();
    let mut lefts = Vec::with_capacity(values.len());
    // Pair every eigenvalue with the closest unused eigenvalue of the transpose.
    let mut used = vec![false; values_t.len()];
    for z in &sorted {
        let best = (0..values_t.len())
            .filter(|&k| !used[k])
            .min_by(|&a, &b| distance(z, &values_t[a]).total_cmp(&distance(z, &values_t[b])))
            .ok_or_else(|| Error::Internal("eigenvalue pairing ran out".into()))?;
        used[best] = true;
        lefts.push(left[best].clone());
    }
    Ok(Spectrum::dense(sorted, rights, lefts))
}

fn distance(a: &Eigenvalue, b: &Eigenvalue) -> f64 {
    (a.re - b.re).hypot(a.im - b.im)
}

pub(crate) fn sorted_order(values: &[Eigenvalue]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| {
        let (x, y) = (values[a], values[b]);
        // Moduli equal to rounding count as ties, so that conjugate pairs and repeated
        // eigenvalues come out in a stable order.
        let (mx, my) = (x.modulus(), y.modulus());
        if (mx - my).abs() > 1e-12 * mx.max(my).max(1.0) {
            return my.total_cmp(&mx);
        }
        y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im))
    });
    order
}

type Decomposition = (Vec<Eigenvalue>, Vec<Vec<(f64, f64)>>);

fn decompose(a: &Mat<f64>) -> Result<Decomposition> {
    let evd = a
        .eigen()
        .map_err(|e| Error::Internal(format!("eigendecomposition failed: {e:?}")))?;
    let s = evd.S();
    let u = evd.U();
    let n = a.nrows();
    let values = (0..n)
        .map(|k| {
            let z = s.column_vector()[k];
            Eigenvalue { re: z.re, im: z.im }
        })
        .collect();
    let vectors = (0..n)
        .map(|k| (0..n).map(|i| (u[(i, k)].re, u[(i, k)].im)).collect())
        .collect();
    Ok((values, vectors))
}
