//! `limitsurf render MESH [--method M] [--scheme S] [--levels N] [--view V]
//! [--shading flat|smooth] [--edges] [--color deviation|curvature] [--save-mesh MESH]
//! -o OUT.png`.

use crate::commands::tessellate::SurfaceArgs;
use crate::scheme_arg::{parse_scheme, warn_about_shape};
use anyhow::Result;
use clap::Args;
use limitsurf::tessellate::TessellateOptions;
use limitsurf_render::pictures::{picture, Colouring, Picture};
use limitsurf_render::Shading;
use std::path::PathBuf;

/// Arguments of `render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Mesh file (.obj, .ply, .off).
    pub mesh: PathBuf,
    /// Polygonization to render (uniform, limit, adaptive, bezier-spokes, exact,
    /// bezier-triangles); without it, the control mesh itself.
    #[arg(long)]
    pub method: Option<String>,
    #[command(flatten)]
    pub surface: SurfaceArgs,
    /// three-quarter, top, side, or close-up (on --focus).
    #[arg(long, default_value = "three-quarter")]
    pub view: String,
    /// The base vertex a close-up looks at. Default: the first extraordinary vertex.
    #[arg(long)]
    pub focus: Option<usize>,
    /// flat (one normal per triangle: shows facets) or smooth (the vertex normals).
    /// Default: smooth for a polygonization, flat for the control mesh.
    #[arg(long)]
    pub shading: Option<String>,
    /// Draw the polygon edges (the polygons, not the diagonals that split them).
    #[arg(long)]
    pub edges: bool,
    /// Colour map: deviation (each triangle's normal deviation from the exact limit
    /// normal) or curvature (Gaussian curvature of the exact limit); needs --method.
    #[arg(long, alias = "colour")]
    pub color: Option<String>,
    /// Image width in pixels.
    #[arg(long, default_value_t = 800)]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 600)]
    pub height: u32,
    /// Samples per pixel along each axis (1 to 8).
    #[arg(long, default_value_t = 3)]
    pub supersample: u32,
    /// Output PNG.
    #[arg(long, short = 'o')]
    pub output: PathBuf,
    /// Also write the mesh drawn (.obj, .ply, .off, .gltf, .glb): the polygonization
    /// as `tessellate -o` writes it (PLY and glTF with each vertex's provenance), or
    /// without --method the control mesh.
    #[arg(long)]
    pub save_mesh: Option<PathBuf>,
}

/// Run `render`.
pub fn run(args: &RenderArgs) -> Result<()> {
    let shading = args.shading.as_deref().map(parse_shading).transpose()?;
    let png = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !png {
        return Err(limitsurf::Error::invalid(
            "-o",
            format!(
                "{}: render writes PNG; name the file .png",
                args.output.display()
            ),
        )
        .into());
    }
    if let Some(path) = &args.save_mesh {
        limitsurf::io::MeshFormat::from_path(path)?;
    }
    let colouring = args.color.as_deref().map(Colouring::parse).transpose()?;
    let method = args
        .method
        .as_deref()
        .map(crate::commands::tessellate::parse_method)
        .transpose()?;
    if colouring.is_some() && method.is_none() {
        return Err(limitsurf::Error::invalid("--color", "a colour map needs --method").into());
    }
    let scheme = parse_scheme(&args.surface.scheme)?;
    let crate::cage_arg::Cage {
        mesh,
        topology,
        rules,
    } = args.surface.cage(&args.mesh)?;
    warn_about_shape(scheme.as_ref(), &topology);
    let needs_surface = method.is_some() || args.view == "close-up";
    crate::budget::check_frame(args.width, args.height, args.supersample)?;
    if method.is_some() {
        crate::budget::check_polygonization(&mesh, args.surface.levels)?;
    } else if needs_surface {
        crate::budget::check_evaluator(&mesh)?;
    }
    let request = Picture {
        method,
        tessellation: TessellateOptions::default()
            .with_levels(args.surface.levels)
            .with_rules(&rules)
            .with_ring_density(args.surface.ring_density),
        view: args.view.clone(),
        focus: args.focus,
        shading,
        edges: args.edges,
        colouring,
        width: args.width,
        height: args.height,
        supersample: args.supersample,
    };
    crate::progress::phase(format!(
        "rendering {}×{}, {}² samples per pixel",
        args.width, args.height, args.supersample
    ));
    let (image, triangles) = picture(&mesh, scheme.as_ref(), &request)?;
    crate::outputs::file(&args.output, |temp| Ok(image.save(temp)?))?;
    if let Some(path) = &args.save_mesh {
        save_mesh(path, &mesh, scheme.as_ref(), &request)?;
    }
    crate::progress::finish();
    eprintln!(
        "limitsurf: wrote {} ({}×{}, {} triangles{})",
        args.output.display(),
        image.width,
        image.height,
        triangles,
        method
            .map(|m| format!(", {}", m.name()))
            .unwrap_or_default()
    );
    if let Some(path) = &args.save_mesh {
        eprintln!("limitsurf: wrote {} (the mesh drawn)", path.display());
    }
    Ok(())
}

/// `--save-mesh`: the mesh [`picture`] drew, tessellated again with the same request
/// (the polygonizations are deterministic, so it is the same mesh).
fn save_mesh(
    path: &std::path::Path,
    mesh: &limitsurf::mesh::PolyMesh,
    scheme: &dyn limitsurf::scheme::Scheme,
    request: &Picture,
) -> Result<()> {
    crate::progress::phase(format!("writing {}", path.display()));
    match request.method {
        Some(method) => {
            let t = limitsurf::tessellate::tessellate(mesh, scheme, method, &request.tessellation)?;
            crate::outputs::file(path, |temp| Ok(t.write(temp)?))
        }
        None => crate::outputs::file(path, |temp| Ok(limitsurf::io::write_mesh(temp, mesh)?)),
    }
}

/// `--shading`: flat or smooth.
fn parse_shading(text: &str) -> Result<Shading> {
    match text {
        "flat" => Ok(Shading::Flat),
        "smooth" => Ok(Shading::Smooth),
        s => Err(limitsurf::Error::invalid(
            "--shading",
            format!("unknown shading {s:?}; flat or smooth"),
        )
        .into()),
    }
}
