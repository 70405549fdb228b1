//! Hessians in characteristic-map coordinates, and the least-squares fit of the μ
//! eigenvectors to the quadratics x² + y², x² − y² and 2xy.
//!
//! Over the annulus, with χ = (X, Y) the characteristic map, J = ∂χ/∂(s, t) and
//! ∇ₓz = J^{−T}∇_{st}z, the Hessian of a field z as a function of (x, y) is
//! Hₓ(z) = J^{−T}(H_{st}(z) − Σ_c (∇ₓz)_c H_{st}(χ_c)) J^{−1}: linear in z for a fixed χ.
//! The cup should have Hₓ = 2I, the saddles diag(2, −2) and [[0, 2], [2, 0]]: a cup
//! whose Hₓ stays within spectral distance 1 of 2I at every sample is strictly convex,
//! and likewise the saddles hyperbolic. Samples are weighted by |det J|^{1/2}.

/// The characteristic map's first and second derivatives at one sample, prepared.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    /// J⁻¹.
    inv: [[f64; 2]; 2],
    /// det J.
    pub(crate) det: f64,
    x: [f64; 6],
    y: [f64; 6],
}

impl Frame {
    /// The frame of χ = (x, y), each `[f, f_s, f_t, f_ss, f_st, f_tt]`.
    pub(crate) fn new(x: &[f64; 6], y: &[f64; 6]) -> Self {
        let det = x[1] * y[2] - x[2] * y[1];
        let inv = [[y[2] / det, -x[2] / det], [-y[1] / det, x[1] / det]];
        Frame {
            inv,
            det,
            x: *x,
            y: *y,
        }
    }

    /// Hₓ(z) as (xx, xy, yy).
    pub(crate) fn hessian(&self, z: &[f64; 6]) -> [f64; 3] {
        let m = self.inv;
        // ∇ₓz = J^{−T} ∇_{st} z = Mᵀ (z_s, z_t).
        let gx = m[0][0] * z[1] + m[1][0] * z[2];
        let gy = m[0][1] * z[1] + m[1][1] * z[2];
        let h = |k: usize| z[k] - gx * self.x[k] - gy * self.y[k];
        let (hss, hst, htt) = (h(3), h(4), h(5));
        // Mᵀ h M.
        let hm = [
            [hss * m[0][0] + hst * m[1][0], hss * m[0][1] + hst * m[1][1]],
            [hst * m[0][0] + htt * m[1][0], hst * m[0][1] + htt * m[1][1]],
        ];
        let entry = |a: usize, b: usize| m[0][a] * hm[0][b] + m[1][a] * hm[1][b];
        [entry(0, 0), entry(0, 1), entry(1, 1)]
    }
}

/// Spectral norm of the symmetric 2 × 2 matrix (a, b, c) = [[a, b], [b, c]].
pub(crate) fn spectral(h: [f64; 3]) -> f64 {
    let mean = (h[0] + h[2]) / 2.0;
    let half = (h[0] - h[2]) / 2.0;
    mean.abs() + half.hypot(h[1])
}

/// One sample of a fit: its weight and, per target, the K basis Hessians and the
/// target Hessian.
pub(crate) type WeightedRow<const K: usize> = (f64, Vec<([[f64; 3]; K], [f64; 3])>);

/// Weighted least squares: the `K` coefficients c minimising
/// Σ_samples w² Σ_targets ‖Σ_k c_k H_k − T‖²_F over several (basis Hessians, target)
/// groups that share the coefficients. `rows[sample][group][k]` holds H_k; a tiny ridge
/// picks the smallest solution where the fit has a null direction (the cup's constant).
pub(crate) fn least_squares<const K: usize>(rows: &[WeightedRow<K>]) -> Option<[f64; K]> {
    let mut ata = [[0.0; K]; K];
    let mut atb = [0.0; K];
    // Off-diagonal entries count twice in the Frobenius norm.
    const ENTRY: [f64; 3] = [1.0, 2.0, 1.0];
    for (w, groups) in rows {
        let w2 = w * w;
        for (basis, target) in groups {
            for e in 0..3 {
                let weight = w2 * ENTRY[e];
                for i in 0..K {
                    atb[i] += weight * basis[i][e] * target[e];
                    for j in 0..K {
                        ata[i][j] += weight * basis[i][e] * basis[j][e];
                    }
                }
            }
        }
    }
    let trace: f64 = (0..K).map(|i| ata[i][i]).sum();
    for (i, row) in ata.iter_mut().enumerate() {
        row[i] += 1e-12 * trace.max(f64::MIN_POSITIVE);
    }
    solve(ata, atb)
}

/// Gaussian elimination with partial pivoting.
pub(crate) fn solve<const K: usize>(mut a: [[f64; K]; K], mut b: [f64; K]) -> Option<[f64; K]> {
    for col in 0..K {
        let pivot = (col..K).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let top = a[col];
        for row in col + 1..K {
            let f = a[row][col] / top[col];
            for (x, y) in a[row][col..].iter_mut().zip(&top[col..]) {
                *x -= f * y;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; K];
    for row in (0..K).rev() {
        let s: f64 = (row + 1..K).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On the identity map, Hₓ is the (s, t) Hessian; on a rotated, scaled map it
    /// transforms as a quadratic form.
    #[test]
    fn hessians_of_quadratics_in_a_linear_chart() {
        // χ(s, t) = 2 (cos a s − sin a t, sin a s + cos a t).
        let a = 0.3f64;
        let (c, s) = (a.cos(), a.sin());
        let x = [0.0, 2.0 * c, -2.0 * s, 0.0, 0.0, 0.0];
        let y = [0.0, 2.0 * s, 2.0 * c, 0.0, 0.0, 0.0];
        let f = Frame::new(&x, &y);
        // z = x² + y² = 4 (s² + t²): z_ss = z_tt = 8.
        let cup = f.hessian(&[0.0, 0.0, 0.0, 8.0, 0.0, 8.0]);
        assert!(
            (cup[0] - 2.0).abs() < 1e-12 && cup[1].abs() < 1e-12 && (cup[2] - 2.0).abs() < 1e-12
        );
        assert!((spectral([1.0, 0.0, -3.0]) - 3.0).abs() < 1e-15);
        assert!((spectral([0.0, 2.0, 0.0]) - 2.0).abs() < 1e-15);
    }

    #[test]
    fn least_squares_recovers_an_exact_combination() {
        let basis = [[1.0, 0.0, 0.0], [0.0, 1.0, 1.0]];
        let target = [3.0, -2.0, -2.0];
        let rows = vec![(1.0, vec![(basis, target)])];
        let c = least_squares::<2>(&rows).unwrap();
        assert!((c[0] - 3.0).abs() < 1e-9 && (c[1] + 2.0).abs() < 1e-9);
    }
}
