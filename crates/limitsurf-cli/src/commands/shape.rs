//! `limitsurf shape NAME -o OUT`: the procedural meshes of the asset suite.

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `shape`.
#[derive(Debug, Args)]
pub struct ShapeArgs {
    /// Shape name (see --list), e.g. cube, fan-8, pole-64, torus-12x8.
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
    let suite = limitsurf::shapes::asset_suite();
    if args.list {
        for (name, mesh) in &suite {
            println!(
                "{name}\t{} vertices, {} faces",
                mesh.vertex_count(),
                mesh.face_count()
            );
        }
        return Ok(());
    }
    let (Some(name), Some(output)) = (&args.name, &args.output) else {
        unreachable!("clap requires both unless --list");
    };
    let Some((_, mesh)) = suite.iter().find(|(n, _)| n == name) else {
        let names: Vec<&str> = suite.iter().map(|(n, _)| n.as_str()).collect();
        return Err(limitsurf::Error::invalid(
            "shape",
            format!("unknown shape '{name}'; available: {}", names.join(", ")),
        )
        .into());
    };
    limitsurf::io::write_mesh(output, mesh)?;
    Ok(())
}
