//! Applying a scheme's [`NeighbourhoodRules`] around extraordinary vertices.
//!
//! An interior EV whose faces are all quads gets the scheme's rules for its new vertex
//! point, its spoke edge points and the face points of its quads. Where two EVs would
//! claim the same new point (EVs sharing a face, as on a cube's base mesh), neither gets
//! tuned rules at that level: both keep the standard rules for one step, after which
//! uniform refinement has separated them. This is the usual convention for tuned
//! schemes, whose analysis concerns an isolated EV.

use super::config::{one_ring, ConfigCache};
use super::RefineOptions;
use crate::mesh::Topology;
use crate::scheme::{NeighbourhoodRules, Scheme};
use crate::{Error, Result};
use std::collections::HashMap;
use std::sync::Arc;

/// Replacement rows for the three stencil tables of a level (row index, entries).
#[derive(Debug, Default)]
pub(crate) struct Overrides {
    pub(crate) faces: Vec<(usize, Vec<(u32, f64)>)>,
    pub(crate) edges: Vec<(usize, Vec<(u32, f64)>)>,
    pub(crate) vertices: Vec<(usize, Vec<(u32, f64)>)>,
    /// The EVs that received tuned rules.
    pub(crate) tuned: Vec<u32>,
}

/// Collect the overrides the scheme asks for on this level.
pub(crate) fn neighbourhood_overrides(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<Overrides> {
    let mut rules_by_valence: HashMap<usize, Option<Arc<NeighbourhoodRules>>> = HashMap::new();
    let mut candidates = Vec::new();
    let configs: ConfigCache<()> = ConfigCache::new(parent, options.boundary);
    for v in 0..parent.vertex_count() {
        // Cheap test first: most vertices of a refined level are regular.
        if parent.valence(v) == 4 || parent.is_boundary_vertex(v) {
            continue;
        }
        let config = configs.config(v);
        if !(config.is_extraordinary() && config.all_quads) {
            continue;
        }
        let rules = match rules_by_valence.get(&config.edges) {
            Some(r) => r.clone(),
            None => {
                let r = scheme.neighbourhood_rules(config.edges)?;
                if let Some(r) = &r {
                    check_rules(r, config.edges, &scheme.name())?;
                }
                rules_by_valence.insert(config.edges, r.clone());
                r
            }
        };
        if let Some(rules) = rules {
            candidates.push((v, rules));
        }
    }
    Ok(exclusive_overrides(parent, &candidates))
}

/// Keep only EVs whose faces no other candidate EV touches, and build their rows.
fn exclusive_overrides(
    parent: &Topology,
    candidates: &[(usize, Arc<NeighbourhoodRules>)],
) -> Overrides {
    let mut claims: HashMap<u32, u32> = HashMap::new();
    for (v, _) in candidates {
        for &f in parent.ring(*v).faces {
            *claims.entry(f).or_insert(0) += 1;
        }
    }
    let mut out = Overrides::default();
    for (v, rules) in candidates {
        let ring = parent.ring(*v);
        if ring.faces.iter().any(|f| claims[f] > 1) {
            continue;
        }
        let neighbourhood = one_ring(parent, *v);
        let row = |weights: &[f64]| -> Vec<(u32, f64)> {
            neighbourhood
                .iter()
                .copied()
                .zip(weights.iter().copied())
                .collect()
        };
        if let Some(w) = &rules.vertex {
            out.vertices.push((*v, row(w)));
        }
        if let Some(spokes) = &rules.spoke_edges {
            for (&e, w) in ring.edges.iter().zip(spokes) {
                out.edges.push((e as usize, row(w)));
            }
        }
        if let Some(faces) = &rules.faces {
            for (&f, w) in ring.faces.iter().zip(faces) {
                out.faces.push((f as usize, row(w)));
            }
        }
        out.tuned.push(*v as u32);
    }
    out
}

/// A scheme's rules must have the documented shape and be affine invariant.
fn check_rules(rules: &NeighbourhoodRules, valence: usize, scheme: &str) -> Result<()> {
    let len = 2 * valence + 1;
    let bad = |what: &str| {
        Error::Internal(format!(
            "scheme {scheme} returned malformed rules at valence {valence}: {what}"
        ))
    };
    if rules.valence != valence {
        return Err(bad("wrong valence"));
    }
    let mut stencils: Vec<&Vec<f64>> = Vec::new();
    stencils.extend(rules.vertex.iter());
    for group in [&rules.spoke_edges, &rules.faces].into_iter().flatten() {
        if group.len() != valence {
            return Err(bad("a group does not have one stencil per spoke"));
        }
        stencils.extend(group.iter());
    }
    for s in stencils {
        if s.len() != len {
            return Err(bad("a stencil does not have 2n+1 weights"));
        }
        let sum: f64 = s.iter().sum();
        if (sum - 1.0).abs() > 1e-9 || s.iter().any(|w| !w.is_finite()) {
            return Err(bad(&format!("a stencil sums to {sum}, not 1")));
        }
    }
    Ok(())
}
