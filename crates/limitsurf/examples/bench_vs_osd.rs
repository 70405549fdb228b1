//! limitsurf against OpenSubdiv 3.5 on the same meshes, in the same run.
//!
//! ```text
//! cargo run --release -p limitsurf --example bench_vs_osd [-- --reps R] [--json]
//! ```
//!
//! For each mesh (torus 100×100 and octagon torus 41×41, both to level 4) this times,
//! as medians over R runs (default 5):
//!
//! * limitsurf: base topology + plan construction (`Topology::new` +
//!   `RefinementPlan::new`), position application (`refine_positions`, on rayon's global
//!   pool and on a one-thread pool), the one-shot total (all of it in one timed span),
//!   and, for information, the limit plan and its application on the last level;
//! * OpenSubdiv (through the oracle in `tests/oracle/osd_oracle.cpp`, single-threaded):
//!   `TopologyRefinerFactory::Create` + `RefineUniform`, `PrimvarRefiner::Interpolate`
//!   through all levels, and the flat stencil table of the last level (build, one eval).
//!
//! Then the polygonizations (`bench_vs_osd/polygonize.rs`): `uniform`, `limit`, `exact`
//! and `bezier-triangles` under Catmull-Clark and `bounded:lambda=0.9` on TR-689's
//! Figure-1 shape at levels 4–6 and on the torus 100×100 at levels 2 and 3, each whole
//! `tessellate` call against OpenSubdiv's uniform refinement of the same cage to the same
//! level, its nearest counterpart.
//!
//! It checks that both libraries produce the same number of vertices and faces and
//! prints one Markdown table per mesh (or, with `--json`, one JSON object). Without the
//! oracle (no g++ or libosd-dev) it prints the limitsurf rows and says why OpenSubdiv is
//! missing.

#[path = "bench_vs_osd/polygonize.rs"]
mod polygonize;

#[path = "../tests/common/oracle.rs"]
mod oracle;

use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::{RefineBuffers, RefineOptions, RefinementPlan};
use limitsurf::scheme::CatmullClark;
use limitsurf::shapes::{octagon_torus, torus};
use serde_json::{json, Value};
use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

const LEVELS: usize = 4;
const DEFAULT_REPS: u32 = 5;
/// OpenSubdiv's name of `RefineOptions::default()`'s boundary rule.
const OSD_BOUNDARY: &str = "edge-only";

type Error = Box<dyn std::error::Error>;

struct Args {
    reps: u32,
    json: bool,
}

fn usage() -> String {
    "usage: bench_vs_osd [--reps R] [--json]\n  \
     --reps R  runs per measurement, medians reported (default 5)\n  \
     --json    print the figures as one JSON object instead of Markdown"
        .to_string()
}

fn parse_args() -> Result<Option<Args>, String> {
    let mut args = Args {
        reps: DEFAULT_REPS,
        json: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--reps" => {
                let v = it.next().ok_or("--reps needs a value")?;
                args.reps = v
                    .parse()
                    .ok()
                    .filter(|&r| r > 0)
                    .ok_or_else(|| format!("--reps: expected a positive integer, got {v:?}"))?;
            }
            "--json" => args.json = true,
            "-h" | "--help" => return Ok(None),
            other => return Err(format!("unknown argument {other:?}\n{}", usage())),
        }
    }
    Ok(Some(args))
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

/// Seconds since `t0`.
fn since(t0: Instant) -> f64 {
    t0.elapsed().as_secs_f64()
}

/// limitsurf's medians for one mesh.
struct Ours {
    vertices_out: usize,
    faces_out: usize,
    /// `Topology::new` alone (part of `plan`).
    base_topology: f64,
    /// `Topology::new` + `RefinementPlan::new`.
    plan: f64,
    /// `refine_into` (reused buffers) on rayon's global pool.
    positions: f64,
    /// `refine_into` (reused buffers) on a one-thread pool.
    positions_1t: f64,
    /// `refine_positions` (fresh buffers) on rayon's global pool.
    positions_fresh: f64,
    /// Topology + plan + positions in one timed span.
    one_shot: f64,
    /// `LimitPlan::new` on the last level.
    limit_plan: f64,
    /// `LimitPlan::apply` on the last level.
    limit_apply: f64,
}

