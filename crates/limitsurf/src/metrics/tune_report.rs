//! The JSON of `scheme tune --json`, row by row, for the command line and the Python
//! package's `tune`: the 1-ring family's tuned λ, the eigenvector-designed 2-ring
//! family's, and the 2-ring rules tuned at a fixed λ.

use crate::analysis::{RingTuned, Tuned};
use crate::design::TwoRingTuned;
use crate::{Error, Result};
use serde_json::{json, Value};

/// The objective every λ tuner reports.
const OBJECTIVE: &str = "cup max|K|/min|K| over the characteristic ring";

/// A number for JSON: null where it is not finite.
fn finite(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

/// `scheme tune --json` of the 1-ring family (`bounded`).
pub fn bounded_json(results: &[Tuned]) -> Value {
    let rows: Vec<Value> = results
        .iter()
        .map(|t| {
            json!({
                "valence": t.valence,
                "lambda": t.lambda,
                "cup_ratio": finite(t.cup_ratio),
                "cup_convex": t.cup_ratio.is_finite(),
                "saddle_ratios": [finite(t.saddle_ratios[0]), finite(t.saddle_ratios[1])],
                "regular": t.regular,
                "largest_convex_lambda": t.largest_convex_lambda,
            })
        })
        .collect();
    json!({ "scheme": "bounded", "objective": OBJECTIVE, "valences": rows })
}

/// `scheme tune --family bounded-2ring --json`.
pub fn two_ring_family_json(results: &[TwoRingTuned]) -> Value {
    let rows: Vec<Value> = results
        .iter()
        .map(|t| {
            json!({
                "valence": t.valence,
                "lambda": t.lambda,
                "cup_ratio": finite(t.cup_ratio),
                "largest_convex_lambda": t.largest_convex_lambda,
            })
        })
        .collect();
    json!({ "scheme": "bounded-2ring", "objective": OBJECTIVE, "valences": rows })
}

/// `scheme tune --two-ring --lambda X --json`.
pub fn ring_rules_json(results: &[RingTuned]) -> Value {
    let rows: Vec<Value> = results
        .iter()
        .map(|t| {
            json!({
                "valence": t.valence, "lambda": t.lambda, "params": t.params,
                "cup_ratio": finite(t.cup_ratio), "objective": finite(t.objective),
                "objective_one_ring": finite(t.objective_one_ring),
                "largest_other_eigenvalue": t.largest_other,
            })
        })
        .collect();
    json!({ "valences": rows })
}

/// Parse `3-16` or `3,5,8` (valence 4 is skipped: it is regular).
pub fn parse_valences(text: &str) -> Result<Vec<usize>> {
    let bad = || {
        Error::invalid(
            "--valences",
            format!(
                "'{text}' is not a valence range like 3-16 or a list like 3,5,8 (each 3 to 64)"
            ),
        )
    };
    let mut out = Vec::new();
    for part in text.split(',') {
        let (a, b) = match part.split_once('-') {
            Some((a, b)) => (a.trim().parse::<usize>(), b.trim().parse::<usize>()),
            None => (part.trim().parse::<usize>(), part.trim().parse::<usize>()),
        };
        let (a, b) = (a.map_err(|_| bad())?, b.map_err(|_| bad())?);
        if a < 3 || b > 64 || a > b {
            return Err(bad());
        }
        out.extend((a..=b).filter(|&n| n != 4));
    }
    Ok(out)
}
