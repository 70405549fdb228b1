//! The shape a scheme gives real data near an EV: a fan carrying a quadratic, its exact
//! limit's Gaussian curvature ring by ring.
//!
//! The mesh is [`crate::shapes::fan`]`(n, 3)` (the regular star of sectors around a
//! valence-n EV) or its polar twin [`crate::shapes::figure_one`]`(n, 3)`, with z
//! replaced by the quadratic at every control point. Ring k is the
//! characteristic annulus scaled by 2⁻ᵏ: the samples of
//! [`crate::analysis::ring_points`] (12 · SAMPLES² per sector), moved to
//! (u, v)·2⁻ᵏ of their face. K comes from [`crate::eval::LimitSample::curvatures`]
//! (exact evaluation, any depth). Above [`MAX_SECTORS`] sectors, evenly spaced sectors
//! are sampled. For a bounded-curvature scheme max |K| per ring
//! settles to a finite value; for Catmull-Clark above valence 4 it grows with k.

use crate::eval::{EvalOptions, Evaluator};
use crate::scheme::Scheme;
use crate::{Error, Result};
use serde::Serialize;

/// Most sectors sampled; at higher valences every ⌈n / 16⌉-th sector is (the cost stays
/// bounded, and neighbouring sectors of a high-valence fan differ little).
pub const MAX_SECTORS: usize = 16;

/// Quadratic data z = a x² + b y².
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quadratic {
    /// Coefficient of x².
    pub a: f64,
    /// Coefficient of y².
    pub b: f64,
}

impl Quadratic {
    /// The data sets the tests and `scheme analyze` use: x² + y², x² + ½y², x² − y².
    pub const STANDARD: [Quadratic; 3] = [
        Quadratic { a: 1.0, b: 1.0 },
        Quadratic { a: 1.0, b: 0.5 },
        Quadratic { a: 1.0, b: -1.0 },
    ];

    /// A readable name: `x² + ½y²` as `x^2+0.5y^2`.
    pub fn name(&self) -> String {
        format!("{}x^2{:+}y^2", self.a, self.b)
    }
}

/// Gaussian curvature over one ring.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RingCurvature {
    /// Ring (level) k.
    pub ring: u32,
    /// Smallest K.
    pub k_min: f64,
    /// Largest K.
    pub k_max: f64,
}

/// The layout of the fan's control points in the plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FanLayout {
    /// [`crate::shapes::fan`]: each sector a regular grid between two spokes (a star).
    Star,
    /// [`crate::shapes::figure_one`]: ring r at radius r/3, its points evenly spaced in
    /// angle (TR-689's Figure-1 layout).
    Polar,
}

/// K over rings `rings` of the fan carrying `data`, for `scheme` at valence `n`.
pub fn data_curvature(
    scheme: &dyn Scheme,
    n: usize,
    layout: FanLayout,
    data: Quadratic,
    rings: std::ops::RangeInclusive<u32>,
) -> Result<Vec<RingCurvature>> {
    let size = crate::analysis::RING_FAN_SIZE;
    let mut mesh = match layout {
        FanLayout::Star => crate::shapes::fan(n, size),
        FanLayout::Polar => crate::shapes::figure_one(n, size),
    };
    for p in mesh.positions.chunks_mut(3) {
        p[2] = data.a * p[0] * p[0] + data.b * p[1] * p[1];
    }
    let eval = Evaluator::new(&mesh, scheme, &EvalOptions::default())?;
    // Only the sample positions of the ring are needed (the same for every scheme).
    let stride = n.div_ceil(MAX_SECTORS);
    let base: Vec<_> = crate::analysis::ring_points(n)?
        .into_iter()
        .filter(|s| s.sector % stride == 0)
        .collect();
    let mut out = Vec::new();
    for k in rings {
        let scale = 0.5f64.powi(k as i32);
        let points: Vec<(usize, f64, f64)> = base
            .iter()
            .map(|s| (s.face, s.u * scale, s.v * scale))
            .collect();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for sample in eval.evaluate_many(&points) {
            let (kg, _) = sample?.curvatures();
            if !kg.is_finite() {
                return Err(Error::Internal(format!(
                    "curvature not finite in ring {k} of the valence-{n} fan"
                )));
            }
            lo = lo.min(kg);
            hi = hi.max(kg);
        }
        out.push(RingCurvature {
            ring: k,
            k_min: lo,
            k_max: hi,
        });
    }
    Ok(out)
}
