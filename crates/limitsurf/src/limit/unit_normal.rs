//! Unit normals from tangent vectors of any magnitude.

/// `a × b / |a × b|`, or zero when the cross product vanishes.
pub(crate) fn unit_cross(a: &[f64], b: &[f64]) -> [f64; 3] {
    // Scaled by powers of two first (exact, so the result is bit for bit the unscaled
    // one wherever that neither overflows nor underflows): a cage at 1e200 or 1e-200
    // still gets unit normals.
    let (a, b) = (power_scaled(a), power_scaled(b));
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        [c[0] / len, c[1] / len, c[2] / len]
    } else {
        [0.0; 3]
    }
}

/// `v` times the power of two that brings its largest component into [1, 2) (zero,
/// and non-finite vectors, as they are).
pub(crate) fn power_scaled(v: &[f64]) -> [f64; 3] {
    let v = [v[0], v[1], v[2]];
    let largest = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return v;
    }
    let e = largest.log2().floor() as i32;
    // Two factors: 2^-e alone over- or underflows for e near the exponent limits.
    let (h1, h2) = (e / 2, e - e / 2);
    let (s1, s2) = (2f64.powi(-h1), 2f64.powi(-h2));
    v.map(|x| x * s1 * s2)
}
