//! Quad domains of the base mesh and canonical keys of their parameter points.
//!
//! Every tessellation is built in parameter space: each base quad is one unit-square
//! domain, each n-gon (n ≠ 4) n domains, its quad sub-faces in OpenSubdiv Bfr's layout
//! (see [`crate::eval`]). A point of a domain is held as integers (a, b) in units of
//! 2⁻[`BITS`], so that dyadic points are exact, and it gets a key that names it
//! independently of the domain it was reached from: a base vertex, a point along an
//! undirected base edge, a point along a seam between two sub-faces of an n-gon, an
//! n-gon's centre, or a point inside one domain. Two domains that share a point share
//! its key, which is what makes every tessellation crack-free by construction.

use crate::eval::{Coord, FacePoint};
use crate::mesh::Topology;

/// Bits of the fixed-point domain coordinates: (a, b) ∈ [0, 2^BITS]². 120 rather than
/// 60 so that the characteristic-map rings of λ up to [`crate::scheme::MAX_LAMBDA`]
/// (58 levels below a face at ring density 1, 111 at density 16) stay distinct grid
/// points; the coordinates are u128, with room for sums of a few of them.
pub const BITS: u32 = 120;
/// The coordinate of a domain's far side.
pub const FULL: Fixed = 1 << BITS;
/// A fixed-point domain coordinate.
pub type Fixed = u128;

/// A domain-independent name of a parameter point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PointKey {
    /// A base vertex.
    Vertex(u32),
    /// A point on the base edge between vertices `lo < hi`, at `t`/[`FULL`] from `lo`.
    Edge { lo: u32, hi: u32, t: Fixed },
    /// A point on the seam of n-gon `face` from the midpoint of its edge `seam` to its
    /// centre, at `t`/[`FULL`] from the midpoint.
    Seam { face: u32, seam: u32, t: Fixed },
    /// The centre of n-gon `face`.
    Centre(u32),
    /// A point inside domain `domain` (its index in [`Domains`]).
    Inside { domain: u32, a: Fixed, b: Fixed },
}

/// One unit-square domain: a base quad, or sub-face `sub` of an n-gon.
#[derive(Debug, Clone, PartialEq)]
pub struct Domain {
    /// Base face.
    pub face: u32,
    /// Sub-face index for an n-gon, `None` for a quad.
    pub sub: Option<u32>,
    /// The face's vertices (all of them, in order).
    pub vertices: Vec<u32>,
    /// Corners (0 at (0,0), 1 at (1,0), 2 at (1,1), 3 at (0,1)) at extraordinary
    /// vertices (interior, valence other than 4; an n-gon's centre included).
    pub extraordinary: [bool; 4],
    /// Origin of the sub-face's tile in the face's (u, v) (zero for quads).
    origin: (f64, f64),
}

/// All domains of a base mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Domains {
    /// The domains, quads in face order, n-gon sub-faces in sub-face order.
    pub list: Vec<Domain>,
    /// Per base vertex: interior with valence 2 (a fold: its two faces share both its
    /// edges, so cells at it must be split through it, or the two faces' triangles
    /// there coincide back to back).
    pub folds: Vec<bool>,
}

impl Domains {
    /// The domains of `topology`.
    pub fn new(topology: &Topology) -> Self {
        // Extraordinary: interior, valence other than 4. Boundary vertices with other
        // than two faces are irregular too, but they are no EVs: the polygonizers treat
        // their faces as regular ones.
        let irregular = |v: u32| {
            let ring = topology.ring(v as usize);
            !ring.boundary && !ring.is_isolated() && ring.valence() != 4
        };
        let mut list = Vec::new();
        for f in 0..topology.face_count() {
            let vertices = topology.face(f).to_vec();
            let n = vertices.len();
            if n == 4 {
                let irr = std::array::from_fn(|k| irregular(vertices[k]));
                list.push(Domain {
                    face: f as u32,
                    sub: None,
                    vertices,
                    extraordinary: irr,
                    origin: (0.0, 0.0),
                });
            } else {
                let dim = (n as f64).sqrt().ceil() as usize;
                for i in 0..n {
                    list.push(Domain {
                        face: f as u32,
                        sub: Some(i as u32),
                        vertices: vertices.clone(),
                        // Edge midpoints are regular; the centre has valence n.
                        extraordinary: [irregular(vertices[i]), false, true, false],
                        origin: ((i % dim) as f64, (i / dim) as f64),
                    });
                }
            }
        }
        let folds = (0..topology.vertex_count())
            .map(|v| {
                let ring = topology.ring(v);
                !ring.boundary && ring.valence() == 2
            })
            .collect();
        Domains { list, folds }
    }
}

