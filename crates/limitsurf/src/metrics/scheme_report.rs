//! Everything `scheme analyze` reports about a scheme at one valence, computed once for
//! the command line's text and JSON and for the Python package's `Scheme.analyze`:
//! the local subdivision matrix's spectrum and eigen stencils, the characteristic map
//! and the curvature of its cup and saddles, and the curvature of real quadratic data
//! ring by ring.

use super::{data_curvature_table, DataCurvature, RingCurvature};
use crate::analysis::{analyze, characteristic, Analysis, Characteristic, RingSampler, SAMPLES};
use crate::mesh::TopologyOptions;
use crate::scheme::{Reach, Scheme};
use crate::{Error, Result};
use serde_json::{json, Value};

/// The rings of real data the report measures.
pub const DATA_RINGS: std::ops::RangeInclusive<u32> = 3..=20;

/// What `scheme analyze` reports.
#[derive(Debug, Clone)]
pub struct SchemeReport {
    pub scheme: String,
    pub analysis: std::sync::Arc<Analysis>,
    pub characteristic: Characteristic,
    pub data: Vec<DataCurvature>,
}

/// The report of `scheme` at `valence`; `reach` `None` takes the 1-ring matrix unless
/// the scheme's rules read the 2-ring.
pub fn scheme_report(
    scheme: &dyn Scheme,
    valence: usize,
    reach: Option<Reach>,
) -> Result<SchemeReport> {
    let max = TopologyOptions::DEFAULT_MAX_VALENCE;
    if !(3..=max).contains(&valence) {
        return Err(Error::invalid(
            "--valence",
            format!("valence {valence} is out of range; analysis covers 3 to {max}"),
        ));
    }
    let analysis = match reach {
        Some(r) => analyze(scheme, valence, r)?,
        None => match analyze(scheme, valence, Reach::OneRing) {
            Err(Error::Unsupported(_)) => analyze(scheme, valence, Reach::TwoRing)?,
            other => other?,
        },
    };
    // The 2-ring analysis and the ring sampler are shared (and cached): built once
    // here, then the characteristic map and the real-data rows run side by side. A
    // failure here is reported by the characteristic map, which asks for both again.
    let _ = RingSampler::of(scheme, valence);
    let (c, data) = rayon::join(
        || characteristic(scheme, valence),
        || data_curvature_table(scheme, valence, DATA_RINGS),
    );
    Ok(SchemeReport {
        scheme: scheme.name(),
        analysis,
        characteristic: c?,
        data: data?,
    })
}

/// `positive`, `negative` or `changes` over every ring.
pub fn data_sign(rings: &[RingCurvature]) -> &'static str {
    if rings.iter().all(|r| r.k_min > 0.0) {
        "positive"
    } else if rings.iter().all(|r| r.k_max < 0.0) {
        "negative"
    } else {
        "changes"
    }
}

impl SchemeReport {
    /// The report as `scheme analyze --json` prints it.
    pub fn to_json(&self) -> Value {
        let (a, c) = (&self.analysis, &self.characteristic);
        let n = a.valence;
        json!({
            "scheme": self.scheme,
            "valence": n,
            "reach": if a.reach == Reach::OneRing { "one-ring" } else { "two-ring" },
            "eigenvalues": a.spectrum.values,
            "lambda": a.lambda,
            "mu": a.mu,
            "mu_over_lambda_squared": a.mu / (a.lambda * a.lambda),
            "limit_stencil": stencil_json(&a.stencils.limit, n),
            "tangent_stencils": [
                stencil_json(&a.stencils.tangents[0], n),
                stencil_json(&a.stencils.tangents[1], n),
            ],
            "characteristic_map": {
                "regular": c.regular,
                "injective": c.injective,
                "winding": c.winding,
                "jacobian_range": c.jacobian_range,
                "ring_shape": c.ring_shape,
                "samples_per_patch_side": SAMPLES,
            },
            "curvature": { "cup": c.cup, "saddles": c.saddles },
            "data_curvature": self.data.iter().map(|d| json!({
                "layout": d.layout,
                "data": d.data.name(),
                "rings": d.rings,
                "sign": data_sign(&d.rings),
            })).collect::<Vec<_>>(),
        })
    }
}

/// A stencil split into the EV's own weight, edge and face neighbours (and the outer
/// 2-ring points, four per sector, for the 2-ring).
fn stencil_json(w: &[f64], n: usize) -> Value {
    let mut out = json!({
        "center": w[0],
        "edge": &w[1..=n],
        "face": &w[n + 1..2 * n + 1],
    });
    if w.len() > 2 * n + 1 {
        out["outer"] = json!(&w[2 * n + 1..]);
    }
    out
}
