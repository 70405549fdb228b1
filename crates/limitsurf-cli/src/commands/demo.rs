//! `limitsurf demo [-o DIR]`: TR-689's Figure 1, reproduced and measured.
//!
//! Builds the Figure-1 shape (valence-8 EV at the centre of z = x² + ½ y², a round
//! fan of 8 × 4 × 4 quads), polygonizes it with all six methods at level 3 under the
//! eigenvector-designed 2-ring family at λ = 0.9 (TR-689's worked example, whose limit
//! surface is smooth), under the 1-ring family at λ = 0.9 (whose limit surface itself
//! ripples) and under the 1-ring tuner's value for valence 8, and writes:
//! * one picture per method in TR-689's layout (rendered surface, polygon edges,
//!   close-up on the EV), a composite of all methods per scheme, and every method
//!   coloured by its normal deviation;
//! * the fidelity tables as JSON (the shape of `compare --json`) and Markdown;
//! * `viewer.html`, the interactive page of the λ = 0.9 polygonizations (`limitsurf
//!   view`'s);
//! * the plots: spectra, curvature along rays, fidelity against triangle count, and the
//!   spoke/edge ratio against (λ/½)ⁿ.

use crate::commands::tessellate::fidelity_markdown;
use anyhow::{Context, Result};
use clap::Args;
use limitsurf::design::BoundedTwoRing;
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::metrics::{measure, Fidelity};
use limitsurf::scheme::{Bounded, Scheme};
use limitsurf::tessellate::{tessellate, Method, TessellateOptions, TriMesh};
use limitsurf_render::{render, Image, RenderOptions, Shading, View};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Output directory (created if missing).
    #[arg(long, short = 'o', default_value = "demo-out")]
    pub output: PathBuf,
}

/// Uniform levels of every polygonization in the demo.
pub const LEVELS: u32 = 3;
/// Valence and rings of the Figure-1 shape.
const VALENCE: usize = 8;
const RINGS: usize = 4;

/// One scheme's run: its name for files, its polygonizations and their fidelity.
struct Run {
    slug: &'static str,
    title: String,
    scheme: Box<dyn Scheme>,
    surface: Evaluator,
    polygons: Vec<(Method, TriMesh)>,
    fidelity: Vec<Fidelity>,
}

/// Progress on standard error, one line per step.
struct Progress {
    step: usize,
    total: usize,
    clock: Instant,
}

impl Progress {
    fn say(&mut self, what: &str) {
        self.step += 1;
        eprintln!(
            "[{:>2}/{}] {:>5.1} s  {what}",
            self.step,
            self.total,
            self.clock.elapsed().as_secs_f64()
        );
    }
}

/// Run `demo`.
pub fn run(args: &DemoArgs) -> Result<()> {
    let dir = &args.output;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut progress = Progress {
        step: 0,
        total: 10,
        clock: Instant::now(),
    };
    let mut written = Vec::new();
    progress.say("building the Figure-1 shape");
    let mesh = limitsurf::shapes::figure_one(VALENCE, RINGS);
    let shape_path = dir.join("figure-1.obj");
    crate::outputs::file(&shape_path, |temp| {
        Ok(limitsurf::io::write_mesh(temp, &mesh)?)
    })?;
    written.push(shape_path);
    let topology = Topology::new(&mesh)?;
    let ev = limitsurf_render::pictures::focus_vertex(&topology);
    let mut runs = Vec::new();
    for (slug, scheme, title) in schemes()? {
        progress.say(&format!("polygonizing with all six methods under {title}"));
        runs.push(polygonize(&mesh, slug, scheme, title)?);
    }
    progress.say("rendering one picture per method (λ = 0.9)");
    let main = &runs[0];
    let views = Views::of(&mesh, &topology, main, ev)?;
    for (method, t) in &main.polygons {
        let panels = method_panels(t, &views, 400, 300)?;
        let title = format!("{} — {}, level {LEVELS}", method.name(), main.title);
        let image = tr689_row(Some(&title), &panels);
        written.push(save(&image, dir, &format!("method-{}.png", method.name()))?);
    }
    progress.say("composing the Figure-1 composites");
    for run in &runs {
        let views = Views::of(&mesh, &topology, run, ev)?;
        let mut rows = Vec::new();
        for (method, t) in &run.polygons {
            let panels = method_panels(t, &views, 320, 240)?;
            rows.push(tr689_row(Some(&figure_label(*method)), &panels));
        }
        let mut header = Image::filled(rows[0].width, 44, [255; 3]);
        limitsurf_render::text::draw(
            &mut header,
            &format!(
                "TR-689 Figure 1: {} at valence {VALENCE}, level {LEVELS}",
                run.title
            ),
            12,
            8,
            26.0,
            [0, 0, 0],
        );
        rows.insert(0, header);
        let image = Image::stack(&rows, 6);
        written.push(save(&image, dir, &format!("figure-1-{}.png", run.slug))?);
    }
    progress.say("colouring each method by its normal deviation (λ = 0.9)");
    written.push(deviation_figure(dir, main, &views)?);
    progress.say("writing the fidelity tables and the viewer page");
    written.extend(write_tables(dir, &runs)?);
    written.push(write_viewer(dir, &mesh, &topology, main)?);
    progress.say("plotting spectra, curvature, fidelity and spoke ratios");
    written.extend(crate::commands::demo_plots::write_plots(
        dir,
        &mesh,
        &topology,
        ev,
        &runs_for_plots(&runs),
    )?);
    progress.say("done");
    eprintln!(
        "limitsurf demo: wrote {} files to {}:",
        written.len(),
        dir.display()
    );
    for p in &written {
        crate::say!("{}", p.display())?;
    }
    Ok(())
}

