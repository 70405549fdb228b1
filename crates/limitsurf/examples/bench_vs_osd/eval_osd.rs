//! OpenSubdiv's side of the evaluation rows, through `osd_oracle eval`: timings from
//! its `--reps` mode, values from one more run, compared with limitsurf's samples.

use super::common::{num, parse_json};
use super::oracle;
use super::points::Point;
use limitsurf::eval::LimitSample;
use std::path::Path;

/// OpenSubdiv's level for its exact-where-regular methods (Bfr and patch table).
pub const EXACT_DEPTH: u32 = 10;

pub struct Method {
    pub name: &'static str,
    method: &'static str,
    level: Option<u32>,
}

pub const BFR_DEFAULT: Method = Method {
    name: "Bfr default",
    method: "bfr",
    level: None,
};

pub const BFR_ONLY: [Method; 1] = [BFR_DEFAULT];

pub const ALL_METHODS: [Method; 3] = [
    BFR_DEFAULT,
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

impl Method {
    /// What OpenSubdiv's setup and evaluation times cover.
    pub fn measures(&self) -> &'static str {
        match self.method {
            "bfr" => {
                "Bfr: refiner + RefinerSurfaceFactory (setup); each face's Surface on first \
                 use + Surface::Evaluate (eval)"
            }
            _ => {
                "Far::PatchTable: adaptive refinement to level 10 + table (Gregory end caps) \
                 + refined and local points (setup); PatchMap lookup + EvaluateBasis (eval)"
            }
        }
    }
}

pub struct Theirs {
    pub setup_s: f64,
    pub eval_s: f64,
    pub points_per_s: f64,
    pub points_per_s_cached: Option<f64>,
    /// Largest |P_limitsurf − P_osd| (Euclidean, absolute).
    pub max_dp: f64,
    /// `max_dp` and `max_dd_rel` over the points limitsurf resolved at most
    /// [`EXACT_DEPTH`] levels down, where OpenSubdiv's level-10 methods are exact
    /// B-spline patches too (level-10 methods only).
    pub shallow: Option<(f64, f64)>,
    /// Largest |Δ du|, |Δ dv| relative to OpenSubdiv's |du|, |dv| (points at an
    /// irregular vertex excluded).
    pub max_dd_rel: f64,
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

/// Times method `m` on `points` of the mesh in `obj` and compares its values with
/// `samples` (limitsurf's, `None` where a point failed).
pub fn measure(
    obj: &Path,
    points: &[Point],
    samples: &[Option<LimitSample>],
    m: &Method,
    boundary: &str,
    reps: u32,
) -> Result<Theirs, String> {
    let raw = parse_json(&oracle::oracle_eval_bench(
        obj, points, boundary, m.method, m.level, reps,
    )?)?;
    let rows = oracle::oracle_eval(obj, points, boundary, m.method, m.level)?;
    let (mut max_dp, mut max_dd_rel) = (0.0f64, 0.0f64);
    let mut shallow: Option<(f64, f64)> = None;
    for (s, row) in samples.iter().zip(&rows) {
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
        setup_s: num(&raw, "setup_s")?,
        eval_s: num(&raw, "eval_s")?,
        points_per_s: num(&raw, "points_per_s")?,
        points_per_s_cached: raw["points_per_s_cached"].as_f64(),
        max_dp,
        shallow,
        max_dd_rel,
    })
}
