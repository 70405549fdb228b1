//! The frame the rasterizer works in: the scene moved to its bounding box's centre and
//! scaled by a power of two to a half-extent in [1, 2).
//!
//! The camera, its clipping planes and the rasterizer's tolerances are absolute numbers
//! chosen for scenes of about unit size; a cage at 1e200 overflows the bounding
//! sphere's squared extent and one at 1e-20 falls below its 1e-12 floor, and either
//! gave an empty or a wrong picture. In this frame every scale draws the same picture.
//! Scaling by a power of two is exact, so only the centring rounds (relatively, as any
//! subtraction); normals are directions and do not change.

use crate::camera::View;

/// The map p ↦ (p − centre) · factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Normalise {
    centre: [f64; 3],
    factor: f64,
}

impl Normalise {
    /// The frame of `positions` (the identity for an empty or single-point scene).
    pub fn of(positions: &[[f64; 3]]) -> Self {
        let (lo, hi) = crate::scene::bounding_box(positions);
        if positions.is_empty() {
            return Normalise {
                centre: [0.0; 3],
                factor: 1.0,
            };
        }
        // Halves first: lo + hi and hi − lo overflow near f64::MAX.
        let centre: [f64; 3] = std::array::from_fn(|k| 0.5 * lo[k] + 0.5 * hi[k]);
        let half = (0..3)
            .map(|k| 0.5 * hi[k] - 0.5 * lo[k])
            .fold(0.0, f64::max);
        let factor = if half > 0.0 && half.is_finite() {
            // 2^−e with 2^e ≤ half < 2^(e+1), in two steps so that 2^±1074 stays finite.
            let e = half.log2().floor().clamp(-1074.0, 1023.0) as i32;
            let first = (-e).clamp(-1000, 1000);
            (2f64.powi(first), 2f64.powi(-e - first))
        } else {
            (1.0, 1.0)
        };
        Normalise {
            centre,
            factor: factor.0 * factor.1,
        }
        .finite_or_identity(factor)
    }

    /// Where the product of the two steps overflows or vanishes (extents near the ends
    /// of the subnormal range), keep the first step only.
    fn finite_or_identity(self, steps: (f64, f64)) -> Self {
        if self.factor.is_finite() && self.factor > 0.0 {
            self
        } else {
            Normalise {
                factor: steps.0,
                ..self
            }
        }
    }

    /// A point in the frame.
    pub fn point(&self, p: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|k| (p[k] - self.centre[k]) * self.factor)
    }

    /// A view in the frame (a close-up's target and radius move with the scene).
    pub fn view(&self, view: View) -> View {
        match view {
            View::CloseUp {
                target,
                direction,
                radius,
            } => View::CloseUp {
                target: self.point(target),
                direction,
                radius: radius * self.factor,
            },
            other => other,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_scale_lands_in_the_unit_frame() {
        for s in [1e-300, 1e-100, 1e-20, 1.0, 3.0, 1e20, 1e200, 1e307] {
            let pts = [[s, 2.0 * s, -s], [-s, 0.0, 3.0 * s]];
            let n = Normalise::of(&pts);
            let q = pts.map(|p| n.point(p));
            let half = (0..3)
                .map(|k| 0.5 * (q[0][k] - q[1][k]).abs())
                .fold(0.0, f64::max);
            assert!((1.0..2.0).contains(&half), "scale {s}: half extent {half}");
            assert!(q.iter().flatten().all(|x| x.is_finite()));
        }
        assert_eq!(Normalise::of(&[]).point([1.0, 2.0, 3.0]), [1.0, 2.0, 3.0]);
    }
}
