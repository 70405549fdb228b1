//! limitsurf's exact limit evaluator against OpenSubdiv 3.5, on the same points, in the
//! same run.
//!
//! ```text
//! cargo run --release -p limitsurf --example bench_eval_vs_osd [-- --reps R]
//! ```
//!
//! Point sets (position and first and second derivatives at every point):
//!
//! * **a** regular: 200 000 uniform points on the torus 64×64 (every face regular);
//! * **b** EV faces, Catmull-Clark: 100 000 points on the 8 faces of `fan(8, 4)` at its
//!   valence-8 centre, u and v log-uniform in [1e-6, 1] from the centre's corner (most
//!   points are deep: many levels below the base mesh);
//! * **c** the same points under the bounded scheme, λ = 0.9 (limitsurf only:
//!   OpenSubdiv has no tuned schemes);
//! * **d** mixed: 100 000 uniform points on every face of `octagon_torus(4, 3)`
//!   (valence-8 and valence-3 vertices next to each other);
//! * **e** n-gons: 50 000 uniform points on `prism(6)` (two hexagons, in OpenSubdiv's
//!   quad sub-face layout).
//!
//! limitsurf: `Evaluator::new` (median of R builds) and `Evaluator::evaluate_many_into`
//! (median of R runs) on rayon's global pool and on a one-thread pool. OpenSubdiv, through
//! `tests/oracle/osd_oracle.cpp eval` (single-threaded, double precision): `Bfr::Surface`
//! with its default approximation levels and with level 10, and a `Far::PatchTable`
//! (Gregory end caps) adaptively refined to isolation level 10; setup and evaluation
//! medians over R runs, from the oracle's JSON. One more oracle run per method prints
//! its values, whose largest distance from limitsurf's positions is reported. Without
//! the oracle (no g++ or libosd-dev) only the limitsurf columns are printed.

#[path = "../tests/common/oracle.rs"]
mod oracle;

use limitsurf::eval::{EvalOptions, Evaluator, LimitSample};
use limitsurf::mesh::PolyMesh;
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::shapes::{fan, octagon_torus, prism, torus};
use serde_json::Value;
use std::hint::black_box;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

const DEFAULT_REPS: u32 = 5;
/// OpenSubdiv's name of `EvalOptions::default()`'s boundary rule.
const OSD_BOUNDARY: &str = "edge-only";
const BOUNDED_LAMBDA: f64 = 0.9;
/// OpenSubdiv's level for its exact-where-regular methods (Bfr and patch table).
const EXACT_DEPTH: u32 = 10;

type Point = (usize, f64, f64);
type Error = Box<dyn std::error::Error>;

// ------------------------------------------------------------- points ---

/// SplitMix64: small, fast, reproducible.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }

    /// Log-uniform in (10^-decades, 1].
    fn log_uniform(&mut self, decades: f64) -> f64 {
        10f64.powf(-decades * self.unit())
    }
}

/// Tiles per row of OpenSubdiv's quad sub-face layout of an n-gon.
fn subface_dim(n: usize) -> usize {
    match n {
        0..=4 => 2,
        5..=9 => 3,
        _ => 1 + (n - 1).isqrt(),
    }
}

/// Uniform (u, v) on a face of `n` corners: the unit square, or a uniformly chosen
/// quad sub-face [a, a + ½] × [b, b + ½].
fn uniform_uv(rng: &mut Rng, n: usize) -> (f64, f64) {
    let (s, t) = (rng.unit(), rng.unit());
    if n == 4 {
        return (s, t);
    }
    let d = subface_dim(n);
    let i = rng.below(n);
    ((i % d) as f64 + 0.5 * s, (i / d) as f64 + 0.5 * t)
}

fn uniform_points(mesh: &PolyMesh, count: usize, rng: &mut Rng) -> Vec<Point> {
    let sizes: Vec<usize> = mesh.faces().map(<[u32]>::len).collect();
    (0..count)
        .map(|_| {
            let f = rng.below(sizes.len());
            let (u, v) = uniform_uv(rng, sizes[f]);
            (f, u, v)
        })
        .collect()
}

