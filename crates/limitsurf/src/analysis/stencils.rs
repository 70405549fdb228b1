//! Limit and tangent stencils from left eigenvectors.
//!
//! The limit stencil is the left eigenvector of eigenvalue 1, scaled to sum 1. The two
//! tangent stencils span the (real) left eigenspace of the subdominant eigenvalue λ;
//! of all bases of that plane we return the one whose edge weights best follow
//! cos(iθ) and sin(iθ) (θ = 2π/n), scaled so that the cosine amplitude is 1, so that
//! `t1 × t2` points outwards as for the closed forms.

use super::{LocalMatrix, Spectrum};
use crate::scheme::Reach;
use crate::{Error, Result};
use std::f64::consts::PI;

/// Limit stencil and tangent stencils over the neighbourhood of a [`Reach`].
#[derive(Debug, Clone, PartialEq)]
pub struct EigenStencils {
    /// Limit position weights (sum 1).
    pub limit: Vec<f64>,
    /// Tangent weights (each sums to 0).
    pub tangents: [Vec<f64>; 2],
}

/// Derive the stencils of `matrix`; `spectrum` (its spectrum) must have 1 first and the
/// λ pair next.
pub fn eigen_stencils(
    spectrum: &Spectrum,
    matrix: &LocalMatrix,
    n: usize,
    reach: Reach,
) -> Result<EigenStencils> {
    let size = reach.len(n);
    if spectrum.values.len() != size || size < 3 {
        return Err(Error::Internal(
            "spectrum does not match the neighbourhood".into(),
        ));
    }
    let one = spectrum.values[0];
    if (one.re - 1.0).abs() > 1e-9 || one.im.abs() > 1e-9 {
        return Err(Error::Unsupported(format!(
            "the dominant eigenvalue is {} {:+}i, not 1: the scheme is not affine invariant \
             or not convergent",
            one.re, one.im
        )));
    }
    let limit = normalised_limit(&spectrum.left(0))?;
    let plane = real_plane(&spectrum.left(1), &spectrum.left(2))
        .or_else(|_| null_plane(matrix, spectrum.values[1].re))?;
    let tangents = oriented_basis(&plane, n);
    Ok(EigenStencils { limit, tangents })
}

fn normalised_limit(v: &[(f64, f64)]) -> Result<Vec<f64>> {
    // The eigenvector is complex up to a phase; rotate it onto the real axis.
    let (sr, si) = v.iter().fold((0.0, 0.0), |(a, b), &(r, i)| (a + r, b + i));
    let norm = sr * sr + si * si;
    if norm < 1e-300 {
        return Err(Error::Unsupported(
            "the limit eigenvector sums to zero; the scheme has no limit stencil".into(),
        ));
    }
    // (r + i·im) / (sr + i·si), real part.
    Ok(v.iter().map(|&(r, i)| (r * sr + i * si) / norm).collect())
}

/// An orthonormal real basis of the span of the real and imaginary parts of two
/// complex vectors (the λ eigenspace).
fn real_plane(a: &[(f64, f64)], b: &[(f64, f64)]) -> Result<[Vec<f64>; 2]> {
    let candidates: Vec<Vec<f64>> = vec![
        a.iter().map(|x| x.0).collect(),
        a.iter().map(|x| x.1).collect(),
        b.iter().map(|x| x.0).collect(),
        b.iter().map(|x| x.1).collect(),
    ];
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for mut c in candidates {
        for q in &basis {
            let d = dot(&c, q);
            c.iter_mut().zip(q).for_each(|(x, y)| *x -= d * y);
        }
        let len = dot(&c, &c).sqrt();
        if len > 1e-8 {
            c.iter_mut().for_each(|x| *x /= len);
            basis.push(c);
        }
        if basis.len() == 2 {
            let second = basis.pop().expect("two vectors");
            let first = basis.pop().expect("two vectors");
            return Ok([first, second]);
        }
    }
    Err(Error::Unsupported(
        "the subdominant eigenspace is one-dimensional: no tangent plane at the EV".into(),
    ))
}

/// When the eigensolver returns (numerically) parallel vectors for the double
/// eigenvalue λ: the left eigenspace is the null space of Sᵀ − λI, read off the two
/// smallest singular values of an SVD.
fn null_plane(matrix: &LocalMatrix, lambda: f64) -> Result<[Vec<f64>; 2]> {
    let m = matrix.size;
    let d = matrix.to_dense();
    let a = faer::Mat::<f64>::from_fn(m, m, |i, j| {
        d[j * m + i] - if i == j { lambda } else { 0.0 }
    });
    let svd = a
        .svd()
        .map_err(|e| Error::Internal(format!("SVD failed: {e:?}")))?;
    let (s, v) = (svd.S().column_vector(), svd.V());
    let scale = s[0].max(1.0);
    if s[m - 2] > 1e-8 * scale {
        return Err(Error::Unsupported(
            "the subdominant eigenvalue is not a double, semisimple eigenvalue: no tangent \
             plane at the EV"
                .into(),
        ));
    }
    let column = |k: usize| (0..m).map(|i| v[(i, k)]).collect::<Vec<f64>>();
    Ok([column(m - 1), column(m - 2)])
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The basis of `plane` whose edge weights follow cos(iθ) and sin(iθ).
fn oriented_basis(plane: &[Vec<f64>; 2], n: usize) -> [Vec<f64>; 2] {
    let theta = 2.0 * PI / n as f64;
    // Project the edge parts onto the cosine and the sine mode.
    let modes = |v: &Vec<f64>| {
        let c: f64 = (0..n).map(|i| v[1 + i] * (i as f64 * theta).cos()).sum();
        let s: f64 = (0..n).map(|i| v[1 + i] * (i as f64 * theta).sin()).sum();
        [c, s]
    };
    let (p, q) = (modes(&plane[0]), modes(&plane[1]));
    // Solve [p q] x = target for the combinations reaching (n/2, 0) and (0, n/2).
    let det = p[0] * q[1] - q[0] * p[1];
    let half = n as f64 / 2.0;
    let combine = |x: f64, y: f64| -> Vec<f64> {
        plane[0]
            .iter()
            .zip(&plane[1])
            .map(|(a, b)| x * a + y * b)
            .collect()
    };
    if det.abs() < 1e-12 {
        return [plane[0].clone(), plane[1].clone()];
    }
    let t1 = combine(half * q[1] / det, -half * p[1] / det);
    let t2 = combine(-half * q[0] / det, half * p[0] / det);
    [t1, t2]
}