/// A scheme of the demo: its file-name slug, the scheme, its title.
type DemoScheme = (&'static str, Box<dyn Scheme>, String);

/// The schemes of the demo: TR-689's λ = 0.9 under the 2-ring family (whose limit
/// surface is smooth there), the 1-ring family at the same λ (whose limit surface
/// itself ripples: an instructive comparison), and the 1-ring tuner's value at
/// valence 8.
fn schemes() -> Result<Vec<DemoScheme>> {
    let tuned = Bounded::tuned();
    let lambda =
        limitsurf::analysis::analyze(&tuned, VALENCE, limitsurf::scheme::Reach::TwoRing)?.lambda;
    Ok(vec![
        (
            "lambda-0.9",
            Box::new(BoundedTwoRing::new(0.9)?) as Box<dyn Scheme>,
            "bounded-2ring, λ = 0.9".to_string(),
        ),
        (
            "lambda-0.9-one-ring",
            Box::new(Bounded::new(0.9)?),
            "1-ring family, λ = 0.9 (its limit surface ripples)".to_string(),
        ),
        (
            "tuned",
            Box::new(tuned),
            format!("bounded curvature, tuned λ = {lambda:.4}"),
        ),
    ])
}

fn polygonize(
    mesh: &PolyMesh,
    slug: &'static str,
    scheme: Box<dyn Scheme>,
    title: String,
) -> Result<Run> {
    let surface = Evaluator::new(mesh, scheme.as_ref(), &EvalOptions::default())?;
    let options = TessellateOptions::default().with_levels(LEVELS);
    let mut polygons = Vec::new();
    let mut fidelity = Vec::new();
    for method in Method::ALL {
        let clock = Instant::now();
        let t = tessellate(mesh, scheme.as_ref(), method, &options)?;
        let seconds = clock.elapsed().as_secs_f64();
        fidelity.push(measure(&t, &surface, method.name(), seconds, true)?);
        polygons.push((method, t));
    }
    Ok(Run {
        slug,
        title,
        scheme,
        surface,
        polygons,
        fidelity,
    })
}

/// The views of TR-689's layout: the rendered surface and the polygon edges around the
/// EV (4.5 times its level-n faces), and the close-up (2 times).
struct Views {
    around: View,
    close: View,
}

impl Views {
    fn of(mesh: &PolyMesh, topology: &Topology, run: &Run, ev: usize) -> Result<Views> {
        let at = |zoom| {
            limitsurf_render::pictures::close_up(
                mesh,
                topology,
                run.scheme.as_ref(),
                &run.surface,
                ev,
                LEVELS,
                zoom,
            )
        };
        Ok(Views {
            around: at(4.5)?,
            close: at(2.0)?,
        })
    }
}

/// The rendered surface around the EV, its polygon edges over flat shading, and a
/// close-up of the EV region. The rendered surface is what a renderer given only the
/// polygons shows: smooth shading with normals averaged from the triangles around each
/// vertex (given the exact limit normals, every method would shade alike).
fn method_panels(t: &TriMesh, views: &Views, w: u32, h: u32) -> Result<[Image; 3]> {
    let scene = limitsurf_render::pictures::polygonization(t);
    let base = RenderOptions::default().with_size(w, h);
    let polygons_only = limitsurf_render::Scene {
        normals: None,
        ..scene.clone()
    };
    let surface = render(&polygons_only, &base.clone().with_view(views.around))?;
    let flat = base.with_shading(Shading::Flat).with_edges(true);
    let edges = render(&scene, &flat.clone().with_view(views.around))?;
    let close = render(&scene, &flat.with_view(views.close))?;
    Ok([surface, edges, close])
}

fn tr689_row(title: Option<&str>, panels: &[Image; 3]) -> Image {
    Image::figure(
        title,
        &[
            ("rendered surface", &panels[0]),
            ("polygon edges", &panels[1]),
            ("close-up at the EV", &panels[2]),
        ],
        8,
    )
}

/// Every method around the EV, each triangle coloured by its normal deviation from the
/// exact limit normal, on one scale (0° to the largest deviation near the EV of the
/// accurate methods, so that `uniform`'s and `limit`'s saturate): where each one errs.
fn deviation_figure(dir: &Path, run: &Run, views: &Views) -> Result<PathBuf> {
    let top = run
        .fidelity
        .iter()
        .filter(|f| !matches!(f.method.as_str(), "uniform" | "limit"))
        .map(|f| f.max_normal_deviation_near_deg)
        .fold(1.0f64, f64::max);
    let scale = limitsurf_render::ColorScale {
        label: "normal deviation (°)".into(),
        min: 0.0,
        max: top,
    };
    let mut panels = Vec::new();
    for (method, t) in &run.polygons {
        let (values, _) = limitsurf_render::pictures::colour_values(
            limitsurf_render::pictures::Colouring::Deviation,
            t,
            &run.surface,
        )?;
        let mut scene = limitsurf_render::pictures::polygonization(t);
        scene.values = values;
        let options = RenderOptions::default()
            .with_size(460, 300)
            .with_shading(Shading::Flat)
            .with_view(views.around)
            .with_scale(scale.clone());
        panels.push((figure_label(*method), render(&scene, &options)?));
    }
    let row = |r: &[(String, Image)]| {
        let refs: Vec<(&str, &Image)> = r.iter().map(|(l, i)| (l.as_str(), i)).collect();
        Image::figure(None, &refs, 8)
    };
    let mut header = Image::filled(3 * 468 + 8, 44, [255; 3]);
    limitsurf_render::text::draw(
        &mut header,
        &format!(
            "Normal deviation from the exact limit, {}, level {LEVELS}",
            run.title
        ),
        12,
        8,
        24.0,
        [0, 0, 0],
    );
    let image = Image::stack(&[header, row(&panels[..3]), row(&panels[3..])], 4);
    save(&image, dir, &format!("deviation-{}.png", run.slug))
}

/// TR-689's panel letters (its (e) is both `exact`'s mesh and the Bézier triangles).
fn figure_label(method: Method) -> String {
    let letter = match method {
        Method::Uniform => "(a)",
        Method::Limit => "(b)",
        Method::Adaptive => "(c)",
        Method::BezierSpokes => "(d)",
        Method::Exact => "(e)",
        Method::BezierTriangles => "(f)",
    };
    format!("{letter} {}", method.name())
}

fn save(image: &Image, dir: &Path, name: &str) -> Result<PathBuf> {
    let path = dir.join(name);
    crate::outputs::file(&path, |temp| Ok(image.save(temp)?))?;
    Ok(path)
}

/// `fidelity-<scheme>.json` in the shape of `compare --json`, and `fidelity.md`.
fn write_tables(dir: &Path, runs: &[Run]) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut md = format!(
        "# Figure-1 fidelity\n\nValence-{VALENCE} EV at the centre of z = x² + ½ y² (`shapes::figure_one({VALENCE}, {RINGS})`), \
         level {LEVELS}, written by `limitsurf demo`. Normal deviation: each triangle's normal against the exact limit \
         normal at its centroid's parameters; distance: parametric.\n"
    );
    for run in runs {
        let json = serde_json::json!({
            "mesh": "figure-1.obj",
            "scheme": run.scheme.name(),
            "levels": LEVELS,
            "methods": run.fidelity,
        });
        let path = dir.join(format!("fidelity-{}.json", run.slug));
        crate::outputs::bytes(
            &path,
            (serde_json::to_string_pretty(&json)? + "\n").as_bytes(),
        )?;
        out.push(path);
        md += &format!(
            "\n## {} (`{}`)\n\n{}",
            run.title,
            run.scheme.name(),
            fidelity_markdown(&run.fidelity)
        );
    }
    let path = dir.join("fidelity.md");
    crate::outputs::bytes(&path, md.as_bytes())?;
    out.push(path);
    Ok(out)
}

