//! The isolation-memory rows: the peak-RSS growth and the time of building what exact
//! evaluation needs, limitsurf's `Evaluator::new(mesh, &CatmullClark,
//! &EvalOptions::default())` against OpenSubdiv's adaptive refinement and
//! `Far::PatchTable`, on the same cages (`cages.rs`).
//!
//! limitsurf is measured in a fresh child process per case (`rss.rs`), OpenSubdiv in
//! the oracle's `memory` mode, each the same way: VmHWM after the build − VmRSS
//! before it, with the peak reset through /proc/self/clear_refs. A refused build (e.g.
//! `EvalOptions::max_faces` exceeded) is printed in its row.

use super::args::Section;
use super::cages::{cage, CageFacts, CASES};
use super::common::{base_bytes, num, parse_json, write_obj, Error, OSD_BOUNDARY};
use super::eval_osd::EXACT_DEPTH;
use super::oracle;
use super::report::{fixed, Row, Table};
use serde_json::{json, Value};
use std::collections::HashMap;
use std::process::Command;

/// This program's reading of issue 14's "a bounded amount per irregular feature".
const PER_IRREGULAR_BYTES: f64 = 32.0 * 1024.0;
/// And of "within 3× the base mesh's".
const BASE_FACTOR: f64 = 3.0;

/// limitsurf's measurement of case `index`, from a fresh process.
fn ours(index: usize, reps: u32) -> Result<Value, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this program: {e}"))?;
    let out = Command::new(exe)
        .args([
            "--memory-child",
            &index.to_string(),
            "--reps",
            &reps.to_string(),
        ])
        .args(super::args::isolation_flag())
        .output()
        .map_err(|e| format!("cannot run the memory child: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "memory child failed ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text.lines().last().unwrap_or_default();
    serde_json::from_str(line).map_err(|e| format!("memory child JSON {line:?}: {e}"))
}

fn theirs(key: &str, reps: u32) -> Result<Value, String> {
    let mesh = cage(key).map_err(|e| e.to_string())?;
    let obj = write_obj(&mesh)?;
    parse_json(&oracle::oracle_memory(
        &obj.0,
        OSD_BOUNDARY,
        Some(EXACT_DEPTH),
        reps,
    )?)
}

fn mb(bytes: Option<f64>) -> String {
    fixed(bytes.map(|b| b / 1e6), 2)
}

fn verdict(met: Option<bool>) -> &'static str {
    match met {
        Some(true) => "met",
        Some(false) => "not met",
        None => "—",
    }
}

