//! The polygonization rows of `bench_vs_osd`: limitsurf's `tessellate` against the
//! nearest thing OpenSubdiv has, uniform refinement of the same cage to the same level
//! (its topology plus `PrimvarRefiner::Interpolate`; OpenSubdiv has none of TR-689's
//! methods). At level n both give the same quads, which `uniform` splits into twice as
//! many triangles. limitsurf's time is a whole `tessellate` call: its evaluator, the
//! parameter mesh, exact limit positions and normals at every vertex.

use super::oracle;
use super::{median, since, Error, OSD_BOUNDARY};
use limitsurf::mesh::PolyMesh;
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
use serde_json::{json, Value};
use std::time::Instant;

/// One comparison: a method under a scheme at a level of one cage.
pub struct PolyRow {
    pub phase: String,
    pub triangles: usize,
    pub ours: f64,
    pub theirs: Option<f64>,
}

/// The cages and levels measured: TR-689's Figure-1 shape at levels 4–6 and a
/// 10 000-face torus at levels 2 and 3.
fn cases() -> Vec<(&'static str, PolyMesh, Vec<u32>)> {
    vec![
        (
            "Figure-1 shape fan(8, 6)",
            limitsurf::shapes::figure_one(8, 6),
            vec![4, 5, 6],
        ),
        (
            "torus 100×100",
            limitsurf::shapes::torus(100, 100),
            vec![2, 3],
        ),
    ]
}

const METHODS: [Method; 4] = [
    Method::Uniform,
    Method::Limit,
    Method::Exact,
    Method::BezierTriangles,
];

/// Every row, limitsurf timed over `reps` runs (median), OpenSubdiv's refinement once
/// per cage and level (its own medians over `reps`).
pub fn measure(reps: u32) -> Result<Vec<PolyRow>, Error> {
    let schemes: Vec<(&str, Box<dyn Scheme>)> = vec![
        ("Catmull-Clark", Box::new(CatmullClark)),
        ("bounded λ = 0.9", Box::new(Bounded::new(0.9)?)),
    ];
    let mut rows = Vec::new();
    for (name, mesh, levels) in cases() {
        for &level in &levels {
            let theirs = osd_uniform(&mesh, level, reps).ok();
            let options = TessellateOptions::default().with_levels(level);
            for (scheme_name, scheme) in &schemes {
                for method in METHODS {
                    let mut times = Vec::new();
                    let mut triangles = 0;
                    for _ in 0..reps.max(1) {
                        let t0 = Instant::now();
                        let t = tessellate(&mesh, scheme.as_ref(), method, &options)?;
                        times.push(since(t0));
                        triangles = t.triangles.len();
                    }
                    rows.push(PolyRow {
                        phase: format!(
                            "tessellate {}, {scheme_name}, level {level} ({name})",
                            method.name()
                        ),
                        triangles,
                        ours: median(times),
                        theirs,
                    });
                }
            }
        }
    }
    Ok(rows)
}

/// OpenSubdiv's uniform refinement of `mesh` to `level`: topology + Interpolate.
fn osd_uniform(mesh: &PolyMesh, level: u32, reps: u32) -> Result<f64, String> {
    let positions: Vec<[f64; 3]> = (0..mesh.vertex_count()).map(|v| mesh.position(v)).collect();
    let faces: Vec<Vec<u32>> = mesh.faces().map(<[u32]>::to_vec).collect();
    let line = oracle::oracle_bench(&positions, &faces, level, reps, OSD_BOUNDARY)?;
    let raw: Value = serde_json::from_str(&line).map_err(|e| format!("oracle JSON: {e}"))?;
    let num = |k: &str| {
        raw[k]
            .as_f64()
            .ok_or_else(|| format!("oracle JSON has no {k}"))
    };
    Ok(num("topology_seconds")? + num("interpolate_seconds")?)
}

const COUNTERPART: &str = "OpenSubdiv: uniform refinement to the same level (topology + \
    Interpolate), its nearest counterpart; it has no TR-689 methods";

pub fn print_markdown(rows: &[PolyRow]) {
    println!("#### polygonization");
    println!();
    println!("{COUNTERPART}.");
    println!();
    println!("| phase | triangles | limitsurf s | OpenSubdiv s | limitsurf Mtri/s | ratio (limitsurf/OSD time) |");
    println!("|---|---:|---:|---:|---:|---:|");
    for r in rows {
        let theirs = r.theirs.map_or("—".into(), |t| format!("{t:.4}"));
        let ratio = r
            .theirs
            .map_or("—".into(), |t| format!("{:.2}", r.ours / t));
        println!(
            "| {} | {} | {:.4} | {theirs} | {:.2} | {ratio} |",
            r.phase,
            r.triangles,
            r.ours,
            r.triangles as f64 / r.ours / 1e6
        );
    }
    println!();
}

pub fn json(rows: &[PolyRow]) -> Value {
    let rows: Vec<Value> = rows
        .iter()
        .map(|r| {
            json!({
                "phase": r.phase,
                "measures": COUNTERPART,
                "triangles": r.triangles,
                "limitsurf_seconds": r.ours,
                "opensubdiv_seconds": r.theirs,
                "limitsurf_mtriangles_per_s": r.triangles as f64 / r.ours / 1e6,
                "ratio_limitsurf_over_osd_time": r.theirs.map(|t| r.ours / t),
            })
        })
        .collect();
    Value::Array(rows)
}
