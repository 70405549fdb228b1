//! Limit positions, tangents and normals of the vertices of a level.
//!
//! Exact: the masks are the left eigenvectors of the scheme's local subdivision matrix
//! (closed forms for Catmull-Clark, see [`crate::scheme::CatmullClark`]), so the results
//! are the limit surface's points and tangent planes at the vertices, to rounding.
//! Limit masks need quads around a vertex; where a level still has other faces (a base
//! mesh with triangles or n-gons), or where a tuned scheme's EVs are not yet isolated
//! enough for its rules to apply, the plan takes refinement steps first (at most
//! [`MAX_PRE_STEPS`]) and applies the masks to each vertex's descendant vertex point,
//! whose limit is the same point. A tuned EV whose rules carry their own limit stencils
//! ([`crate::scheme::NeighbourhoodRules::limit`]) gets those.

use super::config::ConfigCache;
use super::level::{child_topology, ChildLayout};
use super::override_rules::{has_conflicts, tuned_evs};
use super::plan::{level_stencils, mesh_of, LevelStencils};
use super::stencil::{Row, StencilTable};
use super::RefineOptions;
use crate::mesh::{PolyMesh, Topology};
use crate::scheme::{LimitMask, LimitMasks, Scheme, VertexConfig};
use crate::{Error, Result};
use std::collections::HashMap;

/// Most refinement steps a [`LimitPlan`] takes before applying limit masks.
pub const MAX_PRE_STEPS: usize = 4;

/// Limit positions and frames of every vertex of a level.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitFrame {
    /// Limit positions, xyz per vertex.
    pub positions: Vec<f64>,
    /// First limit tangents, xyz per vertex (scale without meaning).
    pub tangents1: Vec<f64>,
    /// Second limit tangents, xyz per vertex.
    pub tangents2: Vec<f64>,
    /// Unit normals `t1 × t2 / |t1 × t2|`, outward; zero where the frame degenerates.
    pub normals: Vec<f64>,
}

/// Limit stencils of one topology, built once and applied to any positions.
#[derive(Debug, Clone)]
pub struct LimitPlan {
    vertex_count: usize,
    pre_steps: Vec<LevelStencils>,
    position: StencilTable,
    tangents: [StencilTable; 2],
}

impl LimitPlan {
    /// Limit stencils of every vertex of `topology` under `scheme`.
    pub fn new(topology: &Topology, scheme: &dyn Scheme, options: &RefineOptions) -> Result<Self> {
        let mut rows: Vec<usize> = (0..topology.vertex_count()).collect();
        let mut pre_steps = Vec::new();
        let mut child: Topology;
        let mut level = topology;
        while needs_step(level, scheme, options)? {
            if pre_steps.len() == MAX_PRE_STEPS {
                return Err(Error::Unsupported(format!(
                    "scheme {}: extraordinary vertices still share neighbourhoods after {} \
                     steps; limit masks cannot be applied",
                    scheme.name(),
                    MAX_PRE_STEPS
                )));
            }
            pre_steps.push(level_stencils(level, scheme, options)?);
            let layout = ChildLayout::of(level);
            rows.iter_mut()
                .for_each(|r| *r = layout.vertex_point(*r) as usize);
            child = child_topology(level)?;
            level = &child;
        }
        let [position, t1, t2] = limit_tables(level, &rows, scheme, options)?;
        Ok(LimitPlan {
            vertex_count: topology.vertex_count(),
            pre_steps,
            position,
            tangents: [t1, t2],
        })
    }

    /// Limit positions, tangents and normals for `positions` (xyz per vertex).
    pub fn apply(&self, positions: &[f64]) -> Result<LimitFrame> {
        if positions.len() != 3 * self.vertex_count {
            return Err(Error::invalid(
                "positions",
                format!(
                    "{} values given, the level has {} vertices",
                    positions.len(),
                    self.vertex_count
                ),
            ));
        }
        let mut stepped: Option<Vec<f64>> = None;
        for step in &self.pre_steps {
            stepped = Some(step.apply(stepped.as_deref().unwrap_or(positions)));
        }
        let source = stepped.as_deref().unwrap_or(positions);
        let n3 = 3 * self.vertex_count;
        let mut frame = LimitFrame {
            positions: vec![0.0; n3],
            tangents1: vec![0.0; n3],
            tangents2: vec![0.0; n3],
            normals: vec![0.0; n3],
        };
        self.position.apply(source, &mut frame.positions);
        self.tangents[0].apply(source, &mut frame.tangents1);
        self.tangents[1].apply(source, &mut frame.tangents2);
        for (k, n) in frame.normals.chunks_exact_mut(3).enumerate() {
            let t1 = &frame.tangents1[3 * k..3 * k + 3];
            let t2 = &frame.tangents2[3 * k..3 * k + 3];
            n.copy_from_slice(&unit_cross(t1, t2));
        }
        Ok(frame)
    }
}

