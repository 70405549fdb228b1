//! Reading, checking and writing scheme files ([`crate::scheme::custom`]).
//!
//! Loading parses the file (TOML or JSON, by extension), checks its stencils, analyses
//! each listed valence (the spectrum is reported; limit and tangent masks come from
//! the left eigenvectors), and refuses a valence whose dominant eigenvalue is not 1.
//! Exporting writes any scheme's rules at the given valences as a file, by reading the
//! rows of its local subdivision matrix; loading that file reproduces the scheme.

use super::{analyze_uncached, local_matrix, Eigenvalue};
use crate::scheme::{
    CustomScheme, LimitMask, LimitMasks, NeighbourhoodLimit, Reach, Scheme, SchemeFile,
    ValenceRules,
};
use crate::{Error, Result};
use std::path::Path;

/// What the analysis found for one valence of a loaded file.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ValenceReport {
    /// Valence.
    pub valence: usize,
    /// Subdominant eigenvalue.
    pub lambda: f64,
    /// Largest eigenvalue after the λ pair.
    pub mu: f64,
    /// The eight largest eigenvalues.
    pub leading: Vec<Eigenvalue>,
}

/// The text formats of scheme files.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileFormat {
    /// TOML (`.toml`).
    Toml,
    /// JSON (`.json`).
    Json,
}

impl FileFormat {
    /// The format of `path`, by extension.
    pub fn of(path: &Path) -> Result<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("toml") => Ok(FileFormat::Toml),
            Some("json") => Ok(FileFormat::Json),
            _ => Err(Error::Unsupported(format!(
                "{}: scheme files are .toml or .json",
                path.display()
            ))),
        }
    }
}

/// Parse a scheme file's text.
pub fn parse_scheme_file(text: &str, format: FileFormat) -> Result<SchemeFile> {
    match format {
        FileFormat::Json => serde_json::from_str(text)
            .map_err(|e| Error::invalid(format!("line {}", e.line()), format!("{e}"))),
        FileFormat::Toml => toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
                .unwrap_or(0);
            Error::invalid(format!("line {line}"), e.message().to_string())
        }),
    }
}

/// Read, check and analyse a scheme file.
pub fn load_scheme(path: &Path) -> Result<(CustomScheme, Vec<ValenceReport>)> {
    let format = FileFormat::of(path)?;
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: name.clone(),
        source,
    })?;
    scheme_from_text(&text, format, &name)
}

/// Parse, check and analyse a scheme file's text, as [`load_scheme`] does with a file's
/// content; `name` (a file name) goes into error messages.
pub fn scheme_from_text(
    text: &str,
    format: FileFormat,
    name: &str,
) -> Result<(CustomScheme, Vec<ValenceReport>)> {
    let file = parse_scheme_file(text, format).map_err(|e| e.in_file(name))?;
    let mut scheme = CustomScheme::from_file(&file).map_err(|e| e.in_file(name))?;
    let reach = scheme.reach();
    let mut reports = Vec::new();
    for n in scheme.valences() {
        let a = analyze_uncached(&scheme, n, reach).map_err(|e| match e {
            Error::Unsupported(m) => Error::invalid(format!("{name}:valence {n}"), m),
            other => other,
        })?;
        let s = &a.stencils;
        match reach {
            Reach::OneRing => scheme.set_limit(n, one_ring_masks(&s.limit, &s.tangents, n), None),
            Reach::TwoRing => {
                let limit = NeighbourhoodLimit {
                    position: s.limit.clone(),
                    tangents: s.tangents.clone(),
                };
                let masks = crate::scheme::CatmullClark
                    .limit_masks(&crate::scheme::VertexConfig::interior(n))?;
                scheme.set_limit(n, masks, Some(limit));
            }
        }
        reports.push(ValenceReport {
            valence: n,
            lambda: a.lambda,
            mu: a.mu,
            leading: a.spectrum.values.iter().take(8).copied().collect(),
        });
    }
    Ok((scheme, reports))
}

