//! limitsurf against OpenSubdiv 3.5 on the same meshes, in the same run: every
//! comparison of issue 14 as limitsurf / OpenSubdiv / ratio.
//!
//! ```text
//! cargo run --release -p limitsurf --example bench_vs_osd [-- --reps R] [--json]
//!     [--only refine,eval,memory,tessellate]
//! ```
//!
//! Sections, each a module of `bench_vs_osd/` (medians over R runs, default 5):
//!
//! * `refine` (`refinement.rs`): uniform Catmull-Clark refinement to level 4 of the
//!   torus 100×100 and the octagon torus 41×41: topology, positions, one-shot;
//! * `eval` (`evaluation.rs`, `eval_osd.rs`, `points.rs`): exact evaluation of point
//!   sets a–e against Bfr (default and level 10) and a level-10 patch table, and of
//!   2 000 points on valence-8, 64 and 360 poles against Bfr;
//! * `memory` (`memory.rs`, `cages.rs`, `rss.rs`): peak-RSS growth and time of
//!   `Evaluator::new` against OpenSubdiv's adaptive patch table on a torus, a
//!   100 000-quad cage with 1 024 EVs and a valence-360 pole;
//! * `tessellate` (`polygonize.rs`): the polygonizations against OpenSubdiv's uniform
//!   refinement to the same level.
//!
//! OpenSubdiv runs through the oracle `tests/oracle/osd_oracle.cpp` (single-threaded,
//! double precision). Every row has the JSON shape of `report.rs`; where OpenSubdiv has
//! no counterpart (tuned schemes, TR-689's methods) the row names the stand-in in its
//! note. Without the oracle (no g++ or libosd-dev) the limitsurf columns are printed
//! with the reason OpenSubdiv is missing.

#[path = "bench_vs_osd/args.rs"]
mod args;
#[path = "bench_vs_osd/cages.rs"]
mod cages;
#[path = "bench_vs_osd/common.rs"]
mod common;
#[path = "bench_vs_osd/eval_osd.rs"]
mod eval_osd;
#[path = "bench_vs_osd/evaluation.rs"]
mod evaluation;
#[path = "bench_vs_osd/memory.rs"]
mod memory;
#[path = "../tests/common/oracle.rs"]
mod oracle;
#[path = "bench_vs_osd/points.rs"]
mod points;
#[path = "bench_vs_osd/polygonize.rs"]
mod polygonize;
#[path = "bench_vs_osd/refinement.rs"]
mod refinement;
#[path = "bench_vs_osd/report.rs"]
mod report;
#[path = "bench_vs_osd/rss.rs"]
mod rss;

use args::{Args, Section};
use common::Error;
use serde_json::{json, Map};
use std::process::ExitCode;

/// The machine facts, as a sentence and as JSON fields.
fn machine(args: &Args, osd: &Result<(), String>) -> (String, Map<String, serde_json::Value>) {
    let threads = rayon::current_num_threads();
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let build = if cfg!(debug_assertions) {
        "debug (timings meaningless: use --release)"
    } else {
        "release"
    };
    let cpu = common::cpu_model();
    let osd_text = match osd {
        Ok(()) => "OpenSubdiv: single-threaded CPU, double precision".to_string(),
        Err(e) => format!("OpenSubdiv missing: {e}"),
    };
    let sentence = format!(
        "machine: {cores} logical CPUs ({cpu}), rayon threads: {threads}, {} {}, build: \
         {build}, reps: {} (medians); {osd_text}",
        std::env::consts::OS,
        std::env::consts::ARCH,
        args.reps
    );
    let mut o = Map::new();
    o.insert("cpu".into(), cpu.into());
    o.insert("threads".into(), threads.into());
    o.insert("logical_cpus".into(), cores.into());
    o.insert("reps".into(), args.reps.into());
    o.insert("build".into(), build.into());
    o.insert("machine".into(), sentence.clone().into());
    let sections: Vec<&str> = args.only.iter().map(|s| s.name()).collect();
    o.insert("sections_run".into(), json!(sections));
    o.insert(
        "opensubdiv".into(),
        match osd {
            Ok(()) => json!({ "available": true }),
            Err(e) => json!({ "available": false, "reason": e }),
        },
    );
    (sentence, o)
}

/// Runs the chosen sections; the second value lists what went wrong on the way.
fn run(args: &Args) -> Result<Vec<String>, Error> {
    let osd = oracle::oracle_binary().map(|_| ());
    let (sentence, header) = machine(args, &osd);
    if !args.json {
        println!("# limitsurf vs OpenSubdiv 3.5");
        println!();
        println!("{sentence}");
        println!();
    }
    let mut tables = Vec::new();
    let mut problems = Vec::new();
    for section in &args.only {
        let (table, mut p) = match section {
            Section::Refine => refinement::table(args.reps, &osd)?,
            Section::Eval => evaluation::table(args.reps, &osd)?,
            Section::Memory => memory::table(args.reps, &osd)?,
            Section::Tessellate => (polygonize::table(args.reps, &osd)?, Vec::new()),
        };
        if !args.json {
            report::print_markdown(&table);
        }
        problems.append(&mut p);
        tables.push(table);
    }
    if args.json {
        println!("{}", report::json(header, &tables));
    } else {
        println!("ratio < 1: limitsurf is faster (or smaller).");
    }
    Ok(problems)
}

fn main() -> ExitCode {
    let args = match args::parse() {
        Ok(Some(a)) => a,
        Ok(None) => {
            println!("{}", args::usage());
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    if let Some(case) = &args.memory_child {
        return match rss::run_child(case, args.reps) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        };
    }
    if let Some(set) = &args.profile_eval {
        return match evaluation::profile(set, args.reps) {
            Ok(line) => {
                println!("{line}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(2)
            }
        };
    }
    match run(&args) {
        Ok(problems) if problems.is_empty() => ExitCode::SUCCESS,
        Ok(problems) => {
            for p in problems {
                eprintln!("error: {p}");
            }
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
