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
    /// Output mesh file (.obj, .ply, .off; .gltf, .glb for shapes without creases).
    #[arg(long, short = 'o', required_unless_present = "list")]
    pub output: Option<PathBuf>,
    /// List the available shapes.
    #[arg(long)]
    pub list: bool,
}

/// Run `shape`.
pub fn run(args: &ShapeArgs) -> Result<()> {
    if args.list {
        for (name, mesh) in &limitsurf::shapes::named_shapes() {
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
    let mesh = limitsurf::shapes::shape(name)?;
    crate::outputs::file(output, |temp| Ok(limitsurf::io::write_mesh(temp, &mesh)?))?;
    Ok(())
}
