//! Parsing `--scheme` and `--boundary` (DESIGN.md §7).

use anyhow::Result;
use limitsurf::scheme::Scheme;

/// The scheme named on the command line (`limitsurf::catalog`), with a progress line
/// while a scheme file is analysed and each analysed valence's λ and μ on stderr.
pub fn parse_scheme(text: &str) -> Result<Box<dyn Scheme>> {
    let Some(path) = text.strip_prefix("file:") else {
        return Ok(limitsurf::catalog::scheme(text)?);
    };
    let path = std::path::Path::new(path);
    crate::outputs::input(path);
    // Each listed valence is analysed; one without rotational symmetry takes a dense
    // eigen-analysis, cubic in the valence (seconds at valence 200).
    crate::progress::phase(format!(
        "loading {} and analysing each of its valences",
        path.display()
    ));
    let (scheme, reports) = limitsurf::catalog::scheme_with_reports(text)?;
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
    Ok(scheme)
}

/// The rules named on the command line (each `None` when not given).
pub fn parse_rules(
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
    fvar: Option<&str>,
) -> Result<limitsurf::mesh::FileRules> {
    Ok(limitsurf::catalog::rules(
        boundary,
        crease_method,
        triangles,
        fvar,
    )?)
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