fn measure_limitsurf(mesh: &PolyMesh, reps: u32) -> Result<Ours, Error> {
    let options = RefineOptions::default();
    let one_thread = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let mut t = [(); 8].map(|_| Vec::with_capacity(reps as usize));
    let mut counts = (0, 0);
    for _ in 0..reps {
        // (a) base topology + plan.
        let t0 = Instant::now();
        let topology = Topology::new(mesh)?;
        let base = since(t0);
        let plan = RefinementPlan::new(&topology, &CatmullClark, LEVELS, &options)?;
        let plan_s = since(t0);
        drop(topology);

        // (b) positions: into reused buffers (as OpenSubdiv's Interpolate writes into
        // buffers allocated outside its timed region), on all threads and on one; and
        // once into fresh buffers.
        let t0 = Instant::now();
        let positions = plan.refine_positions(&mesh.positions)?;
        let fresh_s = since(t0);
        black_box(&positions);
        drop(positions);
        let mut buffers = RefineBuffers::default();
        plan.refine_into(&mesh.positions, &mut buffers)?;
        let t0 = Instant::now();
        black_box(plan.refine_into(&mesh.positions, &mut buffers)?);
        let pos_s = since(t0);
        let t0 = Instant::now();
        one_thread.install(|| {
            plan.refine_into(&mesh.positions, &mut buffers)
                .map(|p| black_box(p.len()))
        })?;
        let pos1_s = since(t0);
        let positions = plan.refine_positions(&mesh.positions)?;

        // Limit of the last level (limitsurf only: the oracle does not time Limit).
        let last = plan.topology(LEVELS);
        counts = (last.vertex_count(), last.face_count());
        let t0 = Instant::now();
        let limit_plan = LimitPlan::new(last, &CatmullClark, &options)?;
        let lplan_s = since(t0);
        let t0 = Instant::now();
        let frame = limit_plan.apply(&positions)?;
        let lapply_s = since(t0);
        black_box(&frame);
        drop((frame, limit_plan, positions, plan));

        // (c) one shot, as a caller who refines once would run it.
        let t0 = Instant::now();
        let topology = Topology::new(mesh)?;
        let plan = RefinementPlan::new(&topology, &CatmullClark, LEVELS, &options)?;
        let positions = plan.refine_positions(&mesh.positions)?;
        let one_s = since(t0);
        black_box(&positions);
        drop((positions, plan, topology));

        for (v, x) in t.iter_mut().zip([
            base, plan_s, pos_s, pos1_s, fresh_s, one_s, lplan_s, lapply_s,
        ]) {
            v.push(x);
        }
    }
    let [base, plan, positions, positions_1t, positions_fresh, one_shot, limit_plan, limit_apply] =
        t.map(median);
    Ok(Ours {
        vertices_out: counts.0,
        faces_out: counts.1,
        base_topology: base,
        plan,
        positions,
        positions_1t,
        positions_fresh,
        one_shot,
        limit_plan,
        limit_apply,
    })
}

/// OpenSubdiv's medians for one mesh, as the oracle reports them.
struct Theirs {
    topology: f64,
    stencil_table: f64,
    interpolate: f64,
    stencil_eval: f64,
    vertices_out: usize,
    faces_out: usize,
    raw: Value,
}

fn measure_osd(mesh: &PolyMesh, reps: u32) -> Result<Theirs, String> {
    let positions: Vec<[f64; 3]> = (0..mesh.vertex_count()).map(|v| mesh.position(v)).collect();
    let faces: Vec<Vec<u32>> = mesh.faces().map(<[u32]>::to_vec).collect();
    let line = oracle::oracle_bench(&positions, &faces, LEVELS as u32, reps, OSD_BOUNDARY)?;
    let raw: Value =
        serde_json::from_str(&line).map_err(|e| format!("oracle JSON {line:?}: {e}"))?;
    let num = |k: &str| {
        raw[k]
            .as_f64()
            .ok_or_else(|| format!("oracle JSON has no number {k:?}: {line}"))
    };
    Ok(Theirs {
        topology: num("topology_seconds")?,
        stencil_table: num("stencil_table_seconds")?,
        interpolate: num("interpolate_seconds")?,
        stencil_eval: num("stencil_eval_seconds")?,
        vertices_out: num("vertices_out")? as usize,
        faces_out: num("faces_out")? as usize,
        raw,
    })
}

