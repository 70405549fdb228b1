//! Face-varying data (texture coordinates) refined as OpenSubdiv refines a face-varying
//! channel, through a cage of its own: the *value mesh*.
//!
//! The value mesh has the cage's faces, in the same order and with the same corner
//! order, but its vertices are the cage's vertices split along seams: one vertex per
//! cage vertex and *UV region* around it (a maximal run of faces around the vertex,
//! joined across edges whose values agree at both ends), placed at (u, v, 0). A seam is
//! then a boundary of the value mesh, so the rules the value mesh is refined with are
//! the cage's rules plus what OpenSubdiv's `Vtr::FVarLevel` decides per value
//! (`completeTopologyFromFaceValues`), written as sharpness:
//!
//! * a value whose faces around its vertex agree with the cage (no seam at the vertex,
//!   and no rule forcing otherwise) follows the cage's rule there: same creases, same
//!   vertex sharpness;
//! * a value on a seam or boundary is a *crease* (the value mesh's boundary rule), or a
//!   *corner* (infinitely sharp vertex) where the [`FvarInterpolation`] option sharpens
//!   it: UV corners, junctions of three or more regions, darts, a region that holds an
//!   infinitely sharp edge, everything on a boundary under `boundaries`;
//! * a value whose region holds semi-sharp edges, or whose vertex is semi-sharp, keeps
//!   that sharpness and decays with it, as OpenSubdiv's semi-sharp values do;
//! * under `all`, every edge and vertex of the value mesh is infinitely sharp, which
//!   makes its refinement bilinear.
//!
//! The value mesh is refined by the same [`RefinementPlan`] as any cage (with the same
//! scheme: tuned rules apply to the texture coordinates as to the positions), and its
//! limit, limit evaluation and polygonizations are those of any cage, so the texture
//! coordinates of a refined face, of a limit point at (face, u, v) or of a tessellation
//! vertex come from the same code as its position.
//!
//! # Exactness against OpenSubdiv
//!
//! Refinement matches `Far::PrimvarRefiner::InterpolateFaceVarying` to rounding
//! (`tests/osd_face_varying.rs`, 1e-12 on 12 cages × 6 options), including
//! OpenSubdiv's own way of telling values apart around a vertex ([`siblings`]), with one
//! known exception: a *dependent* value
//! (under `corners-plus1`/`corners-plus2`, the region without semi-sharp edges at a
//! vertex whose other region has some) is given the largest sharpness of the other
//! region's semi-sharp edges, which reproduces OpenSubdiv's rule when that region holds
//! one semi-sharp edge under the uniform crease method, and approximates it otherwise.
//! The limit differs from `LimitFaceVarying` where OpenSubdiv is not exact: it weights
//! crease values with 1/6 and 2/3 rounded to `f32` (about 1e-8), and, as for positions,
//! applies the corner mask to values whose sharpness has not yet decayed.

use super::sharpness::LevelSharpness;
use super::{creasing, RefineOptions, RefinementPlan};
use crate::mesh::{
    BoundaryInterpolation, Corner, Crease, FaceVarying, FvarInterpolation, PolyMesh,
    SubdivisionTags, Topology, INFINITELY_SHARP,
};
use crate::scheme::Scheme;
use crate::{Error, Result};

/// The cage of a mesh's texture coordinates (see the module doc).
#[derive(Debug, Clone)]
pub struct ValueMesh {
    /// Positions (u, v, 0), the cage's faces over the split vertices, and the tags that
    /// make its refinement the face-varying refinement.
    pub mesh: PolyMesh,
    /// The options to refine it with: the cage's, with the boundary rule `edge-only`
    /// (seams are boundaries of the value mesh; the cage's own boundary rule is already
    /// written into its tags and holes).
    pub options: RefineOptions,
    /// `FvarInterpolation::All`: refined bilinearly (face centroids, edge midpoints,
    /// vertices kept), level after level, and its own limit.
    pub linear: bool,
}

