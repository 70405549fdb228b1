//! Uniform bicubic B-spline patches with vector control points.
//!
//! Written out for the evaluator's inner loop: every point of a regular face and every
//! exit quad near an irregular vertex ends here, so the loops are fixed-size and
//! unrolled by the compiler, with no closures or array maps in the way.

/// Uniform cubic B-spline basis at `t`, with its first and second derivatives, in
/// Horner form with multiplications only (the division by 6 of the textbook form costs
/// more than the rest of the basis).
#[inline(always)]
fn basis(t: f64) -> [[f64; 4]; 3] {
    const SIXTH: f64 = 1.0 / 6.0;
    let s = 1.0 - t;
    let (t2, s2) = (t * t, s * s);
    [
        [
            s2 * s * SIXTH,
            (t2 * (3.0 * t - 6.0) + 4.0) * SIXTH,
            (t * (t * (3.0 - 3.0 * t) + 3.0) + 1.0) * SIXTH,
            t2 * t * SIXTH,
        ],
        [
            -0.5 * s2,
            t * (1.5 * t - 2.0),
            t * (1.0 - 1.5 * t) + 0.5,
            0.5 * t2,
        ],
        [s, 3.0 * t - 2.0, 1.0 - 3.0 * t, t],
    ]
}

/// Value and derivatives `[P, P_s, P_t, P_ss, P_st, P_tt]` of the patch with control
/// points `net[4 j + i]` at (s, t) = (i − 1, j − 1) in units of the patch. Without
/// `second`, the last three are zero and cost nothing (about 40 % of the work).
#[inline]
pub(crate) fn evaluate(net: &[[f64; 3]; 16], s: f64, t: f64, second: bool) -> [[f64; 3]; 6] {
    // Two copies with fixed loop bounds, so that each is fully unrolled.
    if second {
        evaluate_to::<true>(net, s, t)
    } else {
        evaluate_to::<false>(net, s, t)
    }
}

fn evaluate_to<const SECOND: bool>(net: &[[f64; 3]; 16], s: f64, t: f64) -> [[f64; 3]; 6] {
    let (bs, bt) = (basis(s), basis(t));
    // Separable: each row of the net weighted by the s-basis and its two derivatives.
    let mut rows = [[[0.0; 3]; 4]; 3];
    let orders = if SECOND { 3 } else { 2 };
    for j in 0..4 {
        let r = &net[4 * j..4 * j + 4];
        for d in 0..orders {
            let w = &bs[d];
            for k in 0..3 {
                rows[d][j][k] = w[0] * r[0][k] + w[1] * r[1][k] + w[2] * r[2][k] + w[3] * r[3][k];
            }
        }
    }
    let column = |rows: &[[f64; 3]; 4], w: &[f64; 4]| -> [f64; 3] {
        let mut out = [0.0; 3];
        for k in 0..3 {
            out[k] = w[0] * rows[0][k] + w[1] * rows[1][k] + w[2] * rows[2][k] + w[3] * rows[3][k];
        }
        out
    };
    let (p, ps, pt) = (
        column(&rows[0], &bt[0]),
        column(&rows[1], &bt[0]),
        column(&rows[0], &bt[1]),
    );
    if !SECOND {
        return [p, ps, pt, [0.0; 3], [0.0; 3], [0.0; 3]];
    }
    [
        p,
        ps,
        pt,
        column(&rows[2], &bt[0]),
        column(&rows[1], &bt[1]),
        column(&rows[0], &bt[2]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The basis is the textbook one (the analysis module's, with its divisions), to
    /// rounding, and a partition of unity with derivatives summing to zero.
    #[test]
    fn basis_is_the_uniform_cubic_b_spline() {
        for i in 0..=64 {
            let t = i as f64 / 64.0;
            let ours = basis(t);
            let theirs = crate::analysis::patch::basis(t);
            for d in 0..3 {
                for k in 0..4 {
                    assert!(
                        (ours[d][k] - theirs[d][k]).abs() < 1e-15,
                        "t = {t}, d = {d}"
                    );
                }
            }
            assert!((ours[0].iter().sum::<f64>() - 1.0).abs() < 1e-15);
            assert!(ours[1].iter().sum::<f64>().abs() < 1e-15);
            assert!(ours[2].iter().sum::<f64>().abs() < 1e-15);
        }
    }

    /// A net of a plane's points reproduces the plane and its derivatives (B-splines
    /// reproduce linear functions; the net's spacing is one patch unit).
    #[test]
    fn linear_net_gives_the_plane() {
        let net: [[f64; 3]; 16] =
            std::array::from_fn(|k| [(k % 4) as f64 - 1.0, (k / 4) as f64 - 1.0, 2.0]);
        let v = evaluate(&net, 0.25, 0.75, true);
        assert_eq!(evaluate(&net, 0.25, 0.75, false)[..3], v[..3]);
        let expected = [[0.25, 0.75, 2.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        for (got, want) in v.iter().zip(expected.iter().chain([[0.0; 3]; 3].iter())) {
            for k in 0..3 {
                assert!((got[k] - want[k]).abs() < 1e-14, "{got:?} vs {want:?}");
            }
        }
    }
}