/// One row of the table; `None` where a library has no counterpart.
struct Row {
    name: &'static str,
    ours: Option<f64>,
    theirs: Option<f64>,
    what: &'static str,
}

fn rows(ours: &Ours, theirs: Option<&Theirs>) -> Vec<Row> {
    let t = |f: fn(&Theirs) -> f64| theirs.map(f);
    vec![
        Row {
            name: "topology (plan)",
            ours: Some(ours.plan),
            theirs: t(|o| o.topology),
            what: "Topology::new + RefinementPlan::new | TopologyRefinerFactory::Create + RefineUniform",
        },
        Row {
            name: "positions",
            ours: Some(ours.positions),
            theirs: t(|o| o.interpolate),
            what: "refine_into, reused buffers (rayon pool) | PrimvarRefiner::Interpolate, all levels",
        },
        Row {
            name: "positions, 1 thread",
            ours: Some(ours.positions_1t),
            theirs: t(|o| o.interpolate),
            what: "refine_into, reused buffers (1-thread pool) | PrimvarRefiner::Interpolate, all levels",
        },
        Row {
            name: "positions, fresh buffers",
            ours: Some(ours.positions_fresh),
            theirs: None,
            what: "refine_positions, allocating its output (rayon pool) | —",
        },
        Row {
            name: "one-shot total",
            ours: Some(ours.one_shot),
            theirs: t(|o| o.topology + o.interpolate),
            what: "topology + plan + positions in one span | topology + Interpolate (sum of medians)",
        },
        Row {
            name: "OSD stencil table",
            ours: None,
            theirs: t(|o| o.stencil_table),
            what: "— | StencilTableFactory::Create, flat table base → last level",
        },
        Row {
            name: "OSD stencil eval",
            ours: None,
            theirs: t(|o| o.stencil_eval),
            what: "— | StencilTable::UpdateValues, once",
        },
        Row {
            name: "limit plan (last level)",
            ours: Some(ours.limit_plan),
            theirs: None,
            what: "LimitPlan::new | (not timed by the oracle)",
        },
        Row {
            name: "limit apply (last level)",
            ours: Some(ours.limit_apply),
            theirs: None,
            what: "LimitPlan::apply: positions, 2 tangents, normals | (not timed by the oracle)",
        },
    ]
    .into_iter()
    .filter(|r| r.ours.is_some() || r.theirs.is_some())
    .collect()
}

fn mverts(vertices: usize, seconds: f64) -> f64 {
    vertices as f64 / seconds / 1e6
}

fn cell(x: Option<f64>, f: impl Fn(f64) -> String) -> String {
    x.map_or_else(|| "—".to_string(), f)
}

fn print_markdown(name: &str, ours: &Ours, theirs: &Result<Theirs, String>) {
    println!("### {name} → level {LEVELS}");
    println!();
    print!(
        "output: {} vertices, {} faces (limitsurf)",
        ours.vertices_out, ours.faces_out
    );
    match theirs {
        Ok(o) => println!(
            "; {} vertices, {} faces (OpenSubdiv): {}",
            o.vertices_out,
            o.faces_out,
            if counts_agree(ours, o) {
                "agree"
            } else {
                "MISMATCH"
            }
        ),
        Err(e) => println!("; OpenSubdiv missing: {e}"),
    }
    println!();
    println!(
        "| phase | limitsurf s | OpenSubdiv s | limitsurf Mvert/s | OpenSubdiv Mvert/s | \
         ratio (limitsurf/OSD time) |"
    );
    println!("|---|---:|---:|---:|---:|---:|");
    let n = ours.vertices_out;
    for r in rows(ours, theirs.as_ref().ok()) {
        let ratio = match (r.ours, r.theirs) {
            (Some(a), Some(b)) => format!("{:.2}", a / b),
            _ => "—".to_string(),
        };
        println!(
            "| {} | {} | {} | {} | {} | {} |",
            r.name,
            cell(r.ours, |s| format!("{s:.4}")),
            cell(r.theirs, |s| format!("{s:.4}")),
            cell(r.ours, |s| format!("{:.2}", mverts(n, s))),
            cell(r.theirs, |s| format!("{:.2}", mverts(n, s))),
            ratio
        );
    }
    println!();
    println!(
        "(limitsurf base Topology::new alone: {:.4} s, included in \"topology (plan)\")",
        ours.base_topology
    );
    println!();
}

