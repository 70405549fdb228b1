//! Rotation- and mirror-symmetric vectors over the 2-ring of a valence-n EV, from the
//! amplitudes of one sector.
//!
//! A vector of frequency m takes the value a·e^{imθs} at slot a of sector s (θ = 2π/n).
//! Mirror symmetry across sector 0's bisector maps grid point (i, j) to (j, i) and asks
//! value(j, i) = e^{imθ} · conj(value(i, j)). So sector 0 is fixed by six real numbers
//! (the parameters of [`symmetric`]): the values at (1, 0) and (2, 0) (real), the
//! diagonal points (1, 1) and (2, 2) (real multiples of e^{imθ/2}), and the complex value
//! at (2, 1), which fixes (1, 2). The EV's value is zero unless m = 0.

use crate::scheme::Reach;
use std::f64::consts::PI;

/// Number of real parameters of a symmetric vector of one frequency.
pub const PARAMETERS: usize = 6;

/// A complex number as (re, im).
type C = (f64, f64);

fn mul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn unit(angle: f64) -> C {
    (angle.cos(), angle.sin())
}

/// The complex vector of frequency `m` at valence `n` with parameters
/// `p = [v(1,0), v(1,1)/e^{imθ/2}, v(2,0), Re v(2,1), Im v(2,1), v(2,2)/e^{imθ/2}]`, as
/// its real and imaginary parts in the order of [`Reach::TwoRing`]; `ev` is the EV's
/// value (real part).
pub fn symmetric(n: usize, m: usize, p: &[f64; PARAMETERS], ev: f64) -> [Vec<f64>; 2] {
    let theta = 2.0 * PI / n as f64;
    let half = unit(m as f64 * theta / 2.0);
    let full = unit(m as f64 * theta);
    let (re21, im21) = (p[3], p[4]);
    // Sector-0 values in the order (1,0), (1,1), (2,0), (2,1), (2,2), (1,2).
    let slots: [C; 6] = [
        (p[0], 0.0),
        mul((p[1], 0.0), half),
        (p[2], 0.0),
        (re21, im21),
        mul((p[5], 0.0), half),
        mul(full, (re21, -im21)),
    ];
    let len = Reach::TwoRing.len(n);
    let (mut re, mut im) = (vec![0.0; len], vec![0.0; len]);
    re[0] = ev;
    for s in 0..n {
        let phase = unit(m as f64 * theta * s as f64);
        for (slot, &a) in slots.iter().enumerate() {
            let z = mul(a, phase);
            let k = index(n, s, slot);
            re[k] = z.0;
            im[k] = z.1;
        }
    }
    [re, im]
}

/// Index in [`Reach::TwoRing`] order of slot `slot` ((1,0), (1,1), (2,0), (2,1), (2,2),
/// (1,2)) of sector `s`.
pub fn index(n: usize, s: usize, slot: usize) -> usize {
    match slot {
        0 => 1 + s,
        1 => 1 + n + s,
        2 => 1 + 2 * n + 4 * s,
        3 => 1 + 2 * n + 4 * s + 1,
        4 => 1 + 2 * n + 4 * s + 2,
        _ => 1 + 2 * n + 4 * s + 3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rotating by one sector multiplies a frequency-m vector by e^{imθ}; mirroring
    /// conjugates it up to the phase e^{imθ}.
    #[test]
    fn vectors_are_rotation_and_mirror_symmetric() {
        for (n, m) in [(5, 1), (8, 2), (6, 0), (3, 2)] {
            let p = [0.7, 1.1, 1.3, 0.4, -0.2, 0.9];
            let [re, im] = symmetric(n, m, &p, 0.0);
            let theta = 2.0 * PI / n as f64;
            let (c, s) = ((m as f64 * theta).cos(), (m as f64 * theta).sin());
            for k in 1..re.len() {
                let r = Reach::rotate(k, n);
                let want = (c * re[k] - s * im[k], s * re[k] + c * im[k]);
                assert!((re[r] - want.0).abs() < 1e-12 && (im[r] - want.1).abs() < 1e-12);
            }
            // Mirror: (2,1) of sector 0 against (1,2) of sector 0.
            let (a, b) = (index(n, 0, 3), index(n, 0, 5));
            let want = (c * re[a] + s * im[a], s * re[a] - c * im[a]);
            assert!((re[b] - want.0).abs() < 1e-12 && (im[b] - want.1).abs() < 1e-12);
        }
    }
}
