//! Limit stencils stored compactly: per row, the gathered neighbourhood (vertex indices)
//! and the index of a weight set shared by every row of the same configuration.
//!
//! A level of n vertices has a handful of configurations, so storing three weights per
//! entry (position and two tangents) would cost ~30 f64 per vertex for no information;
//! here a row costs its neighbour indices and one configuration index, and applying
//! the table reads each neighbourhood once for all three results.

use super::unit_normal::unit_cross;
use rayon::prelude::*;

/// Rows per parallel task when applying.
const CHUNK_ROWS: usize = 4096;

/// Weights of one configuration: position and two tangents, aligned with the row's
/// neighbourhood.
pub(crate) type WeightSet = [Vec<f64>; 3];

/// Position-and-tangent stencils with shared weights.
#[derive(Debug, Clone, Default)]
pub(crate) struct FrameStencils {
    offsets: Vec<u32>,
    points: Vec<u32>,
    set_of_row: Vec<u32>,
    sets: Vec<WeightSet>,
}

impl FrameStencils {
    pub(crate) fn new() -> Self {
        FrameStencils {
            offsets: vec![0],
            ..Default::default()
        }
    }

    /// Add a weight set; returns its index for [`FrameStencils::push_row`].
    pub(crate) fn add_set(&mut self, set: WeightSet) -> u32 {
        self.sets.push(set);
        (self.sets.len() - 1) as u32
    }

    /// Add a row over `points` using weight set `set`.
    pub(crate) fn push_row(&mut self, points: &[u32], set: u32) {
        self.points.extend_from_slice(points);
        self.offsets.push(self.points.len() as u32);
        self.set_of_row.push(set);
    }

    /// Replace rows by their own neighbourhoods and weights (tuned EVs' stencils), in
    /// one rebuild.
    pub(crate) fn replace_rows(&mut self, replacements: Vec<(usize, Vec<u32>, WeightSet)>) {
        if replacements.is_empty() {
            return;
        }
        let mut by_row: Vec<Option<(Vec<u32>, u32)>> = vec![None; self.rows()];
        for (row, points, set) in replacements {
            let id = self.add_set(set);
            by_row[row] = Some((points, id));
        }
        let mut rebuilt = FrameStencils::new();
        rebuilt.sets = std::mem::take(&mut self.sets);
        for (r, replacement) in by_row.iter().enumerate() {
            match replacement {
                Some((points, id)) => rebuilt.push_row(points, *id),
                None => rebuilt.push_row(self.row_points(r), self.set_of_row[r]),
            }
        }
        *self = rebuilt;
    }

    pub(crate) fn rows(&self) -> usize {
        self.set_of_row.len()
    }

    /// Points and weights of row `r`.
    pub(crate) fn row(&self, r: usize) -> (&[u32], &WeightSet) {
        (self.row_points(r), &self.sets[self.set_of_row[r] as usize])
    }

    fn row_points(&self, r: usize) -> &[u32] {
        &self.points[self.offsets[r] as usize..self.offsets[r + 1] as usize]
    }

    /// Concatenate tables built for consecutive blocks of rows.
    pub(crate) fn concatenate(parts: Vec<FrameStencils>) -> Self {
        let mut out = FrameStencils::new();
        for part in parts {
            let (base_set, base_point) = (out.sets.len() as u32, out.points.len() as u32);
            out.points.extend_from_slice(&part.points);
            out.offsets
                .extend(part.offsets[1..].iter().map(|o| o + base_point));
            out.set_of_row
                .extend(part.set_of_row.iter().map(|s| s + base_set));
            out.sets.extend(part.sets);
        }
        out
    }

    /// Evaluate on `src` (xyz per point): positions, two tangents and unit normals,
    /// xyz per row each.
    pub(crate) fn apply(&self, src: &[f64]) -> [Vec<f64>; 4] {
        let n3 = 3 * self.rows();
        let mut out: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; n3]);
        let [p, t1, t2, n] = &mut out;
        let chunk = 3 * CHUNK_ROWS;
        p.par_chunks_mut(chunk)
            .zip(t1.par_chunks_mut(chunk))
            .zip(t2.par_chunks_mut(chunk).zip(n.par_chunks_mut(chunk)))
            .enumerate()
            .for_each(|(c, ((p, t1), (t2, n)))| {
                let first = c * CHUNK_ROWS;
                for k in 0..p.len() / 3 {
                    let r = first + k;
                    let sums = self.row_sums(r, src);
                    p[3 * k..3 * k + 3].copy_from_slice(&sums[0]);
                    t1[3 * k..3 * k + 3].copy_from_slice(&sums[1]);
                    t2[3 * k..3 * k + 3].copy_from_slice(&sums[2]);
                    n[3 * k..3 * k + 3].copy_from_slice(&unit_cross(&sums[1], &sums[2]));
                }
            });
        out
    }

    fn row_sums(&self, r: usize, src: &[f64]) -> [[f64; 3]; 3] {
        let set = &self.sets[self.set_of_row[r] as usize];
        let mut acc = [[0.0f64; 3]; 3];
        for (k, &i) in self.row_points(r).iter().enumerate() {
            let s = &src[3 * i as usize..3 * i as usize + 3];
            for (a, w) in acc.iter_mut().zip(set) {
                let wk = w[k];
                a[0] += wk * s[0];
                a[1] += wk * s[1];
                a[2] += wk * s[2];
            }
        }
        acc
    }
}
