//! Uniform bicubic B-spline patches with vector control points.

use crate::analysis::patch::basis;

/// Value and derivatives `[P, P_s, P_t, P_ss, P_st, P_tt]` of the patch with control
/// points `net[4 j + i]` at (s, t) = (i − 1, j − 1) in units of the patch.
pub(crate) fn evaluate(net: &[[f64; 3]; 16], s: f64, t: f64) -> [[f64; 3]; 6] {
    let (bs, bt) = (basis(s), basis(t));
    const ORDERS: [(usize, usize); 6] = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];
    let mut out = [[0.0; 3]; 6];
    for (slot, &(ds, dt)) in out.iter_mut().zip(&ORDERS) {
        for j in 0..4 {
            // Sum the row first: one multiplication by the t-basis per row.
            let mut row = [0.0; 3];
            for i in 0..4 {
                let w = bs[ds][i];
                let p = &net[4 * j + i];
                row[0] += w * p[0];
                row[1] += w * p[1];
                row[2] += w * p[2];
            }
            let w = bt[dt][j];
            slot[0] += w * row[0];
            slot[1] += w * row[1];
            slot[2] += w * row[2];
        }
    }
    out
}
