//! Schemes and rules by name: the strings the command line (`--scheme`, `--boundary`,
//! `--crease-method`, `--triangles`; DESIGN.md §7) and the Python package accept, parsed
//! once here so that both give the same answers and the same messages.
//!
//! Scheme names: `catmull-clark` (alias `cc`), `bounded` (λ tuned per valence),
//! `bounded:lambda=X`, `bounded-2ring`, `bounded-2ring:lambda=X` (optionally
//! `,limit=catmull-clark` or `,limit=minimal-change`), and `file:PATH` (a scheme file,
//! analysed at each valence it lists).

use crate::analysis::{load_scheme, ValenceReport};
use crate::design::{BoundedTwoRing, LimitChoice};
use crate::mesh::{CreaseMethod, FileRules, FvarInterpolation, TriangleSubdivision};
use crate::scheme::{BoundaryInterpolation, Bounded, CatmullClark, Scheme};
use crate::{Error, Result};
use std::path::Path;

/// The scheme named `text`.
pub fn scheme(text: &str) -> Result<Box<dyn Scheme>> {
    scheme_with_reports(text).map(|(scheme, _)| scheme)
}

/// The scheme named `text`, and for a scheme file the analysis of each valence it lists
/// (empty for the built-in schemes).
pub fn scheme_with_reports(text: &str) -> Result<(Box<dyn Scheme>, Vec<ValenceReport>)> {
    let built_in = |s: Box<dyn Scheme>| Ok((s, Vec::new()));
    match text {
        "catmull-clark" | "cc" => built_in(Box::new(CatmullClark)),
        "bounded" => built_in(Box::new(Bounded::tuned())),
        "bounded-2ring" => built_in(Box::new(BoundedTwoRing::tuned())),
        t if t.starts_with("bounded-2ring:") => built_in(two_ring(&t["bounded-2ring:".len()..])?),
        t if t.starts_with("bounded:") => built_in(Box::new(Bounded::new(lambda(
            &t["bounded:".len()..],
            "bounded",
        )?)?)),
        t if t.starts_with("file:") => {
            let (scheme, reports) = load_scheme(Path::new(&t["file:".len()..]))?;
            Ok((Box::new(scheme), reports))
        }
        t => Err(Error::invalid(
            "--scheme",
            format!(
                "unknown scheme '{t}'; expected catmull-clark (alias cc), bounded, \
                 bounded:lambda=X, bounded-2ring, bounded-2ring:lambda=X (optionally \
                 ,limit=catmull-clark) or file:PATH"
            ),
        )),
    }
}

/// `bounded-2ring`'s parameters: `lambda=X`, `limit=catmull-clark`, or both separated
/// by a comma.
fn two_ring(params: &str) -> Result<Box<dyn Scheme>> {
    let bad = |why: String| Error::invalid("--scheme", why);
    let (mut lambda_value, mut limit) = (None, LimitChoice::default());
    for part in params.split(',') {
        if let Some(choice) = part.strip_prefix("limit=") {
            limit = match choice {
                "catmull-clark" => LimitChoice::CatmullClark,
                "minimal-change" => LimitChoice::MinimalChange,
                other => {
                    return Err(bad(format!(
                        "unknown bounded-2ring limit '{other}'; expected catmull-clark or \
                         minimal-change"
                    )))
                }
            };
        } else {
            lambda_value = Some(lambda(part, "bounded-2ring")?);
        }
    }
    let family = match lambda_value {
        Some(l) => BoundedTwoRing::new(l)?,
        None => BoundedTwoRing::tuned(),
    };
    Ok(Box::new(family.with_limit(limit)))
}

/// `lambda=X` (the only parameter of the bounded families).
fn lambda(params: &str, family: &str) -> Result<f64> {
    let bad = |why: String| Error::invalid("--scheme", why);
    let Some(value) = params.strip_prefix("lambda=") else {
        return Err(bad(format!(
            "unknown {family} parameter '{params}'; expected {family}:lambda=X"
        )));
    };
    value
        .parse()
        .map_err(|_| bad(format!("lambda '{value}' is not a number")))
}

/// The boundary rule named `text`: `none`, `edge-only` or `edge-and-corner`.
pub fn boundary(text: &str) -> Result<BoundaryInterpolation> {
    BoundaryInterpolation::parse(text).ok_or_else(|| {
        Error::invalid(
            "--boundary",
            format!("unknown boundary rule '{text}'; expected none, edge-only or edge-and-corner"),
        )
    })
}

/// The rules named (each `None` when not given): boundary, crease method (`uniform` or
/// `chaikin`) and triangle rule (`catmull-clark` or `smooth`).
pub fn rules(
    boundary_rule: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
    fvar: Option<&str>,
) -> Result<FileRules> {
    let bad = |flag: &str, text: &str, expected: &str| {
        Error::invalid(flag, format!("unknown value '{text}'; expected {expected}"))
    };
    Ok(FileRules {
        boundary: boundary_rule.map(boundary).transpose()?,
        crease_method: crease_method
            .map(|t| {
                CreaseMethod::parse(t)
                    .ok_or_else(|| bad("--crease-method", t, "uniform or chaikin"))
            })
            .transpose()?,
        triangles: triangles
            .map(|t| {
                TriangleSubdivision::parse(t)
                    .ok_or_else(|| bad("--triangles", t, "catmull-clark or smooth"))
            })
            .transpose()?,
        fvar: fvar
            .map(|t| {
                FvarInterpolation::parse(t).ok_or_else(|| {
                    bad(
                        "--fvar",
                        t,
                        "none, corners-only, corners-plus1, corners-plus2, boundaries or all",
                    )
                })
            })
            .transpose()?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_names_say_what_is_expected() {
        for name in [
            "catmull-clark",
            "bounded:lambda=0.9",
            "bounded-2ring:lambda=0.8",
        ] {
            assert_eq!(scheme(name).unwrap().name(), name);
        }
        assert_eq!(scheme("cc").unwrap().name(), "catmull-clark");
        let e = scheme("loop").unwrap_err().to_string();
        assert!(
            e.contains("unknown scheme 'loop'") && e.contains("file:PATH"),
            "{e}"
        );
        let e = scheme("bounded:lambda=x").unwrap_err().to_string();
        assert!(e.contains("lambda 'x' is not a number"), "{e}");
        assert!(scheme("bounded:lambda=1.5").is_err());
        assert_eq!(
            boundary("edge-only").unwrap(),
            BoundaryInterpolation::EdgeOnly
        );
        assert!(boundary("sideways")
            .unwrap_err()
            .to_string()
            .contains("expected none"));
        let r = rules(Some("none"), Some("chaikin"), None, Some("corners-plus2")).unwrap();
        assert_eq!(r.boundary, Some(BoundaryInterpolation::None));
        assert_eq!(r.fvar, Some(FvarInterpolation::CornersPlus2));
        assert!(rules(None, Some("fast"), None, None).is_err());
        assert!(rules(None, None, None, Some("linear"))
            .unwrap_err()
            .to_string()
            .contains("corners-only"));
    }
}
