//! Uniform bicubic B-spline patches with vector control points.

use crate::analysis::patch::basis;

/// Value and derivatives `[P, P_s, P_t, P_ss, P_st, P_tt]` of the patch with control
/// points `net[4 j + i]` at (s, t) = (i − 1, j − 1) in units of the patch.
pub(crate) fn evaluate(net: &[[f64; 3]; 16], s: f64, t: f64) -> [[f64; 3]; 6] {
    let (bs, bt) = (basis(s), basis(t));
    // Separable: the rows weighted by the s-basis and its two derivatives, once each.
    let mut rows = [[[0.0; 3]; 4]; 3];
    for (d, weights) in bs.iter().enumerate() {
        for j in 0..4 {
            let mut acc = [0.0; 3];
            for (i, &w) in weights.iter().enumerate() {
                let p = &net[4 * j + i];
                acc[0] += w * p[0];
                acc[1] += w * p[1];
                acc[2] += w * p[2];
            }
            rows[d][j] = acc;
        }
    }
    const ORDERS: [(usize, usize); 6] = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];
    ORDERS.map(|(ds, dt)| {
        let mut out = [0.0; 3];
        for (j, &w) in bt[dt].iter().enumerate() {
            let r = &rows[ds][j];
            out[0] += w * r[0];
            out[1] += w * r[1];
            out[2] += w * r[2];
        }
        out
    })
}
