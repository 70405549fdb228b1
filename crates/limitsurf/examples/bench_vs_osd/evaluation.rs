//! The evaluation rows: limitsurf's exact limit evaluator against OpenSubdiv on the
//! same points: position and first derivatives at every point (what Bfr's `Evaluate`
//! is asked for here), with limitsurf's unit normal on top (`Derivatives::First`).
//!
//! * **a** regular: 200 000 uniform points on the torus 64×64 (every face regular);
//! * **b** EV faces, Catmull-Clark: 100 000 points on the 8 faces of `fan(8, 4)` at its
//!   valence-8 centre, u and v log-uniform in [1e-6, 1] from the centre's corner (most
//!   points are deep: many levels below the base mesh);
//! * **c** the same points under the bounded scheme, λ = 0.9; OpenSubdiv has no tuned
//!   schemes, so its counterpart is Catmull-Clark on the same points (b's run);
//! * **d** mixed: 100 000 uniform points on every face of `octagon_torus(4, 3)`
//!   (valence-8 and valence-3 vertices next to each other);
//! * **e** n-gons: 50 000 uniform points on `prism(6)` (two hexagons, in OpenSubdiv's
//!   quad sub-face layout);
//! * **pole valence n**, n = 8, 64, 360: 2 000 uniform points on `pole(n, 2)`, against
//!   Bfr's default only, so that the growth with the valence shows.
//!
//! limitsurf: `Evaluator::new` (median of R builds) and `evaluate_many_into` into one
//! reused buffer (median of R runs), on a one-thread pool (the row's seconds, as
//! OpenSubdiv runs single-threaded) and on rayon's global pool. OpenSubdiv: Bfr with
//! its default approximation levels and with level 10, and a level-10 patch table
//! (see `eval_osd.rs`).

use super::args::Section;
use super::common::{median, since, write_obj, Error, OSD_BOUNDARY};
use super::eval_osd::{self, Method, Theirs, BFR_DEFAULT, EXACT_DEPTH};
use super::points::{sets, Set};
use super::report::{fixed, Row, Table};
use limitsurf::eval::{Derivatives, EvalOptions, Evaluator, LimitSample};
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use serde_json::json;
use std::hint::black_box;
use std::time::Instant;

struct Ours {
    build_s: f64,
    eval_s: f64,
    eval_1t_s: f64,
    /// `None` where the point failed.
    samples: Vec<Option<LimitSample>>,
    errors: usize,
    first_error: Option<String>,
    non_finite: usize,
    isolation_level: usize,
    irregular_vertices: usize,
    templates: usize,
    max_depth: u32,
    mean_depth: f64,
}

fn finite(s: &LimitSample) -> bool {
    [s.position, s.du, s.dv, s.normal]
        .iter()
        .flatten()
        .all(|x| x.is_finite())
}

/// The set's scheme, and the evaluator options every limitsurf row uses.
fn scheme_and_options(set: &Set) -> Result<(Box<dyn Scheme>, EvalOptions), Error> {
    let scheme: Box<dyn Scheme> = match set.bounded {
        None => Box::new(CatmullClark),
        Some(l) => Box::new(Bounded::new(l)?),
    };
    let options = EvalOptions::default()
        .with_isolation(super::args::isolation())
        .with_derivatives(Derivatives::First);
    Ok((scheme, options))
}

