//! Face parameters through refinement: which child quad a point falls in, its
//! coordinates there, and the chain rule back to the base face.
//!
//! Every map here is a quadrant selection followed by a rotation or reflection of the
//! unit square, so coordinates are computed exactly (`2x − a` and `1 − x` for x ≥ ½ are
//! exact in floating point) and the Jacobian is a power of two times a signed
//! permutation, kept as an exponent and a matrix so that it never overflows.

use super::face_point::Coord;

/// The parameter corners of a quad: corner k at `CORNERS[k]`.
const CORNERS: [(u8, u8); 4] = [(0, 0), (1, 0), (1, 1), (0, 1)];

/// How a child quad's parameters follow from its parent's inside one quadrant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct QuadMap {
    /// The quadrant: which parent corner the child touches.
    pub corner: u8,
    /// The child's first parameter reads the parent's second one.
    swap: bool,
    /// The child's first (second) parameter runs against the parent's.
    flip: [bool; 2],
}

impl QuadMap {
    /// The map into the quad at parent corner `corner` whose corners are, in the child's
    /// own order, the parent corner's vertex point, the point of the edge to the next
    /// corner, the face point and the point of the edge from the previous corner, read
    /// starting at child corner `rot`.
    pub fn new(corner: u8, rot: u8) -> Self {
        // Child corners in the quadrant's own unit square (doubled parent coordinates).
        let c = corner as usize;
        let (ox, oy) = CORNERS[c];
        let mid = |a: (u8, u8), b: (u8, u8)| ((a.0 + b.0), (a.1 + b.1)); // doubled
        let doubled = |p: (u8, u8)| (2 * p.0, 2 * p.1);
        let own = [
            doubled(CORNERS[c]),
            mid(CORNERS[c], CORNERS[(c + 1) % 4]),
            (1, 1),
            mid(CORNERS[c], CORNERS[(c + 3) % 4]),
        ];
        // The quadrant's own unit square spans doubled coordinates (ox, oy) … (ox + 1, oy + 1).
        let square = |p: (u8, u8)| (p.0 as i8 - ox as i8, p.1 as i8 - oy as i8);
        let q = |k: usize| square(own[(rot as usize + k) % 4]);
        let (q0, q1, q3) = (q(0), q(1), q(3));
        let axis = |to: (i8, i8)| (to.0 - q0.0, to.1 - q0.1);
        let (s_axis, t_axis) = (axis(q1), axis(q3));
        let swap = s_axis.0 == 0;
        let flip_of = |a: (i8, i8)| a.0 + a.1 < 0;
        debug_assert!((s_axis.0 == 0) != (t_axis.0 == 0));
        QuadMap {
            corner,
            swap,
            flip: [flip_of(s_axis), flip_of(t_axis)],
        }
    }

    /// The maps into the four children with their own corner orders (rotation 0), as
    /// uniform refinement numbers them.
    pub fn aligned(corner: u8) -> Self {
        const ALIGNED: [QuadMap; 4] = [
            QuadMap {
                corner: 0,
                swap: false,
                flip: [false, false],
            },
            QuadMap {
                corner: 1,
                swap: true,
                flip: [false, true],
            },
            QuadMap {
                corner: 2,
                swap: false,
                flip: [true, true],
            },
            QuadMap {
                corner: 3,
                swap: true,
                flip: [true, false],
            },
        ];
        ALIGNED[corner as usize]
    }

    /// The quadrant of (s, t): the parent corner whose child contains the point (points
    /// on a dividing line go to the larger side).
    pub fn quadrant(s: f64, t: f64) -> u8 {
        match (s >= 0.5, t >= 0.5) {
            (false, false) => 0,
            (true, false) => 1,
            (true, true) => 2,
            (false, true) => 3,
        }
    }

    /// The child's parameters of parent point (s, t) (which must lie in the quadrant).
    pub fn apply(&self, s: f64, t: f64) -> (f64, f64) {
        let (ox, oy) = CORNERS[self.corner as usize];
        let (a, b) = (2.0 * s - ox as f64, 2.0 * t - oy as f64);
        let (p, q) = if self.swap { (b, a) } else { (a, b) };
        let f = |x: f64, flip: bool| if flip { 1.0 - x } else { x };
        (f(p, self.flip[0]), f(q, self.flip[1]))
    }

    /// [`QuadMap::apply`] on parameters held by their nearer end (exact at every
    /// corner).
    pub fn apply_coords(&self, s: Coord, t: Coord) -> (Coord, Coord) {
        let (ox, oy) = CORNERS[self.corner as usize];
        let (a, b) = (s.double(ox == 1), t.double(oy == 1));
        let (p, q) = if self.swap { (b, a) } else { (a, b) };
        let f = |x: Coord, flip: bool| if flip { x.flip() } else { x };
        (f(p, self.flip[0]), f(q, self.flip[1]))
    }

    /// The quadrant of held parameters (as [`QuadMap::quadrant`]).
    pub fn quadrant_of(s: Coord, t: Coord) -> u8 {
        match (s.upper(), t.upper()) {
            (false, false) => 0,
            (true, false) => 1,
            (true, true) => 2,
            (false, true) => 3,
        }
    }

    /// The signed permutation part of d(child)/d(parent) (the factor 2 is kept apart).
    pub fn matrix(&self) -> [[i8; 2]; 2] {
        let sign = |flip: bool| if flip { -1 } else { 1 };
        let (s, t) = (sign(self.flip[0]), sign(self.flip[1]));
        if self.swap {
            [[0, s], [t, 0]]
        } else {
            [[s, 0], [0, t]]
        }
    }
}