/// One row from the two measurements.
fn row(
    name: &str,
    facts: &CageFacts,
    base: f64,
    ours: &Result<Value, String>,
    theirs: &Result<Value, String>,
) -> Row {
    let o = ours.as_ref().ok();
    let t = theirs.as_ref().ok();
    let refused = o.and_then(|o| o["refused"].as_str().map(str::to_string));
    let built = o.filter(|_| refused.is_none());
    let ours_bytes = built.and_then(|o| o["peak_rss_delta_bytes"].as_f64());
    let ours_s = built.and_then(|o| o["seconds"].as_f64());
    let level = built
        .and_then(|o| o["isolation_level"].as_u64())
        .map(|l| l as usize);
    let theirs_bytes = t.and_then(|t| num(t, "peak_rss_delta_bytes").ok());
    let theirs_s = t.and_then(|t| num(t, "seconds").ok());
    let theirs_pts = t.and_then(|t| num(t, "with_points_peak_rss_delta_bytes").ok());
    let allowed = BASE_FACTOR * base + PER_IRREGULAR_BYTES * facts.irregular as f64;
    let memory_met = match (&refused, ours_bytes) {
        (Some(_), _) => Some(false),
        (None, b) => b.map(|b| b <= allowed),
    };
    let speed_met = match (&refused, ours_s.zip(theirs_s)) {
        (Some(_), _) => Some(false),
        (None, p) => p.map(|(a, b)| a <= b),
    };
    let ratio_bytes = ours_bytes.zip(theirs_bytes).map(|(a, b)| a / b);
    let kept = built.and_then(|o| o["kept_vertices"].as_u64());
    let mut r = Row::new(format!("isolation memory, {name}"), ours_s, theirs_s)
        .measures(
            "Evaluator::new (CatmullClark, EvalOptions::default()) | \
             TopologyRefinerFactory::Create + RefineAdaptive + PatchTableFactory::Create \
             (isolation 10, Gregory end caps)",
        )
        .cell(mb(Some(base)))
        .cell(mb(ours_bytes))
        .cell(mb(theirs_bytes))
        .cell(fixed(ratio_bytes, 2))
        .cell(fixed(ours_bytes.map(|b| b / base), 1))
        .cell(fixed(theirs_bytes.map(|b| b / base), 1))
        .cell(mb(theirs_pts))
        .cell(format!("{} / {}", facts.vertices, facts.irregular))
        .cell(format!(
            "{} / {}",
            level.map_or("—".to_string(), |l| l.to_string()),
            t.map_or("—".to_string(), |t| t["max_level"].to_string())
        ))
        .cell(format!(
            "{} / {}",
            kept.map_or("—".to_string(), |v| v.to_string()),
            t.map_or("—".to_string(), |t| t["refined_vertices"].to_string())
        ))
        .cell(format!(
            "{} (≤ {:.2} MB)",
            verdict(memory_met),
            allowed / 1e6
        ))
        .cell(verdict(speed_met))
        .field("limitsurf_bytes", json!(ours_bytes))
        .field("opensubdiv_bytes", json!(theirs_bytes))
        .field("ratio_limitsurf_over_osd_bytes", json!(ratio_bytes))
        .field("base_mesh_bytes", base)
        .field("base_vertices", facts.vertices)
        .field("base_faces", facts.faces)
        .field("irregular_vertices", facts.irregular)
        .field("max_valence", facts.max_valence)
        .field("limitsurf_isolation_level", json!(level))
        .field("limitsurf_kept_vertices", json!(kept))
        .field("limitsurf", json!(o))
        .field("opensubdiv_bytes_with_points", json!(theirs_pts))
        .field("opensubdiv", json!(t))
        .field("target_bytes", allowed)
        .field("memory_target_met", json!(memory_met))
        .field("build_time_target_met", json!(speed_met));
    let mut notes = Vec::new();
    if let Some(e) = &refused {
        notes.push(format!("limitsurf refused the build: {e}"));
    }
    if let Err(e) = ours {
        notes.push(format!("limitsurf not measured: {e}"));
    }
    if let Err(e) = theirs {
        notes.push(format!("OpenSubdiv missing: {e}"));
    }
    let no_reset = [o, t]
        .iter()
        .flatten()
        .any(|v| v["clear_refs"] == json!(false));
    if no_reset {
        notes.push(
            "/proc/self/clear_refs not writable: growth = peak since process start − RSS \
             before the build"
                .to_string(),
        );
    }
    if !notes.is_empty() {
        r = r.note(notes.join("; "));
    }
    r
}

pub fn table(reps: u32, osd: &Result<(), String>) -> Result<(Table, Vec<String>), Error> {
    let mut table = Table::new(
        Section::Memory,
        "Isolation memory (peak RSS growth, measured)",
    );
    table.intro.push(format!(
        "Bytes = VmHWM after the build − VmRSS before it (Linux /proc/self/status, the peak \
         reset through /proc/self/clear_refs), first build, each library in its own fresh \
         process; seconds = median build time. limitsurf: Evaluator::new(mesh, \
         &CatmullClark, &EvalOptions::default()). OpenSubdiv: TopologyRefinerFactory::Create \
         + RefineAdaptive + PatchTableFactory::Create, isolation {EXACT_DEPTH}, Gregory end \
         caps, as the evaluation rows' patch table; \"OSD + points\" adds the refined and \
         end-cap local points its evaluation also needs (limitsurf's build includes its \
         points). Base = the mesh's positions (f64) and face sizes and indices (u32). Issue \
         14's target, as this program reads it: limitsurf's bytes ≤ {BASE_FACTOR}× base + \
         {} KiB per irregular vertex, and a build no slower than OpenSubdiv's.",
        PER_IRREGULAR_BYTES / 1024.0
    ));
    table.columns = [
        "base MB",
        "limitsurf MB",
        "OSD MB",
        "ratio (bytes)",
        "limitsurf / base",
        "OSD / base",
        "OSD + points MB",
        "base vertices / irregular",
        "levels (limitsurf / OSD)",
        "vertices kept, all levels (limitsurf / OSD)",
        "memory target",
        "build ≤ OSD",
    ]
    .map(String::from)
    .to_vec();
    let mut problems = Vec::new();
    let mut osd_of: HashMap<&str, Result<Value, String>> = HashMap::new();
    for (i, case) in CASES.iter().enumerate() {
        eprintln!("memory: {} ...", case.name);
        let mesh = cage(case.key)?;
        let facts = CageFacts::of(&mesh)?;
        let base = base_bytes(&mesh) as f64;
        drop(mesh);
        let ours = ours(i, reps);
        let theirs = osd_of
            .entry(case.key)
            .or_insert_with(|| osd.clone().and_then(|()| theirs(case.key, reps)))
            .clone();
        if let Err(e) = &ours {
            problems.push(format!("memory {}: {e}", case.name));
        }
        table
            .rows
            .push(row(case.name, &facts, base, &ours, &theirs));
    }
    Ok((table, problems))
}