impl Domain {
    /// Levels below the base mesh of the domain's own unit square (1 for sub-faces).
    pub fn level(&self) -> u32 {
        u32::from(self.sub.is_some())
    }

    /// The base face's (u, v) of domain point (a, b).
    pub fn uv(&self, a: Fixed, b: Fixed) -> (f64, f64) {
        self.uv_real(a as f64, b as f64)
    }

    /// The evaluator's point at domain point (a, b), each coordinate held from the
    /// nearer side of the square, so that points 100 levels below any corner stay exact
    /// (the base face's (u, v) would round them to 2⁻⁵³ next to u = 1 or v = 1).
    pub fn face_point(&self, a: Fixed, b: Fixed) -> FacePoint {
        let coord = |x: Fixed| {
            if x <= FULL / 2 {
                Coord::new(x as f64 / FULL as f64)
            } else {
                Coord::from_one((FULL - x) as f64 / FULL as f64)
            }
        };
        FacePoint {
            face: self.face as usize,
            sub: self.sub.map(|s| s as usize),
            s: coord(a),
            t: coord(b),
        }
    }

    /// The base face's (u, v) of a domain point given as reals.
    pub fn uv_real(&self, a: f64, b: f64) -> (f64, f64) {
        let (s, t) = (a / FULL as f64, b / FULL as f64);
        match self.sub {
            None => (s, t),
            Some(_) => (self.origin.0 + 0.5 * s, self.origin.1 + 0.5 * t),
        }
    }

    /// The key of domain point (a, b) of domain number `index`.
    pub fn key(&self, index: u32, a: Fixed, b: Fixed) -> PointKey {
        let v = &self.vertices;
        let n = v.len();
        let edge = |from: u32, to: u32, t: Fixed| {
            if from < to {
                PointKey::Edge {
                    lo: from,
                    hi: to,
                    t,
                }
            } else {
                PointKey::Edge {
                    lo: to,
                    hi: from,
                    t: FULL - t,
                }
            }
        };
        match self.sub {
            None => match (a, b) {
                (0, 0) => PointKey::Vertex(v[0]),
                (FULL, 0) => PointKey::Vertex(v[1]),
                (FULL, FULL) => PointKey::Vertex(v[2]),
                (0, FULL) => PointKey::Vertex(v[3]),
                (_, 0) => edge(v[0], v[1], a),
                (FULL, _) => edge(v[1], v[2], b),
                (_, FULL) => edge(v[2], v[3], FULL - a),
                (0, _) => edge(v[3], v[0], FULL - b),
                _ => PointKey::Inside {
                    domain: index,
                    a,
                    b,
                },
            },
            Some(i) => {
                let i = i as usize;
                let (here, next, prev) = (v[i], v[(i + 1) % n], v[(i + n - 1) % n]);
                let face = self.face;
                let seam = |s: usize, t: Fixed| {
                    if t == FULL {
                        PointKey::Centre(face)
                    } else if t == 0 {
                        // The seam's start is its edge's midpoint.
                        let (x, y) = (v[s], v[(s + 1) % n]);
                        edge(x, y, FULL / 2)
                    } else {
                        PointKey::Seam {
                            face,
                            seam: s as u32,
                            t,
                        }
                    }
                };
                match (a, b) {
                    (0, 0) => PointKey::Vertex(here),
                    (_, 0) => edge(here, next, a / 2),
                    (FULL, _) => seam(i, b),
                    (_, FULL) => seam((i + n - 1) % n, a),
                    (0, _) => edge(prev, here, FULL - b / 2),
                    _ => PointKey::Inside {
                        domain: index,
                        a,
                        b,
                    },
                }
            }
        }
    }
}