/// `viewer.html`: the interactive page of `run`'s six polygonizations.
fn write_viewer(dir: &Path, mesh: &PolyMesh, topology: &Topology, run: &Run) -> Result<PathBuf> {
    let title = format!(
        "Figure 1: figure-1.obj under {}, level {LEVELS}",
        run.scheme.name()
    );
    let page = limitsurf_render::viewer::page(&limitsurf_render::viewer::PageInput {
        title: &title,
        cage: mesh,
        topology,
        scheme: run.scheme.as_ref(),
        surface: &run.surface,
        levels: LEVELS,
        shown: run
            .polygons
            .iter()
            .zip(&run.fidelity)
            .map(|((_, mesh), fidelity)| limitsurf_render::viewer::Shown { mesh, fidelity })
            .collect(),
        refused: Vec::new(),
    })?;
    let path = dir.join("viewer.html");
    crate::outputs::bytes(&path, page.as_bytes())?;
    Ok(path)
}

/// What the plots need of each run.
fn runs_for_plots(runs: &[Run]) -> Vec<crate::commands::demo_plots::PlotRun<'_>> {
    runs.iter()
        .map(|r| crate::commands::demo_plots::PlotRun {
            slug: r.slug,
            title: &r.title,
            scheme: r.scheme.as_ref(),
            surface: &r.surface,
            fidelity: &r.fidelity,
            level: LEVELS,
        })
        .collect()
}
