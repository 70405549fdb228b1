//! Edge and vertex stencils of a level with sharp features (creases, corners, darts,
//! sharpness running out), with OpenSubdiv's masks: a sharp edge's point is its
//! midpoint, a crease vertex moves along its two sharp edges (¾, ⅛, ⅛), a corner stays,
//! and where sharpness decays to smooth in this step the parent's and the child's masks
//! are blended by the fractional weight. Smooth elements keep the scheme's masks, so a
//! tuned scheme's rules apply wherever nothing is sharp.

use super::config::ConfigCache;
use super::creasing::{self, Rule};
use super::plan::{flat_vertex_mask, vertex_neighbourhood};
use super::sharpness::LevelSharpness;
use super::stencil::StencilTable;
use super::{ChildLayout, RefineOptions};
use crate::mesh::{Topology, TriangleSubdivision};
use crate::scheme::Scheme;
use crate::Result;

/// OpenSubdiv's face weight of a triangle next to a smooth edge under `TRI_SUB_SMOOTH`.
const SMOOTH_TRIANGLE_WEIGHT: f64 = 0.470;

/// The edge points of `parent`: rows over the parent's vertices followed by the new
/// face points, as [`super::plan`]'s tables.
pub(super) fn edge_stencils(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
    sharp: &LevelSharpness,
    child: &LevelSharpness,
) -> Result<StencilTable> {
    let nv = parent.vertex_count() as u32;
    let layout = ChildLayout::of(parent);
    let smooth = scheme.edge_mask(false);
    let mut table = StencilTable::new();
    for e in 0..parent.edge_count() {
        let [a, b] = parent.edge(e);
        let s = sharp.edges[e];
        let child_rule = child.rules[layout.edge_point(e) as usize];
        if creasing::is_sharp(s) && (child_rule == Rule::Crease || parent.is_boundary_edge(e)) {
            let set = table.add_set(&[0.5, 0.5]);
            table.push_row(set, &[a, b]);
            continue;
        }
        let [f0, f1] = parent.edge_faces(e);
        let (mut ends, mut faces) = (smooth.ends, smooth.faces);
        if options.triangles == TriangleSubdivision::Smooth {
            let tri = |f: u32| parent.face(f as usize).len() == 3;
            if tri(f0) || tri(f1) {
                let w = |f: u32| if tri(f) { SMOOTH_TRIANGLE_WEIGHT } else { 0.25 };
                let fw = 0.5 * (w(f0) + w(f1));
                let vw = 0.5 * (1.0 - 2.0 * fw);
                (ends, faces) = ([vw, vw], [fw, fw]);
            }
        }
        if creasing::is_sharp(s) {
            // Semi-sharp, smooth in the child: blend towards the midpoint by s.
            let p = f64::from(s);
            let c = 1.0 - p;
            ends = ends.map(|x| p * 0.5 + c * x);
            faces = faces.map(|x| x * c);
        }
        let set = table.add_set(&[ends[0], ends[1], faces[0], faces[1]]);
        table.push_row(set, &[a, b, nv + f0, nv + f1]);
    }
    Ok(table)
}

/// The vertex points of `parent` (rows over the parent's vertices and the new face
/// points).
pub(super) fn vertex_stencils(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
    sharp: &LevelSharpness,
    child: &LevelSharpness,
) -> Result<StencilTable> {
    let layout = ChildLayout::of(parent);
    let mut smooth_sets: ConfigCache<u32> = ConfigCache::new(parent, options.boundary);
    let mut table = StencilTable::new();
    let mut points = Vec::with_capacity(32);
    for v in 0..parent.vertex_count() {
        let ring = parent.ring(v);
        vertex_neighbourhood(parent, v, &mut points);
        let (ne, nf) = (ring.valence(), ring.face_count());
        let p_rule = sharp.rules[v];
        let c_rule = child.rules[layout.vertex_point(v) as usize];
        let smooth_mask = || -> Result<Vec<f64>> {
            let config = crate::scheme::VertexConfig {
                rule: crate::scheme::VertexRule::Smooth,
                edges: ne,
                faces: nf,
                all_quads: ring
                    .faces
                    .iter()
                    .all(|&f| parent.face(f as usize).len() == 4),
            };
            flat_vertex_mask(scheme, &config)
        };
        if matches!(p_rule, Rule::Smooth | Rule::Dart) {
            let set = *smooth_sets.get(v, |config| {
                let mut config = *config;
                config.rule = crate::scheme::VertexRule::Smooth;
                let mask = flat_vertex_mask(scheme, &config)?;
                Ok(table.add_set(&mask))
            })?;
            table.push_row(set, &points);
            continue;
        }
        let around = sharp.ring_edges(parent, v);
        let halves = creasing::child_edges_at_vertex(&around, options.crease_method);
        let mut mask = rule_mask(p_rule, &around, ne, nf);
        if c_rule != p_rule {
            let child_mask = match c_rule {
                Rule::Smooth | Rule::Dart => smooth_mask()?,
                rule => rule_mask(rule, &halves, ne, nf),
            };
            let (pv, cv) = (sharp.vertices[v], creasing::decrement(sharp.vertices[v]));
            let p = f64::from(creasing::fractional_weight(
                pv,
                cv,
                &around,
                &halves,
                options.crease_method,
            ));
            let c = 1.0 - p;
            for (m, x) in mask.iter_mut().zip(&child_mask) {
                *m = p * *m + c * x;
            }
        }
        let set = table.add_set(&mask);
        table.push_row(set, &points);
    }
    Ok(table)
}

/// The crease or corner mask (vertex, edges, faces) of a vertex with `ne` edges and
/// `nf` faces whose edges have sharpness `around`.
fn rule_mask(rule: Rule, around: &[f32], ne: usize, nf: usize) -> Vec<f64> {
    let mut mask = vec![0.0; 1 + ne + nf];
    match (rule, creasing::crease_ends(around)) {
        (Rule::Crease, Some([i, j])) => {
            mask[0] = 0.75;
            mask[1 + i] = 0.125;
            mask[1 + j] = 0.125;
        }
        _ => mask[0] = 1.0,
    }
    mask
}
