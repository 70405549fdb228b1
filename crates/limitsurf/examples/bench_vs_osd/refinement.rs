//! The refinement rows: uniform Catmull-Clark refinement to level 4 of the torus
//! 100×100 and the octagon torus 41×41.
//!
//! limitsurf: base topology + plan (`Topology::new` + `RefinementPlan::new`), positions
//! (`refine_into` into reused buffers, on rayon's global pool and on a one-thread pool;
//! `refine_positions` into fresh ones), the one-shot total (all of it in one timed
//! span) and, limitsurf only, the limit plan of the last level and its application.
//! OpenSubdiv (the oracle's `bench` mode, single-threaded): `TopologyRefinerFactory::
//! Create` + `RefineUniform`, `PrimvarRefiner::Interpolate` through all levels, and,
//! OpenSubdiv only, its flat stencil table of the last level (build, one evaluation).
//! Both must produce the same vertex and face counts.

use super::args::Section;
use super::common::{arrays, median, num, parse_json, since, Error, OSD_BOUNDARY};
use super::oracle;
use super::report::{fixed, Row, Table};
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::{RefineBuffers, RefineOptions, RefinementPlan};
use limitsurf::scheme::CatmullClark;
use limitsurf::shapes::{octagon_torus, torus};
use std::hint::black_box;
use std::time::Instant;

const LEVELS: usize = 4;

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
    limit_plan: f64,
    limit_apply: f64,
}