/// Push every vertex of `mesh` to its limit position and attach limit normals.
pub fn limit_points(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<PolyMesh> {
    let topology = Topology::new(mesh)?;
    let frame = LimitPlan::new(&topology, scheme, options)?.apply(&mesh.positions)?;
    let mut out = mesh_of(&topology, frame.positions);
    out.normals = Some(frame.normals);
    Ok(out)
}

/// Limit masks apply directly only to all-quad levels whose tuned EVs are isolated.
fn needs_step(level: &Topology, scheme: &dyn Scheme, options: &RefineOptions) -> Result<bool> {
    Ok(!level.is_all_quads() || has_conflicts(level, scheme, options)?)
}

/// `a × b / |a × b|`, or zero when the cross product vanishes.
pub(crate) fn unit_cross(a: &[f64], b: &[f64]) -> [f64; 3] {
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        [c[0] / len, c[1] / len, c[2] / len]
    } else {
        [0.0; 3]
    }
}

/// Position and tangent stencils of the listed vertices of an all-quad neighbourhood.
fn limit_tables(
    topology: &Topology,
    vertices: &[usize],
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<[StencilTable; 3]> {
    let all_quads = topology.is_all_quads();
    let table = |which: usize| {
        StencilTable::build_blocks(vertices.len(), |range| {
            let mut cache = ConfigCache::with_quads(topology, options.boundary, all_quads);
            let mut table = StencilTable::with_capacity(range.len(), 9);
            for &v in &vertices[range] {
                let masks = cache.get(v, |config| {
                    let masks = scheme.limit_masks(config)?;
                    check_limit_masks(&masks, config, &scheme.name())?;
                    Ok(masks)
                })?;
                let mask = [&masks.position, &masks.tangents[0], &masks.tangents[1]][which];
                push_limit_row(&mut table, topology, v, mask);
            }
            Ok(table)
        })
    };
    let mut tables = [table(0)?, table(1)?, table(2)?];
    apply_neighbourhood_limits(&mut tables, topology, vertices, scheme, options)?;
    Ok(tables)
}

/// Replace the rows of tuned EVs whose rules bring their own limit stencils.
fn apply_neighbourhood_limits(
    tables: &mut [StencilTable; 3],
    topology: &Topology,
    vertices: &[usize],
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<()> {
    let tuned = tuned_evs(topology, scheme, options)?;
    if tuned.iter().all(|(_, rules)| rules.limit.is_none()) {
        return Ok(());
    }
    let row_of: HashMap<usize, usize> = vertices.iter().enumerate().map(|(r, &v)| (v, r)).collect();
    let mut replacements: [Vec<Row>; 3] = Default::default();
    for (hood, rules) in &tuned {
        let (Some(limit), Some(&row)) = (&rules.limit, row_of.get(&(hood.points[0] as usize)))
        else {
            continue;
        };
        let stencils = [&limit.position, &limit.tangents[0], &limit.tangents[1]];
        for (k, w) in stencils.iter().enumerate() {
            let entries = hood.points.iter().copied().zip(w.iter().copied()).collect();
            replacements[k].push((row, entries));
        }
    }
    for (table, rows) in tables.iter_mut().zip(&replacements) {
        table.replace_rows(rows);
    }
    Ok(())
}

fn push_limit_row(table: &mut StencilTable, topology: &Topology, v: usize, mask: &LimitMask) {
    let ring = topology.ring(v);
    table.push(v as u32, mask.vertex);
    for (&e, &w) in ring.edges.iter().zip(&mask.edges) {
        table.push(topology.other_end(e as usize, v as u32), w);
    }
    for ((&f, &c), &w) in ring.faces.iter().zip(ring.corners).zip(&mask.faces) {
        let face = topology.face(f as usize);
        table.push(face[(c as usize + 2) % face.len()], w);
    }
    table.end_row();
}

fn check_limit_masks(masks: &LimitMasks, config: &VertexConfig, scheme: &str) -> Result<()> {
    let all = [&masks.position, &masks.tangents[0], &masks.tangents[1]];
    for (k, m) in all.iter().enumerate() {
        let expected = if k == 0 { 1.0 } else { 0.0 };
        if m.edges.len() != config.edges
            || m.faces.len() != config.faces
            || (m.sum() - expected).abs() > 1e-9
        {
            return Err(Error::Internal(format!(
                "scheme {scheme} returned a malformed limit mask for {config:?}"
            )));
        }
    }
    Ok(())
}
