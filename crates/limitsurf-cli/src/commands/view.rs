//! `limitsurf view MESH [--scheme S] [--levels N] [--boundary B] [--methods LIST]
//! -o view.html`: the interactive viewer page (`limitsurf_render::viewer`), one
//! self-contained HTML file with every polygonization of the cage's limit surface.

use crate::commands::tessellate::{is_refusal, parse_method, read_input, run_method, SurfaceArgs};
use anyhow::Result;
use clap::Args;
use limitsurf::tessellate::Method;
use limitsurf::Error;
use limitsurf_render::viewer::{self, PageInput, Shown, PAGE_BUDGET};
use std::path::PathBuf;

/// Arguments of `view`.
#[derive(Debug, Args)]
pub struct ViewArgs {
    /// Mesh file (.obj, .ply, .off).
    pub mesh: PathBuf,
    #[command(flatten)]
    pub surface: SurfaceArgs,
    /// The methods to show, comma-separated (uniform, limit, adaptive, bezier-spokes,
    /// exact, bezier-triangles). Default: all six.
    #[arg(long, value_delimiter = ',')]
    pub methods: Vec<String>,
    /// Output page (.html).
    #[arg(long, short = 'o')]
    pub output: PathBuf,
}

/// Run `view`.
pub fn run(args: &ViewArgs) -> Result<()> {
    let html = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"));
    if !html {
        return Err(Error::invalid(
            "-o",
            format!(
                "{}: view writes an HTML page; name the file .html",
                args.output.display()
            ),
        )
        .into());
    }
    let methods = chosen_methods(&args.methods)?;
    let input = read_input(&args.mesh, &args.surface)?;
    check_page_size(&input.mesh, args.surface.levels, methods.len())?;
    let mut made = Vec::new();
    let mut refused = Vec::new();
    // As in `compare`: a method that refuses this cage is listed on the page, not shown.
    for &method in &methods {
        match run_method(&input, method) {
            Ok(done) => made.push(done),
            Err(e) if is_refusal(&e) => refused.push((method, format!("{e:#}"))),
            Err(e) => return Err(e),
        }
    }
    if made.is_empty() {
        let why: Vec<String> = refused
            .iter()
            .map(|(m, e)| format!("{}: {e}", m.name()))
            .collect();
        return Err(
            Error::invalid("view", format!("every method refused: {}", why.join("; "))).into(),
        );
    }
    crate::progress::phase("building the page".to_string());
    let title = format!(
        "{} under {}, level {}",
        args.mesh
            .file_name()
            .map(|n| n.to_string_lossy())
            .unwrap_or_default(),
        input.scheme.name(),
        args.surface.levels
    );
    let page = viewer::page(&PageInput {
        title: &title,
        cage: &input.mesh,
        topology: &input.topology,
        scheme: input.scheme.as_ref(),
        surface: &input.surface,
        levels: args.surface.levels,
        shown: made
            .iter()
            .map(|(mesh, fidelity)| Shown { mesh, fidelity })
            .collect(),
        refused,
    })?;
    crate::outputs::bytes(&args.output, page.as_bytes())?;
    crate::progress::finish();
    eprintln!(
        "limitsurf: wrote {} ({}; {} of {} methods, level {}, {})",
        args.output.display(),
        size(page.len() as f64),
        made.len(),
        methods.len(),
        args.surface.levels,
        input.scheme.name()
    );
    Ok(())
}

/// `--methods`, each once, in the given order; all six when empty.
fn chosen_methods(names: &[String]) -> Result<Vec<Method>> {
    if names.is_empty() {
        return Ok(Method::ALL.to_vec());
    }
    let mut out = Vec::new();
    for name in names {
        let m = parse_method(name.trim())?;
        if !out.contains(&m) {
            out.push(m);
        }
    }
    Ok(out)
}

/// Refuse before polygonizing a page whose meshes would not fit the viewer's budget,
/// naming the largest level that would.
fn check_page_size(mesh: &limitsurf::mesh::PolyMesh, levels: u32, methods: usize) -> Result<()> {
    // Each face of the cage becomes (size) quads at level 1 and 4× as many at each
    // level after; each quad two triangles. The accurate methods add a few percent
    // (`adaptive` 12% on the Figure-1 shape, the others 1–4%): 2.1 per quad in all.
    let bytes = |n: u32| {
        let quads = mesh.face_vertices.len() as f64 * 4f64.powi(n.max(1) as i32 - 1);
        viewer::estimated_bytes(methods, 2.1 * quads)
    };
    let budget = PAGE_BUDGET as f64;
    if bytes(levels) <= budget {
        return Ok(());
    }
    let fits = (1..levels).rev().find(|&n| bytes(n) <= budget);
    let hint = match fits {
        Some(n) => format!("--levels {n} would fit, or show fewer --methods"),
        None => "show fewer --methods, or a smaller cage".to_string(),
    };
    Err(Error::Unsupported(format!(
        "the viewer page would embed about {} of meshes at level {levels}, over its budget of \
         {} MiB; {hint}",
        size(bytes(levels)),
        PAGE_BUDGET >> 20
    ))
    .into())
}

fn size(bytes: f64) -> String {
    if bytes >= f64::from(1 << 20) {
        format!("{:.1} MiB", bytes / f64::from(1 << 20))
    } else {
        format!("{:.0} KiB", bytes / 1024.0)
    }
}
