//! Shapes by name: the names `limitsurf shape` and the Python package's `shape()` accept.

use super::{asset_suite, creased_torus, fan, pole, tagged_suite};
use crate::mesh::PolyMesh;
use crate::{Error, Result};

/// Largest valence of a parametric shape.
const MAX_SHAPE_VALENCE: usize = 1024;
/// Most rings per sector of a parametric shape.
const MAX_SHAPE_RINGS: usize = 16;
/// Most quads around either circle of a creased torus.
const MAX_TORUS_SIDE: usize = 4096;

/// Every fixed shape, by name: the asset suite and the tagged suite.
pub fn named_shapes() -> Vec<(String, PolyMesh)> {
    let mut suite = asset_suite();
    suite.extend(tagged_suite());
    suite
}

/// The shape called `name`: one of [`named_shapes`], or `pole-NxM`, `fan-NxM` (valence
/// N, M rings) or `creased-torus-NxM`.
pub fn shape(name: &str) -> Result<PolyMesh> {
    let suite = named_shapes();
    if let Some((_, mesh)) = suite.iter().find(|(n, _)| n == name) {
        return Ok(mesh.clone());
    }
    if let Some(mesh) = parametric(name)? {
        return Ok(mesh);
    }
    let names: Vec<&str> = suite.iter().map(|(n, _)| n.as_str()).collect();
    Err(Error::invalid(
        "shape",
        format!(
            "unknown shape '{name}'; available: {}, pole-NxM, fan-NxM, creased-torus-NxM",
            names.join(", ")
        ),
    ))
}

/// `pole-NxM`, `fan-NxM` or `creased-torus-NxM`; `None` for any other name, an error
/// when N or M is out of range.
fn parametric(name: &str) -> Result<Option<PolyMesh>> {
    if let Some(size) = name.strip_prefix("creased-torus-") {
        return torus_of(name, size).map(Some);
    }
    let Some((kind, size)) = name.split_once('-') else {
        return Ok(None);
    };
    let Some((n, m)) = size.split_once('x') else {
        return Ok(None);
    };
    let (Ok(n), Ok(m)) = (n.parse::<usize>(), m.parse::<usize>()) else {
        return Ok(None);
    };
    if !["pole", "fan"].contains(&kind) {
        return Ok(None);
    }
    if !(3..=MAX_SHAPE_VALENCE).contains(&n) || !(1..=MAX_SHAPE_RINGS).contains(&m) {
        return Err(Error::invalid(
            "shape",
            format!(
                "'{name}': the valence must be 3 to {MAX_SHAPE_VALENCE} and the rings 1 to \
                 {MAX_SHAPE_RINGS}"
            ),
        ));
    }
    Ok(Some(if kind == "pole" {
        pole(n, m)
    } else {
        fan(n, m)
    }))
}

/// `creased-torus-NxM`: N quads around the axis, M around the tube.
fn torus_of(name: &str, size: &str) -> Result<PolyMesh> {
    let parsed = size
        .split_once('x')
        .and_then(|(n, m)| Some((n.parse::<usize>().ok()?, m.parse::<usize>().ok()?)));
    match parsed {
        Some((n, m)) if (3..=MAX_TORUS_SIDE).contains(&n) && (3..=MAX_TORUS_SIDE).contains(&m) => {
            Ok(creased_torus(n, m))
        }
        _ => Err(Error::invalid(
            "shape",
            format!("'{name}': give creased-torus-NxM with N and M from 3 to {MAX_TORUS_SIDE}"),
        )),
    }
}
