//! Applying a scheme's [`NeighbourhoodRules`] around extraordinary vertices.
//!
//! An interior EV whose neighbourhood has the shape the rules' reach needs (see
//! [`super::neighbourhood::gather`]) gets the scheme's rules for every group of new
//! points they replace. Where two EVs would replace the same new point (EVs sharing a
//! face, as on a cube's base mesh, or closer than their 2-rings allow), neither gets
//! tuned rules at that level: both keep the standard rules for one step, after which
//! uniform refinement has moved them apart. This is the usual convention for tuned
//! schemes, whose analysis concerns an isolated EV. An EV whose neighbourhood never
//! takes the required shape (a boundary within its 2-ring) keeps the standard rules.

use super::config::ConfigCache;
use super::neighbourhood::{gather, Neighbourhood};
use super::stencil::Row;
use super::RefineOptions;
use crate::mesh::Topology;
use crate::scheme::{NeighbourhoodRules, Scheme};
use crate::{Error, Result};
use std::collections::HashMap;
use std::sync::Arc;

/// Replacement rows for the three stencil tables of a level (row index, entries).
#[derive(Debug, Default)]
pub(crate) struct Overrides {
    pub(crate) faces: Vec<Row>,
    pub(crate) edges: Vec<Row>,
    pub(crate) vertices: Vec<Row>,
}

/// Rules per valence, asked of the scheme once and checked.
pub(crate) struct RulesCache<'a> {
    scheme: &'a dyn Scheme,
    by_valence: HashMap<usize, Option<Arc<NeighbourhoodRules>>>,
}

impl<'a> RulesCache<'a> {
    pub(crate) fn new(scheme: &'a dyn Scheme) -> Self {
        RulesCache {
            scheme,
            by_valence: HashMap::new(),
        }
    }

    pub(crate) fn get(&mut self, n: usize) -> Result<Option<Arc<NeighbourhoodRules>>> {
        if let Some(r) = self.by_valence.get(&n) {
            return Ok(r.clone());
        }
        let r = self.scheme.neighbourhood_rules(n)?;
        if let Some(r) = &r {
            check_rules(r, n, &self.scheme.name())?;
        }
        self.by_valence.insert(n, r.clone());
        Ok(r)
    }
}

