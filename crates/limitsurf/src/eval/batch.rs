//! Many points at once: [`Evaluator::evaluate_many`] and its variants.
//!
//! Points that finish in their descent (regular faces, the first level below the
//! isolated one) are written in place at once. The others, near an irregular vertex and
//! deeper, wait: sorted by vertex, depth and exit quad, each chunk of them iterates the
//! vertex's subdivision once down to its deepest point, so points near the same vertex
//! share that work. Results are the same, bit for bit, as one [`Evaluator::evaluate`]
//! per point.

use super::evaluator::{Descent, Evaluator, PLACEHOLDER};
use super::face_point::FacePoint;
use super::iteration::{step, widen};
use super::sampling::{deep_net, finish_deep, Pending};
use super::LimitSample;
use crate::Result;
use rayon::prelude::*;

/// A point waiting for the iteration: (instance, steps, exit quad, index, its state),
/// sorted in that order so that a chunk iterates once to its deepest point.
type Waiting = (u32, u32, u32, u32, Pending);

/// Fewest points per parallel task in [`Evaluator::evaluate_many`].
const CHUNK: usize = 256;

impl Evaluator {
    /// [`Evaluator::evaluate`] at many points, in parallel; points near the same
    /// irregular vertex share the subdivision work (sorted by depth, each chunk iterates
    /// once to its deepest point).
    pub fn evaluate_many(&self, points: &[(usize, f64, f64)]) -> Vec<Result<LimitSample>> {
        let mut out = Vec::new();
        self.evaluate_many_into(points, &mut out);
        out
    }

    /// [`Evaluator::evaluate_many`] into `out` (cleared first), reusing its memory: a
    /// caller evaluating many batches allocates once, as OpenSubdiv's callers do.
    pub fn evaluate_many_into(
        &self,
        points: &[(usize, f64, f64)],
        out: &mut Vec<Result<LimitSample>>,
    ) {
        self.evaluate_many_with(points, |&(f, u, v)| self.face_point(f, u, v), out)
    }

    /// [`Evaluator::evaluate_many`] at [`FacePoint`]s.
    pub fn evaluate_many_at(&self, points: &[FacePoint]) -> Vec<Result<LimitSample>> {
        let mut out = Vec::new();
        self.evaluate_many_at_into(points, &mut out);
        out
    }

    /// [`Evaluator::evaluate_many_at`] into `out` (cleared first), reusing its memory.
    pub fn evaluate_many_at_into(&self, points: &[FacePoint], out: &mut Vec<Result<LimitSample>>) {
        self.evaluate_many_with(points, |p| Ok(*p), out)
    }

    fn evaluate_many_with<P: Sync>(
        &self,
        points: &[P],
        point: impl Fn(&P) -> Result<FacePoint> + Sync,
        out: &mut Vec<Result<LimitSample>>,
    ) {
        // Finished samples in place; the rest wait, with a placeholder, for their
        // iteration, listed apart (only those: most points finish at once).
        (0..points.len())
            .into_par_iter()
            .map(|_| Ok(PLACEHOLDER))
            .collect_into_vec(out);
        let mut waiting: Vec<Waiting> = out
            .par_iter_mut()
            .zip(points.par_iter())
            .enumerate()
            .filter_map(|(i, (slot, p))| {
                match point(p).and_then(|p| self.descend(&p)) {
                    Ok(Descent::Done(s)) => *slot = Ok(s),
                    Ok(Descent::Pending(w)) => {
                        return Some((w.instance, w.steps, w.exit, i as u32, w))
                    }
                    Err(e) => *slot = Err(e),
                }
                None
            })
            .collect();
        if waiting.is_empty() {
            return;
        }
        waiting.par_sort_unstable_by_key(|w| (w.0, w.1, w.2, w.3));
        // Chunks share one iteration each: as large as possible while every thread
        // still gets a few.
        let chunk = (waiting.len() / (4 * rayon::current_num_threads())).clamp(CHUNK, 16 * CHUNK);
        let mut chunks: Vec<&[Waiting]> = Vec::new();
        for run in waiting.chunk_by(|a, b| a.0 == b.0) {
            chunks.extend(run.chunks(chunk));
        }
        let finished: Vec<Vec<(u32, LimitSample)>> = chunks
            .par_iter()
            .map(|chunk| self.finish_chunk(chunk))
            .collect();
        for (i, s) in finished.into_iter().flatten() {
            out[i as usize] = Ok(s);
        }
    }

    /// One iteration chain for points of one instance sorted by depth.
    fn finish_chunk(&self, chunk: &[Waiting]) -> Vec<(u32, LimitSample)> {
        let inst = &self.instances[chunk[0].0 as usize];
        let mut d = inst.offsets.clone();
        let mut exponent = 0i32;
        let mut done = 0usize;
        let mut out = Vec::with_capacity(chunk.len());
        // Widened offsets of the current depth, and the last net (points sorted by
        // depth then exit quad share both).
        let mut wide: Option<Vec<[f64; 3]>> = None;
        let mut last: Option<(u32, u32, [[f64; 3]; 16])> = None;
        for &(_, steps, _, i, ref p) in chunk {
            let target = steps.saturating_sub(2) as usize;
            while done < target {
                exponent += step(&inst.template, &mut d);
                done += 1;
                wide = None;
            }
            let net = match last {
                Some((s, e, net)) if s == steps && e == p.exit => net,
                _ => {
                    let d3 = wide.get_or_insert_with(|| widen(&inst.template, &d));
                    let net = deep_net(inst, p, d3);
                    last = Some((steps, p.exit, net));
                    net
                }
            };
            out.push((i, finish_deep(inst, p, &net, exponent)));
        }
        out
    }
}