impl ValueMesh {
    /// The value mesh of `mesh`'s texture coordinates over its `topology`, or `None`
    /// when it has none. Errors name the face corner or texture coordinate at fault.
    pub fn new(
        mesh: &PolyMesh,
        topology: &Topology,
        options: &RefineOptions,
    ) -> Result<Option<Self>> {
        let Some(uvs) = mesh.uvs.as_ref() else {
            return Ok(None);
        };
        check(uvs, topology)?;
        let base = LevelSharpness::base(topology, options.boundary);
        let smooth_corners = options.boundary != BoundaryInterpolation::EdgeAndCorner;
        let regions = Regions::new(uvs, topology, &base, options.fvar, smooth_corners);
        let mesh = regions.value_mesh(uvs, topology, &base, options.fvar);
        let linear = options.fvar == FvarInterpolation::All;
        let options = RefineOptions {
            boundary: BoundaryInterpolation::EdgeOnly,
            ..*options
        };
        Ok(Some(ValueMesh {
            mesh,
            options,
            linear,
        }))
    }

    /// The texture coordinates of `plan`'s refined faces, `levels` steps of `scheme`
    /// (with `at_limit`, their limit points): one value per refined face corner, faces
    /// in the order of [`RefinementPlan::refine`]'s mesh (holes left out).
    pub fn refine(
        &self,
        scheme: &dyn Scheme,
        levels: usize,
        at_limit: bool,
    ) -> Result<FaceVarying> {
        let topology = Topology::new(&self.mesh).map_err(in_value_mesh)?;
        let plan = RefinementPlan::new(&topology, scheme, levels, &self.options)?;
        let refined = plan.refine(&self.mesh.positions)?;
        let positions = if self.linear {
            bilinear(&plan, &self.mesh.positions)
        } else if at_limit {
            let all = plan.refine_positions(&self.mesh.positions)?;
            crate::limit::LimitPlan::for_level(&plan, levels, scheme, &self.options)?
                .apply(&all)?
                .positions
        } else {
            refined.positions
        };
        Ok(FaceVarying {
            values: positions
                .chunks_exact(3)
                .flat_map(|p| [p[0], p[1]])
                .collect(),
            indices: refined.face_vertices,
        })
    }
}

/// `positions` refined bilinearly through `plan`'s levels: each level's vertices are its
/// parent's face centroids, then edge midpoints, then vertices, as the plan orders them.
fn bilinear(plan: &RefinementPlan, positions: &[f64]) -> Vec<f64> {
    let mut values = positions.to_vec();
    for level in 0..plan.levels() {
        let t = plan.topology(level);
        let at = |v: u32| &values[3 * v as usize..3 * v as usize + 3];
        let mut next = Vec::with_capacity(3 * (t.face_count() + t.edge_count() + t.vertex_count()));
        for f in 0..t.face_count() {
            let face = t.face(f);
            let mut c = [0.0; 3];
            for &v in face {
                for (sum, x) in c.iter_mut().zip(at(v)) {
                    *sum += x;
                }
            }
            next.extend(c.map(|x| x / face.len() as f64));
        }
        for &[a, b] in t.edges() {
            next.extend((0..3).map(|k| 0.5 * (at(a)[k] + at(b)[k])));
        }
        next.extend_from_slice(&values);
        values = next;
    }
    values
}

/// An error found in the value mesh is one of the texture coordinates.
fn in_value_mesh(e: Error) -> Error {
    match e {
        Error::InvalidInput(e) => {
            Error::invalid(format!("texture coordinates, {}", e.location), e.message)
        }
        other => other,
    }
}

/// One value per corner, every index in range, every value finite.
fn check(uvs: &FaceVarying, topology: &Topology) -> Result<()> {
    let corners = topology.corner_count();
    if uvs.indices.len() != corners {
        return Err(Error::invalid(
            "texture coordinates",
            format!(
                "{} corner values for {corners} face corners; every face corner needs one",
                uvs.indices.len()
            ),
        ));
    }
    let count = uvs.value_count();
    if let Some(k) = uvs.values.iter().position(|x| !x.is_finite()) {
        return Err(Error::invalid(
            format!("texture coordinate {}", k / 2),
            "is not a finite number",
        ));
    }
    for f in 0..topology.face_count() {
        let start = topology.face_offsets()[f] as usize;
        for c in 0..topology.face(f).len() {
            let i = uvs.indices[start + c];
            if i as usize >= count {
                return Err(Error::invalid(
                    format!("face {f} corner {c}"),
                    format!("names texture coordinate {i}; there are {count}"),
                ));
            }
        }
    }
    Ok(())
}