fn counts_agree(ours: &Ours, theirs: &Theirs) -> bool {
    ours.vertices_out == theirs.vertices_out && ours.faces_out == theirs.faces_out
}

fn json_of(name: &str, mesh: &PolyMesh, ours: &Ours, theirs: &Result<Theirs, String>) -> Value {
    let n = ours.vertices_out;
    let table: Vec<Value> = rows(ours, theirs.as_ref().ok())
        .iter()
        .map(|r| {
            json!({
                "phase": r.name,
                "measures": r.what,
                "limitsurf_seconds": r.ours,
                "opensubdiv_seconds": r.theirs,
                "limitsurf_mvertices_per_s": r.ours.map(|s| mverts(n, s)),
                "opensubdiv_mvertices_per_s": r.theirs.map(|s| mverts(n, s)),
                "ratio_limitsurf_over_osd_time": r.ours.zip(r.theirs).map(|(a, b)| a / b),
            })
        })
        .collect();
    let osd = match theirs {
        Ok(o) => json!({
            "available": true,
            "vertices_out": o.vertices_out,
            "faces_out": o.faces_out,
            "counts_agree": counts_agree(ours, o),
            "oracle": o.raw,
        }),
        Err(e) => json!({ "available": false, "reason": e }),
    };
    json!({
        "mesh": name,
        "base_vertices": mesh.vertex_count(),
        "base_faces": mesh.face_count(),
        "levels": LEVELS,
        "vertices_out": ours.vertices_out,
        "faces_out": ours.faces_out,
        "limitsurf_base_topology_seconds": ours.base_topology,
        "opensubdiv": osd,
        "rows": table,
    })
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

fn run(args: &Args) -> Result<bool, Error> {
    let threads = rayon::current_num_threads();
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let profile = if cfg!(debug_assertions) {
        "debug (timings meaningless: use --release)"
    } else {
        "release"
    };
    let facts = format!(
        "machine: {} logical CPUs ({}), rayon threads: {threads}, {} {}, build: {profile}, \
         reps: {} (medians), OpenSubdiv: single-threaded CPU, double precision",
        cores,
        cpu_model(),
        std::env::consts::OS,
        std::env::consts::ARCH,
        args.reps
    );
    let meshes = [
        ("torus 100×100", torus(100, 100)),
        ("octagon torus 41×41", octagon_torus(41, 41)),
    ];
    if !args.json {
        println!("# limitsurf vs OpenSubdiv 3.5, Catmull-Clark, uniform level {LEVELS}");
        println!();
        println!("{facts}");
        println!();
    }
    let mut all_agree = true;
    let mut out = Vec::new();
    for (name, mesh) in &meshes {
        let ours = measure_limitsurf(mesh, args.reps)?;
        let theirs = measure_osd(mesh, args.reps);
        if let Ok(o) = &theirs {
            all_agree &= counts_agree(&ours, o);
        }
        if args.json {
            out.push(json_of(name, mesh, &ours, &theirs));
        } else {
            print_markdown(name, &ours, &theirs);
        }
    }
    let polygons = polygonize::measure(args.reps)?;
    if !args.json {
        polygonize::print_markdown(&polygons);
    }
    if args.json {
        let doc = json!({
            "polygonization": polygonize::json(&polygons),
            "levels": LEVELS,
            "reps": args.reps,
            "rayon_threads": threads,
            "logical_cpus": cores,
            "cpu": cpu_model(),
            "build": profile,
            "machine": facts,
            "meshes": out,
        });
        println!("{doc}");
    } else {
        println!(
            "Mvert/s = output vertices of the last level / seconds. ratio < 1: limitsurf \
             is faster. OpenSubdiv's topology includes building its base level from the \
             descriptor, as limitsurf's includes Topology::new."
        );
    }
    Ok(all_agree)
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(Some(a)) => a,
        Ok(None) => {
            println!("{}", usage());
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    match run(&args) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => {
            eprintln!("error: limitsurf and OpenSubdiv disagree on the output vertex/face counts");
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
