//! From a base face's parameters to the face of the isolated level that holds them.
//!
//! Each level below the base takes the quadrant of the point and the child's own corner
//! order ([`QuadMap::aligned`]), so after m levels the point lies in one of the 2^m × 2^m
//! cells of its face, with a local frame that is a rotation or reflection of the face's.
//! [`Cells`] lists the m-level path of every cell once per evaluator, so that most points
//! find their face with one lookup instead of m steps. Exactness: the fast path takes
//! only points inside a cell (not on any dividing line, where the stepwise rule decides
//! which side), scales by 2^m and subtracts the cell's integer corner, both exact, so it
//! holds the same real parameters as the steps and rounds them the same way.

use super::evaluator::{Evaluator, UniformRoute};
use super::face_point::{Coord, FacePoint};
use super::isolation::FaceKind;
use super::param::{Jacobian, QuadMap};
use crate::Result;

/// Most levels the cell table covers (4^6 cells, 32 KB); deeper isolation steps.
const MAX_TABLE_LEVELS: usize = 6;

/// One cell's path: the sum of its children's indices (c₀·4^(m−1) + … + c_{m−1}, the
/// offset of its face among the level's descendants of the base face) and the signed
/// permutation from the face's frame to the cell's (the product of the steps' maps).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cell {
    path: u32,
    matrix: [[i8; 2]; 2],
}

/// The cells of a face `levels` levels down, row by row (`cells[j · 2^m + i]`).
#[derive(Debug, Clone, Default)]
pub(super) struct Cells {
    levels: usize,
    cells: Vec<Cell>,
}

impl Cells {
    /// The table for `levels` levels, or an empty one (every point steps) when there is
    /// nothing to skip or the table would be large.
    pub(super) fn new(levels: usize) -> Cells {
        if levels == 0 || levels > MAX_TABLE_LEVELS {
            return Cells::default();
        }
        let n = 1usize << levels;
        let mut cells = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                // The cell's centre is inside every quadrant it passes: no ties.
                let centre = |k: usize| Coord::new((k as f64 + 0.5) / n as f64);
                cells.push(path_of(centre(i), centre(j), levels).0);
            }
        }
        Cells { levels, cells }
    }

    /// The cell strictly holding (x, y) of the face, with the point's parameters in
    /// it; `None` on a dividing line, outside [0, 1)², or without a table.
    fn find(&self, x: f64, y: f64) -> Option<(Cell, Coord, Coord)> {
        if self.cells.is_empty() {
            return None;
        }
        let n = (1usize << self.levels) as f64;
        let (sx, sy) = (x * n, y * n);
        let (i, j) = (sx.floor(), sy.floor());
        let (fx, fy) = (sx - i, sy - j);
        if !(fx > 0.0 && fy > 0.0 && sx < n && sy < n) {
            return None;
        }
        let cell = self.cells[((j as usize) << self.levels) | i as usize];
        let local = |row: [i8; 2]| match row {
            [1, 0] => Coord::new(fx),
            [-1, 0] => Coord::from_one(fx),
            [0, 1] => Coord::new(fy),
            _ => Coord::from_one(fy),
        };
        Some((cell, local(cell.matrix[0]), local(cell.matrix[1])))
    }
}

/// The stepwise descent of (s, t) through `levels` levels from a face numbered 0: the
/// cell and the point's parameters in it.
fn path_of(mut s: Coord, mut t: Coord, levels: usize) -> (Cell, Coord, Coord) {
    let mut jac = Jacobian::IDENTITY;
    let mut path = 0u32;
    for _ in 0..levels {
        let c = QuadMap::quadrant_of(s, t);
        let map = QuadMap::aligned(c);
        (s, t) = map.apply_coords(s, t);
        jac = jac.then(map.matrix());
        path = 4 * path + u32::from(c);
    }
    let cell = Cell {
        path,
        matrix: jac.matrix,
    };
    (cell, s, t)
}

impl Evaluator {
    /// The layer and face holding `point`, the point's parameters there (still held by
    /// their nearer ends), and d(local)/d(base).
    pub(super) fn locate(
        &self,
        point: &FacePoint,
    ) -> Result<(usize, usize, Coord, Coord, Jacobian)> {
        let face = point.face;
        point.check(self.face_size(face)?)?;
        match &self.uniform {
            Some(route) => {
                let (f, s, t, jac) = self.locate_uniform(route, point);
                Ok((0, f, s, t, jac))
            }
            None => self.locate_adaptive(point),
        }
    }

