//! One level of the isolation: its points, what each face is, and the B-spline nets of
//! its regular faces.
//!
//! Uniform isolation keeps one layer, the isolated level. Feature-adaptive isolation
//! keeps one per level, each holding only the faces around the features still being
//! separated there (with a margin that the next level's rules need), so memory grows
//! with the number of features and not with the mesh times 4^levels.

use super::bspline;
use super::isolation::FaceKind;
use super::net::Net;

/// One level's faces and points.
#[derive(Debug, Clone, Default)]
pub(super) struct Layer {
    /// Refinement steps from the base mesh.
    pub level: u32,
    /// xyz per vertex of the level (of its kept part, under feature-adaptive isolation).
    pub positions: Vec<f64>,
    pub kinds: Vec<FaceKind>,
    pub nets: Vec<[u32; 16]>,
    pub phantom_nets: Vec<Net>,
    /// Per face, a hole (empty when there is none).
    pub holes: Vec<bool>,
}

impl Layer {
    /// The 16 control points of a regular face (`Spline` or `Phantom`), or `None` for
    /// any other kind.
    #[inline]
    pub fn patch_points(&self, kind: FaceKind) -> Option<[[f64; 3]; 16]> {
        let mut pts = [[0.0; 3]; 16];
        match kind {
            FaceKind::Spline { net } => {
                for (slot, &p) in pts.iter_mut().zip(&self.nets[net as usize]) {
                    let q = 3 * p as usize;
                    *slot = [
                        self.positions[q],
                        self.positions[q + 1],
                        self.positions[q + 2],
                    ];
                }
            }
            FaceKind::Phantom { net } => {
                let net = &self.phantom_nets[net as usize];
                for (slot, cell) in pts.iter_mut().zip(net.iter().flatten()) {
                    for (p, w) in cell.entries() {
                        let q = &self.positions[3 * p as usize..3 * p as usize + 3];
                        slot.iter_mut().zip(q).for_each(|(a, b)| *a += w * b);
                    }
                }
            }
            _ => return None,
        }
        Some(pts)
    }

    /// Patch values (position, first and, with `second`, second derivatives) of a
    /// regular face.
    #[inline]
    pub fn patch_values(
        &self,
        kind: FaceKind,
        s: f64,
        t: f64,
        second: bool,
    ) -> Option<[[f64; 3]; 6]> {
        self.patch_points(kind)
            .map(|pts| bspline::evaluate(&pts, s, t, second))
    }

    /// True when face `f` is a hole.
    pub fn is_hole(&self, f: usize) -> bool {
        self.holes.get(f) == Some(&true)
    }
}
