//! Sparse stencil tables: each row is a weighted sum of source points.

use rayon::prelude::*;

/// Rows at or above which [`StencilTable::apply`] runs in parallel; below it the thread
/// hand-off costs more than the arithmetic.
const PARALLEL_ROWS: usize = 4096;
/// Rows per parallel task.
const CHUNK_ROWS: usize = 1024;

/// A replacement row for [`StencilTable::replace_rows`]: row index and entries.
pub type Row = (usize, Vec<(u32, f64)>);

/// A compressed-row table of stencils: row `r` is `Σ weights[k] · src[indices[k]]` for
/// `k` in `offsets[r]..offsets[r + 1]`, applied to xyz points.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StencilTable {
    offsets: Vec<u32>,
    indices: Vec<u32>,
    weights: Vec<f64>,
}

impl StencilTable {
    /// An empty table with room for `rows` rows of about `per_row` entries.
    pub fn with_capacity(rows: usize, per_row: usize) -> Self {
        let mut offsets = Vec::with_capacity(rows + 1);
        offsets.push(0);
        StencilTable {
            offsets,
            indices: Vec::with_capacity(rows * per_row),
            weights: Vec::with_capacity(rows * per_row),
        }
    }

    /// Build a table of `rows` rows in parallel blocks: `block` builds the rows of one
    /// range of row indices, in order. The result does not depend on the thread count.
    pub fn build_blocks<F>(rows: usize, block: F) -> crate::Result<Self>
    where
        F: Fn(std::ops::Range<usize>) -> crate::Result<StencilTable> + Sync,
    {
        const BLOCK_ROWS: usize = 16384;
        let ranges: Vec<_> = (0..rows)
            .step_by(BLOCK_ROWS)
            .map(|a| a..(a + BLOCK_ROWS).min(rows))
            .collect();
        let parts: Vec<StencilTable> = ranges
            .into_par_iter()
            .map(&block)
            .collect::<crate::Result<_>>()?;
        Ok(Self::concatenate(parts))
    }

    fn concatenate(parts: Vec<StencilTable>) -> Self {
        let rows = parts.iter().map(|p| p.rows()).sum();
        let entries = parts.iter().map(|p| p.indices.len()).sum();
        let mut out = StencilTable::with_capacity(rows, 0);
        out.indices.reserve(entries);
        out.weights.reserve(entries);
        for part in parts {
            let base = out.indices.len() as u32;
            out.offsets
                .extend(part.offsets[1..].iter().map(|o| o + base));
            out.indices.extend_from_slice(&part.indices);
            out.weights.extend_from_slice(&part.weights);
        }
        out
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Append one entry to the row being built.
    pub fn push(&mut self, index: u32, weight: f64) {
        if weight != 0.0 {
            self.indices.push(index);
            self.weights.push(weight);
        }
    }

    /// Close the row being built.
    pub fn end_row(&mut self) {
        self.offsets.push(self.indices.len() as u32);
    }

    /// Row `r` as (indices, weights).
    pub fn row(&self, r: usize) -> (&[u32], &[f64]) {
        let (a, b) = (self.offsets[r] as usize, self.offsets[r + 1] as usize);
        (&self.indices[a..b], &self.weights[a..b])
    }

    /// Replace row `r` (used for the few rows a scheme overrides near an EV).
    pub fn replace_rows(&mut self, replacements: &[Row]) {
        if replacements.is_empty() {
            return;
        }
        let mut map: Vec<Option<&Vec<(u32, f64)>>> = vec![None; self.rows()];
        for (r, entries) in replacements {
            map[*r] = Some(entries);
        }
        let mut out = StencilTable::with_capacity(self.rows(), 0);
        for (r, replacement) in map.iter().enumerate() {
            match replacement {
                Some(entries) => entries.iter().for_each(|&(i, w)| out.push(i, w)),
                None => {
                    let (idx, w) = self.row(r);
                    out.indices.extend_from_slice(idx);
                    out.weights.extend_from_slice(w);
                }
            }
            out.end_row();
        }
        *self = out;
    }

    /// Evaluate every row on `src` (xyz per point) into `dst` (xyz per row).
    pub fn apply(&self, src: &[f64], dst: &mut [f64]) {
        debug_assert_eq!(dst.len(), 3 * self.rows());
        if self.rows() >= PARALLEL_ROWS {
            dst.par_chunks_mut(3 * CHUNK_ROWS)
                .enumerate()
                .for_each(|(chunk, out)| self.apply_rows(src, chunk * CHUNK_ROWS, out));
        } else {
            self.apply_rows(src, 0, dst);
        }
    }

    fn apply_rows(&self, src: &[f64], first: usize, out: &mut [f64]) {
        for (k, p) in out.chunks_exact_mut(3).enumerate() {
            let (idx, w) = self.row(first + k);
            let mut acc = [0.0f64; 3];
            for (&i, &wi) in idx.iter().zip(w) {
                let s = &src[3 * i as usize..3 * i as usize + 3];
                acc[0] += wi * s[0];
                acc[1] += wi * s[1];
                acc[2] += wi * s[2];
            }
            p.copy_from_slice(&acc);
        }
    }
}