fn measure_ours(mesh: &PolyMesh, reps: u32) -> Result<Ours, Error> {
    let options = RefineOptions::default();
    let one_thread = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let mut t = [(); 8].map(|_| Vec::with_capacity(reps as usize));
    let mut counts = (0, 0);
    for _ in 0..reps {
        let t0 = Instant::now();
        let topology = Topology::new(mesh)?;
        let base = since(t0);
        let plan = RefinementPlan::new(&topology, &CatmullClark, LEVELS, &options)?;
        let plan_s = since(t0);
        drop(topology);

        // Into reused buffers, as OpenSubdiv's Interpolate writes into buffers
        // allocated outside its timed region; and once into fresh buffers.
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

        // One shot, as a caller who refines once would run it.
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
}

fn measure_osd(mesh: &PolyMesh, reps: u32) -> Result<Theirs, String> {
    let (positions, faces) = arrays(mesh);
    let raw = parse_json(&oracle::oracle_bench(
        &positions,
        &faces,
        LEVELS as u32,
        reps,
        OSD_BOUNDARY,
    )?)?;
    Ok(Theirs {
        topology: num(&raw, "topology_seconds")?,
        stencil_table: num(&raw, "stencil_table_seconds")?,
        interpolate: num(&raw, "interpolate_seconds")?,
        stencil_eval: num(&raw, "stencil_eval_seconds")?,
        vertices_out: num(&raw, "vertices_out")? as usize,
        faces_out: num(&raw, "faces_out")? as usize,
    })
}

/// (phase, limitsurf, OpenSubdiv, what each side times) for one mesh.
fn comparisons(
    o: &Ours,
    t: Option<&Theirs>,
) -> Vec<(&'static str, Option<f64>, Option<f64>, &'static str)> {
    let th = |f: fn(&Theirs) -> f64| t.map(f);
    vec![
        (
            "topology (plan)",
            Some(o.plan),
            th(|t| t.topology),
            "Topology::new + RefinementPlan::new | TopologyRefinerFactory::Create + RefineUniform",
        ),
        (
            "positions",
            Some(o.positions),
            th(|t| t.interpolate),
            "refine_into, reused buffers (rayon pool) | PrimvarRefiner::Interpolate, all levels",
        ),
        (
            "positions, 1 thread",
            Some(o.positions_1t),
            th(|t| t.interpolate),
            "refine_into, reused buffers (1-thread pool) | PrimvarRefiner::Interpolate, all levels",
        ),
        (
            "positions, fresh buffers",
            Some(o.positions_fresh),
            None,
            "refine_positions, allocating its output (rayon pool) | —",
        ),
        (
            "one-shot total",
            Some(o.one_shot),
            th(|t| t.topology + t.interpolate),
            "topology + plan + positions in one span | topology + Interpolate (sum of medians)",
        ),
        (
            "positions by stencil table: build",
            None,
            th(|t| t.stencil_table),
            "— | StencilTableFactory::Create, flat table base → last level",
        ),
        (
            "positions by stencil table: apply",
            None,
            th(|t| t.stencil_eval),
            "— | StencilTable::UpdateValues, once",
        ),
        (
            "positions at the limit: plan",
            Some(o.limit_plan),
            None,
            "LimitPlan::new on the last level | (not timed by the oracle)",
        ),
        (
            "positions at the limit: apply",
            Some(o.limit_apply),
            None,
            "LimitPlan::apply: positions, 2 tangents, normals | (not timed by the oracle)",
        ),
    ]
}

fn mverts(vertices: usize, seconds: Option<f64>) -> String {
    fixed(seconds.map(|s| vertices as f64 / s / 1e6), 2)
}

/// The refinement table; `Err` in the second place lists count mismatches.
pub fn table(reps: u32, osd: &Result<(), String>) -> Result<(Table, Vec<String>), Error> {
    let mut table = Table::new(
        Section::Refine,
        format!("Refinement: Catmull-Clark, uniform to level {LEVELS}"),
    );
    table.intro.push(
        "limitsurf: Topology::new + RefinementPlan::new, then positions into reused buffers \
         (refine_into) on rayon's pool and on one thread. OpenSubdiv (single-threaded): \
         TopologyRefinerFactory::Create + RefineUniform, PrimvarRefiner::Interpolate \
         through all levels. One-shot = topology + positions. Mvert/s = output vertices \
         of the last level / seconds."
            .to_string(),
    );
    table.columns = vec!["limitsurf Mvert/s".into(), "OpenSubdiv Mvert/s".into()];
    let mut problems = Vec::new();
    let meshes = [
        ("torus 100×100", torus(100, 100)),
        ("octagon torus 41×41", octagon_torus(41, 41)),
    ];
    for (name, mesh) in &meshes {
        eprintln!("refine: {name} ...");
        let ours = measure_ours(mesh, reps)?;
        let theirs = osd.clone().and_then(|()| measure_osd(mesh, reps));
        let n = ours.vertices_out;
        let agree = theirs
            .as_ref()
            .ok()
            .map(|t| t.vertices_out == n && t.faces_out == ours.faces_out);
        if agree == Some(false) {
            problems.push(format!(
                "refinement counts of {name} differ between the libraries"
            ));
        }
        table.notes.push(format!(
            "{name} → level {LEVELS}: {} vertices, {} faces (limitsurf){}; limitsurf's \
             Topology::new alone {:.4} s, included in \"topology (plan)\".",
            ours.vertices_out,
            ours.faces_out,
            match &theirs {
                Ok(t) => format!(
                    ", {} vertices, {} faces (OpenSubdiv): {}",
                    t.vertices_out,
                    t.faces_out,
                    if agree == Some(true) {
                        "agree"
                    } else {
                        "MISMATCH"
                    }
                ),
                Err(e) => format!(", OpenSubdiv missing: {e}"),
            },
            ours.base_topology
        ));
        for (phase, a, b, what) in comparisons(&ours, theirs.as_ref().ok()) {
            let row = Row::new(format!("{phase}, {name} → level {LEVELS}"), a, b)
                .measures(what)
                .cell(mverts(n, a))
                .cell(mverts(n, b))
                .field("mesh", *name)
                .field("levels", LEVELS)
                .field("vertices_out", n)
                .field("faces_out", ours.faces_out)
                .field("limitsurf_mvertices_per_s", a.map(|s| n as f64 / s / 1e6))
                .field("opensubdiv_mvertices_per_s", b.map(|s| n as f64 / s / 1e6))
                .field("counts_agree", agree);
            table.rows.push(row);
        }
    }
    table.notes.push(
        "ratio < 1: limitsurf is faster. OpenSubdiv's topology includes building its base \
         level from the descriptor, as limitsurf's includes Topology::new."
            .to_string(),
    );
    Ok((table, problems))
}
