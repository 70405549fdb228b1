//! The λ the tuned families accept: one check, called by every constructor
//! ([`super::Bounded::new`], `design::BoundedTwoRing::new`), so that every command, the
//! tuners and the library refuse the same values with the same message.
//!
//! The upper end, [`MAX_LAMBDA`] = 0.95, is where the analysis stays meaningful and every
//! polygonization still works:
//! - the limit masks grow like 1/(1 − λ), so towards 1 the limit surface leaves the cage
//!   and its eigenvectors lose their conditioning;
//! - the characteristic map of low valences already folds below 0.95 (valence 3 of the
//!   1-ring family from λ ≈ 0.93: `limitsurf scheme analyze --valence 3 --scheme
//!   bounded:lambda=0.93`), which `scheme analyze` reports and the characteristic-map
//!   polygonizations refuse;
//! - those polygonizations place a ring at radius ρ log(1/ρ)/log(1/λ) levels below its
//!   face: at 0.95 and ring density 1 that is 58 levels, 111 at density 16, which the
//!   2⁻¹²⁰ parameter grid of `tessellate` holds (density 16 up to level 5).
//!
//! The tuners search up to the same end ([`crate::analysis::TUNE_RANGE`],
//! `design::GRID`).

use crate::{Error, Result};

/// The largest λ the tuned families accept.
pub const MAX_LAMBDA: f64 = 0.95;

/// Check `lambda` for `family`, whose smallest λ is `min` (exclusive) for the reason
/// `why_min`.
pub fn check_lambda(family: &str, lambda: f64, min: f64, why_min: &str) -> Result<()> {
    if lambda.is_finite() && lambda > min && lambda <= MAX_LAMBDA {
        return Ok(());
    }
    Err(Error::invalid(
        family,
        format!(
            "lambda = {lambda} is out of range: {family} takes λ in ({min:.4}, {MAX_LAMBDA}] — \
             {why_min}; at most {MAX_LAMBDA}, beyond which the limit masks grow like \
             1/(1 − λ) and the characteristic map folds"
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_ends_and_non_finite_values_are_refused() {
        assert!(check_lambda("bounded", 0.95, 0.5, "why").is_ok());
        assert!(check_lambda("bounded", 0.6, 0.5, "why").is_ok());
        for bad in [
            0.5,
            0.9500001,
            0.9999999,
            1.0,
            f64::NAN,
            f64::INFINITY,
            -0.7,
        ] {
            let e = check_lambda("bounded", bad, 0.5, "why")
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("out of range") && e.contains("(0.5000, 0.95]"),
                "{e}"
            );
        }
    }
}
