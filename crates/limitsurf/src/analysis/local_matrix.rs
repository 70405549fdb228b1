//! The local subdivision matrix of an interior extraordinary vertex, assembled by the
//! refinement code itself on a canonical neighbourhood, so that the analysis sees
//! exactly the rules refinement applies.
//!
//! The canonical neighbourhood is [`crate::shapes::fan`]`(n, 2)`: n sectors of 2 × 2
//! quads around the EV, whose 2-ring is regular. One refinement step maps its old 2-ring
//! (or 1-ring) to the new one; row `i`, column `j` of the matrix is the weight of old
//! point `j` in new point `i`, both in the orders of [`Reach`].

use crate::mesh::Topology;
use crate::refine::{gather, ChildLayout, RefineOptions, RefinementPlan, StencilTable};
use crate::scheme::{Reach, Scheme};
use crate::{Error, Result};

/// A dense square matrix, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalMatrix {
    /// Valence of the EV.
    pub valence: usize,
    /// The neighbourhood the rows and columns index.
    pub reach: Reach,
    /// Number of rows (= columns): 2n + 1 or 6n + 1.
    pub size: usize,
    /// Entries, row-major.
    pub data: Vec<f64>,
}

impl LocalMatrix {
    /// Entry (row `i`, column `j`).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.size + j]
    }
}

/// The local subdivision matrix of `scheme` at an interior EV of valence `n` (n ≥ 3).
///
/// For [`Reach::OneRing`] the new 1-ring must depend on the old 1-ring only (true of
/// Catmull-Clark and of every scheme whose EV rules have 1-ring reach); otherwise an
/// error says so and the 2-ring matrix is the one to use.
pub fn local_matrix(scheme: &dyn Scheme, n: usize, reach: Reach) -> Result<LocalMatrix> {
    if n < 3 {
        return Err(Error::Unsupported(format!(
            "local subdivision matrices need valence 3 or more, not {n}"
        )));
    }
    let mesh = crate::shapes::fan(n, 2);
    let parent = Topology::with_options(
        &mesh,
        &crate::mesh::TopologyOptions::default().with_max_valence(n.max(4)),
    )?;
    let plan = RefinementPlan::new(&parent, scheme, 1, &RefineOptions::default())?;
    let child = plan.topology(1);
    let layout = ChildLayout::of(&parent);
    let centre = layout.vertex_point(0) as usize;
    let shape = |what: &str| Error::Internal(format!("canonical fan has no regular {what}"));
    let old = gather(&parent, 0, reach).ok_or_else(|| shape("old neighbourhood"))?;
    let new = gather(child, centre, reach).ok_or_else(|| shape("new neighbourhood"))?;
    // Column of each parent vertex (usize::MAX outside the neighbourhood): a table, not
    // a map, since a 2-ring scheme's rows read every one of the 6n + 1 points.
    let mut column = vec![usize::MAX; parent.vertex_count()];
    for (j, &p) in old.points.iter().enumerate() {
        column[p as usize] = j;
    }
    let [faces, edges, vertices] = plan.step_stencils(0);
    let size = reach.len(n);
    let mut data = vec![0.0; size * size];
    for (i, &p) in new.points.iter().enumerate() {
        for (source, w) in child_row(p as usize, &layout, faces, edges, vertices) {
            match column
                .get(source as usize)
                .copied()
                .filter(|&j| j != usize::MAX)
            {
                Some(j) => data[i * size + j] += w,
                None if w.abs() > 1e-15 => {
                    return Err(Error::Unsupported(format!(
                        "scheme {}: at valence {n} the new neighbourhood depends on points \
                         outside the old {reach:?}; analyse it with Reach::TwoRing",
                        scheme.name()
                    )))
                }
                None => {}
            }
        }
    }
    Ok(LocalMatrix {
        valence: n,
        reach,
        size,
        data,
    })
}

/// The stencil of child point `p` over parent points (face points expanded).
fn child_row(
    p: usize,
    layout: &ChildLayout,
    faces: &StencilTable,
    edges: &StencilTable,
    vertices: &StencilTable,
) -> Vec<(u32, f64)> {
    let nv = layout.vertices as u32;
    let (idx, w) = if p < layout.faces {
        faces.row(p)
    } else if p < layout.faces + layout.edges {
        edges.row(p - layout.faces)
    } else {
        vertices.row(p - layout.faces - layout.edges)
    };
    if p < layout.faces {
        return idx.iter().copied().zip(w.iter().copied()).collect();
    }
    let mut out = Vec::with_capacity(2 * idx.len());
    for (&i, &wi) in idx.iter().zip(w) {
        if i < nv {
            out.push((i, wi));
        } else {
            let (fi, fw) = faces.row((i - nv) as usize);
            out.extend(fi.iter().zip(fw).map(|(&j, &wj)| (j, wi * wj)));
        }
    }
    out
}