/// What OpenSubdiv decides for one value at one vertex.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    /// The vertex's own rule (also for creases along seams: the value mesh's boundary).
    Natural,
    /// Infinitely sharp.
    Corner,
    /// Sharpened by the other value at its vertex, to this sharpness.
    Dependent(f32),
}

/// The UV regions of every vertex: which value-mesh vertex each face corner uses, and
/// how sharp each value-mesh vertex is.
struct Regions {
    /// The value-mesh vertex of each face corner.
    corner_vertex: Vec<u32>,
    /// Per value-mesh vertex: its value and its sharpness.
    values: Vec<u32>,
    sharpness: Vec<f32>,
}

/// A maximal run of faces around a vertex joined across continuous edges.
struct Fan {
    /// Positions in the vertex's ring.
    faces: Vec<usize>,
    value: u32,
    /// OpenSubdiv's sibling index of the value at this vertex (see [`siblings`]).
    sibling: u32,
    /// Semi-sharp and infinitely sharp edges between its faces, and the sharpest
    /// semi-sharp one.
    semi: usize,
    infinite: usize,
    max_semi: f32,
}

impl Regions {
    fn new(
        uvs: &FaceVarying,
        topology: &Topology,
        base: &LevelSharpness,
        fvar: FvarInterpolation,
        smooth_geometric_corners: bool,
    ) -> Self {
        let value_at =
            |f: u32, c: u32| uvs.indices[topology.face_offsets()[f as usize] as usize + c as usize];
        // Pass 1: seams (edges whose faces disagree at either end) and the vertices
        // they and the boundary rules make "mismatched".
        let mut seam = vec![false; topology.edge_count()];
        for v in 0..topology.vertex_count() {
            let ring = topology.ring(v);
            let n = ring.faces.len();
            for i in usize::from(ring.boundary)..n {
                let prev = if i == 0 { n - 1 } else { i - 1 };
                if value_at(ring.faces[prev], ring.corners[prev])
                    != value_at(ring.faces[i], ring.corners[i])
                {
                    seam[ring.edges[i] as usize] = true;
                }
            }
        }
        let linear_boundaries =
            matches!(fvar, FvarInterpolation::Boundaries | FvarInterpolation::All);
        let corners_sharp = fvar != FvarInterpolation::None;
        let mut mismatch = vec![false; topology.vertex_count()];
        for (e, _) in seam.iter().enumerate().filter(|(_, &s)| s) {
            let [a, b] = topology.edge(e);
            mismatch[a as usize] = true;
            mismatch[b as usize] = true;
        }
        for (v, m) in mismatch.iter_mut().enumerate() {
            let ring = topology.ring(v);
            if !ring.boundary || *m || ring.faces.is_empty() {
                continue;
            }
            *m = linear_boundaries
                || (ring.faces.len() == 1 && corners_sharp && smooth_geometric_corners);
        }
        // Pass 2: the value-mesh vertices.
        let mut out = Regions {
            corner_vertex: vec![0; topology.corner_count()],
            values: Vec::new(),
            sharpness: Vec::new(),
        };
        for (v, &mismatched) in mismatch.iter().enumerate() {
            let ring = topology.ring(v);
            let fans = fans(topology, base, &seam, v, &value_at);
            let kinds = if mismatched {
                classify(&fans, base.vertices[v], ring.boundary, fvar)
            } else {
                vec![Kind::Natural; fans.len()]
            };
            for (fan, kind) in fans.iter().zip(kinds) {
                let id = out.values.len() as u32;
                out.values.push(fan.value);
                out.sharpness.push(match kind {
                    Kind::Natural => base.vertices[v],
                    Kind::Corner => INFINITELY_SHARP,
                    Kind::Dependent(s) => s.max(base.vertices[v]),
                });
                for &i in &fan.faces {
                    let (f, c) = (ring.faces[i], ring.corners[i]);
                    out.corner_vertex[topology.face_offsets()[f as usize] as usize + c as usize] =
                        id;
                }
            }
        }
        out
    }