fn measure_ours(set: &Set, reps: u32, one_thread: &rayon::ThreadPool) -> Result<Ours, Error> {
    let (scheme, options) = scheme_and_options(set)?;
    let mut build = Vec::new();
    let mut evaluator = None;
    for _ in 0..reps {
        let t0 = Instant::now();
        let e = Evaluator::new(&set.mesh, scheme.as_ref(), &options)?;
        build.push(since(t0));
        // The previous evaluator is dropped here, outside the timed span.
        evaluator = Some(e);
    }
    let ev = evaluator.ok_or("no repetitions")?;

    // First run: the results (and a warm-up).
    let mut errors = 0;
    let mut first_error = None;
    let samples: Vec<Option<LimitSample>> = ev
        .evaluate_many(&set.points)
        .into_iter()
        .zip(&set.points)
        .map(|(r, p)| {
            r.map_err(|e| {
                errors += 1;
                first_error.get_or_insert_with(|| format!("{p:?}: {e}"));
            })
            .ok()
        })
        .collect();
    let ok: Vec<&LimitSample> = samples.iter().flatten().collect();
    // `None`: rayon's global pool.
    let timed = |pool: Option<&rayon::ThreadPool>| {
        let mut t = Vec::new();
        let mut out = Vec::new();
        for _ in 0..reps {
            let t0 = Instant::now();
            match pool {
                Some(p) => p.install(|| ev.evaluate_many_into(black_box(&set.points), &mut out)),
                None => ev.evaluate_many_into(black_box(&set.points), &mut out),
            }
            t.push(since(t0));
            black_box(&out);
        }
        median(t)
    };
    Ok(Ours {
        build_s: median(build),
        eval_s: timed(None),
        eval_1t_s: timed(Some(one_thread)),
        non_finite: ok.iter().filter(|s| !finite(s)).count(),
        max_depth: ok.iter().map(|s| s.depth).max().unwrap_or(0),
        mean_depth: ok.iter().map(|s| f64::from(s.depth)).sum::<f64>() / ok.len().max(1) as f64,
        samples,
        errors,
        first_error,
        isolation_level: ev.isolation_level(),
        irregular_vertices: ev.irregular_vertex_count(),
        templates: ev.template_count(),
    })
}

fn scheme_name(set: &Set) -> String {
    set.bounded
        .map_or("Catmull-Clark".to_string(), |l| format!("bounded λ = {l}"))
}

fn mpts(points: usize, seconds: Option<f64>) -> String {
    fixed(seconds.map(|s| points as f64 / s / 1e6), 3)
}

fn sci(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |v| format!("{v:.1e}"))
}

/// One row: set `set` (limitsurf `ours`) against `theirs` (method `m`); the values
/// are compared only where OpenSubdiv ran the same scheme (no twin).
fn row(set: &Set, ours: &Ours, m: &Method, theirs: Option<&Theirs>, threads: usize) -> Row {
    let n = set.points.len();
    let comparable = set.twin.is_none();
    let dp = theirs.filter(|_| comparable).map(|t| t.max_dp);
    let shallow = theirs.filter(|_| comparable).and_then(|t| t.shallow);
    let dd = theirs.filter(|_| comparable).map(|t| t.max_dd_rel);
    let theirs_s = theirs.map(|t| t.eval_s);
    // With the build for the whole-command rows.
    let pool_s = ours.eval_s + if set.whole { ours.build_s } else { 0.0 };
    let (a, b, what) = if set.whole {
        (
            ours.build_s + ours.eval_1t_s,
            theirs.map(|t| t.setup_s + t.eval_s),
            "Evaluator::new + evaluate_many_into on a 1-thread pool",
        )
    } else {
        (
            ours.eval_1t_s,
            theirs_s,
            "Evaluator::evaluate_many_into on a 1-thread pool",
        )
    };
    Row::new(format!("eval {} vs {}", set.label, m.name), Some(a), b)
        .measures(format!(
            "{what} | {}{}",
            m.measures(),
            if set.whole { ", setup + eval" } else { "" }
        ))
        .cell(n.to_string())
        .cell(format!("{:.4}", ours.build_s))
        .cell(fixed(theirs.map(|t| t.setup_s), 4))
        .cell(mpts(n, Some(ours.eval_1t_s)))
        .cell(mpts(n, Some(ours.eval_s)))
        .cell(mpts(n, theirs_s))
        .cell(fixed(
            theirs.and_then(|t| t.points_per_s_cached).map(|p| p / 1e6),
            3,
        ))
        .cell(fixed(b.map(|t| pool_s / t), 2))
        .cell(sci(dp))
        .cell(shallow.map_or("—".to_string(), |(p, d)| format!("{p:.1e} / {d:.1e}")))
        .cell(sci(dd))
        .field("set", set.label.clone())
        .field("mesh", set.mesh_name.clone())
        .field("scheme", scheme_name(set))
        .field("opensubdiv_method", m.name)
        .field("points", n)
        .field("limitsurf_build_seconds", ours.build_s)
        .field("limitsurf_seconds_global_pool", pool_s)
        .field("limitsurf_eval_seconds_1_thread", ours.eval_1t_s)
        .field("limitsurf_eval_seconds_global_pool", ours.eval_s)
        .field("opensubdiv_eval_seconds", json!(theirs_s))
        .field("rayon_threads", threads)
        .field(
            "ratio_global_pool_over_osd_time",
            json!(b.map(|t| pool_s / t)),
        )
        .field(
            "limitsurf_mpoints_per_s_1_thread",
            n as f64 / ours.eval_1t_s / 1e6,
        )
        .field(
            "limitsurf_mpoints_per_s_global_pool",
            n as f64 / ours.eval_s / 1e6,
        )
        .field("opensubdiv_setup_seconds", json!(theirs.map(|t| t.setup_s)))
        .field(
            "opensubdiv_mpoints_per_s",
            json!(theirs.map(|t| t.points_per_s / 1e6)),
        )
        .field(
            "opensubdiv_mpoints_per_s_cached",
            json!(theirs.and_then(|t| t.points_per_s_cached).map(|p| p / 1e6)),
        )
        .field("max_abs_dp", json!(dp))
        .field("max_abs_dp_depth_le_10", json!(shallow.map(|s| s.0)))
        .field("max_rel_dd_depth_le_10", json!(shallow.map(|s| s.1)))
        .field("max_rel_dd", json!(dd))
        .field("limitsurf_errors", ours.errors)
        .field("limitsurf_non_finite", ours.non_finite)
}

