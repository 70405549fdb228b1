//! Regular bicubic B-spline patches: evaluating a scalar patch of a 4 × 4 control grid
//! with its first and second derivatives.

/// Uniform cubic B-spline basis at `t` and its first two derivatives.
pub(crate) fn basis(t: f64) -> [[f64; 4]; 3] {
    let s = 1.0 - t;
    [
        [
            s * s * s / 6.0,
            (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0,
            (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0,
            t * t * t / 6.0,
        ],
        [
            -s * s / 2.0,
            (3.0 * t * t - 4.0 * t) / 2.0,
            (-3.0 * t * t + 2.0 * t + 1.0) / 2.0,
            t * t / 2.0,
        ],
        [s, 3.0 * t - 2.0, -3.0 * t + 1.0, t],
    ]
}

/// Value and derivatives of a scalar bicubic patch at (u, v):
/// `[f, f_u, f_v, f_uu, f_uv, f_vv]`.
pub fn evaluate(values: &[[f64; 4]; 4], u: f64, v: f64) -> [f64; 6] {
    let (bu, bv) = (basis(u), basis(v));
    let mut out = [0.0; 6];
    let orders = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];
    for (k, &(du, dv)) in orders.iter().enumerate() {
        let mut acc = 0.0;
        for (j, row) in values.iter().enumerate() {
            for (i, &x) in row.iter().enumerate() {
                acc += bu[du][i] * bv[dv][j] * x;
            }
        }
        out[k] = acc;
    }
    out
}
