//! `limitsurf tessellate MESH --method M [--scheme S] [--levels N] [--boundary B] -o OUT
//! [--stats FILE.json]` and `limitsurf compare MESH [--scheme S] [--levels N] [--json]`.

use crate::cage_arg::{read_cage, Cage};
use crate::scheme_arg::parse_scheme;
use anyhow::Result;
use clap::Args;
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::mesh::PolyMesh;
use limitsurf::metrics::{measure, Fidelity};
use limitsurf::scheme::Scheme;
use limitsurf::tessellate::{tessellate, Method, TessellateOptions, TriMesh};
use limitsurf::Error;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The surface and level options both commands take.
#[derive(Debug, Args)]
pub struct SurfaceArgs {
    /// Subdivision scheme: catmull-clark (cc), bounded, bounded:lambda=X, file:PATH.
    #[arg(long, default_value = "catmull-clark")]
    pub scheme: String,
    /// Uniform levels n.
    #[arg(long, short = 'n', default_value_t = 3)]
    pub levels: u32,
    #[command(flatten)]
    pub rules: crate::cage_arg::RuleArgs,
    /// Rings per step of γ = (1 − λ)/λ in exact, bezier-spokes and bezier-triangles
    /// (1 to 16; 1 is TR-689's).
    #[arg(long, default_value_t = 1)]
    pub ring_density: u32,
}

impl SurfaceArgs {
    /// The cage at `path` with these arguments' rules.
    pub fn cage(&self, path: &Path) -> Result<Cage> {
        read_cage(path, &self.rules)
    }
}

/// Arguments of `tessellate`.
#[derive(Debug, Args)]
pub struct TessellateArgs {
    /// Mesh file (.obj, .ply, .off).
    pub mesh: PathBuf,
    /// uniform, limit, adaptive, bezier-spokes, exact or bezier-triangles.
    #[arg(long, short = 'm')]
    pub method: String,
    #[command(flatten)]
    pub surface: SurfaceArgs,
    /// Output triangle mesh with normals (.obj, .ply, .off, .gltf, .glb). PLY also
    /// carries each vertex's provenance as the vertex properties `face`, `u` and `v`,
    /// glTF as the attributes `_FACE` and `_UV`.
    #[arg(long, short = 'o')]
    pub output: PathBuf,
    /// Also write the fidelity metrics as JSON.
    #[arg(long)]
    pub stats: Option<PathBuf>,
    /// Also write each vertex's provenance, one `face u v` line per vertex in the
    /// output's vertex order (the input format of `limitsurf eval`).
    #[arg(long)]
    pub provenance: Option<PathBuf>,
}

/// Arguments of `compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Mesh file (.obj, .ply, .off).
    pub mesh: PathBuf,
    #[command(flatten)]
    pub surface: SurfaceArgs,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Also plot max and RMS normal deviation against triangles for the six methods
    /// to this PNG.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// What both commands (and `view`) read: the mesh, its topology, the scheme and the
/// options.
pub(crate) struct Input {
    pub mesh: PolyMesh,
    pub topology: limitsurf::mesh::Topology,
    pub open: bool,
    pub scheme: Box<dyn Scheme>,
    pub options: TessellateOptions,
    pub surface: Evaluator,
}

pub(crate) fn read_input(mesh: &Path, args: &SurfaceArgs) -> Result<Input> {
    let scheme = parse_scheme(&args.scheme)?;
    let name = mesh.display().to_string();
    let Cage {
        mesh,
        topology,
        rules,
    } = args.cage(mesh)?;
    crate::scheme_arg::warn_about_shape(scheme.as_ref(), &topology);
    crate::budget::check_polygonization(&mesh, args.levels)?;
    let options = TessellateOptions::default()
        .with_levels(args.levels)
        .with_rules(&rules)
        .with_ring_density(args.ring_density);
    crate::progress::phase(format!(
        "building the exact evaluator of {} faces under {}",
        mesh.face_count(),
        scheme.name()
    ));
    let surface = Evaluator::new(
        &mesh,
        scheme.as_ref(),
        &EvalOptions::default().with_rules(&rules),
    )
    .map_err(|e| e.in_file(&name))?;
    Ok(Input {
        open: !topology.is_closed(),
        topology,
        mesh,
        scheme,
        options,
        surface,
    })
}

pub(crate) fn run_method(input: &Input, method: Method) -> Result<(TriMesh, Fidelity)> {
    crate::progress::phase(format!(
        "polygonizing by {} at level {}",
        method.name(),
        input.options.levels
    ));
    let clock = Instant::now();
    let t = tessellate(&input.mesh, input.scheme.as_ref(), method, &input.options)?;
    crate::progress::phase(format!("measuring the {} polygonization", method.name()));
    let seconds = clock.elapsed().as_secs_f64();
    let f = measure(&t, &input.surface, method.name(), seconds, input.open)?;
    Ok((t, f))
}

