//! How a design reproduces quadratic data: the cup's share of x² + y².
//!
//! Near the EV, data z on the 2-ring becomes z_k = A^k z ≈ ℓ₁·z + μ^k (ℓ_cup·z) cup + …,
//! and the x coordinate x_k ≈ ℓ₁·x + λ^k (ℓ_x·x) χ_x + … (ℓ_cup and ℓ_x the left
//! eigenvectors dual to the cup and to χ_x). The cup is fitted to x² + y² in χ's
//! coordinates, so data z = x² + y² keeps its curvature at the EV when
//! share = (ℓ_cup·z) / (ℓ_x·x)² is 1; the limit's K there is about share² times the
//! data's. The right-eigenvector design leaves the left eigenvectors free; the shares
//! are measured on a natural layout, the 2-ring on a polar grid (ring r at radius r, its
//! points evenly spaced in angle, as in [`crate::shapes::figure_one`]), and reported
//! with each design ([`super::TwoRingDesign`]). [`super::completion`] explains why the
//! cup's EV value is not spent on them.

use crate::analysis::Spectrum;
use crate::scheme::Reach;
use std::f64::consts::PI;

/// The polar 2-ring of valence `n`: x and y of every point in [`Reach::TwoRing`] order.
pub(crate) fn polar_ring(n: usize) -> [Vec<f64>; 2] {
    let len = Reach::TwoRing.len(n);
    let (mut x, mut y) = (vec![0.0; len], vec![0.0; len]);
    let theta = 2.0 * PI / n as f64;
    let mut put = |k: usize, r: f64, angle: f64| {
        x[k] = r * angle.cos();
        y[k] = r * angle.sin();
    };
    for s in 0..n {
        let a = s as f64 * theta;
        put(1 + s, 1.0, a);
        put(1 + n + s, 1.0, a + theta / 2.0);
        for k in 0..4 {
            put(1 + 2 * n + 4 * s + k, 2.0, a + k as f64 * theta / 4.0);
        }
    }
    [x, y]
}

/// The shares (module docs) of `x² + y²` in the cup and of `x² − y²` in the first
/// saddle on the polar 2-ring, from the spectrum `spec` of the valence-`n` matrix
/// whose eigenvectors `chi` (λ) and `mu_vectors` = [cup, saddle_re, saddle_im] (μ)
/// were designed; `None` when the left eigenspaces cannot be resolved.
pub(crate) fn shares(
    spec: &Spectrum,
    n: usize,
    chi: [&[f64]; 2],
    mu_vectors: [&[f64]; 3],
) -> Option<[f64; 2]> {
    let real = |k: usize| -> [Vec<f64>; 2] {
        let l = spec.left(k);
        [
            l.iter().map(|z| z.0).collect(),
            l.iter().map(|z| z.1).collect(),
        ]
    };
    // Real spans of the left eigenspaces of λ (values 1, 2) and μ (3, 4, 5).
    let lambda_space: Vec<Vec<f64>> = [1, 2].iter().flat_map(|&k| real(k)).collect();
    let mu_space: Vec<Vec<f64>> = [3, 4, 5].iter().flat_map(|&k| real(k)).collect();
    let ell_x = dual(&lambda_space, &[chi[0], chi[1]], 0)?;
    let ell_cup = dual(&mu_space, &mu_vectors, 0)?;
    let ell_saddle = dual(&mu_space, &mu_vectors, 1)?;
    let [x, y] = polar_ring(n);
    let cup: Vec<f64> = x.iter().zip(&y).map(|(a, b)| a * a + b * b).collect();
    let saddle: Vec<f64> = x.iter().zip(&y).map(|(a, b)| a * a - b * b).collect();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| p * q).sum::<f64>();
    let a = dot(&ell_x, &x);
    (a.abs() > 1e-12).then(|| {
        [
            dot(&ell_cup, &cup) / (a * a),
            dot(&ell_saddle, &saddle) / (a * a),
        ]
    })
}

/// The vector ℓ in the span of `space` with ℓ·targets[j] = δ_{j, which}, by least
/// squares over the (possibly redundant) spanning set.
fn dual(space: &[Vec<f64>], targets: &[&[f64]], which: usize) -> Option<Vec<f64>> {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| p * q).sum::<f64>();
    let k = space.len();
    let t = targets.len();
    // M[j][i] = space_i · target_j; solve M c = e_which in the least-squares sense.
    let m = faer::Mat::<f64>::from_fn(t, k, |j, i| dot(&space[i], targets[j]));
    let svd = m.svd().ok()?;
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let top = s[0];
    let mut c = vec![0.0; k];
    for r in 0..t.min(k) {
        if s[r] <= 1e-10 * top {
            continue;
        }
        let coef = u[(which, r)] / s[r];
        for (i, ci) in c.iter_mut().enumerate() {
            *ci += coef * v[(i, r)];
        }
    }
    let len = space[0].len();
    let ell: Vec<f64> = (0..len)
        .map(|p| (0..k).map(|i| c[i] * space[i][p]).sum())
        .collect();
    let check: Vec<f64> = targets.iter().map(|tg| dot(&ell, tg)).collect();
    let ok = check
        .iter()
        .enumerate()
        .all(|(j, &v)| (v - f64::from(u8::from(j == which))).abs() < 1e-6);
    ok.then_some(ell)
}
