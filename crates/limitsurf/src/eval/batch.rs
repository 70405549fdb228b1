//! Many points at once: [`Evaluator::evaluate_many`] and its variants.
//!
//! Points that finish in their descent (regular faces, the first level below the
//! isolated one) are written in place at once. The others, near an irregular vertex and
//! deeper, wait. The distinct (vertex, depth, exit quad) they need are listed; each
//! vertex iterates its subdivision once down to its deepest point and keeps the 4 × 4
//! net of every listed exit on the way. Then every waiting point looks its net up and
//! is written in input order (scattered writes into a large output cost a cache miss
//! each). Results are the same, bit for bit, as one [`Evaluator::evaluate`] per point.

use super::evaluator::{Descent, Evaluator, PLACEHOLDER};
use super::face_point::FacePoint;
use super::isolation::Instance;
use super::iteration::{step, widen};
use super::sampling::{deep_net, finish_deep, Pending};
use super::LimitSample;
use crate::Result;
use rayon::prelude::*;

/// A point waiting for the iteration: its slot in the output and its state.
type Waiting = (u32, Pending);

/// What a waiting point needs from the iteration: (instance, steps, exit quad), packed
/// in that order so that sorted keys list each instance's needs by depth.
fn need_of(w: &Pending) -> u128 {
    (u128::from(w.instance) << 64) | (u128::from(w.steps) << 32) | u128::from(w.exit)
}

fn instance_of(key: u128) -> u32 {
    (key >> 64) as u32
}

/// Exit nets of offsets, one per listed need, with the exponent by which they are
/// scaled up.
type Nets = Vec<([[f64; 3]; 16], i32)>;

impl Evaluator {
    /// [`Evaluator::evaluate`] at many points, in parallel; points near the same
    /// irregular vertex share the subdivision work (each vertex iterates once, to its
    /// deepest point).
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
        let waiting: Vec<Waiting> = out
            .par_iter_mut()
            .zip(points.par_iter())
            .enumerate()
            .filter_map(|(i, (slot, p))| {
                match point(p).and_then(|p| self.descend(&p)) {
                    Ok(Descent::Done(s)) => *slot = Ok(s),
                    Ok(Descent::Pending(w)) => return Some((i as u32, w)),
                    Err(e) => *slot = Err(e),
                }
                None
            })
            .collect();
        if waiting.is_empty() {
            return;
        }
        let mut needs: Vec<u128> = waiting.par_iter().map(|(_, w)| need_of(w)).collect();
        needs.par_sort_unstable();
        needs.dedup();
        let mut runs: Vec<&[u128]> = needs
            .chunk_by(|a, b| instance_of(*a) == instance_of(*b))
            .collect();
        // Deepest first, so that the longest iterations start early.
        runs.sort_by_key(|run| std::cmp::Reverse(run.len()));
        let mut nets: Vec<(&[u128], Nets)> = runs
            .into_par_iter()
            .map(|run| (run, self.exit_nets(run)))
            .collect();
        nets.sort_unstable_by_key(|(run, _)| run[0]);
        let starts: Vec<u128> = nets.iter().map(|(run, _)| run[0]).collect();
        let results: Vec<(u32, LimitSample)> = waiting
            .par_iter()
            .map(|(i, p)| {
                let need = need_of(p);
                let r = starts.partition_point(|&s| s <= need) - 1;
                let (run, nets) = &nets[r];
                let k = run.partition_point(|&n| n < need);
                let (net, exponent) = &nets[k];
                let inst = &self.instances[p.instance as usize];
                (*i, finish_deep(inst, p, net, *exponent, self.second))
            })
            .collect();
        for (i, s) in results {
            out[i as usize] = Ok(s);
        }
    }

    /// The exit nets one instance's waiting points need (`run`: its sorted needs), in
    /// one iteration down to the deepest.
    fn exit_nets(&self, run: &[u128]) -> Nets {
        let inst: &Instance = &self.instances[instance_of(run[0]) as usize];
        let mut d = inst.offsets.clone();
        let mut exponent = 0i32;
        let mut done = 0usize;
        let mut wide: Option<(usize, Vec<[f64; 3]>)> = None;
        let mut nets = Vec::with_capacity(run.len());
        for &need in run {
            let (steps, exit) = ((need >> 32) as u32, need as u32);
            let target = steps.saturating_sub(2) as usize;
            while done < target {
                exponent += step(&inst.template, &mut d);
                done += 1;
            }
            if wide.as_ref().is_none_or(|(at, _)| *at != done) {
                wide = Some((done, widen(&inst.template, &d)));
            }
            let d3 = &wide.as_ref().expect("widened above").1;
            nets.push((deep_net(inst, exit, d3), exponent));
        }
        nets
    }
}