fn describe(set: &Set, ours: &Ours, threads: usize) -> String {
    format!(
        "* {}: {}, {}; isolation level {}, {} irregular vertices, {} templates; point \
         depth mean {:.1}, max {}; build {:.4} s, evaluate_many_into {:.4} s ({threads} \
         threads) / {:.4} s (1 thread); errors {}, non-finite samples {}{}",
        set.label,
        set.mesh_name,
        scheme_name(set),
        ours.isolation_level,
        ours.irregular_vertices,
        ours.templates,
        ours.mean_depth,
        ours.max_depth,
        ours.build_s,
        ours.eval_s,
        ours.eval_1t_s,
        ours.errors,
        ours.non_finite,
        ours.first_error
            .as_ref()
            .map_or_else(String::new, |e| format!(" (first: {e})"))
    )
}

/// OpenSubdiv's results for every method of `set` (errors kept per method).
fn measure_theirs(
    set: &Set,
    ours: &Ours,
    reps: u32,
) -> Result<Vec<Result<Theirs, String>>, String> {
    let obj = write_obj(&set.mesh)?;
    Ok(set
        .methods
        .iter()
        .map(|m| eval_osd::measure(&obj.0, &set.points, &ours.samples, m, OSD_BOUNDARY, reps))
        .collect())
}