/// Points on the quads at vertex `centre`, offsets from its corner log-uniform over
/// `decades` decades.
fn corner_points(
    mesh: &PolyMesh,
    centre: u32,
    count: usize,
    decades: f64,
    rng: &mut Rng,
) -> Vec<Point> {
    let faces: Vec<(usize, usize)> = mesh
        .faces()
        .enumerate()
        .filter(|(_, f)| f.len() == 4)
        .filter_map(|(i, f)| f.iter().position(|&v| v == centre).map(|c| (i, c)))
        .collect();
    assert!(!faces.is_empty(), "no quad touches vertex {centre}");
    (0..count)
        .map(|_| {
            let (f, corner) = faces[rng.below(faces.len())];
            let (x, y) = (rng.log_uniform(decades), rng.log_uniform(decades));
            // Corners (0,0), (1,0), (1,1), (0,1).
            let u = if corner == 1 || corner == 2 {
                1.0 - x
            } else {
                x
            };
            let v = if corner >= 2 { 1.0 - y } else { y };
            (f, u, v)
        })
        .collect()
}

// ------------------------------------------------------------- limitsurf ---

#[derive(Debug, Clone, Copy)]
enum SchemeChoice {
    CatmullClark,
    Bounded(f64),
}

impl SchemeChoice {
    fn build(self) -> Result<Box<dyn Scheme>, Error> {
        Ok(match self {
            SchemeChoice::CatmullClark => Box::new(CatmullClark),
            SchemeChoice::Bounded(l) => Box::new(Bounded::new(l)?),
        })
    }

    /// OpenSubdiv implements Catmull-Clark only.
    fn osd_can(self) -> bool {
        matches!(self, SchemeChoice::CatmullClark)
    }

    fn name(self) -> String {
        match self {
            SchemeChoice::CatmullClark => "Catmull-Clark".to_string(),
            SchemeChoice::Bounded(l) => format!("bounded λ = {l}"),
        }
    }
}

struct Set {
    label: &'static str,
    mesh_name: &'static str,
    mesh: PolyMesh,
    scheme: SchemeChoice,
    points: Vec<Point>,
}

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

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn since(t0: Instant) -> f64 {
    t0.elapsed().as_secs_f64()
}

fn finite(s: &LimitSample) -> bool {
    [s.position, s.du, s.dv, s.duu, s.duv, s.dvv, s.normal]
        .iter()
        .flatten()
        .all(|x| x.is_finite())
}

fn measure_ours(set: &Set, reps: u32, one_thread: &rayon::ThreadPool) -> Result<Ours, Error> {
    let scheme = set.scheme.build()?;
    let options = EvalOptions::default();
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
    let results = ev.evaluate_many(&set.points);
    let mut errors = 0;
    let mut first_error = None;
    let samples: Vec<Option<LimitSample>> = results
        .into_iter()
        .zip(&set.points)
        .map(|(r, p)| match r {
            Ok(s) => Some(s),
            Err(e) => {
                errors += 1;
                first_error.get_or_insert_with(|| format!("{p:?}: {e}"));
                None
            }
        })
        .collect();
    let ok: Vec<&LimitSample> = samples.iter().flatten().collect();
    let non_finite = ok.iter().filter(|s| !finite(s)).count();
    let max_depth = ok.iter().map(|s| s.depth).max().unwrap_or(0);
    let mean_depth = ok.iter().map(|s| f64::from(s.depth)).sum::<f64>() / ok.len().max(1) as f64;

    // Into one buffer reused between runs, as OpenSubdiv's callers write into arrays
    // they allocated beforehand (`evaluate_many_into`).
    let timed = |pool: Option<&rayon::ThreadPool>| {
        let mut t = Vec::new();
        let mut out = Vec::new();
        for _ in 0..reps {
            let t0 = Instant::now();
            match pool {
                Some(p) => p.install(|| ev.evaluate_many_into(black_box(&set.points), &mut out)),
                None => ev.evaluate_many_into(black_box(&set.points), &mut out),
            };
            t.push(since(t0));
            black_box(&out);
        }
        median(t)
    };
    let eval_s = timed(None);
    let eval_1t_s = timed(Some(one_thread));
    Ok(Ours {
        build_s: median(build),
        eval_s,
        eval_1t_s,
        samples,
        errors,
        first_error,
        non_finite,
        isolation_level: ev.isolation_level(),
        irregular_vertices: ev.irregular_vertex_count(),
        templates: ev.template_count(),
        max_depth,
        mean_depth,
    })
}