fn one_ring_masks(limit: &[f64], tangents: &[Vec<f64>; 2], n: usize) -> LimitMasks {
    let split = |w: &[f64]| LimitMask::from_flat(w, n);
    LimitMasks {
        position: split(limit),
        tangents: [split(&tangents[0]), split(&tangents[1])],
    }
}

/// The rules of `scheme` at `valences`, as a scheme file of the given reach.
pub fn export_scheme(
    scheme: &dyn Scheme,
    name: &str,
    valences: &[usize],
    reach: Reach,
) -> Result<SchemeFile> {
    let mut out = SchemeFile {
        name: name.to_string(),
        reach: if reach == Reach::OneRing {
            "one-ring"
        } else {
            "two-ring"
        }
        .to_string(),
        valence: Vec::new(),
    };
    for &n in valences.iter().filter(|&&n| n != 4) {
        let m = local_matrix(scheme, n, reach)?;
        let row = |i: usize| m.dense_row(i);
        let outer = |k: usize| {
            (0..n)
                .map(|i| row(1 + 2 * n + 4 * i + k))
                .collect::<Vec<_>>()
        };
        // Write the groups the scheme replaces (all of them for a scheme that replaces
        // none, like Catmull-Clark): a group written out claims its new points, and
        // EVs whose claims collide keep the standard rules (see refine/override_rules.rs).
        let own = scheme.neighbourhood_rules(n)?;
        let has = |group: fn(&crate::scheme::NeighbourhoodRules) -> bool| {
            own.as_ref().is_none_or(|r| group(r))
        };
        let mut v = ValenceRules {
            n,
            symmetric: true,
            vertex: has(|r| r.vertex.is_some()).then(|| row(0)),
            spoke_edges: has(|r| r.spoke_edges.is_some()).then(|| (1..=n).map(row).collect()),
            faces: has(|r| r.faces.is_some()).then(|| (n + 1..=2 * n).map(row).collect()),
            ring_vertices: None,
            ring_edges: None,
        };
        let two_ring_groups = has(|r| r.ring_vertices.is_some() || r.ring_edges.is_some());
        if reach == Reach::TwoRing && two_ring_groups {
            // New 2-ring: r_{i,0} is e_i's vertex point, r_{i,2} f_i's, r_{i,1} and
            // r_{i,3} the points of the edges e_i f_i and f_i e_{i+1}.
            let mut ring_vertices = outer(0);
            ring_vertices.extend(outer(2));
            let (a, b) = (outer(1), outer(3));
            v.ring_vertices = Some(ring_vertices);
            v.ring_edges = Some(a.into_iter().zip(b).flat_map(|(x, y)| [x, y]).collect());
        }
        // Declare symmetry only where it holds (checked as on load).
        let probe = SchemeFile {
            name: String::new(),
            reach: out.reach.clone(),
            valence: vec![v.clone()],
        };
        v.symmetric = CustomScheme::from_file(&probe).is_ok();
        out.valence.push(v);
    }
    Ok(out)
}

/// What every TOML scheme file starts with: the orderings, so that the file explains
/// itself.
const TOML_HEADER: &str = "\
# limitsurf scheme file (format: crates/limitsurf/src/scheme/custom.rs).
# Weights are over the old neighbourhood of the EV: v, e_0..e_{n-1} (far ends of its
# edges, counter-clockwise), f_0..f_{n-1} (far corners of its quads, f_i between e_i and
# e_{i+1}); two-ring files then list r_{i,0..3} per sector i.
";

/// Write a scheme file (TOML or JSON, by extension).
pub fn write_scheme_file(file: &SchemeFile, path: &Path) -> Result<()> {
    let text = match FileFormat::of(path)? {
        FileFormat::Json => serde_json::to_string_pretty(file)
            .map_err(|e| Error::Internal(format!("JSON encoding failed: {e}")))?,
        FileFormat::Toml => {
            let body = toml::to_string(file)
                .map_err(|e| Error::Internal(format!("TOML encoding failed: {e}")))?;
            format!("{TOML_HEADER}{body}")
        }
    };
    std::fs::write(path, text).map_err(|source| Error::Io {
        path: path.display().to_string(),
        source,
    })
}