/// d(local)/d(base) = 2^exponent · matrix, accumulated down a refinement path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Jacobian {
    pub exponent: i32,
    pub matrix: [[i8; 2]; 2],
}

impl Jacobian {
    pub const IDENTITY: Jacobian = Jacobian {
        exponent: 0,
        matrix: [[1, 0], [0, 1]],
    };

    /// The Jacobian after one more step with `m` (d(child)/d(parent) = 2 · m).
    pub fn then(&self, m: [[i8; 2]; 2]) -> Jacobian {
        let a = self.matrix;
        let mut out = [[0i8; 2]; 2];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = m[i][0] * a[0][j] + m[i][1] * a[1][j];
            }
        }
        Jacobian {
            exponent: self.exponent + 1,
            matrix: out,
        }
    }

    /// [`Jacobian::then`] for `levels` steps at once whose maps multiply to `m` (the
    /// same integer products, so the same result).
    pub fn then_all(&self, m: [[i8; 2]; 2], levels: i32) -> Jacobian {
        let mut out = self.then(m);
        out.exponent += levels - 1;
        out
    }

    /// Derivatives with respect to the base parameters from those with respect to the
    /// local ones, `[d/ds, d/dt]`, each already scaled by `2^scale`:
    /// `d/du = J₀₀ d/ds + J₁₀ d/dt`, `d/dv = J₀₁ d/ds + J₁₁ d/dt`.
    pub fn first(&self, ds: [f64; 3], dt: [f64; 3], factor: f64) -> [[f64; 3]; 2] {
        let m = self.matrix;
        let comb = |a: f64, b: f64| -> [f64; 3] {
            std::array::from_fn(|k| factor * (a * ds[k] + b * dt[k]))
        };
        [
            comb(m[0][0] as f64, m[1][0] as f64),
            comb(m[0][1] as f64, m[1][1] as f64),
        ]
    }

    /// Second derivatives `[uu, uv, vv]` from the local `[ss, st, tt]`.
    pub fn second(&self, local: [[f64; 3]; 3], factor: f64) -> [[f64; 3]; 3] {
        let m = self.matrix;
        // d²/du_a du_b = Σ_ij J_ia J_jb d²/ds_i ds_j, with d²/ds_0 ds_1 = st.
        let h = |i: usize, j: usize| match (i, j) {
            (0, 0) => local[0],
            (1, 1) => local[2],
            _ => local[1],
        };
        let entry = |a: usize, b: usize| -> [f64; 3] {
            let mut out = [0.0; 3];
            for i in 0..2 {
                for j in 0..2 {
                    let w = (m[i][a] * m[j][b]) as f64;
                    if w != 0.0 {
                        let v = h(i, j);
                        for k in 0..3 {
                            out[k] += factor * w * v[k];
                        }
                    }
                }
            }
            out
        };
        [entry(0, 0), entry(0, 1), entry(1, 1)]
    }
}

/// OpenSubdiv Bfr's layout of an n-gon's quad sub-faces (`QUAD_SUBFACES`): sub-face i is
/// the unit tile (i mod d, i div d) of a d × d grid, of which the sub-face uses the
/// lower-left half-square [0, ½]²; (0, 0) of a tile is the face's vertex i.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct SubFaces {
    pub size: usize,
    pub dim: usize,
}

impl SubFaces {
    pub fn new(size: usize) -> Self {
        let dim = if size < 5 {
            2
        } else if size < 10 {
            3
        } else {
            1 + ((size - 1) as f64).sqrt() as usize
        };
        SubFaces { size, dim }
    }

    /// Sub-face and its normalised coordinates in [0, 1]² for face parameters (u, v), or
    /// `None` outside the face's domain.
    pub fn locate(&self, u: f64, v: f64) -> Option<(usize, f64, f64)> {
        let tile = |x: f64| -> Option<(usize, f64)> {
            let i = x.floor();
            let frac = x - i;
            let (i, frac) = if frac > 0.75 {
                (i + 1.0, frac - 1.0)
            } else {
                (i, frac)
            };
            (0.0..=0.5)
                .contains(&frac)
                .then_some((i as usize, 2.0 * frac))
        };
        if !(u >= 0.0 && v >= 0.0 && u.is_finite() && v.is_finite()) {
            return None;
        }
        let (iu, s) = tile(u)?;
        let (iv, t) = tile(v)?;
        let index = iv * self.dim + iu;
        (iu < self.dim && index < self.size).then_some((index, s, t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Child corners land where the child's own vertex order says, for every quadrant
    /// and every rotation.
    #[test]
    fn aligned_maps_are_rotation_zero() {
        for c in 0..4 {
            assert_eq!(QuadMap::aligned(c), QuadMap::new(c, 0));
        }
    }

    #[test]
    fn quad_maps_send_parent_corners_to_child_corners() {
        let own = |c: usize| {
            let p = |k: usize| {
                let (x, y) = CORNERS[k % 4];
                (x as f64, y as f64)
            };
            let (a, b, d) = (p(c), p(c + 1), p(c + 3));
            let mid = |q: (f64, f64), r: (f64, f64)| ((q.0 + r.0) / 2.0, (q.1 + r.1) / 2.0);
            [a, mid(a, b), (0.5, 0.5), mid(a, d)]
        };
        for corner in 0..4u8 {
            for rot in 0..4u8 {
                let map = QuadMap::new(corner, rot);
                let pts = own(corner as usize);
                for k in 0..4 {
                    let (s, t) = pts[(rot as usize + k) % 4];
                    let (x, y) = CORNERS[k];
                    assert_eq!(map.apply(s, t), (x as f64, y as f64), "{corner} {rot} {k}");
                }
            }
        }
    }
}