// ------------------------------------------------------------ OpenSubdiv ---

struct Method {
    name: &'static str,
    method: &'static str,
    level: Option<u32>,
}

const METHODS: [Method; 3] = [
    Method {
        name: "Bfr default",
        method: "bfr",
        level: None,
    },
    Method {
        name: "Bfr level 10",
        method: "bfr",
        level: Some(EXACT_DEPTH),
    },
    Method {
        name: "patch level 10",
        method: "patch",
        level: Some(EXACT_DEPTH),
    },
];

struct Theirs {
    setup_s: f64,
    eval_s: f64,
    points_per_s: f64,
    points_per_s_cached: Option<f64>,
    /// Largest |P_limitsurf − P_osd| (Euclidean, absolute).
    max_dp: f64,
    /// `max_dp` and `max_dd_rel` over the points limitsurf resolved at most
    /// [`EXACT_DEPTH`] levels down, where OpenSubdiv's level-10 methods are exact B-spline
    /// patches too (level-10 methods only).
    shallow: Option<(f64, f64)>,
    /// Largest |Δ du|, |Δ dv| relative to OpenSubdiv's |du|, |dv| (points at an
    /// irregular vertex excluded).
    max_dd_rel: f64,
}

fn dist(a: &[f64; 3], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

fn norm(a: &[f64]) -> f64 {
    a.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn measure_osd(
    obj: &Path,
    set: &Set,
    ours: &Ours,
    m: &Method,
    reps: u32,
) -> Result<Theirs, String> {
    let line = oracle::oracle_eval_bench(obj, &set.points, OSD_BOUNDARY, m.method, m.level, reps)?;
    let raw: Value =
        serde_json::from_str(&line).map_err(|e| format!("oracle JSON {line:?}: {e}"))?;
    let num = |k: &str| {
        raw[k]
            .as_f64()
            .ok_or_else(|| format!("oracle JSON has no number {k:?}: {line}"))
    };
    let rows = oracle::oracle_eval(obj, &set.points, OSD_BOUNDARY, m.method, m.level)?;
    let (mut max_dp, mut max_dd_rel) = (0.0f64, 0.0f64);
    let mut shallow: Option<(f64, f64)> = None;
    for (s, row) in ours.samples.iter().zip(&rows) {
        let Some(s) = s else { continue };
        let dp = dist(&s.position, &row[0..3]);
        let dd = if s.at_irregular_vertex {
            0.0
        } else {
            [(&s.du, &row[3..6]), (&s.dv, &row[6..9])]
                .iter()
                .map(|(d, r)| dist(d, r) / norm(r).max(f64::MIN_POSITIVE))
                .fold(0.0, f64::max)
        };
        max_dp = max_dp.max(dp);
        max_dd_rel = max_dd_rel.max(dd);
        if s.depth <= EXACT_DEPTH && m.level == Some(EXACT_DEPTH) {
            let (p, d) = shallow.unwrap_or_default();
            shallow = Some((p.max(dp), d.max(dd)));
        }
    }
    Ok(Theirs {
        setup_s: num("setup_s")?,
        eval_s: num("eval_s")?,
        points_per_s: num("points_per_s")?,
        points_per_s_cached: raw["points_per_s_cached"].as_f64(),
        max_dp,
        shallow,
        max_dd_rel,
    })
}

// ------------------------------------------------------------- printing ---

fn mpts(points: usize, seconds: f64) -> String {
    format!("{:.3}", points as f64 / seconds / 1e6)
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".to_string())
}

fn sets() -> Result<Vec<Set>, Error> {
    let mut rng = Rng(0x5eed_2024);
    let torus = torus(64, 64);
    let regular = uniform_points(&torus, 200_000, &mut rng);
    let fan = fan(8, 4);
    let deep = corner_points(&fan, 0, 100_000, 6.0, &mut rng);
    let mixed_mesh = octagon_torus(4, 3);
    let mixed = uniform_points(&mixed_mesh, 100_000, &mut rng);
    let prism = prism(6);
    let ngons = uniform_points(&prism, 50_000, &mut rng);
    Ok(vec![
        Set {
            label: "a. regular",
            mesh_name: "torus 64×64",
            mesh: torus,
            scheme: SchemeChoice::CatmullClark,
            points: regular,
        },
        Set {
            label: "b. EV faces, CC",
            mesh_name: "fan(8, 4), faces at the centre, u, v log-uniform in [1e-6, 1]",
            mesh: fan.clone(),
            scheme: SchemeChoice::CatmullClark,
            points: deep.clone(),
        },
        Set {
            label: "c. EV faces, bounded λ = 0.9",
            mesh_name: "fan(8, 4), the points of b",
            mesh: fan,
            scheme: SchemeChoice::Bounded(BOUNDED_LAMBDA),
            points: deep,
        },
        Set {
            label: "d. mixed",
            mesh_name: "octagon_torus(4, 3), uniform on all faces",
            mesh: mixed_mesh,
            scheme: SchemeChoice::CatmullClark,
            points: mixed,
        },
        Set {
            label: "e. n-gons",
            mesh_name: "prism(6), uniform on all faces (hexagons: quad sub-faces)",
            mesh: prism,
            scheme: SchemeChoice::CatmullClark,
            points: ngons,
        },
    ])
}

fn parse_reps() -> Result<Option<u32>, String> {
    let mut reps = DEFAULT_REPS;
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--reps" => {
                let v = it.next().ok_or("--reps needs a value")?;
                reps = v
                    .parse()
                    .ok()
                    .filter(|&r| r > 0)
                    .ok_or_else(|| format!("--reps: expected a positive integer, got {v:?}"))?;
            }
            "-h" | "--help" => return Ok(None),
            other => return Err(format!("unknown argument {other:?}; usage: [--reps R]")),
        }
    }
    Ok(Some(reps))
}