/// Every interior EV of the level with rules from the scheme and a neighbourhood of
/// the shape the rules need.
pub(crate) fn tuned_evs(
    level: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<Vec<(Neighbourhood, Arc<NeighbourhoodRules>)>> {
    tuned_evs_where(level, scheme, options, &|_| true)
}

/// As [`tuned_evs`], over the vertices `smooth` accepts only: the neighbourhood's every
/// point must pass (a tuned rule never reads across a sharp feature).
fn tuned_evs_where(
    level: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
    smooth: &dyn Fn(usize) -> bool,
) -> Result<Vec<(Neighbourhood, Arc<NeighbourhoodRules>)>> {
    let mut cache = RulesCache::new(scheme);
    let configs: ConfigCache<()> = ConfigCache::new(level, options.boundary);
    let mut out = Vec::new();
    for v in 0..level.vertex_count() {
        // Cheap test first: most vertices of a refined level are regular.
        if level.valence(v) == 4 || level.is_boundary_vertex(v) {
            continue;
        }
        let config = configs.config(v);
        if !(config.is_extraordinary() && config.all_quads) {
            continue;
        }
        if let Some(rules) = cache.get(config.edges)? {
            if let Some(hood) = gather(level, v, rules.reach) {
                if hood.points.iter().all(|&p| smooth(p as usize)) {
                    out.push((hood, rules));
                }
            }
        }
    }
    Ok(out)
}

/// Collect the overrides the scheme asks for on this level.
pub(crate) fn neighbourhood_overrides(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<Overrides> {
    Ok(collect(parent, scheme, options, &|_| true)?.0)
}

/// As [`neighbourhood_overrides`], at EVs whose whole neighbourhood `smooth` accepts.
pub(crate) fn neighbourhood_overrides_where(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
    smooth: &dyn Fn(usize) -> bool,
) -> Result<Overrides> {
    Ok(collect(parent, scheme, options, smooth)?.0)
}

/// True when some EV of the level would get tuned rules but cannot, because another
/// EV claims the same new points (the level is not yet isolated for this scheme).
pub(crate) fn has_conflicts(
    level: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<bool> {
    Ok(collect(level, scheme, options, &|_| true)?.1 > 0)
}

/// The exclusive overrides of a level and the number of EVs dropped for conflicts.
fn collect(
    level: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
    smooth: &dyn Fn(usize) -> bool,
) -> Result<(Overrides, usize)> {
    let candidates = tuned_evs_where(level, scheme, options, smooth)?;
    let rows: Vec<Overrides> = candidates
        .iter()
        .map(|(hood, rules)| rows_of(hood, rules))
        .collect();
    Ok(exclusive(rows))
}

/// The replacement rows of one EV.
fn rows_of(hood: &Neighbourhood, rules: &NeighbourhoodRules) -> Overrides {
    let row = |w: &Vec<f64>| -> Vec<(u32, f64)> {
        hood.points.iter().copied().zip(w.iter().copied()).collect()
    };
    let mut out = Overrides::default();
    let v = hood.points[0] as usize;
    let n = rules.valence;
    if let Some(w) = &rules.vertex {
        out.vertices.push((v, row(w)));
    }
    for (targets, stencils, table) in [
        (&hood.spokes, &rules.spoke_edges, 0),
        (&hood.faces, &rules.faces, 1),
        (&hood.ring_edges, &rules.ring_edges, 0),
    ] {
        for (&t, w) in targets.iter().zip(stencils.iter().flatten()) {
            let list = if table == 0 {
                &mut out.edges
            } else {
                &mut out.faces
            };
            list.push((t as usize, row(w)));
        }
    }
    if let Some(stencils) = &rules.ring_vertices {
        for (k, w) in stencils.iter().enumerate() {
            out.vertices
                .push((hood.points[1 + k % (2 * n)] as usize, row(w)));
        }
    }
    out
}

/// Merge the EVs' rows, dropping every EV that claims a row another EV claims too;
/// also returns how many EVs were dropped.
fn exclusive(per_ev: Vec<Overrides>) -> (Overrides, usize) {
    let mut claims: HashMap<(u8, usize), u32> = HashMap::new();
    let keys = |o: &Overrides| -> Vec<(u8, usize)> {
        let mut k: Vec<(u8, usize)> = o.faces.iter().map(|r| (0, r.0)).collect();
        k.extend(o.edges.iter().map(|r| (1, r.0)));
        k.extend(o.vertices.iter().map(|r| (2, r.0)));
        k
    };
    for o in &per_ev {
        for key in keys(o) {
            *claims.entry(key).or_insert(0) += 1;
        }
    }
    let mut out = Overrides::default();
    let mut dropped = 0;
    for o in per_ev {
        if keys(&o).iter().any(|k| claims[k] > 1) {
            dropped += 1;
            continue;
        }
        out.faces.extend(o.faces);
        out.edges.extend(o.edges);
        out.vertices.extend(o.vertices);
    }
    (out, dropped)
}

/// A scheme's rules must have the documented shape and be affine invariant.
fn check_rules(rules: &NeighbourhoodRules, valence: usize, scheme: &str) -> Result<()> {
    let len = rules.stencil_len();
    let bad = |what: String| {
        Error::Internal(format!(
            "scheme {scheme} returned malformed rules at valence {valence}: {what}"
        ))
    };
    if rules.valence != valence {
        return Err(bad("wrong valence".into()));
    }
    let mut stencils: Vec<(&Vec<f64>, f64)> = rules.vertex.iter().map(|s| (s, 1.0)).collect();
    let groups = [
        ("spoke_edges", &rules.spoke_edges, valence),
        ("faces", &rules.faces, valence),
        ("ring_vertices", &rules.ring_vertices, 2 * valence),
        ("ring_edges", &rules.ring_edges, 2 * valence),
    ];
    for (name, group, count) in groups {
        if let Some(g) = group {
            if g.len() != count {
                return Err(bad(format!("{name} has {} stencils, not {count}", g.len())));
            }
            stencils.extend(g.iter().map(|s| (s, 1.0)));
        }
    }
    let two_ring_only = rules.ring_vertices.is_some() || rules.ring_edges.is_some();
    if two_ring_only && rules.reach != crate::scheme::Reach::TwoRing {
        return Err(bad(
            "ring_vertices and ring_edges need Reach::TwoRing".into()
        ));
    }
    if let Some(limit) = &rules.limit {
        stencils.push((&limit.position, 1.0));
        stencils.extend(limit.tangents.iter().map(|t| (t, 0.0)));
    }
    for (s, expected) in stencils {
        let sum: f64 = s.iter().sum();
        if s.len() != len {
            return Err(bad(format!("a stencil has {} weights, not {len}", s.len())));
        }
        if (sum - expected).abs() > 1e-9 || s.iter().any(|w| !w.is_finite()) {
            return Err(bad(format!("a stencil sums to {sum}, not {expected}")));
        }
    }
    Ok(())
}