pub fn parse_method(text: &str) -> Result<Method> {
    Method::parse(text).ok_or_else(|| {
        let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        Error::invalid(
            "--method",
            format!("unknown method {text:?}; one of {}", names.join(", ")),
        )
        .into()
    })
}

/// Run `tessellate`.
pub fn run_tessellate(args: &TessellateArgs) -> Result<()> {
    let method = parse_method(&args.method)?;
    limitsurf::io::MeshFormat::from_path(&args.output)?;
    let input = read_input(&args.mesh, &args.surface)?;
    let (t, f) = run_method(&input, method)?;
    crate::progress::phase(format!("writing {}", args.output.display()));
    crate::outputs::file(&args.output, |temp| Ok(t.write(temp)?))?;
    if let Some(path) = &args.provenance {
        let mut text = String::from("# face u v of each vertex of the tessellation\n");
        for p in &t.provenance {
            text.push_str(&format!("{} {:e} {:e}\n", p.face, p.u, p.v));
        }
        crate::outputs::bytes(path, text.as_bytes())?;
    }
    if let Some(path) = &args.stats {
        let text = serde_json::to_string_pretty(&f)?;
        crate::outputs::bytes(path, (text + "\n").as_bytes())?;
    }
    crate::progress::finish();
    eprintln!(
        "limitsurf: wrote {} ({} triangles, {} vertices; {}, level {}, {}; max normal deviation {:.3}°, {})",
        args.output.display(),
        f.triangles,
        f.vertices,
        method.name(),
        args.surface.levels,
        input.scheme.name(),
        f.max_normal_deviation_deg,
        if f.watertight { "watertight" } else { "NOT watertight" }
    );
    Ok(())
}

/// Run `compare`.
pub fn run_compare(args: &CompareArgs) -> Result<()> {
    let input = read_input(&args.mesh, &args.surface)?;
    let mut rows = Vec::new();
    // A method that refuses this input (e.g. `adaptive` where every face touches an
    // EV) is reported and skipped; the others still run. Internal errors still stop.
    let mut refused: Vec<(Method, String)> = Vec::new();
    for method in Method::ALL {
        match run_method(&input, method) {
            Ok((_, f)) => rows.push(f),
            Err(e) if is_refusal(&e) => refused.push((method, format!("{e:#}"))),
            Err(e) => return Err(e),
        }
    }
    crate::progress::finish();
    if rows.is_empty() {
        let why: Vec<String> = refused
            .iter()
            .map(|(m, e)| format!("{}: {e}", m.name()))
            .collect();
        return Err(Error::invalid(
            "compare",
            format!("every method refused: {}", why.join("; ")),
        )
        .into());
    }
    if let Some(path) = &args.plot {
        let title = format!(
            "{} under {}, level {}",
            args.mesh.display(),
            input.scheme.name(),
            args.surface.levels
        );
        let png = crate::commands::demo_plots::fidelity_rows_plot(&rows, &title)?;
        crate::outputs::bytes(path, &png)?;
        eprintln!("limitsurf: wrote {}", path.display());
    }
    if args.json {
        let out = serde_json::json!({
            "mesh": args.mesh.display().to_string(),
            "scheme": input.scheme.name(),
            "levels": args.surface.levels,
            "methods": rows,
            "refused": refused
                .iter()
                .map(|(m, e)| serde_json::json!({ "method": m.name(), "error": e }))
                .collect::<Vec<_>>(),
        });
        crate::say!("{out}")?;
        return Ok(());
    }
    crate::say!(
        "{} under {}, level {} (normal deviation: triangle normal vs exact limit normal at its centroid)",
        args.mesh.display(),
        input.scheme.name(),
        args.surface.levels
    )?;
    crate::outputs::print(&fidelity_markdown(&rows))?;
    for (m, e) in &refused {
        crate::say!("{} refused: {e}", m.name())?;
    }
    Ok(())
}

/// Whether `e` is the library refusing the input (the user's to act on).
pub(crate) fn is_refusal(e: &anyhow::Error) -> bool {
    e.downcast_ref::<Error>().is_some_and(|e| e.is_user_error())
}

/// The fidelity rows as a Markdown table (the one `compare` prints).
pub fn fidelity_markdown(rows: &[Fidelity]) -> String {
    let mut out = String::from(
        "| method | triangles | vertices | max dev ° | rms dev ° | max dev near EVs ° | max dev elsewhere ° | max distance | longest edge ratio near EVs | watertight | seconds |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n",
    );
    for f in rows {
        out += &format!(
            "| {} | {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.2e} | {:.2} | {} | {:.3} |\n",
            f.method,
            f.triangles,
            f.vertices,
            f.max_normal_deviation_deg,
            f.rms_normal_deviation_deg,
            f.max_normal_deviation_near_deg,
            f.max_normal_deviation_regular_deg,
            f.max_distance,
            f.longest_edge_ratio,
            if f.watertight { "yes" } else { "no" },
            f.seconds
        );
    }
    out
}
