//! Sparse stencil tables: each row is a weighted sum of source points.
//!
//! Rows of the same configuration share one weight set: a row stores only its point
//! indices and the index of its set. A refined level has a handful of configurations
//! (face sizes, interior or boundary edges, vertex rules and valences), so this halves
//! to thirds the memory the position pass must stream, compared with storing a weight
//! per entry; rows a scheme overrides near an EV get sets of their own.

use rayon::prelude::*;

/// Rows at or above which [`StencilTable::apply`] runs in parallel; below it the thread
/// hand-off costs more than the arithmetic.
const PARALLEL_ROWS: usize = 4096;
/// Rows per parallel task.
const CHUNK_ROWS: usize = 1024;
/// Rows per parallel block when building.
const BLOCK_ROWS: usize = 16384;

/// A replacement row for [`StencilTable::replace_rows`]: row index and entries.
pub type Row = (usize, Vec<(u32, f64)>);

/// Where a table's point indices point: one array, or two arrays back to back (the
/// parent level's points, then the new face points), without concatenating them.
#[derive(Debug, Clone, Copy)]
pub enum Source<'a> {
    /// One array of xyz points.
    Whole(&'a [f64]),
    /// Indices below `first.len() / 3` read `first`, the others `second`.
    Split {
        /// The first points.
        first: &'a [f64],
        /// The points that follow.
        second: &'a [f64],
    },
}

impl Source<'_> {
    #[inline]
    fn point(&self, i: u32) -> &[f64] {
        let i = 3 * i as usize;
        match self {
            Source::Whole(a) => &a[i..i + 3],
            Source::Split { first, second } => {
                if i < first.len() {
                    &first[i..i + 3]
                } else {
                    &second[i - first.len()..i - first.len() + 3]
                }
            }
        }
    }
}

/// The non-zero weights of a set, and where they sit in the neighbourhood list a row
/// is built from.
#[derive(Debug, Clone, Default, PartialEq)]
struct WeightSet {
    slots: Vec<u32>,
    weights: Vec<f64>,
}

/// A compressed-row table of stencils: row `r` is `Σ weights[k] · src[indices[k]]`,
/// applied to xyz points.
#[derive(Debug, Clone, PartialEq)]
pub struct StencilTable {
    offsets: Vec<u32>,
    indices: Vec<u32>,
    set_of_row: Vec<u32>,
    sets: Vec<WeightSet>,
}

impl Default for StencilTable {
    fn default() -> Self {
        Self::new()
    }
}

impl StencilTable {
    /// An empty table.
    pub fn new() -> Self {
        StencilTable {
            offsets: vec![0],
            indices: Vec::new(),
            set_of_row: Vec::new(),
            sets: Vec::new(),
        }
    }

    /// Register a weight set, laid out over a neighbourhood list; returns its id.
    /// Zero weights are dropped here, once, rather than in every row.
    pub fn add_set(&mut self, weights: &[f64]) -> u32 {
        let mut set = WeightSet::default();
        for (k, &w) in weights.iter().enumerate() {
            if w != 0.0 {
                set.slots.push(k as u32);
                set.weights.push(w);
            }
        }
        self.sets.push(set);
        (self.sets.len() - 1) as u32
    }

    /// Add a row: the points of `neighbourhood` weighted by set `set`.
    pub fn push_row(&mut self, set: u32, neighbourhood: &[u32]) {
        let slots = &self.sets[set as usize].slots;
        self.indices
            .extend(slots.iter().map(|&s| neighbourhood[s as usize]));
        self.offsets.push(self.indices.len() as u32);
        self.set_of_row.push(set);
    }

    /// Add a row with weights of its own.
    pub fn push_entries(&mut self, entries: &[(u32, f64)]) {
        let weights: Vec<f64> = entries.iter().map(|e| e.1).collect();
        let points: Vec<u32> = entries.iter().map(|e| e.0).collect();
        let set = self.add_set(&weights);
        self.push_row(set, &points);
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.set_of_row.len()
    }

    /// Row `r` as (indices, weights).
    pub fn row(&self, r: usize) -> (&[u32], &[f64]) {
        let (a, b) = (self.offsets[r] as usize, self.offsets[r + 1] as usize);
        (
            &self.indices[a..b],
            &self.sets[self.set_of_row[r] as usize].weights,
        )
    }

    /// Build a table of `rows` rows in parallel blocks: `block` builds the rows of one
    /// range of row indices, in order. The result does not depend on the thread count.
    pub fn build_blocks<F>(rows: usize, block: F) -> crate::Result<Self>
    where
        F: Fn(std::ops::Range<usize>) -> crate::Result<StencilTable> + Sync,
    {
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
        let mut out = StencilTable::new();
        for part in parts {
            let (base_set, base_index) = (out.sets.len() as u32, out.indices.len() as u32);
            out.indices.extend_from_slice(&part.indices);
            out.offsets
                .extend(part.offsets[1..].iter().map(|o| o + base_index));
            out.set_of_row
                .extend(part.set_of_row.iter().map(|s| s + base_set));
            out.sets.extend(part.sets);
        }
        out
    }

    /// Replace rows (used for the few rows a scheme overrides near an EV).
    pub fn replace_rows(&mut self, replacements: &[Row]) {
        if replacements.is_empty() {
            return;
        }
        let mut map: Vec<Option<&Vec<(u32, f64)>>> = vec![None; self.rows()];
        for (r, entries) in replacements {
            map[*r] = Some(entries);
        }
        let mut out = StencilTable::new();
        out.sets = std::mem::take(&mut self.sets);
        for (r, replacement) in map.iter().enumerate() {
            match replacement {
                Some(entries) => out.push_entries(entries),
                None => {
                    let (a, b) = (self.offsets[r] as usize, self.offsets[r + 1] as usize);
                    out.indices.extend_from_slice(&self.indices[a..b]);
                    out.offsets.push(out.indices.len() as u32);
                    out.set_of_row.push(self.set_of_row[r]);
                }
            }
        }
        *self = out;
    }

    /// Evaluate every row on `src` (xyz per point) into `dst` (xyz per row).
    pub fn apply(&self, src: &[f64], dst: &mut [f64]) {
        self.apply_from(&Source::Whole(src), dst);
    }

    /// Evaluate every row on `src` into `dst` (xyz per row).
    pub fn apply_from(&self, src: &Source, dst: &mut [f64]) {
        debug_assert_eq!(dst.len(), 3 * self.rows());
        if self.rows() >= PARALLEL_ROWS {
            dst.par_chunks_mut(3 * CHUNK_ROWS)
                .enumerate()
                .for_each(|(chunk, out)| self.apply_rows(src, chunk * CHUNK_ROWS, out));
        } else {
            self.apply_rows(src, 0, dst);
        }
    }

    fn apply_rows(&self, src: &Source, first: usize, out: &mut [f64]) {
        for (k, p) in out.chunks_exact_mut(3).enumerate() {
            let (idx, w) = self.row(first + k);
            let mut acc = [0.0f64; 3];
            for (&i, &wi) in idx.iter().zip(w) {
                let s = src.point(i);
                acc[0] += wi * s[0];
                acc[1] += wi * s[1];
                acc[2] += wi * s[2];
            }
            p.copy_from_slice(&acc);
        }
    }
}