impl Domain {
    /// The point of this domain (number `index`) that `key` names, if the key is a
    /// point of its boundary edges (a base edge or an n-gon seam).
    pub fn locate(&self, index: u32, key: PointKey) -> Option<(Fixed, Fixed)> {
        let v = &self.vertices;
        let n = v.len();
        // Distance from `from` along the base edge from → to, of an edge key.
        let along = |from: u32, to: u32| match key {
            PointKey::Edge { lo, hi, t } if (lo, hi) == (from.min(to), from.max(to)) => {
                Some(if from == lo { t } else { FULL - t })
            }
            _ => None,
        };
        let mut candidates: Vec<(Fixed, Fixed)> = Vec::new();
        match self.sub {
            None => {
                const START: [(Fixed, Fixed); 4] = [(0, 0), (FULL, 0), (FULL, FULL), (0, FULL)];
                for e in 0..4 {
                    if let Some(s) = along(v[e], v[(e + 1) % 4]) {
                        let (x, y) = START[e];
                        candidates.push(match e {
                            0 => (x + s, y),
                            1 => (x, y + s),
                            2 => (x - s, y),
                            _ => (x, y - s),
                        });
                    }
                }
            }
            Some(i) => {
                let i = i as usize;
                let (here, next, prev) = (v[i], v[(i + 1) % n], v[(i + n - 1) % n]);
                if let Some(s) = along(here, next).filter(|&s| s <= FULL / 2) {
                    candidates.push((2 * s, 0));
                }
                if let Some(s) = along(prev, here).filter(|&s| s >= FULL / 2) {
                    candidates.push((0, 2 * (FULL - s)));
                }
                if let PointKey::Seam { face, seam, t } = key {
                    if face == self.face && seam as usize == i {
                        candidates.push((FULL, t));
                    }
                    if face == self.face && seam as usize == (i + n - 1) % n {
                        candidates.push((t, FULL));
                    }
                }
            }
        }
        candidates
            .into_iter()
            .find(|&(a, b)| self.key(index, a, b) == key)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    /// Points shared by neighbouring domains get the same key from both, and every
    /// (face, u, v) a key stands for is the same point of the limit surface.
    #[test]
    fn shared_points_share_keys() {
        use crate::eval::{EvalOptions, Evaluator};
        use crate::scheme::CatmullClark;
        type Users = Vec<(usize, f64, f64)>;
        for mesh in [
            shapes::cube(),
            shapes::prism(5),
            shapes::tetrahedron(),
            shapes::pyramid(7),
        ] {
            let t = Topology::new(&mesh).unwrap();
            let d = Domains::new(&t);
            let eval = Evaluator::new(&mesh, &CatmullClark, &EvalOptions::default()).unwrap();
            let mut by_key: std::collections::HashMap<PointKey, Users> = Default::default();
            // Quarters of a quad meet quarters of the edges of a neighbour's sub-faces,
            // which are halves of its own.
            let quarters = [0, FULL / 4, FULL / 2, 3 * FULL / 4, FULL];
            let halves = [0, FULL / 2, FULL];
            for (k, dom) in d.list.iter().enumerate() {
                let steps: &[Fixed] = if dom.sub.is_some() {
                    &halves
                } else {
                    &quarters
                };
                for &a in steps {
                    for &b in steps {
                        let (u, v) = dom.uv(a, b);
                        let key = dom.key(k as u32, a, b);
                        by_key
                            .entry(key)
                            .or_default()
                            .push((dom.face as usize, u, v));
                    }
                }
            }
            // Every key on a domain's boundary edges is found again by `locate`.
            for (k, dom) in d.list.iter().enumerate() {
                for &a in &quarters {
                    for b in [0, FULL] {
                        for (x, y) in [(a, b), (b, a)] {
                            let key = dom.key(k as u32, x, y);
                            if matches!(key, PointKey::Edge { .. } | PointKey::Seam { .. }) {
                                assert_eq!(dom.locate(k as u32, key), Some((x, y)), "{key:?}");
                            }
                        }
                    }
                }
            }
            for (key, users) in &by_key {
                // On a closed mesh every boundary point of a domain is shared.
                if !matches!(key, PointKey::Inside { .. }) {
                    assert!(users.len() >= 2, "{key:?} used once");
                }
                let first = eval
                    .evaluate(users[0].0, users[0].1, users[0].2)
                    .unwrap()
                    .position;
                for &(f, u, v) in &users[1..] {
                    let p = eval.evaluate(f, u, v).unwrap().position;
                    let gap = (0..3).map(|i| (p[i] - first[i]).abs()).fold(0.0, f64::max);
                    assert!(gap < 1e-14, "{key:?}: {users:?} are {gap:.1e} apart");
                }
            }
        }
    }
}
