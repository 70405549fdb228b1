//! The characteristic annulus: the parameter ring [0, 1]² ∖ [0, ½)² of every quad at an
//! extraordinary vertex, evaluated exactly from the net two levels down.
//!
//! Why two levels: after one step the three children of an EV quad that do not touch
//! the EV are regular, but their 4 × 4 nets contain the next level's spoke and face
//! points, which a tuned scheme computes with its own rules. So the bicubic patches
//! of the level-1 net are *not* the limit surface of a scheme whose spoke, face or
//! 2-ring rules differ from Catmull-Clark's (they are off by 0.02–0.06 on O(1) data at
//! λ = 0.9). Two levels down, the 12 quads (i, j) of each sector with max(i, j) ∈ {2, 3}
//! have nets of points at grid index 1 to 5, and every later refinement inside them
//! uses B-spline rules for any scheme whose tuned rules map the old 2-ring to the new
//! 2-ring. Their patches are the limit surface exactly (`tests/analysis.rs` checks them
//! against [`crate::eval::Evaluator`] to 1e-12 for every kind of scheme).
//!
//! Coordinates: sector s's quad at the EV has sector coordinates (s_, t_) ∈ [0, 1]²,
//! the EV at (0, 0), e_s at (1, 0), e_{s+1} at (0, 1); level-2 quad (i, j) covers
//! [i/4, (i+1)/4] × [j/4, (j+1)/4]. Derivatives are with respect to (s_, t_).

use super::patch::evaluate;
use super::sector_grid::SectorGrids;
use crate::mesh::Topology;

/// Samples per side of each level-2 quad (so 12 · SAMPLES² per sector).
pub const SAMPLES: usize = 5;

/// The 12 level-2 quads of a sector that make up its part of the annulus.
pub(crate) const QUADS: [(usize, usize); 12] = [
    (2, 0),
    (3, 0),
    (2, 1),
    (3, 1),
    (0, 2),
    (1, 2),
    (2, 2),
    (3, 2),
    (0, 3),
    (1, 3),
    (2, 3),
    (3, 3),
];

/// Where one annulus sample lies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnnulusPoint {
    /// Sector (the EV quad between spokes `sector` and `sector + 1`).
    pub sector: usize,
    /// Sector coordinates (s_, t_) of the point.
    pub st: [f64; 2],
    /// True for the one sample per sector used as its centre (on the bisector).
    pub centre: bool,
}

/// The control nets of the annulus quads around one EV of a level-2 topology.
#[derive(Debug, Clone)]
pub(crate) struct Annulus {
    /// `nets[s * 12 + q]`: grid[b][a] is the point at offset (a − 1, b − 1) from quad
    /// `QUADS[q]`'s first corner.
    nets: Vec<[[u32; 4]; 4]>,
    sectors: usize,
}

impl Annulus {
    /// The annulus nets around `ev` of `level2` (a mesh refined twice), or `None` when
    /// the EV is not surrounded by five rings of regular quads.
    pub(crate) fn around(level2: &Topology, ev: u32) -> Option<Self> {
        let grids = SectorGrids::walk(level2, ev, 5)?;
        let sectors = grids.sectors();
        let mut nets = Vec::with_capacity(12 * sectors);
        for s in 0..sectors {
            for &(i, j) in &QUADS {
                let mut net = [[0u32; 4]; 4];
                for (b, row) in net.iter_mut().enumerate() {
                    for (a, p) in row.iter_mut().enumerate() {
                        *p = grids.point(s, i as i32 + a as i32 - 1, j as i32 + b as i32 - 1);
                    }
                }
                nets.push(net);
            }
        }
        Some(Annulus { nets, sectors })
    }

    /// The 12 nets of sector `s` (point indices of the level-2 topology).
    pub(crate) fn sector_nets(&self, s: usize) -> &[[[u32; 4]; 4]] {
        &self.nets[12 * s..12 * (s + 1)]
    }

    /// A scalar field's value and derivatives `[f, f_s, f_t, f_ss, f_st, f_tt]` at every
    /// sample of the first `sectors` sectors, from its level-2 values `value(point)`.
    pub(crate) fn sample(&self, sectors: usize, value: impl Fn(u32) -> f64) -> Vec<[f64; 6]> {
        let count = 12 * sectors.min(self.sectors);
        let mut out = Vec::with_capacity(count * SAMPLES * SAMPLES);
        for net in &self.nets[..count] {
            let values = net.map(|row| row.map(&value));
            for b in 0..SAMPLES {
                for a in 0..SAMPLES {
                    let (u, v) = local(a, b);
                    let f = evaluate(&values, u, v);
                    // Level-2 quads are a quarter of the sector's side.
                    out.push([
                        f[0],
                        4.0 * f[1],
                        4.0 * f[2],
                        16.0 * f[3],
                        16.0 * f[4],
                        16.0 * f[5],
                    ]);
                }
            }
        }
        out
    }
}

/// The sample points of `sectors` sectors, in the order of [`Annulus::sample`]: they
/// depend on nothing but the sector count.
pub(crate) fn points(sectors: usize) -> Vec<AnnulusPoint> {
    let mut out = Vec::with_capacity(12 * sectors * SAMPLES * SAMPLES);
    for s in 0..sectors {
        for &(i, j) in &QUADS {
            for b in 0..SAMPLES {
                for a in 0..SAMPLES {
                    let (u, v) = local(a, b);
                    out.push(AnnulusPoint {
                        sector: s,
                        st: [(i as f64 + u) / 4.0, (j as f64 + v) / 4.0],
                        centre: (i, j) == (2, 2) && a == SAMPLES / 2 && b == SAMPLES / 2,
                    });
                }
            }
        }
    }
    out
}

/// The (u, v) of sample (a, b) inside its quad: cell centres.
pub(crate) fn local(a: usize, b: usize) -> (f64, f64) {
    (
        (a as f64 + 0.5) / SAMPLES as f64,
        (b as f64 + 0.5) / SAMPLES as f64,
    )
}
