//! Peak resident memory of one `Evaluator::new`, measured in a fresh process.
//!
//! The memory section runs this program again as `--memory-child KEY` for each case,
//! so no heap page freed by an earlier section hides the build's growth. On Linux,
//! writing "5" to /proc/self/clear_refs resets the peak (VmHWM) to the current
//! resident set (VmRSS); the growth is VmHWM after the build − VmRSS before it, read
//! while the evaluator is still alive. Where clear_refs cannot be written the peak is
//! the one since process start (`clear_refs: false` in the output).

use super::cages::{cage, CASES};
use super::common::{median, since, Error};
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::scheme::CatmullClark;
use serde_json::json;
use std::time::Instant;

/// VmRSS and VmHWM of this process, bytes.
pub fn status() -> Result<(u64, u64), Error> {
    let text = std::fs::read_to_string("/proc/self/status")
        .map_err(|e| format!("cannot read /proc/self/status (Linux only): {e}"))?;
    let field = |key: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|rest| rest.split_whitespace().next())
            .and_then(|kb| kb.parse::<u64>().ok())
            .map(|kb| kb * 1024)
            .ok_or_else(|| format!("/proc/self/status has no {key} line"))
    };
    Ok((field("VmRSS:")?, field("VmHWM:")?))
}

/// Resets VmHWM to VmRSS; false where that is not possible.
pub fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// Stop repeating a build once the builds so far took this long.
const TIME_BUDGET_S: f64 = 20.0;

/// Measures case `index` of [`CASES`] and prints one JSON line: `peak_rss_delta_bytes`
/// of the first build, the median build `seconds` (up to `reps` builds, fewer past a
/// time budget), and the evaluator's isolation level, irregular vertices and templates;
/// or `refused` with the error when `Evaluator::new` refuses the cage.
pub fn run_child(index: &str, reps: u32) -> Result<(), Error> {
    let case = index
        .parse::<usize>()
        .ok()
        .and_then(|i| CASES.get(i))
        .ok_or_else(|| format!("--memory-child: no case {index:?}"))?;
    let mesh = cage(case.key)?;
    let options = match case.max_faces {
        Some(m) => EvalOptions::default().with_max_faces(m),
        None => EvalOptions::default(),
    }
    .with_isolation(super::args::isolation());
    // Start rayon's threads now, so their stacks are not counted as the build's.
    rayon::join(|| (), || ());

    let clear_refs = reset_peak();
    let (baseline, _) = status()?;
    let t0 = Instant::now();
    let built = Evaluator::new(&mesh, &CatmullClark, &options);
    let first = since(t0);
    let (_, peak) = status()?;
    let evaluator = match built {
        Ok(e) => e,
        Err(e) => {
            let out = json!({
                "refused": e.to_string(),
                "seconds": first,
                "peak_rss_delta_bytes": peak.saturating_sub(baseline),
                "clear_refs": clear_refs,
            });
            println!("{out}");
            return Ok(());
        }
    };
    let facts = (
        evaluator.isolation_level(),
        evaluator.irregular_vertex_count(),
        evaluator.template_count(),
        evaluator.isolation_vertices(),
        evaluator.is_adaptive(),
    );
    drop(evaluator);
    let mut times = vec![first];
    while times.len() < reps as usize && times.iter().sum::<f64>() < TIME_BUDGET_S {
        let t0 = Instant::now();
        let e = Evaluator::new(&mesh, &CatmullClark, &options)?;
        times.push(since(t0));
        drop(e);
    }
    let out = json!({
        "peak_rss_delta_bytes": peak.saturating_sub(baseline),
        "baseline_rss_bytes": baseline,
        "seconds": median(times.clone()),
        "builds": times.len(),
        "clear_refs": clear_refs,
        "isolation_level": facts.0,
        "irregular_vertices": facts.1,
        "templates": facts.2,
        "kept_vertices": facts.3,
        "adaptive": facts.4,
    });
    println!("{out}");
    Ok(())
}
