//! Completing the matrix: the smallest change to Catmull-Clark's 2-ring matrix that
//! has the designed eigenvectors.
//!
//! With X = [1, χ_x, χ_y, cup, saddle_re, saddle_im] ((6n + 1) × 6) and
//! Λ = diag(1, λ, λ, μ, μ, μ), A = A_CC + (XΛ − A_CC X) X⁺ is the smallest change in the
//! Frobenius norm with A X = X Λ. It keeps the symmetries of X and A_CC and row sums
//! of 1 (the constant vector is a column). Its other eigenvalues are those of
//! (I − P) A_CC (I − P), P = X X⁺, which the caller checks against μ.
//!
//! The cup's EV value never reaches the annulus (the EV is in none of the annulus's
//! nets, two levels down), but it changes the matrix and its left eigenvectors, so it
//! is chosen to minimise ‖ΔA‖_F. The shares of quadratic data it leaves
//! (`design/reproduction.rs`) are reported with the design. Spending the EV value on them
//! instead was tried: a cup share equal to the saddle's (about 1.15 at valence 8,
//! λ = 0.9) brings the curvature at the EV down from 9× to 1.3× the data's, but the first
//! ring of faces then ripples (K from −124 to 109 on TR-689's Figure-1 data, against
//! −38 to 12 here: `cargo run --release -p limitsurf --example figure_one_curvature`).
//! Imposing a limit stencil (`limit`: Catmull-Clark's, convex) is a further rank-one
//! change that keeps every designed eigenvector; it fixes the cup's EV value through
//! ℓ·cup = 0, lowers the cup's share (3.1 to 1.2 at valence 8, λ = 0.9) and ripples the
//! first ring similarly (K from −112 to 117; `-- bounded-2ring:0.9,limit=catmull-clark`;
//! the shares: `cargo run --release -p limitsurf --example design_two_ring -- 0.9 8
//! limit=catmull-clark`). (A multiple of the constant vector is not free: Catmull-Clark's outer rules
//! scale it by 1 where the 2-ring scales it by μ, so it changes the cup's shape.)

use super::fit::solve;
use crate::analysis::nelder_mead::nelder_mead;
use crate::analysis::{local_matrix, LocalMatrix};
use crate::scheme::{CatmullClark, Reach};
use crate::{Error, Result};

/// The completed matrix and how far it is from Catmull-Clark's.
#[derive(Debug, Clone)]
pub(crate) struct Completed {
    pub(crate) matrix: LocalMatrix,
    /// max |A − A_CC| over all entries.
    pub(crate) max_change: f64,
    /// ‖A − A_CC‖_F.
    pub(crate) change_norm: f64,
    /// The eigenvectors the matrix has, as completed: [1, χ_x, χ_y, cup (with its EV
    /// value), saddle_re, saddle_im].
    pub(crate) columns: [Vec<f64>; 6],
}

