//! Large valences cost what small ones do (issue 11, part 5): each operation on a
//! valence-360 cage against the same operation on a valence-64 cage of about the same
//! size, in the same run.
//!
//! ```text
//! cargo run --release -p limitsurf --example bench_large_valence [-- --reps R]
//! ```
//!
//! The cages are `shapes::pole(360, 1)` (1 440 faces; `limitsurf shape pole-360x1`) and
//! `shapes::pole(64, 3)` (1 536 faces; `limitsurf shape pole-64x3`), both under
//! Catmull-Clark. Every measurement runs in a fresh child process (this program
//! re-executed with `--one TASK VALENCE`), so no cache of an earlier run helps it, and
//! the table shows medians over R runs (default 3) of the time inside the child:
//!
//! * `analyze`: what `scheme analyze --valence n` computes (1-ring and 2-ring
//!   analysis, characteristic map, the six real-data curvature rows);
//! * `refine`: plan and positions, 3 levels;
//! * `eval`: `Evaluator::new` and 2 000 points spread over the faces;
//! * `tessellate METHOD`: the polygonization at level 3.

use limitsurf::analysis::{analyze, characteristic};
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::mesh::{PolyMesh, Topology, TopologyOptions};
use limitsurf::metrics::data_curvature_table;
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{CatmullClark, Reach};
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
use std::hint::black_box;
use std::process::{Command, ExitCode};
use std::time::Instant;

const DEFAULT_REPS: usize = 3;
const TASKS: [&str; 6] = [
    "analyze",
    "refine",
    "eval",
    "tessellate-uniform",
    "tessellate-exact",
    "tessellate-bezier-triangles",
];

type Error = Box<dyn std::error::Error>;

fn cage(valence: usize) -> PolyMesh {
    match valence {
        360 => limitsurf::shapes::pole(360, 1),
        _ => limitsurf::shapes::pole(64, 3),
    }
}

/// Run one task once and return its time in seconds.
fn one(task: &str, valence: usize) -> Result<f64, Error> {
    let mesh = cage(valence);
    let scheme = CatmullClark;
    let start = Instant::now();
    match task {
        "analyze" => {
            // As the CLI does it: the sampler (with the 2-ring analysis), then the
            // characteristic map and the real-data table side by side.
            black_box(analyze(&scheme, valence, Reach::OneRing)?);
            black_box(limitsurf::analysis::RingSampler::of(&scheme, valence)?);
            let (c, d) = rayon::join(
                || characteristic(&scheme, valence),
                || data_curvature_table(&scheme, valence, 3..=20),
            );
            black_box((c?, d?));
        }
        "refine" => {
            let options = TopologyOptions::default().with_max_valence(valence.max(4));
            let topology = Topology::with_options(&mesh, &options)?;
            let plan = RefinementPlan::new(&topology, &scheme, 3, &RefineOptions::default())?;
            black_box(plan.refine_positions(&mesh.positions)?);
        }
        "eval" => {
            let eval = Evaluator::new(&mesh, &scheme, &EvalOptions::default())?;
            let faces = mesh.face_count();
            let points: Vec<(usize, f64, f64)> = (0..2000)
                .map(|i| {
                    let u = ((i * 37) % 101) as f64 / 100.0;
                    let v = ((i * 53) % 97) as f64 / 96.0;
                    ((i * 7919) % faces, u, v)
                })
                .collect();
            for r in eval.evaluate_many(&points) {
                black_box(r?);
            }
        }
        t if t.starts_with("tessellate-") => {
            let method = Method::parse(&t["tessellate-".len()..])
                .ok_or_else(|| format!("unknown method in {t}"))?;
            black_box(tessellate(
                &mesh,
                &scheme,
                method,
                &TessellateOptions::default(),
            )?);
        }
        other => return Err(format!("unknown task {other}").into()),
    }
    Ok(start.elapsed().as_secs_f64())
}

/// Median time of `reps` fresh child runs.
fn measure(task: &str, valence: usize, reps: usize) -> Result<f64, Error> {
    let exe = std::env::current_exe()?;
    let mut times = Vec::with_capacity(reps);
    for _ in 0..reps {
        let out = Command::new(&exe)
            .args(["--one", task, &valence.to_string()])
            .output()?;
        if !out.status.success() {
            return Err(format!(
                "{task} at valence {valence} failed: {}",
                String::from_utf8_lossy(&out.stderr)
            )
            .into());
        }
        times.push(String::from_utf8(out.stdout)?.trim().parse::<f64>()?);
    }
    times.sort_by(f64::total_cmp);
    Ok(times[times.len() / 2])
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.as_slice() {
        [flag, task, valence] if flag == "--one" => valence
            .parse::<usize>()
            .map_err(Error::from)
            .and_then(|v| one(task, v))
            .map(|t| println!("{t}")),
        [] => table(DEFAULT_REPS),
        [flag, reps] if flag == "--reps" => match reps.parse::<usize>() {
            Ok(r) if r > 0 => table(r),
            _ => Err("--reps needs a positive integer".into()),
        },
        _ => Err("usage: bench_large_valence [--reps R]".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench_large_valence: {e}");
            ExitCode::from(2)
        }
    }
}

fn table(reps: usize) -> Result<(), Error> {
    println!(
        "Catmull-Clark, medians of {reps} fresh runs: pole(360, 1) ({} faces) against \
         pole(64, 3) ({} faces)\n",
        cage(360).face_count(),
        cage(64).face_count()
    );
    println!("| task | valence 360 | valence 64 | ratio |");
    println!("|---|---:|---:|---:|");
    for task in TASKS {
        let (big, small) = (measure(task, 360, reps)?, measure(task, 64, reps)?);
        println!(
            "| {task} | {:.3} s | {:.3} s | {:.2}× |",
            big,
            small,
            big / small
        );
    }
    Ok(())
}
