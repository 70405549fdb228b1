//! `limitsurf shape NAME -o OUT`: the procedural meshes of the asset suite.

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `shape`.
#[derive(Debug, Args)]
pub struct ShapeArgs {
    /// Shape name (see --list), e.g. cube, fan-8, pole-64, torus-12x8; also any
    /// `pole-NxM` (two valence-N poles, M rings of quads per sector) and `fan-NxM`
    /// (a valence-N fan of M × M quads per sector), N from 3 to 1024, M from 1 to 16.
    #[arg(required_unless_present = "list")]
    pub name: Option<String>,
    /// Output mesh file (.obj, .ply, .off).
    #[arg(long, short = 'o', required_unless_present = "list")]
    pub output: Option<PathBuf>,
    /// List the available shapes.
    #[arg(long)]
    pub list: bool,
}

/// Run `shape`.
pub fn run(args: &ShapeArgs) -> Result<()> {
    let mut suite = limitsurf::shapes::asset_suite();
    suite.extend(limitsurf::shapes::tagged_suite());
    if args.list {
        for (name, mesh) in &suite {
            crate::say!(
                "{name}\t{} vertices, {} faces",
                mesh.vertex_count(),
                mesh.face_count()
            )?;
        }
        return Ok(());
    }
    let (Some(name), Some(output)) = (&args.name, &args.output) else {
        unreachable!("clap requires both unless --list");
    };
    let mesh = match suite.iter().find(|(n, _)| n == name) {
        Some((_, mesh)) => mesh.clone(),
        None => match parametric(name)? {
            Some(mesh) => mesh,
            None => {
                let names: Vec<&str> = suite.iter().map(|(n, _)| n.as_str()).collect();
                return Err(limitsurf::Error::invalid(
                    "shape",
                    format!(
                        "unknown shape '{name}'; available: {}, pole-NxM, fan-NxM, creased-torus-NxM",
                        names.join(", ")
                    ),
                )
                .into());
            }
        },
    };
    crate::outputs::file(output, |temp| Ok(limitsurf::io::write_mesh(temp, &mesh)?))?;
    Ok(())
}

/// Largest valence of a parametric shape.
const MAX_SHAPE_VALENCE: usize = 1024;
/// Most rings per sector of a parametric shape.
const MAX_SHAPE_RINGS: usize = 16;

/// `pole-NxM` or `fan-NxM`; `None` for any other name, an error when N or M is out of
/// range.
fn parametric(name: &str) -> Result<Option<limitsurf::mesh::PolyMesh>> {
    if let Some(size) = name.strip_prefix("creased-torus-") {
        return creased_torus(name, size);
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
        return Err(limitsurf::Error::invalid(
            "shape",
            format!(
                "'{name}': the valence must be 3 to {MAX_SHAPE_VALENCE} and the rings 1 to \
                 {MAX_SHAPE_RINGS}"
            ),
        )
        .into());
    }
    Ok(Some(if kind == "pole" {
        limitsurf::shapes::pole(n, m)
    } else {
        limitsurf::shapes::fan(n, m)
    }))
}

/// Most quads around either circle of a creased torus.
const MAX_TORUS_SIDE: usize = 4096;

/// `creased-torus-NxM`: N quads around the axis, M around the tube.
fn creased_torus(name: &str, size: &str) -> Result<Option<limitsurf::mesh::PolyMesh>> {
    let parsed = size
        .split_once('x')
        .and_then(|(n, m)| Some((n.parse::<usize>().ok()?, m.parse::<usize>().ok()?)));
    match parsed {
        Some((n, m)) if (3..=MAX_TORUS_SIDE).contains(&n) && (3..=MAX_TORUS_SIDE).contains(&m) => {
            Ok(Some(limitsurf::shapes::creased_torus(n, m)))
        }
        _ => Err(limitsurf::Error::invalid(
            "shape",
            format!("'{name}': give creased-torus-NxM with N and M from 3 to {MAX_TORUS_SIDE}"),
        )
        .into()),
    }
}
