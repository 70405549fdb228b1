//! Unit normals from tangent vectors of any magnitude.

/// `a × b / |a × b|`, or zero when the cross product vanishes.
pub(crate) fn unit_cross(a: &[f64], b: &[f64]) -> [f64; 3] {
    // The plain formula wherever |a × b|² is comfortably inside f64's range (every
    // ordinary cage); the scaled one below would give the same bits there.
    let c = cross(a, b);
    let len2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (PLAIN_LOW..=PLAIN_HIGH).contains(&len2) {
        // One division, not three (within an ulp of dividing each component).
        let inv = 1.0 / len2.sqrt();
        return [c[0] * inv, c[1] * inv, c[2] * inv];
    }
    // Scaled by powers of two first (exact, so the result is bit for bit the unscaled
    // one wherever that neither overflows nor underflows): a cage at 1e200 or 1e-200
    // still gets unit normals.
    let (a, b) = (power_scaled(a), power_scaled(b));
    let c = cross(&a, &b);
    let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        let inv = 1.0 / len;
        [c[0] * inv, c[1] * inv, c[2] * inv]
    } else {
        [0.0; 3]
    }
}

/// ⌊log2 x⌋ of a finite x > 0, from its bits where it is normal.
fn exponent_of(x: f64) -> i32 {
    if x >= f64::MIN_POSITIVE {
        ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023
    } else {
        x.log2().floor() as i32
    }
}

/// |a × b|² between these takes the plain formula: far from overflow, and far enough
/// above the subnormals that the products kept their bits.
const PLAIN_LOW: f64 = 1e-200;
const PLAIN_HIGH: f64 = 1e200;

fn cross(a: &[f64], b: &[f64]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// 2^e exactly, for any e (zero or infinity beyond f64's range); the integer `powi`
/// of the standard library is a loop of multiplications and shows in profiles.
#[inline]
pub(crate) fn pow2(e: i32) -> f64 {
    match e {
        -1022..=1023 => f64::from_bits(((e + 1023) as u64) << 52),
        // Subnormal: the one mantissa bit of 2^e.
        -1074..=-1023 => f64::from_bits(1u64 << (e + 1074)),
        ..-1074 => 0.0,
        _ => f64::INFINITY,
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
    let e = exponent_of(largest);
    // Two factors: 2^-e alone over- or underflows for e near the exponent limits.
    let (h1, h2) = (e / 2, e - e / 2);
    let (s1, s2) = (pow2(-h1), pow2(-h2));
    v.map(|x| x * s1 * s2)
}

#[cfg(test)]
mod tests {
    use super::pow2;

    /// Every exponent, normal, subnormal and beyond both ends, gives the exact power:
    /// the repeated halving or doubling of 1, which is exact until it rounds to 0 or ∞.
    #[test]
    fn pow2_is_exact_over_the_whole_range() {
        let mut up = 1.0f64;
        let mut down = 1.0f64;
        for e in 0..1200 {
            assert_eq!(pow2(e).to_bits(), up.to_bits(), "2^{e}");
            assert_eq!(pow2(-e).to_bits(), down.to_bits(), "2^-{e}");
            up *= 2.0;
            down *= 0.5;
        }
        assert_eq!(pow2(i32::MAX), f64::INFINITY);
        assert_eq!(pow2(i32::MIN), 0.0);
    }
}
