//! The subdivision iteration near an irregular vertex: Stam's small step on the 2-ring
//! offsets, renormalised, widened to three rings for the exit nets, and cached per depth
//! where the vertex's valence makes each step expensive.
//!
//! Exactness: every step is the scheme's own 2-ring matrix (the template's `a32`); the
//! power-of-two rescaling is exact. The cache stores the same numbers the iteration
//! would recompute.

use super::template::{Row, Template};
use std::sync::{Arc, Mutex};

/// Templates with at least this many 2-ring points (valence 22 and up) cache their
/// iterated nets: a step costs O(valence), and a point at depth k would otherwise repeat
/// k of them.
const CACHE_MIN_POINTS: usize = 128;

/// Depths cached per template instance (a few MB at valence 360); deeper points iterate
/// on from the deepest cached level.
const CACHE_DEPTH: usize = 64;

/// One renormalised step: `d ← A d`, minus its limit (exactly zero in exact
/// arithmetic; removing the rounding keeps it from growing relative to the shrinking
/// offsets), rescaled by a power of two when small. Returns the exponent added.
pub(super) fn step(tpl: &Template, d: &mut Vec<[f64; 3]>) -> i32 {
    let mut next: Vec<[f64; 3]> = tpl.a32[..tpl.n2]
        .iter()
        .map(|row| combine(row, d))
        .collect();
    let mut lim = [0.0; 3];
    for &(j, w) in &tpl.limit[0] {
        (0..3).for_each(|k| lim[k] += w * next[j as usize][k]);
    }
    let mut largest = 0.0f64;
    for p in &mut next {
        (0..3).for_each(|k| {
            p[k] -= lim[k];
            largest = largest.max(p[k].abs());
        });
    }
    let mut exponent = 0;
    const TINY: f64 = 1.0 / (1u64 << 60) as f64;
    if largest > 0.0 && largest < TINY {
        let scale = (largest.log2().floor() as i32).min(-1);
        let factor = crate::limit::pow2(-scale);
        next.iter_mut().flatten().for_each(|x| *x *= factor);
        exponent = -scale;
    }
    *d = next;
    exponent
}

/// The offsets within three rings one level below the 2-ring offsets `d`.
pub(super) fn widen(tpl: &Template, d: &[[f64; 3]]) -> Vec<[f64; 3]> {
    tpl.a32.iter().map(|row| combine(row, d)).collect()
}

/// The weighted sum of `points` a sparse row names.
#[inline]
pub(super) fn combine(row: &Row, points: &[[f64; 3]]) -> [f64; 3] {
    let mut acc = [0.0; 3];
    for &(i, w) in row {
        let p = &points[i as usize];
        acc[0] += w * p[0];
        acc[1] += w * p[1];
        acc[2] += w * p[2];
    }
    acc
}

/// The level after k steps: 2-ring offsets, their widening and the exponent.
#[derive(Debug)]
struct Level {
    offsets: Vec<[f64; 3]>,
    wide: Arc<Vec<[f64; 3]>>,
    exponent: i32,
}

/// Iterated nets of one instance by depth, filled on first use (thread-safe).
#[derive(Debug, Default)]
pub(super) struct DepthCache {
    levels: Mutex<Vec<Level>>,
}

impl Clone for DepthCache {
    /// A fresh, empty cache (the levels are recomputed on use).
    fn clone(&self) -> Self {
        DepthCache::default()
    }
}

impl DepthCache {
    /// The widened offsets after `steps` steps from `offsets` (the instance's level),
    /// and the exponent by which they are scaled up.
    pub(super) fn widened(
        &self,
        tpl: &Template,
        offsets: &[[f64; 3]],
        steps: usize,
    ) -> (Arc<Vec<[f64; 3]>>, i32) {
        if tpl.n2 < CACHE_MIN_POINTS {
            let (d, e) = iterate(tpl, offsets.to_vec(), steps);
            return (Arc::new(widen(tpl, &d)), e);
        }
        let mut levels = self.levels.lock().unwrap_or_else(|p| p.into_inner());
        let cached = steps.min(CACHE_DEPTH);
        while levels.len() <= cached {
            let (mut d, mut e) = match levels.last() {
                Some(l) => (l.offsets.clone(), l.exponent),
                None => (offsets.to_vec(), 0),
            };
            if !levels.is_empty() {
                e += step(tpl, &mut d);
            }
            let wide = Arc::new(widen(tpl, &d));
            levels.push(Level {
                offsets: d,
                wide,
                exponent: e,
            });
        }
        let level = &levels[cached];
        if steps == cached {
            return (level.wide.clone(), level.exponent);
        }
        let (start, e0) = (level.offsets.clone(), level.exponent);
        drop(levels);
        let (d, e) = iterate(tpl, start, steps - cached);
        (Arc::new(widen(tpl, &d)), e0 + e)
    }
}

/// `steps` renormalised steps from `d`: offsets and the exponent by which they were
/// scaled up.
pub(super) fn iterate(tpl: &Template, mut d: Vec<[f64; 3]>, steps: usize) -> (Vec<[f64; 3]>, i32) {
    let mut exponent = 0;
    for _ in 0..steps {
        exponent += step(tpl, &mut d);
    }
    (d, exponent)
}
