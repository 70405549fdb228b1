//! Limit positions, tangents and normals of the vertices of a level.
//!
//! Exact: the masks are the left eigenvectors of the scheme's local subdivision matrix
//! (closed forms for Catmull-Clark, see [`crate::scheme::CatmullClark`]), so the results
//! are the limit surface's points and tangent planes at the vertices, to rounding.
//! Limit masks need quads around a vertex; where a level still has other faces (a base
//! mesh with triangles or n-gons) the plan takes one refinement step first and applies
//! the masks to each vertex's child point, whose limit is the same point.

use super::config::ConfigCache;
use super::level::{child_topology, ChildLayout};
use super::plan::{level_stencils, mesh_of, LevelStencils};
use super::stencil::StencilTable;
use super::RefineOptions;
use crate::mesh::{PolyMesh, Topology};
use crate::scheme::{LimitMask, LimitMasks, Scheme, VertexConfig};
use crate::{Error, Result};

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
    pre_step: Option<LevelStencils>,
    position: StencilTable,
    tangents: [StencilTable; 2],
}

impl LimitPlan {
    /// Limit stencils of every vertex of `topology` under `scheme`.
    pub fn new(topology: &Topology, scheme: &dyn Scheme, options: &RefineOptions) -> Result<Self> {
        let vertices: Vec<usize> = (0..topology.vertex_count()).collect();
        if topology.is_all_quads() {
            let tables = limit_tables(topology, &vertices, scheme, options)?;
            return Ok(Self::from_tables(topology.vertex_count(), None, tables));
        }
        let step = level_stencils(topology, scheme, options)?;
        let child = child_topology(topology)?;
        let layout = ChildLayout::of(topology);
        let rows: Vec<usize> = vertices
            .iter()
            .map(|&v| layout.vertex_point(v) as usize)
            .collect();
        let tables = limit_tables(&child, &rows, scheme, options)?;
        Ok(Self::from_tables(
            topology.vertex_count(),
            Some(step),
            tables,
        ))
    }

    fn from_tables(n: usize, pre_step: Option<LevelStencils>, t: [StencilTable; 3]) -> Self {
        let [position, t1, t2] = t;
        LimitPlan {
            vertex_count: n,
            pre_step,
            position,
            tangents: [t1, t2],
        }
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
        let stepped;
        let source = match &self.pre_step {
            Some(step) => {
                stepped = step.apply(positions);
                &stepped
            }
            None => positions,
        };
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
    Ok([table(0)?, table(1)?, table(2)?])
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