fn run(reps: u32) -> Result<bool, Error> {
    let threads = rayon::current_num_threads();
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let one_thread = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let profile = if cfg!(debug_assertions) {
        "debug (timings meaningless: use --release)"
    } else {
        "release"
    };
    println!("# limitsurf exact evaluation vs OpenSubdiv 3.5 (Bfr, patch table)");
    println!();
    println!(
        "machine: {cores} logical CPUs ({}), rayon threads: {threads}, build: {profile}, \
         reps: {reps} (medians); OpenSubdiv single-threaded, double precision; boundary \
         {OSD_BOUNDARY}; every point with first and second derivatives",
        cpu_model()
    );
    println!();
    let oracle = oracle::oracle_binary();
    let sets = sets()?;
    let mut all_ok = true;
    let mut rows = Vec::new();
    for set in &sets {
        eprintln!("{}: {} points ...", set.label, set.points.len());
        let ours = measure_ours(set, reps, &one_thread)?;
        all_ok &= ours.errors == 0 && ours.non_finite == 0;
        let theirs: Result<Vec<Result<Theirs, String>>, String> = match &oracle {
            Err(e) => Err(e.clone()),
            Ok(_) if !set.scheme.osd_can() => Err(format!(
                "OpenSubdiv cannot evaluate tuned schemes ({})",
                set.scheme.name()
            )),
            Ok(_) => {
                let obj = oracle::scratch_file("eval-mesh", "obj")?;
                limitsurf::io::write_mesh(&obj.0, &set.mesh)?;
                Ok(METHODS
                    .iter()
                    .map(|m| measure_osd(&obj.0, set, &ours, m, reps))
                    .collect())
            }
        };
        rows.push((set, ours, theirs));
    }

    let t_col = format!(
        "limitsurf Mpts/s ({threads} thread{})",
        if threads == 1 { "" } else { "s" }
    );
    match &oracle {
        Ok(_) => {
            println!(
                "| set | points | limitsurf build s | {t_col} | limitsurf Mpts/s (1 thread) | \
                 OSD Bfr default Mpts/s | OSD Bfr level 10 Mpts/s | OSD patch level 10 Mpts/s | \
                 max \\|Δ\\| vs Bfr default | max \\|Δ\\| vs patch level 10 |"
            );
            println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
        }
        Err(_) => {
            println!(
                "| set | points | limitsurf build s | {t_col} | limitsurf Mpts/s (1 thread) |"
            );
            println!("|---|---:|---:|---:|---:|");
        }
    }
    for (set, ours, theirs) in &rows {
        let n = set.points.len();
        print!(
            "| {} | {n} | {:.4} | {} | {} |",
            set.label,
            ours.build_s,
            mpts(n, ours.eval_s),
            mpts(n, ours.eval_1t_s)
        );
        if oracle.is_ok() {
            match theirs {
                Ok(t) => {
                    for r in t {
                        match r {
                            Ok(o) => print!(" {:.3} |", o.points_per_s / 1e6),
                            Err(_) => print!(" error |"),
                        }
                    }
                    for i in [0, 2] {
                        match &t[i] {
                            Ok(o) => print!(" {:.1e} |", o.max_dp),
                            Err(_) => print!(" error |"),
                        }
                    }
                }
                Err(_) => print!(" n/a: OSD has no tuned schemes | — | — | — | — |"),
            }
        }
        println!();
    }
    println!();
    if let Err(e) = &oracle {
        println!("OpenSubdiv columns missing: {e}");
        println!();
    }

    println!("Sets:");
    for (set, ours, _) in &rows {
        println!(
            "* {}: {}, {}; isolation level {}, {} irregular vertices, {} templates; \
             point depth mean {:.1}, max {}; build {:.4} s, evaluate_many {:.4} s \
             ({threads} threads) / {:.4} s (1 thread); errors {}, non-finite samples {}{}",
            set.label,
            set.mesh_name,
            set.scheme.name(),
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
        );
    }
    println!();

    if oracle.is_ok() {
        println!(
            "| set | OSD method | setup s | eval s | Mpts/s | Mpts/s, Bfr surfaces cached | \
             max \\|ΔP\\| | max \\|ΔP\\| / rel. \\|Δdu\\|, \\|Δdv\\|, depth ≤ {EXACT_DEPTH} | max rel. \\|Δdu\\|, \\|Δdv\\| |"
        );
        println!("|---|---|---:|---:|---:|---:|---:|---:|---:|");
        for (set, _, theirs) in &rows {
            let Ok(t) = theirs else { continue };
            for (m, r) in METHODS.iter().zip(t) {
                match r {
                    Ok(o) => println!(
                        "| {} | {} | {:.4} | {:.4} | {:.3} | {} | {:.1e} | {} | {:.1e} |",
                        set.label,
                        m.name,
                        o.setup_s,
                        o.eval_s,
                        o.points_per_s / 1e6,
                        o.points_per_s_cached
                            .map_or_else(|| "—".to_string(), |p| format!("{:.3}", p / 1e6)),
                        o.max_dp,
                        o.shallow
                            .map_or_else(|| "—".to_string(), |(p, d)| format!("{p:.1e} / {d:.1e}")),
                        o.max_dd_rel
                    ),
                    Err(e) => {
                        all_ok = false;
                        println!("| {} | {} | error: {e} | | | | | | |", set.label, m.name);
                    }
                }
            }
        }
        println!();
    }
    println!(
        "Mpts/s = points / median seconds of one evaluation of the whole set. limitsurf \
         build = Evaluator::new (isolating refinement + templates); OSD setup = refiner + \
         Bfr factory, or adaptive refinement + patch table + local points. OSD eval for \
         Bfr includes creating each face's surface on first use (\"cached\": surfaces \
         prebuilt). |Δ| = largest Euclidean distance between limitsurf's and OpenSubdiv's \
         limit positions; Bfr's defaults and the level-10 Gregory end caps approximate the \
         surface near extraordinary vertices, limitsurf is exact there. \"depth ≤ {EXACT_DEPTH}\": \
         only the points limitsurf resolves within {EXACT_DEPTH} levels of the base mesh, \
         where OpenSubdiv's level-{EXACT_DEPTH} methods are exact B-spline patches too."
    );
    Ok(all_ok)
}

fn main() -> ExitCode {
    let reps = match parse_reps() {
        Ok(Some(r)) => r,
        Ok(None) => {
            println!("usage: bench_eval_vs_osd [--reps R]  (runs per measurement, default 5)");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    match run(reps) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => {
            eprintln!("error: some points failed (see above)");
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
