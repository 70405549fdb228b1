//! The polar artifact's cause, measured: under uniform refinement the spokes of an EV
//! shrink by λ per level while the regular edges halve, so their ratio grows like
//! (λ/½)ⁿ (TR-689 §1).
//!
//! Exact: the lengths are those of the refined control meshes (no approximation); the
//! regular edge length is the median edge of the level.

use crate::mesh::{PolyMesh, Topology};
use crate::refine::{RefineOptions, RefinementPlan};
use crate::scheme::Scheme;
use crate::{Error, Result};

/// The spoke/edge ratio at one level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpokeRatio {
    pub level: u32,
    /// Mean length of the EV's edges.
    pub spoke: f64,
    /// Median edge length of the level.
    pub regular: f64,
    pub ratio: f64,
}

/// Spoke/edge ratios of interior vertex `v` (which must be extraordinary) at levels
/// 0 … `levels` of uniform refinement of `mesh` under `scheme`. Vertex points keep
/// their vertex's role level to level, so the EV is followed exactly.
pub fn spoke_ratios(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    v: usize,
    levels: u32,
) -> Result<Vec<SpokeRatio>> {
    let topology = Topology::new(mesh)?;
    if v >= topology.vertex_count() || topology.is_boundary_vertex(v) {
        return Err(Error::invalid(
            "vertex",
            format!("vertex {v} is not an interior vertex of the mesh"),
        ));
    }
    let plan = RefinementPlan::new(
        &topology,
        scheme,
        levels as usize,
        &RefineOptions::default(),
    )?;
    let all = plan.refine_all(&mesh.positions)?;
    let mut vertex = v;
    let mut out = Vec::with_capacity(levels as usize + 1);
    for (level, positions) in all.iter().enumerate() {
        let t = plan.topology(level);
        if level > 0 {
            vertex = crate::refine::ChildLayout::of(plan.topology(level - 1)).vertex_point(vertex)
                as usize;
        }
        let length = |e: [u32; 2]| {
            let (a, b) = (3 * e[0] as usize, 3 * e[1] as usize);
            (0..3)
                .map(|k| (positions[a + k] - positions[b + k]).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let mut lengths: Vec<f64> = t.edges().iter().map(|&e| length(e)).collect();
        let spokes: Vec<f64> = t
            .edges()
            .iter()
            .filter(|e| e.contains(&(vertex as u32)))
            .map(|&e| length(e))
            .collect();
        let mid = lengths.len() / 2;
        lengths.select_nth_unstable_by(mid, f64::total_cmp);
        let regular = lengths[mid];
        let spoke = spokes.iter().sum::<f64>() / spokes.len().max(1) as f64;
        out.push(SpokeRatio {
            level: level as u32,
            spoke,
            regular,
            ratio: spoke / regular,
        });
    }
    Ok(out)
}