/// Complete the matrix of valence `n` for the columns `[χ_x, χ_y, cup, s_re, s_im]`
/// (the cup without its EV value) with eigenvalues λ and μ.
pub(crate) fn complete(
    n: usize,
    lambda: f64,
    mu: f64,
    columns: [Vec<f64>; 5],
    limit: Option<&[f64]>,
) -> Result<Completed> {
    let cc = local_matrix(&CatmullClark, n, Reach::TwoRing)?;
    let size = cc.size;
    let apply = |x: &[f64]| cc.apply(x);
    let ones = vec![1.0; size];
    let mut ev = vec![0.0; size];
    ev[0] = 1.0;
    let [cx, cy, cup, sr, si] = columns;
    let fixed = [ones.clone(), cx, cy, sr, si];
    let images: Vec<Vec<f64>> = fixed.iter().map(|x| apply(x)).collect();
    let (cup_image, ev_image) = (apply(&cup), apply(&ev));
    let eigen = [1.0, lambda, lambda, mu, mu];
    // The cup column with EV value k: cup + k·δ_EV, and its A_CC image.
    let cup_column = |k: &[f64; 1]| -> (Vec<f64>, Vec<f64>) {
        let col = (0..size).map(|i| cup[i] + k[0] * ev[i]).collect();
        let img = (0..size)
            .map(|i| cup_image[i] + k[0] * ev_image[i])
            .collect();
        (col, img)
    };
    let assemble = |k: &[f64; 1]| -> ([Vec<f64>; 6], [Vec<f64>; 6]) {
        let (col, img) = cup_column(k);
        let x = [
            fixed[0].clone(),
            fixed[1].clone(),
            fixed[2].clone(),
            col.clone(),
            fixed[3].clone(),
            fixed[4].clone(),
        ];
        let mut r: [Vec<f64>; 6] = Default::default();
        let values = [eigen[0], eigen[1], eigen[2], mu, eigen[3], eigen[4]];
        let imgs = [
            &images[0], &images[1], &images[2], &img, &images[3], &images[4],
        ];
        for c in 0..6 {
            r[c] = (0..size)
                .map(|i| values[c] * x[c][i] - imgs[c][i])
                .collect();
        }
        (x, r)
    };
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let gram = |x: &[Vec<f64>; 6]| -> [[f64; 6]; 6] {
        std::array::from_fn(|i| std::array::from_fn(|j| dot(&x[i], &x[j])))
    };
    // ΔA = R G⁻¹ Xᵀ: row i is Σ_c R[c][i] (G⁻¹ x_j)[c] over columns j.
    let build = |k: &[f64; 1]| -> Result<Completed> {
        let (x, r) = assemble(k);
        let g = gram(&x);
        let mut coef = vec![[0.0; 6]; size];
        for (j, c) in coef.iter_mut().enumerate() {
            *c = solve(g, std::array::from_fn(|col| x[col][j])).ok_or_else(singular)?;
        }
        let mut data = cc.to_dense();
        let (mut max_change, mut change2) = (0.0f64, 0.0);
        for i in 0..size {
            for j in 0..size {
                let d: f64 = (0..6).map(|c| r[c][i] * coef[j][c]).sum();
                data[i * size + j] += d;
                max_change = max_change.max(d.abs());
                change2 += d * d;
            }
        }
        let matrix = LocalMatrix::from_dense(n, Reach::TwoRing, &data)?;
        Ok(Completed {
            matrix,
            max_change,
            change_norm: change2.sqrt(),
            columns: x,
        })
    };
    // The EV value buys the smallest change (research/bounded-2ring.md §2.4).
    // ‖ΔA‖²_F = tr(G⁻¹ RᵀR), without building ΔA.
    let objective = |k: &[f64; 1]| -> Result<f64> {
        let (x, r) = assemble(k);
        let (g, rr) = (gram(&x), gram(&r));
        // RᵀR is symmetric: its column j is its row j.
        let mut trace = 0.0;
        for (j, column) in rr.iter().enumerate() {
            trace += solve(g, *column).ok_or_else(singular)?[j];
        }
        Ok(trace)
    };
    let Some(ell) = limit else {
        let (knob, _) = nelder_mead(objective, [0.0], 0.5, 80)?;
        return build(&knob);
    };
    // The limit stencil ℓ is a left eigenvector of 1 exactly when ℓ·x = 0 for every
    // other designed column: automatic for the rotating ones (ℓ is rotation-invariant),
    // and for the cup it fixes the EV value.
    if ell.len() != size || ell[0].abs() < 1e-12 {
        return Err(Error::Internal(
            "bounded-2ring: unusable limit stencil".into(),
        ));
    }
    let k = -dot(ell, &cup) / ell[0];
    let mut done = build(&[k])?;
    with_limit(&mut done, ell, &cc)?;
    Ok(done)
}

/// Add the smallest change that makes `ell` a left eigenvector of 1 while keeping the
/// right eigenvectors: E = ℓ cᵀ/‖ℓ‖² with c = ℓ − A₀ᵀℓ. E X = 0 because c ⊥ X (ℓ is
/// dual to none of the designed columns but the constant), and E is orthogonal to the
/// right-eigenvector change, so the total is the smallest with both properties.
fn with_limit(done: &mut Completed, ell: &[f64], cc: &LocalMatrix) -> Result<()> {
    let size = ell.len();
    let mut a = done.matrix.to_dense();
    let c: Vec<f64> = (0..size)
        .map(|j| ell[j] - (0..size).map(|i| a[i * size + j] * ell[i]).sum::<f64>())
        .collect();
    let norm2: f64 = ell.iter().map(|x| x * x).sum();
    let base = cc.to_dense();
    let (mut max_change, mut change2) = (0.0f64, 0.0);
    for i in 0..size {
        for j in 0..size {
            a[i * size + j] += ell[i] * c[j] / norm2;
            let d = a[i * size + j] - base[i * size + j];
            max_change = max_change.max(d.abs());
            change2 += d * d;
        }
    }
    done.matrix = LocalMatrix::from_dense(done.matrix.valence, Reach::TwoRing, &a)?;
    done.max_change = max_change;
    done.change_norm = change2.sqrt();
    Ok(())
}

fn singular() -> Error {
    Error::Unsupported("bounded-2ring: the designed eigenvectors are linearly dependent".into())
}
