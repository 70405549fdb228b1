//! `limitsurf render MESH [--method M] [--scheme S] [--levels N] [--view V]
//! [--shading flat|smooth] [--edges] [--color deviation|curvature] -o OUT.png`.

use crate::commands::tessellate::SurfaceArgs;
use crate::pictures::{self, Colouring};
use crate::scheme_arg::{parse_scheme, warn_about_shape};
use anyhow::Result;
use clap::Args;
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::tessellate::{tessellate, TessellateOptions};
use limitsurf_render::{render, RenderOptions, Shading, View};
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
    let default_shading = if args.method.is_some() {
        "smooth"
    } else {
        "flat"
    };
    let shading = match args.shading.as_deref().unwrap_or(default_shading) {
        "flat" => Shading::Flat,
        "smooth" => Shading::Smooth,
        s => {
            return Err(limitsurf::Error::invalid(
                "--shading",
                format!("unknown shading {s:?}; flat or smooth"),
            )
            .into())
        }
    };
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
    let name = args.mesh.display().to_string();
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
    if needs_surface {
        crate::progress::phase("building the exact evaluator");
    }
    let surface = needs_surface
        .then(|| {
            Evaluator::new(
                &mesh,
                scheme.as_ref(),
                &EvalOptions::default().with_rules(&rules),
            )
        })
        .transpose()
        .map_err(|e| e.in_file(&name))?;
    let view = match (args.view.as_str(), &surface) {
        ("three-quarter", _) => View::ThreeQuarter,
        ("top", _) => View::Top,
        ("side", _) => View::Side,
        ("close-up", Some(s)) => {
            let v = match args.focus {
                Some(v) if v >= topology.vertex_count() => {
                    return Err(limitsurf::Error::invalid(
                        "--focus",
                        format!(
                            "vertex {v} does not exist; the mesh has {}",
                            topology.vertex_count()
                        ),
                    )
                    .into())
                }
                Some(v) => v,
                None => pictures::focus_vertex(&topology),
            };
            let levels = args.surface.levels;
            pictures::close_up(&mesh, &topology, scheme.as_ref(), s, v, levels, 2.5)?
        }
        (v, _) => {
            return Err(limitsurf::Error::invalid(
                "--view",
                format!("unknown view {v:?}; one of {}", View::NAMES.join(", ")),
            )
            .into())
        }
    };
    let tessellation = TessellateOptions::default()
        .with_levels(args.surface.levels)
        .with_rules(&rules)
        .with_ring_density(args.surface.ring_density);
    if let Some(m) = method {
        crate::progress::phase(format!(
            "polygonizing by {} at level {}",
            m.name(),
            args.surface.levels
        ));
    }
    let polygons = method
        .map(|m| tessellate(&mesh, scheme.as_ref(), m, &tessellation))
        .transpose()?;
    let mut scene = match &polygons {
        None => pictures::control_mesh(&mesh),
        Some(t) => pictures::polygonization(t),
    };
    let mut options = RenderOptions::default()
        .with_size(args.width, args.height)
        .with_supersample(args.supersample)
        .with_shading(shading)
        .with_edges(args.edges)
        .with_view(view);
    if let (Some(c), Some(t), Some(s)) = (colouring, &polygons, &surface) {
        let (values, scale) = pictures::colour_values(c, t, s)?;
        scene.values = values;
        options = options.with_scale(scale);
    }
    crate::progress::phase(format!(
        "rendering {} triangles at {}×{}, {}² samples per pixel",
        scene.triangles.len(),
        args.width,
        args.height,
        args.supersample
    ));
    let image = render(&scene, &options)?;
    crate::outputs::file(&args.output, |temp| Ok(image.save(temp)?))?;
    crate::progress::finish();
    eprintln!(
        "limitsurf: wrote {} ({}×{}, {} triangles{})",
        args.output.display(),
        image.width,
        image.height,
        scene.triangles.len(),
        method
            .map(|m| format!(", {}", m.name()))
            .unwrap_or_default()
    );
    Ok(())
}
