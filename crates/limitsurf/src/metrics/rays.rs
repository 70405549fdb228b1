//! Curvature along rays from an extraordinary vertex, from exact evaluation: the
//! behaviour that tuning is about (bounded, convex, or rippling near the EV).
//!
//! Exact: every sample is [`Evaluator::evaluate`] at its parameters, and K and H come
//! from its first and second derivatives ([`crate::eval::LimitSample::curvatures`]).

use crate::eval::Evaluator;
use crate::mesh::Topology;
use crate::{Error, Result};

/// Which way a ray leaves the EV inside a quad face at it, in the face's frame at the
/// EV corner: along the first edge, along the diagonal, or half way between.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RayDirection {
    /// Along the spoke (the face's edge from the EV).
    Spoke,
    /// Between the spoke and the diagonal (parameters (t, t/2)).
    Between,
    /// Along the face's diagonal (parameters (t, t)).
    Diagonal,
}

impl RayDirection {
    pub const ALL: [RayDirection; 3] = [
        RayDirection::Spoke,
        RayDirection::Between,
        RayDirection::Diagonal,
    ];

    pub fn name(self) -> &'static str {
        match self {
            RayDirection::Spoke => "spoke",
            RayDirection::Between => "between",
            RayDirection::Diagonal => "diagonal",
        }
    }

    /// The frame offsets (along the first edge, along the second) at parameter t.
    fn offsets(self, t: f64) -> (f64, f64) {
        match self {
            RayDirection::Spoke => (t, 0.0),
            RayDirection::Between => (t, 0.5 * t),
            RayDirection::Diagonal => (t, t),
        }
    }
}

/// One sample of a ray: distance from the EV's limit point, K, H.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RaySample {
    pub distance: f64,
    pub gaussian: f64,
    pub mean: f64,
}

/// K and H along a ray from vertex `v` through quad face `face` (which must hold it),
/// at `samples` parameters t = 2^(−levels · (1 − i/(samples − 1))) … 1/2 of the face's
/// frame: geometric in t, so that every level down to `levels` gets the same number
/// of samples.
pub fn curvature_along_ray(
    surface: &Evaluator,
    topology: &Topology,
    v: usize,
    face: usize,
    direction: RayDirection,
    levels: u32,
    samples: usize,
) -> Result<Vec<RaySample>> {
    let corners = topology.face(face);
    let corner = corners
        .iter()
        .position(|&x| x as usize == v)
        .filter(|_| corners.len() == 4)
        .ok_or_else(|| Error::invalid("ray", format!("face {face} is not a quad at vertex {v}")))?;
    // (u, v) of the EV corner and the directions of the corner's two edges.
    let (origin, e1, e2) = match corner {
        0 => ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0)),
        1 => ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)),
        2 => ((1.0, 1.0), (-1.0, 0.0), (0.0, -1.0)),
        _ => ((0.0, 1.0), (0.0, -1.0), (1.0, 0.0)),
    };
    let at = surface.evaluate(face, origin.0, origin.1)?.position;
    let samples = samples.max(2);
    let mut out = Vec::with_capacity(samples);
    for i in 0..samples {
        let exponent = -(levels.max(1) as f64) * (1.0 - i as f64 / (samples - 1) as f64) - 1.0;
        let (a, b) = direction.offsets(exponent.exp2());
        let u = origin.0 + a * e1.0 + b * e2.0;
        let w = origin.1 + a * e1.1 + b * e2.1;
        let s = surface.evaluate(face, u, w)?;
        let (k, h) = s.curvatures();
        let d: f64 = (0..3).map(|c| (s.position[c] - at[c]).powi(2)).sum();
        out.push(RaySample {
            distance: d.sqrt(),
            gaussian: k,
            mean: h,
        });
    }
    Ok(out)
}
