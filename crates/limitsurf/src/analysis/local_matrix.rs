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

/// A square matrix stored by rows, nonzeros only (compressed sparse rows, columns
/// ascending). A 1-ring scheme's rows read a few points each, so valence 360's 2-ring
/// matrix holds about 30 000 entries instead of 4.7 million; a 2-ring scheme's rows
/// near the EV are dense, and cost what a dense matrix would.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalMatrix {
    /// Valence of the EV.
    pub valence: usize,
    /// The neighbourhood the rows and columns index.
    pub reach: Reach,
    /// Number of rows (= columns): 2n + 1 or 6n + 1.
    pub size: usize,
    /// Row i's entries are `columns[starts[i]..starts[i + 1]]` and the same range of
    /// `values`.
    starts: Vec<usize>,
    columns: Vec<u32>,
    values: Vec<f64>,
}

impl LocalMatrix {
    /// The matrix whose row `i` is `rows[i]`, given as (column, weight) pairs in any
    /// order; repeated columns are summed and zeros dropped. An error when a column is
    /// out of range or the row count is not `reach.len(valence)`.
    pub fn from_rows(valence: usize, reach: Reach, rows: Vec<Vec<(u32, f64)>>) -> Result<Self> {
        let size = reach.len(valence);
        if rows.len() != size {
            return Err(Error::invalid(
                "local matrix",
                format!("{} rows for a neighbourhood of {size}", rows.len()),
            ));
        }
        let mut m = LocalMatrix {
            valence,
            reach,
            size,
            starts: Vec::with_capacity(size + 1),
            columns: Vec::new(),
            values: Vec::new(),
        };
        m.starts.push(0);
        for (i, mut row) in rows.into_iter().enumerate() {
            if let Some(&(j, _)) = row.iter().find(|e| e.0 as usize >= size) {
                return Err(Error::invalid(
                    "local matrix",
                    format!("row {i} has column {j}, beyond the size {size}"),
                ));
            }
            // Stable, so repeated columns sum in the order given (bit-for-bit what a
            // dense accumulation in that order gives).
            row.sort_by_key(|e| e.0);
            let mut k = 0;
            while k < row.len() {
                let j = row[k].0;
                let mut w = 0.0;
                while k < row.len() && row[k].0 == j {
                    w += row[k].1;
                    k += 1;
                }
                if w != 0.0 {
                    m.columns.push(j);
                    m.values.push(w);
                }
            }
            m.starts.push(m.columns.len());
        }
        Ok(m)
    }

    /// The matrix with row-major entries `data` (`reach.len(valence)`² of them).
    pub fn from_dense(valence: usize, reach: Reach, data: &[f64]) -> Result<Self> {
        let size = reach.len(valence);
        if data.len() != size * size {
            return Err(Error::invalid(
                "local matrix",
                format!("{} entries for a {size} × {size} matrix", data.len()),
            ));
        }
        let rows = data
            .chunks(size)
            .map(|r| {
                r.iter()
                    .enumerate()
                    .filter(|e| *e.1 != 0.0)
                    .map(|(j, &w)| (j as u32, w))
                    .collect()
            })
            .collect();
        Self::from_rows(valence, reach, rows)
    }

    /// Entry (row `i`, column `j`).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (columns, values) = self.row(i);
        match columns.binary_search(&(j as u32)) {
            Ok(k) => values[k],
            Err(_) => 0.0,
        }
    }

    /// Row `i`'s nonzero columns (ascending) and their weights.
    pub fn row(&self, i: usize) -> (&[u32], &[f64]) {
        let range = self.starts[i]..self.starts[i + 1];
        (&self.columns[range.clone()], &self.values[range])
    }

    /// Row `i` with every column.
    pub fn dense_row(&self, i: usize) -> Vec<f64> {
        let mut out = vec![0.0; self.size];
        let (columns, values) = self.row(i);
        for (&j, &w) in columns.iter().zip(values) {
            out[j as usize] = w;
        }
        out
    }

    /// Every entry, row-major.
    pub fn to_dense(&self) -> Vec<f64> {
        (0..self.size).flat_map(|i| self.dense_row(i)).collect()
    }

    /// The product with the column `x` (of length `size`).
    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        (0..self.size)
            .map(|i| {
                let (columns, values) = self.row(i);
                columns
                    .iter()
                    .zip(values)
                    .map(|(&j, &w)| w * x[j as usize])
                    .sum()
            })
            .collect()
    }

    /// The largest |entry|.
    pub fn max_abs(&self) -> f64 {
        self.values.iter().fold(0.0f64, |a, x| a.max(x.abs()))
    }

    /// The number of stored (nonzero) entries.
    pub fn nonzeros(&self) -> usize {
        self.values.len()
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
    let mut rows = Vec::with_capacity(new.points.len());
    for &p in &new.points {
        let mut row = Vec::new();
        for (source, w) in child_row(p as usize, &layout, faces, edges, vertices) {
            match column
                .get(source as usize)
                .copied()
                .filter(|&j| j != usize::MAX)
            {
                Some(j) => row.push((j as u32, w)),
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
        rows.push(row);
    }
    LocalMatrix::from_rows(n, reach, rows)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Sparse storage keeps every entry: dense → rows → dense is the identity, repeated
    /// columns sum, and a product equals the dense one.
    #[test]
    fn rows_and_dense_agree() {
        let n = 3;
        let size = Reach::OneRing.len(n);
        let data: Vec<f64> = (0..size * size)
            .map(|k| {
                if k % 3 == 0 {
                    0.0
                } else {
                    (k as f64 * 0.37).sin()
                }
            })
            .collect();
        let m = LocalMatrix::from_dense(n, Reach::OneRing, &data).unwrap();
        assert_eq!(m.to_dense(), data);
        assert_eq!(m.nonzeros(), data.iter().filter(|&&x| x != 0.0).count());
        let x: Vec<f64> = (0..size).map(|j| j as f64 - 2.5).collect();
        for (i, y) in m.apply(&x).into_iter().enumerate() {
            let dense: f64 = (0..size).map(|j| data[i * size + j] * x[j]).sum();
            assert!((y - dense).abs() < 1e-14);
        }
        let mut rows = vec![Vec::new(); size];
        rows[2] = vec![(4, 0.5), (1, 0.25), (4, 0.25), (3, 0.0)];
        let m = LocalMatrix::from_rows(n, Reach::OneRing, rows).unwrap();
        assert_eq!(m.row(2), (&[1u32, 4][..], &[0.25, 0.75][..]));
        assert_eq!(m.get(2, 4), 0.75);
        assert_eq!(m.get(2, 3), 0.0);
        assert!(LocalMatrix::from_rows(n, Reach::OneRing, vec![Vec::new(); 2]).is_err());
        assert!(LocalMatrix::from_dense(n, Reach::OneRing, &[0.0; 3]).is_err());
    }

    /// An entry present on one side of the rotation only breaks the symmetry.
    #[test]
    fn one_sided_entries_break_symmetry() {
        let n = 5;
        let m = local_matrix(&crate::scheme::CatmullClark, n, Reach::OneRing).unwrap();
        assert!(super::super::is_rotation_symmetric(&m));
        let mut data = m.to_dense();
        // Row 1 (an edge point) gains a weight on a point no other edge row reads.
        data[m.size + m.size - 1] += 1e-3;
        let broken = LocalMatrix::from_dense(n, Reach::OneRing, &data).unwrap();
        assert!(!super::super::is_rotation_symmetric(&broken));
    }
}