    /// The value mesh itself: positions, faces, creases copied from the cage's
    /// continuous edges, corners from the values' sharpness, the cage's holes.
    fn value_mesh(
        &self,
        uvs: &FaceVarying,
        topology: &Topology,
        base: &LevelSharpness,
        fvar: FvarInterpolation,
    ) -> PolyMesh {
        let linear = fvar == FvarInterpolation::All;
        let positions = self
            .values
            .iter()
            .flat_map(|&i| {
                let [u, v] = uvs.value(i as usize);
                [u, v, 0.0]
            })
            .collect();
        let mut creases = Vec::new();
        for e in 0..topology.edge_count() {
            if topology.is_boundary_edge(e) {
                continue;
            }
            let sharpness = if linear {
                INFINITELY_SHARP
            } else {
                base.edges[e]
            };
            if !creasing::is_sharp(sharpness) {
                continue;
            }
            // Seen from each face: one crease if the edge is continuous, and on a seam
            // each side is a boundary already (tagging it changes nothing).
            for f in topology.edge_faces(e) {
                if let Some(ends) = self.edge_in_face(topology, e, f as usize) {
                    creases.push(Crease {
                        vertices: ends,
                        sharpness,
                    });
                }
            }
        }
        let corners = self
            .sharpness
            .iter()
            .enumerate()
            .filter_map(|(i, &s)| {
                let s = if linear { INFINITELY_SHARP } else { s };
                creasing::is_sharp(s).then_some(Corner {
                    vertex: i as u32,
                    sharpness: s,
                })
            })
            .collect();
        let holes = (0..topology.face_count())
            .filter(|&f| base.holes[f])
            .map(|f| f as u32)
            .collect();
        PolyMesh {
            positions,
            face_sizes: (0..topology.face_count())
                .map(|f| topology.face(f).len() as u32)
                .collect(),
            face_vertices: self.corner_vertex.clone(),
            normals: None,
            tags: SubdivisionTags {
                creases,
                corners,
                holes,
                rules: Default::default(),
            },
            uvs: None,
        }
    }

    /// The value-mesh vertices at the ends of edge `e` as face `f` sees them.
    fn edge_in_face(&self, topology: &Topology, e: usize, f: usize) -> Option<[u32; 2]> {
        let k = topology
            .face_edges(f)
            .iter()
            .position(|&x| x as usize == e)?;
        let n = topology.face(f).len();
        let start = topology.face_offsets()[f] as usize;
        Some([
            self.corner_vertex[start + k],
            self.corner_vertex[start + (k + 1) % n],
        ])
    }
}

/// The fans around vertex `v`, in ring order starting after a seam (or at the first
/// face), with their values and the sharpness of their inner edges.
fn fans(
    topology: &Topology,
    base: &LevelSharpness,
    seam: &[bool],
    v: usize,
    value_at: &impl Fn(u32, u32) -> u32,
) -> Vec<Fan> {
    let ring = topology.ring(v);
    let n = ring.faces.len();
    if n == 0 {
        return Vec::new();
    }
    // An interior vertex's ring is a cycle: start right after a seam if it has one.
    let start = if ring.boundary {
        0
    } else {
        (0..n).find(|&i| seam[ring.edges[i] as usize]).unwrap_or(0)
    };
    let values: Vec<u32> = (0..n)
        .map(|i| value_at(ring.faces[i], ring.corners[i]))
        .collect();
    let sibling = siblings(&values, ring.faces, ring.boundary);
    let mut out: Vec<Fan> = Vec::new();
    for step in 0..n {
        let i = (start + step) % n;
        let edge = ring.edges[i] as usize;
        // `edges[i]` lies between faces i - 1 and i; a boundary vertex's edges[0] is a
        // boundary edge, and a cut at `start` opens the cycle.
        let joined = step > 0 && !seam[edge];
        match out.last_mut() {
            Some(fan) if joined => {
                let s = base.edges[edge];
                if creasing::is_infinite(s) {
                    fan.infinite += 1;
                } else if creasing::is_semi_sharp(s) {
                    fan.semi += 1;
                    fan.max_semi = fan.max_semi.max(s);
                }
                fan.faces.push(i);
            }
            _ => out.push(Fan {
                faces: vec![i],
                value: value_at(ring.faces[i], ring.corners[i]),
                sibling: sibling[i],
                semi: 0,
                infinite: 0,
                max_semi: 0.0,
            }),
        }
    }
    // A cycle without any seam is one closed fan: its wrap-around edge is inner too.
    if !ring.boundary && !seam[ring.edges[start] as usize] && out.len() == 1 {
        let s = base.edges[ring.edges[start] as usize];
        let fan = &mut out[0];
        if creasing::is_infinite(s) {
            fan.infinite += 1;
        } else if creasing::is_semi_sharp(s) {
            fan.semi += 1;
            fan.max_semi = fan.max_semi.max(s);
        }
    }
    out
}