pub fn table(reps: u32, osd: &Result<(), String>) -> Result<(Table, Vec<String>), Error> {
    let threads = rayon::current_num_threads();
    let one_thread = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let mut table = Table::new(Section::Eval, "Evaluation: exact limit points");
    table.intro.push(format!(
        "Every point with position and first derivatives on both sides (limitsurf: \
         Derivatives::First, which adds the unit normal), boundary {OSD_BOUNDARY}, double \
         precision. limitsurf s \
         = evaluate_many_into on one thread, into one reused buffer; OpenSubdiv runs \
         single-threaded. Mpts/s = points / median seconds of one evaluation of the whole \
         set. Build = Evaluator::new (isolating refinement + templates); OSD setup = refiner \
         + Bfr factory, or adaptive refinement + patch table + local points. Bfr's eval \
         includes creating each face's surface on first use (\"cached\": surfaces prebuilt). \
         The pole rows time the whole evaluation, as one `limitsurf eval` runs it: \
         limitsurf s = build + evaluation, OpenSubdiv s = setup + evaluation."
    ));
    let t_col = format!("limitsurf Mpts/s ({threads} threads)");
    table.columns = [
        "points",
        "limitsurf build s",
        "OSD setup s",
        "limitsurf Mpts/s (1 thread)",
        &t_col,
        "OSD Mpts/s",
        "OSD Mpts/s, Bfr cached",
        &format!("ratio ({threads} threads)"),
        "max \\|ΔP\\|",
        &format!("max \\|ΔP\\| / rel. \\|Δdu\\|, \\|Δdv\\|, depth ≤ {EXACT_DEPTH}"),
        "max rel. \\|Δdu\\|, \\|Δdv\\|",
    ]
    .map(String::from)
    .to_vec();
    let mut problems = Vec::new();
    let sets = sets();
    let mut theirs_of: Vec<Result<Vec<Result<Theirs, String>>, String>> = Vec::new();
    table.notes.push("Sets:".to_string());
    for set in &sets {
        eprintln!("eval: {}, {} points ...", set.label, set.points.len());
        let ours = measure_ours(set, reps, &one_thread)?;
        if ours.errors > 0 || ours.non_finite > 0 {
            problems.push(format!("eval {}: some points failed", set.label));
        }
        let theirs = match (set.twin, osd) {
            (_, Err(e)) => Err(format!("OpenSubdiv missing: {e}")),
            (Some(_), Ok(())) => Ok(Vec::new()),
            (None, Ok(())) => measure_theirs(set, &ours, reps),
        };
        let results = match set.twin {
            Some(t) => &theirs_of[t],
            None => &theirs,
        };
        match results {
            Err(e) => table
                .rows
                .push(row(set, &ours, &BFR_DEFAULT, None, threads).note(e.clone())),
            Ok(list) => {
                for (m, r) in set.methods.iter().zip(list) {
                    let mut r_row = row(set, &ours, m, r.as_ref().ok(), threads);
                    if let Err(e) = r {
                        problems.push(format!("eval {} vs {}: {e}", set.label, m.name));
                        r_row = r_row.note(format!("OpenSubdiv error: {e}"));
                    } else if set.twin.is_some() {
                        r_row = r_row.note(
                            "OpenSubdiv has no tuned schemes: its figures are Catmull-Clark on \
                             the same mesh and points (set b's run), the nearest equivalent; \
                             |Δ| not comparable (different surfaces)",
                        );
                    }
                    table.rows.push(r_row);
                }
            }
        }
        table.notes.push(describe(set, &ours, threads));
        theirs_of.push(theirs);
    }
    table.notes.push(String::new());
    table.notes.push(format!(
        "|Δ| = largest Euclidean distance between limitsurf's and OpenSubdiv's limit \
         positions (rel. |Δd|: derivatives, relative to OpenSubdiv's, points at an EV \
         itself excluded). Bfr's defaults and the level-{EXACT_DEPTH} Gregory end caps \
         approximate the surface near extraordinary vertices; limitsurf is exact there. \
         \"depth ≤ {EXACT_DEPTH}\": only the points limitsurf resolves within \
         {EXACT_DEPTH} levels of the base mesh, where OpenSubdiv's level-{EXACT_DEPTH} \
         methods are exact B-spline patches too."
    ));
    Ok((table, problems))
}

/// `--profile-eval SET`: limitsurf's evaluation of one set alone, on one thread, `reps`
/// times into one reused buffer (the build once, before), so that a profiler sees only
/// the evaluation. `SET` is a set's letter (`a` … `e`) or `pole8`, `pole64`, `pole360`.
pub fn profile(set: &str, reps: u32) -> Result<String, Error> {
    let sets = sets();
    let wanted = |s: &&Set| match set.strip_prefix("pole") {
        Some(n) => s.label == format!("pole valence {n}"),
        None => s.label.split('.').next() == Some(set),
    };
    let set = sets.iter().find(wanted).ok_or_else(|| {
        format!("--profile-eval: no set {set:?} (a, b, c, d, e, pole8, pole64, pole360)")
    })?;
    let (scheme, options) = scheme_and_options(set)?;
    let ev = Evaluator::new(&set.mesh, scheme.as_ref(), &options)?;
    let one_thread = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let mut out = Vec::new();
    let mut times = Vec::new();
    for _ in 0..reps.max(1) {
        let t0 = Instant::now();
        one_thread.install(|| ev.evaluate_many_into(black_box(&set.points), &mut out));
        times.push(since(t0));
    }
    let errors = out.iter().filter(|r| r.is_err()).count();
    let best = times.iter().copied().fold(f64::INFINITY, f64::min);
    Ok(format!(
        "{}: {} points × {} runs on one thread, median {:.4} s, fastest {:.4} s ({:.3} Mpts/s), {errors} errors",
        set.label,
        set.points.len(),
        times.len(),
        median(times.clone()),
        best,
        set.points.len() as f64 / best / 1e6,
    ))
}
