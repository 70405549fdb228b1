//! Schemes read from a file: Catmull-Clark everywhere, except at the valences the file
//! lists, where its stencils replace the rules around interior extraordinary vertices.
//!
//! File format (TOML or JSON, same fields; `limitsurf scheme export` writes them):
//!
//! ```toml
//! name = "my-scheme"          # used in messages and as the analysis cache key
//! reach = "one-ring"          # or "two-ring": the neighbourhood every stencil weighs
//!
//! [[valence]]
//! n = 5
//! symmetric = true            # optional: refuse the file unless rotation-symmetric
//! vertex = [ ... ]            # the new EV point: 2n+1 (or 6n+1) weights
//! spoke_edges = [[ ... ], ...] # n stencils: the new point on spoke v–e_i
//! faces = [[ ... ], ...]      # n stencils: the new face point of quad v e_i f_i e_{i+1}
//! ring_vertices = [[ ... ]]   # two-ring only: 2n stencils, e_0..e_{n-1} then f_0..f_{n-1}
//! ring_edges = [[ ... ]]      # two-ring only: 2n stencils, e_i f_i at 2i, f_i e_{i+1} at 2i+1
//! ```
//!
//! Weights are over the old neighbourhood in the order of [`Reach`]: `v`, `e_0 … e_{n−1}`
//! (far ends of the EV's edges, counter-clockwise), `f_0 … f_{n−1}` (far corners of its
//! quads, `f_i` between `e_i` and `e_{i+1}`), then for the 2-ring four points per
//! sector. Every group is optional (missing groups keep Catmull-Clark's rule). Checked
//! on load: lengths, finite weights summing to 1, one stencil per element, valences
//! listed once, 2-ring groups only with `reach = "two-ring"`, and rotational symmetry
//! where declared. Limit and tangent masks at the listed valences come from the
//! eigen-analysis of the file's rules (see [`crate::analysis::load_scheme`]).

use super::{
    CatmullClark, LimitMasks, NeighbourhoodLimit, NeighbourhoodRules, Reach, Scheme, VertexConfig,
    VertexRule,
};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::Arc;

/// A scheme file, as read or written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SchemeFile {
    /// Name of the scheme.
    pub name: String,
    /// `one-ring` (default) or `two-ring`.
    #[serde(default = "one_ring")]
    pub reach: String,
    /// Rules per valence.
    pub valence: Vec<ValenceRules>,
}

fn one_ring() -> String {
    "one-ring".into()
}

/// The stencils of one valence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ValenceRules {
    /// Valence.
    pub n: usize,
    /// Whether the stencils must be rotation-symmetric (checked).
    #[serde(default)]
    pub symmetric: bool,
    /// The new EV point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertex: Option<Vec<f64>>,
    /// The new spoke edge points.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spoke_edges: Option<Vec<Vec<f64>>>,
    /// The new face points of the EV's quads.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub faces: Option<Vec<Vec<f64>>>,
    /// The new vertex points of the 1-ring (two-ring reach).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ring_vertices: Option<Vec<Vec<f64>>>,
    /// The new edge points of the 1-ring's outer edges (two-ring reach).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ring_edges: Option<Vec<Vec<f64>>>,
}

/// A scheme built from a [`SchemeFile`].
#[derive(Debug, Clone)]
pub struct CustomScheme {
    name: String,
    rules: HashMap<usize, Arc<NeighbourhoodRules>>,
    limits: HashMap<usize, LimitMasks>,
}

impl CustomScheme {
    /// Check a file's content and build the scheme (without limit masks yet).
    pub fn from_file(file: &SchemeFile) -> Result<Self> {
        let reach = match file.reach.as_str() {
            "one-ring" => Reach::OneRing,
            "two-ring" => Reach::TwoRing,
            other => {
                return Err(bad(
                    "reach",
                    format!("'{other}': expected one-ring or two-ring"),
                ))
            }
        };
        let mut rules = HashMap::new();
        for v in &file.valence {
            let r = v.to_rules(reach)?;
            if rules.insert(v.n, Arc::new(r)).is_some() {
                return Err(bad(&format!("valence {}", v.n), "listed twice".into()));
            }
        }
        Ok(CustomScheme {
            name: file.name.clone(),
            rules,
            limits: HashMap::new(),
        })
    }

    /// The valences the file defines, ascending.
    pub fn valences(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self.rules.keys().copied().collect();
        v.sort_unstable();
        v
    }

    /// The reach of the file's stencils.
    pub fn reach(&self) -> Reach {
        self.rules
            .values()
            .next()
            .map_or(Reach::OneRing, |r| r.reach)
    }

