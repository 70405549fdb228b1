//! Parsing `--scheme` and `--boundary` (DESIGN.md §7).

use anyhow::{bail, Result};
use limitsurf::scheme::{BoundaryInterpolation, CatmullClark, Scheme};

/// The scheme named on the command line.
pub fn parse_scheme(text: &str) -> Result<Box<dyn Scheme>> {
    match text {
        "catmull-clark" | "cc" => Ok(Box::new(CatmullClark)),
        t if t == "bounded" || t.starts_with("bounded:") || t.starts_with("file:") => {
            Err(limitsurf::Error::Unsupported(format!(
                "scheme '{t}' is not available in this version; available: catmull-clark (cc)"
            ))
            .into())
        }
        t => bail!(limitsurf::Error::invalid(
            "--scheme",
            format!(
                "unknown scheme '{t}'; expected catmull-clark (alias cc), bounded, \
                 bounded:lambda=X or file:PATH"
            )
        )),
    }
}

/// The boundary rule named on the command line.
pub fn parse_boundary(text: &str) -> Result<BoundaryInterpolation> {
    BoundaryInterpolation::parse(text).ok_or_else(|| {
        limitsurf::Error::invalid(
            "--boundary",
            format!("unknown boundary rule '{text}'; expected edge-only or edge-and-corner"),
        )
        .into()
    })
}
