//! The polygonization rows of `bench_vs_osd`: limitsurf's `tessellate` against the
//! nearest thing OpenSubdiv has, uniform refinement of the same cage to the same level
//! (its topology plus `PrimvarRefiner::Interpolate`; OpenSubdiv has none of TR-689's
//! methods). At level n both give the same quads, which `uniform` splits into twice as
//! many triangles. limitsurf's time is a whole `tessellate` call: its evaluator, the
//! parameter mesh, exact limit positions and normals at every vertex.

use super::args::Section;
use super::common::{arrays, median, num, parse_json, since, Error, OSD_BOUNDARY};
use super::oracle;
use super::report::{Row, Table};
use limitsurf::mesh::PolyMesh;
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
use std::time::Instant;

/// One comparison: a method under a scheme at a level of one cage.
struct PolyRow {
    phase: String,
    triangles: usize,
    ours: f64,
    theirs: Option<f64>,
    /// Under a tuned scheme, which OpenSubdiv does not have.
    tuned: bool,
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
/// per cage and level (its own medians over `reps`) when `osd` is available.
fn measure(reps: u32, osd: bool) -> Result<Vec<PolyRow>, Error> {
    let schemes: Vec<(&str, Box<dyn Scheme>)> = vec![
        ("Catmull-Clark", Box::new(CatmullClark)),
        ("bounded λ = 0.9", Box::new(Bounded::new(0.9)?)),
    ];
    let mut rows = Vec::new();
    for (name, mesh, levels) in cases() {
        for &level in &levels {
            eprintln!("tessellate: {name}, level {level} ...");
            let theirs = if osd {
                osd_uniform(&mesh, level, reps).ok()
            } else {
                None
            };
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
                        tuned: scheme_name.starts_with("bounded"),
                    });
                }
            }
        }
    }
    Ok(rows)
}

/// OpenSubdiv's uniform refinement of `mesh` to `level`: topology + Interpolate.
fn osd_uniform(mesh: &PolyMesh, level: u32, reps: u32) -> Result<f64, String> {
    let (positions, faces) = arrays(mesh);
    let raw = parse_json(&oracle::oracle_bench(
        &positions,
        &faces,
        level,
        reps,
        OSD_BOUNDARY,
    )?)?;
    Ok(num(&raw, "topology_seconds")? + num(&raw, "interpolate_seconds")?)
}

const COUNTERPART: &str = "OpenSubdiv has none of TR-689's methods: its nearest \
    counterpart is uniform refinement to the same level (topology + Interpolate, \
    positions of the level-n polyhedron without normals)";

const COUNTERPART_TUNED: &str = "OpenSubdiv has neither TR-689's methods nor tuned \
    schemes: its nearest counterpart is Catmull-Clark uniform refinement to the same \
    level (topology + Interpolate, positions of the level-n polyhedron without normals)";

/// The polygonization table.
pub fn table(reps: u32, osd: &Result<(), String>) -> Result<Table, Error> {
    let rows = measure(reps, osd.is_ok())?;
    let mut table = Table::new(Section::Tessellate, "Polygonization");
    table.intro.push(
        "limitsurf's time is a whole `tessellate` call: its evaluator, the parameter \
         mesh, exact limit positions and normals at every vertex. OpenSubdiv: uniform \
         refinement of the same cage to the same level, its nearest counterpart (at level \
         n both give the same quads, which `uniform` splits into twice as many \
         triangles)."
            .to_string(),
    );
    if let Err(e) = osd {
        table.intro.push(format!("OpenSubdiv missing: {e}"));
    }
    table.columns = vec!["triangles".into(), "limitsurf Mtri/s".into()];
    for r in rows {
        let mtri = r.triangles as f64 / r.ours / 1e6;
        let note = if r.tuned {
            COUNTERPART_TUNED
        } else {
            COUNTERPART
        };
        table.rows.push(
            Row::new(r.phase, Some(r.ours), r.theirs)
                .measures(
                    "tessellate (evaluator + parameter mesh + positions and normals) | \
                           TopologyRefinerFactory::Create + RefineUniform + Interpolate",
                )
                .note(note)
                .cell(r.triangles.to_string())
                .cell(format!("{mtri:.2}"))
                .field("triangles", r.triangles)
                .field("limitsurf_mtriangles_per_s", mtri),
        );
    }
    Ok(table)
}