    /// Attach the limit masks of valence `n`: 1-ring masks, or 2-ring stencils.
    pub fn set_limit(&mut self, n: usize, masks: LimitMasks, two_ring: Option<NeighbourhoodLimit>) {
        self.limits.insert(n, masks);
        if let (Some(limit), Some(rules)) = (two_ring, self.rules.get_mut(&n)) {
            let mut r = (**rules).clone();
            r.limit = Some(limit);
            *rules = Arc::new(r);
        }
    }
}

fn bad(location: &str, message: String) -> Error {
    Error::invalid(location, message)
}

impl ValenceRules {
    fn to_rules(&self, reach: Reach) -> Result<NeighbourhoodRules> {
        let n = self.n;
        let at = format!("valence {n}");
        if n < 3 || n == 4 || n > 512 {
            return Err(bad(
                &at,
                "valences must be 3 or 5 to 512 (4 is regular)".into(),
            ));
        }
        let len = reach.len(n);
        let check = |what: &str, s: &Vec<f64>| -> Result<()> {
            let sum: f64 = s.iter().sum();
            if s.len() != len {
                return Err(bad(
                    &at,
                    format!(
                        "{what} has {} weights; the {reach:?} of valence {n} has {len} points",
                        s.len()
                    ),
                ));
            }
            if s.iter().any(|w| !w.is_finite()) || (sum - 1.0).abs() > 1e-9 {
                return Err(bad(
                    &at,
                    format!("{what}: weights must be finite and sum to 1, they sum to {sum}"),
                ));
            }
            Ok(())
        };
        if let Some(v) = &self.vertex {
            check("vertex", v)?;
        }
        let groups = [
            ("spoke_edges", &self.spoke_edges, n, false),
            ("faces", &self.faces, n, false),
            ("ring_vertices", &self.ring_vertices, 2 * n, true),
            ("ring_edges", &self.ring_edges, 2 * n, true),
        ];
        for (name, group, count, two_ring_only) in groups {
            let Some(g) = group else { continue };
            if two_ring_only && reach != Reach::TwoRing {
                return Err(bad(&at, format!("{name} needs reach = \"two-ring\"")));
            }
            if g.len() != count {
                return Err(bad(
                    &at,
                    format!("{name} has {} stencils, needs {count}", g.len()),
                ));
            }
            for (i, s) in g.iter().enumerate() {
                check(&format!("{name}[{i}]"), s)?;
            }
        }
        if self.symmetric {
            self.check_symmetry(n, reach, &at)?;
        }
        Ok(NeighbourhoodRules {
            vertex: self.vertex.clone(),
            spoke_edges: self.spoke_edges.clone(),
            faces: self.faces.clone(),
            ring_vertices: self.ring_vertices.clone(),
            ring_edges: self.ring_edges.clone(),
            ..NeighbourhoodRules::standard(n, reach)
        })
    }

    /// Stencil `i` of a group must be stencil 0 rotated by i sectors; the vertex stencil
    /// must be invariant.
    fn check_symmetry(&self, n: usize, reach: Reach, at: &str) -> Result<()> {
        let rotate = |w: &[f64]| -> Vec<f64> {
            let mut out = vec![0.0; w.len()];
            for (p, &x) in w.iter().enumerate() {
                out[Reach::rotate(p, n)] = x;
            }
            out
        };
        let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
        if let Some(v) = &self.vertex {
            if !close(&rotate(v), v) {
                return Err(bad(
                    at,
                    "declared symmetric, but the vertex stencil is not rotation-invariant".into(),
                ));
            }
        }
        let groups = [
            (&self.spoke_edges, "spoke_edges", 1),
            (&self.faces, "faces", 1),
            (&self.ring_edges, "ring_edges", 2),
        ];
        for (group, name, step) in groups {
            let Some(g) = group else { continue };
            for i in step..g.len() {
                if !close(&rotate(&g[i - step]), &g[i]) {
                    return Err(bad(at, format!("declared symmetric, but {name}[{i}] is not {name}[{}] rotated by one sector", i - step)));
                }
            }
        }
        let _ = reach;
        Ok(())
    }
}

impl Scheme for CustomScheme {
    fn name(&self) -> String {
        format!("file:{}", self.name)
    }
    fn neighbourhood_rules(&self, valence: usize) -> Result<Option<Arc<NeighbourhoodRules>>> {
        Ok(self.rules.get(&valence).cloned())
    }
    fn limit_masks(&self, config: &VertexConfig) -> Result<LimitMasks> {
        if config.rule == VertexRule::Smooth && config.all_quads {
            if let Some(m) = self.limits.get(&config.edges) {
                return Ok(m.clone());
            }
        }
        CatmullClark.limit_masks(config)
    }
}
