//! The 4 × 4 control net of a regular quad: the bicubic B-spline patch that is the limit
//! surface over the quad wherever the scheme's rules around it are the standard ones.
//!
//! A corner is regular when it is an interior valence-4 vertex, a boundary vertex with
//! two faces, or (under [`BoundaryInterpolation::EdgeAndCorner`]) a boundary vertex with
//! one face. Net points beyond the boundary are phantoms, reflections `2 P₀ − P₁` of the
//! row or column inside (twice at a corner), which is what makes the B-spline patch
//! reproduce Catmull-Clark's boundary rules exactly (and what OpenSubdiv's boundary
//! patches do).

use super::sectors;
use crate::mesh::Topology;
use crate::refine::internal::LevelSharpness;
use crate::scheme::BoundaryInterpolation;

/// A net point: an affine combination of at most four mesh vertices.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Combo {
    pub len: u8,
    pub points: [u32; 4],
    pub weights: [f64; 4],
}

impl Combo {
    fn one(p: u32) -> Self {
        Combo {
            len: 1,
            points: [p, 0, 0, 0],
            weights: [1.0, 0.0, 0.0, 0.0],
        }
    }

    /// `2 a − b`, merging repeated points.
    fn reflect(a: &Combo, b: &Combo) -> Option<Self> {
        let mut out = Combo {
            len: 0,
            points: [0; 4],
            weights: [0.0; 4],
        };
        let terms = a.entries().map(|(p, w)| (p, 2.0 * w));
        for (p, w) in terms.chain(b.entries().map(|(p, w)| (p, -w))) {
            match out.points[..out.len as usize].iter().position(|&q| q == p) {
                Some(k) => out.weights[k] += w,
                None if out.len < 4 => {
                    out.points[out.len as usize] = p;
                    out.weights[out.len as usize] = w;
                    out.len += 1;
                }
                None => return None,
            }
        }
        Some(out)
    }

    /// The (point, weight) pairs.
    pub fn entries(&self) -> impl Iterator<Item = (u32, f64)> + '_ {
        (0..self.len as usize).map(|k| (self.points[k], self.weights[k]))
    }
}

/// (offset from the patch's face in its corner's ring, ring index).
type Offset = (i32, usize);

/// Net rows `net[j][i]` at (u, v) = (i − 1, j − 1) in units of the face.
pub(crate) type Net = [[Combo; 4]; 4];

/// The control net of quad `f` with its parameter origin at corner `first` (the face's
/// corner `first` at (0, 0), corner `first + 1` at (1, 0)); `None` unless every corner is
/// regular. With `sharp`, the sharpness of a level whose sharpness is all infinite or
/// zero, infinitely sharp edges bound the patch like boundary edges
/// ([`super::sectors`]).
pub(crate) fn control_net(
    t: &Topology,
    f: usize,
    first: usize,
    boundary: BoundaryInterpolation,
    sharp: Option<&LevelSharpness>,
) -> Option<Net> {
    let face = t.face(f);
    if face.len() != 4 {
        return None;
    }
    const AT: [(i32, i32); 4] = [(1, 1), (2, 1), (2, 2), (1, 2)];
    const AXES: [[(i32, i32); 2]; 4] = [
        [(1, 0), (0, 1)],
        [(0, 1), (-1, 0)],
        [(-1, 0), (0, -1)],
        [(0, -1), (1, 0)],
    ];
    let mut cells: [[Option<u32>; 4]; 4] = [[None; 4]; 4];
    for c in 0..4 {
        let corner = (first + c) % 4;
        let v = face[corner];
        let ring = t.ring(v as usize);
        let j = ring.faces.iter().position(|&x| x as usize == f)?;
        // (offset from face j, ring index) of the edges and faces the patch reads.
        let (edges, faces): (Vec<Offset>, Vec<Offset>) = match sharp {
            None => {
                if !regular_corner(ring.boundary, ring.face_count(), ring.valence(), boundary) {
                    return None;
                }
                let offset = |i: usize| (i as i32 - j as i32, i);
                (
                    (0..ring.valence()).map(offset).collect(),
                    (0..ring.face_count()).map(offset).collect(),
                )
            }
            Some(state) => {
                if !sectors::regular_corner(t, state, v as usize, j) {
                    return None;
                }
                let s = sectors::sector(t, state, v as usize, j);
                (s.edges, s.faces)
            }
        };
        let [a, b] = AXES[c];
        let dirs = [a, b, (-a.0, -a.1), (-b.0, -b.1)];
        let g = AT[c];
        place(&mut cells, g, v)?;
        for (o, i) in edges {
            let d = dirs[o.rem_euclid(4) as usize];
            let far = t.other_end(ring.edges[i] as usize, v);
            place(&mut cells, (g.0 + d.0, g.1 + d.1), far)?;
        }
        for (o, i) in faces {
            let m = o.rem_euclid(4) as usize;
            let (d1, d2) = (dirs[m], dirs[(m + 1) % 4]);
            let quad = t.face(ring.faces[i] as usize);
            if quad.len() != 4 {
                return None;
            }
            let far = quad[(ring.corners[i] as usize + 2) % 4];
            place(&mut cells, (g.0 + d1.0 + d2.0, g.1 + d1.1 + d2.1), far)?;
        }
    }
    fill_phantoms(&cells)
}