/// The sibling index OpenSubdiv gives the value of each face around a vertex
/// (`FVarLevel::completeTopologyFromFaceValues`, first pass), which groups faces by
/// value with one quirk we reproduce: walking the faces from the first one (the
/// boundary's, or the lowest-numbered face of an interior vertex), a value that differs
/// from its predecessor while exactly two are known is taken as new unless it is the
/// *first* one known, so a value that recurs after another in that state becomes a
/// sibling of its own (measured: a pyramid's apex with UV islands alternating,
/// `tests/osd_face_varying.rs`).
fn siblings(values: &[u32], faces: &[u32], boundary: bool) -> Vec<u32> {
    let n = values.len();
    let mut out = vec![0u32; n];
    if n == 0 {
        return out;
    }
    let start = if boundary {
        0
    } else {
        (0..n).min_by_key(|&i| faces[i]).unwrap_or(0)
    };
    let mut unique = vec![values[start]];
    for k in 1..n {
        let (i, prev) = ((start + k) % n, (start + k - 1) % n);
        out[i] = if values[i] == values[prev] {
            out[prev]
        } else if unique.len() == 2 && unique[0] != values[i] || unique.len() == 1 {
            unique.push(values[i]);
            unique.len() as u32 - 1
        } else {
            match unique.iter().position(|&u| u == values[i]) {
                Some(j) => j as u32,
                None => {
                    unique.push(values[i]);
                    unique.len() as u32 - 1
                }
            }
        };
    }
    out
}

/// OpenSubdiv's decision for each fan of a mismatched vertex (`FVarLevel::
/// completeTopologyFromFaceValues`, second pass).
fn classify(fans: &[Fan], vertex: f32, boundary: bool, fvar: FvarInterpolation) -> Vec<Kind> {
    use FvarInterpolation as F;
    let linear_boundaries = matches!(fvar, F::Boundaries | F::All);
    let dependent = matches!(fvar, F::CornersPlus1 | F::CornersPlus2);
    let plus2 = fvar == F::CornersPlus2;
    let corners_sharp = fvar != F::None;
    let sharpen_darts = plus2 || linear_boundaries;
    // OpenSubdiv's values at the vertex (its siblings), and the fans of each.
    let mut values: Vec<u32> = Vec::new();
    for fan in fans {
        if !values.contains(&fan.sibling) {
            values.push(fan.sibling);
        }
    }
    let fans_of = |value: u32| fans.iter().filter(move |f| f.sibling == value);
    let disjoint = |value: u32| fans_of(value).count() > 1;
    let size = |value: u32| fans_of(value).map(|f| f.faces.len()).sum::<usize>();
    let inner = |value: u32| {
        fans_of(value)
            .map(|f| (f.semi, f.infinite))
            .fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
    };
    let mut all_sharp = linear_boundaries
        || creasing::is_infinite(vertex)
        || (dependent && values.len() > 2)
        || (sharpen_darts && values.len() == 1 && !boundary);
    let mut dependent_on: Option<usize> = None;
    if !all_sharp && dependent && values.len() == 2 {
        let (a, b) = (values[0], values[1]);
        all_sharp = inner(a).1 > 0 || inner(b).1 > 0 || disjoint(a) || disjoint(b);
        if plus2 {
            all_sharp |= size(a) == 1 || size(b) == 1;
        }
        if (inner(a).0 > 0) != (inner(b).0 > 0) {
            // The value without semi-sharp edges depends on the other one.
            dependent_on = Some(if inner(a).0 > 0 { 0 } else { 1 });
        }
    }
    fans.iter()
        .map(|fan| {
            let value = fan.sibling;
            if disjoint(value) {
                return Kind::Corner;
            }
            let (semi, infinite) = inner(value);
            if all_sharp || infinite > 0 || (size(value) == 1 && corners_sharp) {
                return Kind::Corner;
            }
            if semi > 0 || creasing::is_semi_sharp(vertex) {
                return Kind::Natural;
            }
            match dependent_on {
                Some(k) if values[k] != value => {
                    let other = values[k];
                    let s = fans_of(other).map(|f| f.max_semi).fold(0.0f32, f32::max);
                    Kind::Dependent(s)
                }
                _ => Kind::Natural,
            }
        })
        .collect()
}
