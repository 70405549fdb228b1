//! Parsing `--scheme` and `--boundary` (DESIGN.md §7).

use anyhow::{bail, Result};
use limitsurf::design::BoundedTwoRing;
use limitsurf::scheme::{BoundaryInterpolation, Bounded, CatmullClark, Scheme};

/// The scheme named on the command line.
pub fn parse_scheme(text: &str) -> Result<Box<dyn Scheme>> {
    match text {
        "catmull-clark" | "cc" => Ok(Box::new(CatmullClark)),
        "bounded" => Ok(Box::new(Bounded::tuned())),
        "bounded-2ring" => Ok(Box::new(BoundedTwoRing::tuned())),
        t if t.starts_with("bounded-2ring:") => parse_two_ring(&t["bounded-2ring:".len()..]),
        t if t.starts_with("bounded:") => Ok(Box::new(Bounded::new(parse_lambda(
            &t["bounded:".len()..],
            "bounded",
        )?)?)),
        t if t.starts_with("file:") => {
            let path = std::path::Path::new(&t["file:".len()..]);
            crate::outputs::input(path);
            // Each listed valence is analysed; one without rotational symmetry takes a
            // dense eigen-analysis, cubic in the valence (seconds at valence 200).
            crate::progress::phase(format!(
                "loading {} and analysing each of its valences",
                path.display()
            ));
            let (scheme, reports) = limitsurf::analysis::load_scheme(path)?;
            crate::progress::finish();
            for r in &reports {
                eprintln!(
                    "limitsurf: {}: valence {}: lambda {:.9}, mu {:.9}",
                    scheme.name(),
                    r.valence,
                    r.lambda,
                    r.mu
                );
            }
            Ok(Box::new(scheme))
        }
        t => bail!(limitsurf::Error::invalid(
            "--scheme",
            format!(
                "unknown scheme '{t}'; expected catmull-clark (alias cc), bounded, \
                 bounded:lambda=X, bounded-2ring, bounded-2ring:lambda=X (optionally \
                 ,limit=catmull-clark) or file:PATH"
            )
        )),
    }
}

/// `bounded-2ring`'s parameters: `lambda=X`, `limit=catmull-clark`, or both separated
/// by a comma.
fn parse_two_ring(params: &str) -> Result<Box<dyn Scheme>> {
    use limitsurf::design::LimitChoice;
    let bad = |why: String| limitsurf::Error::invalid("--scheme", why);
    let (mut lambda, mut limit) = (None, LimitChoice::default());
    for part in params.split(',') {
        if let Some(choice) = part.strip_prefix("limit=") {
            limit = match choice {
                "catmull-clark" => LimitChoice::CatmullClark,
                "minimal-change" => LimitChoice::MinimalChange,
                other => {
                    return Err(bad(format!(
                        "unknown bounded-2ring limit '{other}'; expected catmull-clark or \
                         minimal-change"
                    ))
                    .into())
                }
            };
        } else {
            lambda = Some(parse_lambda(part, "bounded-2ring")?);
        }
    }
    let family = match lambda {
        Some(l) => BoundedTwoRing::new(l)?,
        None => BoundedTwoRing::tuned(),
    };
    Ok(Box::new(family.with_limit(limit)))
}

/// `lambda=X` (the only parameter of the bounded families).
fn parse_lambda(params: &str, family: &str) -> Result<f64> {
    let bad = |why: String| limitsurf::Error::invalid("--scheme", why);
    let Some(value) = params.strip_prefix("lambda=") else {
        return Err(bad(format!(
            "unknown {family} parameter '{params}'; expected {family}:lambda=X"
        ))
        .into());
    };
    Ok(value
        .parse()
        .map_err(|_| bad(format!("lambda '{value}' is not a number")))?)
}

/// The boundary rule named on the command line.
pub fn parse_boundary(text: &str) -> Result<BoundaryInterpolation> {
    BoundaryInterpolation::parse(text).ok_or_else(|| {
        limitsurf::Error::invalid(
            "--boundary",
            format!("unknown boundary rule '{text}'; expected none, edge-only or edge-and-corner"),
        )
        .into()
    })
}

/// The rules named on the command line (each `None` when not given).
pub fn parse_rules(
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
) -> Result<limitsurf::mesh::FileRules> {
    use limitsurf::mesh::{CreaseMethod, TriangleSubdivision};
    let bad = |flag: &str, text: &str, expected: &str| -> anyhow::Error {
        limitsurf::Error::invalid(flag, format!("unknown value '{text}'; expected {expected}"))
            .into()
    };
    Ok(limitsurf::mesh::FileRules {
        boundary: boundary.map(parse_boundary).transpose()?,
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
    })
}

/// Warn on standard error where `scheme`'s limit surface ripples, folds or is not smooth
/// at a valence that `topology` has (`limitsurf::analysis::shape_warnings`).
pub fn warn_about_shape(scheme: &dyn Scheme, topology: &limitsurf::mesh::Topology) {
    let valences = limitsurf::analysis::extraordinary_valences(topology);
    for w in limitsurf::analysis::shape_warnings(scheme, valences) {
        let name = scheme.name();
        eprintln!(
            "limitsurf: warning: {name}: {w} (limitsurf scheme analyze --valence {} --scheme {name})",
            w.valence()
        );
    }
}
