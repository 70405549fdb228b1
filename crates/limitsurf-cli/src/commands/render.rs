//! `limitsurf render MESH [--method M] [--scheme S] [--levels N] [--view V]
//! [--shading flat|smooth] [--edges] [--color deviation|curvature] -o OUT.png`.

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
    Ok(())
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