/// Regular corners of a B-spline patch (see the module docs).
fn regular_corner(
    on_boundary: bool,
    faces: usize,
    valence: usize,
    boundary: BoundaryInterpolation,
) -> bool {
    match (on_boundary, faces) {
        (false, 4) => valence == 4,
        (true, 2) => true,
        (true, 1) => boundary == BoundaryInterpolation::EdgeAndCorner,
        _ => false,
    }
}

fn place(cells: &mut [[Option<u32>; 4]; 4], (i, j): (i32, i32), v: u32) -> Option<()> {
    let slot = &mut cells[j as usize][i as usize];
    match slot {
        Some(w) if *w != v => None,
        _ => {
            *slot = Some(v);
            Some(())
        }
    }
}

/// Real cells as they are; missing edge cells reflected across the nearest row or
/// column; missing corner cells reflected along the side that is missing.
fn fill_phantoms(cells: &[[Option<u32>; 4]; 4]) -> Option<Net> {
    let mut net: [[Option<Combo>; 4]; 4] = [[None; 4]; 4];
    for (j, row) in cells.iter().enumerate() {
        for (i, c) in row.iter().enumerate() {
            net[j][i] = c.map(Combo::one);
        }
    }
    let inner = |k: usize| if k == 0 { (1, 2) } else { (2, 1) };
    for k in [0usize, 3] {
        let (near, far) = inner(k);
        for m in [1usize, 2] {
            if net[k][m].is_none() {
                net[k][m] = Some(Combo::reflect(&net[near][m]?, &net[far][m]?)?);
            }
            if net[m][k].is_none() {
                net[m][k] = Some(Combo::reflect(&net[m][near]?, &net[m][far]?)?);
            }
        }
    }
    for j in [0usize, 3] {
        for i in [0usize, 3] {
            if net[j][i].is_some() {
                continue;
            }
            let (jn, jf) = inner(j);
            let (i_n, i_f) = inner(i);
            // The side whose middle cells are phantoms is the one beyond the boundary.
            let row_missing = cells[j][1].is_none() || cells[j][2].is_none();
            net[j][i] = Some(if row_missing {
                Combo::reflect(&net[jn][i]?, &net[jf][i]?)?
            } else {
                Combo::reflect(&net[j][i_n]?, &net[j][i_f]?)?
            });
        }
    }
    let mut out = [[Combo::one(0); 4]; 4];
    for j in 0..4 {
        for i in 0..4 {
            out[j][i] = net[j][i]?;
        }
    }
    Some(out)
}