    /// Down a uniform isolation: by the numbering of uniform refinement.
    fn locate_uniform(
        &self,
        route: &UniformRoute,
        point: &FacePoint,
    ) -> (usize, Coord, Coord, Jacobian) {
        let face = point.face;
        let (mut s, mut t) = (point.s, point.t);
        let (mut f, mut jac, mut level) = match point.sub {
            None => (face, Jacobian::IDENTITY, 0),
            // Sub-face coordinates are twice the face's: one level down already.
            Some(sub) => (self.base_offset(face) + sub, SUB_FACE, 1),
        };
        let cells = if level == 0 {
            &route.quad_cells
        } else {
            &route.sub_cells
        };
        if let (Some(x), Some(y)) = (s.plain(), t.plain()) {
            if let Some((cell, cs, ct)) = cells.find(x, y) {
                let m = cells.levels;
                let first = if level == 0 {
                    self.base_offset(f)
                } else {
                    4 * f
                };
                let f = (first << (2 * (m - 1))) + cell.path as usize;
                return (f, cs, ct, jac.then_all(cell.matrix, m as i32));
            }
        }
        while level < self.isolation_level() {
            let c = QuadMap::quadrant_of(s, t);
            let map = QuadMap::aligned(c);
            (s, t) = map.apply_coords(s, t);
            jac = jac.then(map.matrix());
            // Child c of a face is numbered after its parent's earlier corners.
            let first = if level == 0 {
                self.base_offset(f)
            } else {
                4 * f
            };
            f = first + c as usize;
            level += 1;
        }
        (f, s, t, jac)
    }

    /// Down a feature-adaptive isolation: each refined face names its children.
    fn locate_adaptive(&self, point: &FacePoint) -> Result<(usize, usize, Coord, Coord, Jacobian)> {
        let (mut s, mut t) = (point.s, point.t);
        let (mut f, mut jac, mut level) = (point.face, Jacobian::IDENTITY, 0);
        if let Some(sub) = point.sub {
            let FaceKind::Refined { first } = self.layers[0].kinds[f] else {
                return Err(internal_kind(f, 0));
            };
            (f, jac, level) = (first as usize + sub, SUB_FACE, 1);
        }
        loop {
            let layer = self
                .layers
                .get(level)
                .ok_or_else(|| internal_kind(f, level))?;
            let FaceKind::Refined { first } = layer.kinds[f] else {
                return Ok((level, f, s, t, jac));
            };
            let c = QuadMap::quadrant_of(s, t);
            let map = QuadMap::aligned(c);
            (s, t) = map.apply_coords(s, t);
            jac = jac.then(map.matrix());
            f = first as usize + c as usize;
            level += 1;
        }
    }
}

/// The Jacobian of an n-gon's sub-face coordinates (twice the face's).
const SUB_FACE: Jacobian = Jacobian {
    exponent: 1,
    matrix: [[1, 0], [0, 1]],
};

fn internal_kind(f: usize, level: usize) -> crate::Error {
    crate::Error::Internal(format!(
        "feature-adaptive isolation: face {f} of level {level} leads nowhere"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table's answer is the stepwise one wherever it answers, and it declines on
    /// every dividing line.
    #[test]
    fn cells_agree_with_the_steps() {
        for levels in 1..=4 {
            let cells = Cells::new(levels);
            let n = 1 << levels;
            for a in 0..=4 * n {
                for b in 0..=4 * n {
                    let (x, y) = (a as f64 / (4 * n) as f64, b as f64 / (4 * n) as f64);
                    let (x, y) = (x + 1e-9 * (a % 3) as f64, y + 1e-9 * (b % 5) as f64);
                    let on_line = (x * n as f64).fract() == 0.0 || (y * n as f64).fract() == 0.0;
                    let Some((cell, s, t)) = cells.find(x, y) else {
                        assert!(on_line || x >= 1.0 || y >= 1.0, "{levels}: ({x}, {y})");
                        continue;
                    };
                    assert!(!on_line);
                    let (steps, ss, tt) = path_of(Coord::new(x), Coord::new(y), levels);
                    assert_eq!(cell, steps);
                    assert_eq!(s.value().to_bits(), ss.value().to_bits());
                    assert_eq!(t.value().to_bits(), tt.value().to_bits());
                }
            }
        }
    }
}
