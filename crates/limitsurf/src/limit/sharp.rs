//! Limit stencils of vertices at sharp features: on or at the end of a crease, at a
//! corner, or with semi-sharp sharpness that has not run out yet.
//!
//! A vertex's limit depends only on the future of its own 1-ring: its child's 1-ring
//! comes from its 1-ring alone (its own rule, its edges' rules, its faces), so the
//! limit is a fixed linear combination of those points. Here that combination is found
//! by refining a local copy of the vertex's neighbourhood with the plan's own sharp
//! rules, step by step, until no semi-sharp sharpness is left at the vertex (at most
//! [`MAX_DECAY_STEPS`]), and then applying the mask of the rule it ends with:
//!
//! * **smooth**: the scheme's limit masks (exact);
//! * **crease** (two infinitely sharp edges): the crease curve's point (⅙, ⅔, ⅙), the
//!   tangent along it, and the tangent across the counter-clockwise span between its
//!   two edges (the side OpenSubdiv reports), from the scheme's boundary masks, which
//!   are exact because an infinitely sharp crease separates the two sides completely;
//! * **corner**: the vertex itself, and OpenSubdiv's tangents along its first two edges
//!   (the sector's true tangents wherever those edges are sharp);
//! * **dart** (one infinitely sharp edge ending here): the dominant left eigenvector of
//!   the dart's own 1-ring step, and the dominant two-dimensional left invariant
//!   subspace after it for the tangent plane, both by iteration to rounding. OpenSubdiv
//!   applies the smooth mask at darts, which is not their limit.
//!
//! The neighbourhood copied is two rings deep, so that Chaikin's rule, which reads the
//! sharpness of the edges at an edge's far end, sees all of them.

use super::frame_stencils::WeightSet;
use crate::mesh::{BoundaryInterpolation, Corner, Crease, PolyMesh, SubdivisionTags, Topology};
use crate::refine::internal::{is_semi_sharp, is_sharp, LevelSharpness, Rule};
use crate::refine::{ChildLayout, RefineOptions, RefinementPlan};
use crate::scheme::{LimitMask, LimitMasks, Scheme, VertexConfig};
use crate::{Error, Result};
use std::collections::HashMap;

/// Most local steps a vertex takes for its semi-sharp sharpness to run out. Sharpness
/// below [`crate::mesh::INFINITELY_SHARP`] (10) loses at least 1 per step under both
/// crease methods.
const MAX_DECAY_STEPS: usize = 12;

/// Most steps of the iterations at a dart (they converge like the ratio of the step's
/// eigenvalues, about 0.5 to 0.8 per step for Catmull-Clark).
const DART_ITERATIONS: usize = 20_000;

/// The limit position and tangent stencils of vertex `v` of `level` (sharpness
/// `state`): the level's vertices they read and the weights.
pub(super) fn sharp_row(
    level: &Topology,
    state: &LevelSharpness,
    v: usize,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<(Vec<u32>, WeightSet)> {
    let local_options = local_options(options);
    let mut hood = Neighbourhood::of(level, state, v, local_options.boundary)?;
    let origin = hood.points.clone();
    // compose[k]: local vertex k (of the current step) over the level's points `origin`.
    let mut compose: Vec<Vec<f64>> = (0..origin.len()).map(|k| unit(origin.len(), k)).collect();
    let mut steps = 0;
    while !hood.is_decided() {
        if steps == MAX_DECAY_STEPS {
            return Err(Error::Internal(format!(
                "vertex {v}: semi-sharp sharpness is left after {MAX_DECAY_STEPS} steps"
            )));
        }
        let (next, rows) = hood.step(scheme, &local_options)?;
        compose = rows
            .iter()
            .map(|row| combine_rows(row, &compose, origin.len()))
            .collect::<Result<_>>()?;
        hood = next;
        steps += 1;
    }
    let local = hood.masks(scheme, &local_options)?;
    let mut weights: WeightSet = std::array::from_fn(|_| vec![0.0; origin.len()]);
    for (out, mask) in weights.iter_mut().zip(&local) {
        for (k, &w) in mask.iter().enumerate().filter(|e| *e.1 != 0.0) {
            let row = compose
                .get(k)
                .ok_or_else(|| Error::Internal(format!("vertex {v}: a mask left its 1-ring")))?;
            out.iter_mut().zip(row).for_each(|(o, &c)| *o += w * c);
        }
    }
    Ok((origin, weights))
}

/// The local steps' options: the plan's, with boundary `none` read as edge-only (it
/// only makes faces holes, which changes no vertex's rule).
fn local_options(options: &RefineOptions) -> RefineOptions {
    let boundary = match options.boundary {
        BoundaryInterpolation::None => BoundaryInterpolation::EdgeOnly,
        b => b,
    };
    options
        .clone()
        .with_boundary(boundary)
        .with_max_faces(u64::MAX)
}

fn unit(n: usize, k: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[k] = 1.0;
    e
}

/// Σ x · rows[j] over a sparse row of (j, x).
fn combine_rows(row: &[(u32, f64)], rows: &[Vec<f64>], width: usize) -> Result<Vec<f64>> {
    let mut out = vec![0.0; width];
    for &(j, x) in row {
        let from = rows.get(j as usize).ok_or_else(|| {
            Error::Internal("a child's 1-ring point reads outside its parent's 1-ring".into())
        })?;
        out.iter_mut().zip(from).for_each(|(o, &c)| *o += x * c);
    }
    Ok(out)
}

/// A sparse row over local vertices: (vertex, weight).
type SparseRow = Vec<(u32, f64)>;

/// A local copy of the faces within two rings of a vertex, which is its vertex 0, with
/// the sharpness of the level it was copied from.
struct Neighbourhood {
    topology: Topology,
    state: LevelSharpness,
    /// The source level's vertex of each local vertex.
    points: Vec<u32>,
}

impl Neighbourhood {
    /// The neighbourhood of `v` in `level`.
    fn of(
        level: &Topology,
        state: &LevelSharpness,
        v: usize,
        boundary: BoundaryInterpolation,
    ) -> Result<Self> {
        let mut points = vec![v as u32];
        let mut index: HashMap<u32, u32> = HashMap::from([(v as u32, 0)]);
        let mut local = |p: u32, points: &mut Vec<u32>| -> u32 {
            *index.entry(p).or_insert_with(|| {
                points.push(p);
                (points.len() - 1) as u32
            })
        };
        // The 1-ring slots first, in ring order, so that they are the same local
        // vertices whatever the second ring adds.
        for p in ring_slots(level, v) {
            local(p, &mut points);
        }
        let mut faces: Vec<u32> = Vec::new();
        for &f in level.ring(v).faces {
            faces.push(f);
        }
        let first_ring: Vec<u32> = points[1..].to_vec();
        for &w in &first_ring {
            for &f in level.ring(w as usize).faces {
                if !faces.contains(&f) {
                    faces.push(f);
                }
            }
        }
        let mut mesh = PolyMesh::default();
        for &f in &faces {
            let face = level.face(f as usize);
            mesh.face_sizes.push(face.len() as u32);
            for &p in face {
                let q = local(p, &mut points);
                mesh.face_vertices.push(q);
            }
        }
        mesh.positions = vec![0.0; 3 * points.len()];
        let mut tags = SubdivisionTags::default();
        for &f in &faces {
            for &e in level.face_edges(f as usize) {
                let s = state.edges[e as usize];
                if is_sharp(s) && !level.is_boundary_edge(e as usize) {
                    let [a, b] = level.edge(e as usize);
                    tags.creases.push(Crease {
                        vertices: [index[&a], index[&b]],
                        sharpness: s,
                    });
                }
            }
        }
        for (k, &p) in points.iter().enumerate() {
            let s = state.vertices[p as usize];
            if is_sharp(s) {
                tags.corners.push(Corner {
                    vertex: k as u32,
                    sharpness: s,
                });
            }
        }
        mesh.tags = tags;
        let topology = Topology::new(&mesh)?;
        let mut local_state = LevelSharpness::base(&topology, boundary);
        local_state.adopt_vertex(0, state, v);
        Ok(Neighbourhood {
            topology,
            state: local_state,
            points,
        })
    }

    /// True when no semi-sharp sharpness is left at vertex 0 or its edges.
    fn is_decided(&self) -> bool {
        !is_semi_sharp(self.state.vertices[0])
            && self
                .topology
                .ring(0)
                .edges
                .iter()
                .all(|&e| !is_semi_sharp(self.state.edges[e as usize]))
    }

    /// One step: the child's neighbourhood, and the rows of its local vertices within
    /// one ring (the prefix that matters) over this neighbourhood's local vertices.
    fn step(
        &self,
        scheme: &dyn Scheme,
        options: &RefineOptions,
    ) -> Result<(Neighbourhood, Vec<SparseRow>)> {
        let plan = RefinementPlan::from_state(
            &self.topology,
            Some(self.state.clone()),
            scheme,
            1,
            options,
        )?;
        let child = plan.topology(1);
        let child_state = plan
            .sharpness(1)
            .ok_or_else(|| Error::Internal("a sharp local step lost its sharpness".into()))?;
        let w = ChildLayout::of(&self.topology).vertex_point(0) as usize;
        let next = Neighbourhood::of(child, child_state, w, options.boundary)?;
        let ring = (1 + ring_slots(child, w).len()).min(next.points.len());
        let step = plan.level_step(0);
        let rows = next.points[..ring]
            .iter()
            .map(|&p| step.child_row(p as usize))
            .collect();
        Ok((next, rows))
    }

    /// The position and tangent weights over the local vertices (zero past the 1-ring)
    /// of vertex 0, whose sharpness is decided.
    fn masks(&self, scheme: &dyn Scheme, options: &RefineOptions) -> Result<WeightSet> {
        let t = &self.topology;
        let ring = t.ring(0);
        let slots: Vec<u32> = std::iter::once(0).chain(ring_slots(t, 0)).collect();
        let sharp: Vec<usize> = (0..ring.valence())
            .filter(|&i| is_sharp(self.state.edges[ring.edges[i] as usize]))
            .collect();
        let n = self.points.len();
        let spread = |masks: &LimitMasks, edges: &[usize], faces: &[usize]| -> WeightSet {
            let ne = ring.valence();
            std::array::from_fn(|m| {
                let mask = if m == 0 {
                    &masks.position
                } else {
                    &masks.tangents[m - 1]
                };
                let mut out = vec![0.0; n];
                out[0] += mask.vertex;
                for (k, &i) in edges.iter().enumerate() {
                    out[slots[1 + i] as usize] += mask.edges[k];
                }
                for (k, &i) in faces.iter().enumerate() {
                    out[slots[1 + ne + i] as usize] += mask.faces[k];
                }
                out
            })
        };
        let all_quads = ring.faces.iter().all(|&f| t.face(f as usize).len() == 4);
        if !all_quads {
            return Err(Error::Internal(
                "limit masks at a sharp vertex need quads around it".into(),
            ));
        }
        match self.state.rules[0] {
            Rule::Smooth if sharp.is_empty() && !ring.boundary => {
                let masks = scheme.limit_masks(&VertexConfig::interior(ring.valence()))?;
                let all: Vec<usize> = (0..ring.valence()).collect();
                Ok(spread(&masks, &all, &all))
            }
            Rule::Crease if sharp.len() == 2 => {
                let (i, j) = (sharp[0], sharp[1]);
                let masks = scheme.limit_masks(&VertexConfig::boundary(j - i))?;
                let edges: Vec<usize> = (i..=j).collect();
                let faces: Vec<usize> = (i..j).collect();
                Ok(spread(&masks, &edges, &faces))
            }
            Rule::Smooth | Rule::Dart if sharp.len() == 1 && !ring.boundary => {
                self.dart_masks(sharp[0], scheme, options)
            }
            _ => {
                let ne = ring.valence();
                let mut position = LimitMask::zeros(ne, ring.face_count());
                position.vertex = 1.0;
                let mut t1 = LimitMask::zeros(ne, ring.face_count());
                let mut t2 = t1.clone();
                if ne >= 2 {
                    (t1.vertex, t1.edges[0]) = (-1.0, 1.0);
                    (t2.vertex, t2.edges[1]) = (-1.0, 1.0);
                }
                let masks = LimitMasks {
                    position,
                    tangents: [t1, t2],
                };
                let edges: Vec<usize> = (0..ne).collect();
                let faces: Vec<usize> = (0..ring.face_count()).collect();
                Ok(spread(&masks, &edges, &faces))
            }
        }
    }

    /// The exact limit stencils at a dart whose sharp edge is ring edge `dart`.
    fn dart_masks(
        &self,
        dart: usize,
        scheme: &dyn Scheme,
        options: &RefineOptions,
    ) -> Result<WeightSet> {
        let n = self.topology.ring(0).valence();
        let here = dart_slots(&self.topology, 0, dart);
        let (next, rows) = self.step(scheme, options)?;
        let child_dart = (0..n)
            .find(|&i| {
                let e = next.topology.ring(0).edges[i];
                is_sharp(next.state.edges[e as usize])
            })
            .ok_or_else(|| Error::Internal("a dart lost its sharp edge".into()))?;
        let there = dart_slots(&next.topology, 0, child_dart);
        // S[k][l]: child slot k over parent slot l, both in dart order.
        let slot_of: HashMap<u32, usize> = here.iter().enumerate().map(|(k, &p)| (p, k)).collect();
        let m = here.len();
        let mut s = vec![vec![0.0; m]; m];
        for (k, &p) in there.iter().enumerate() {
            for &(j, x) in &rows[p as usize] {
                let l = *slot_of.get(&j).ok_or_else(|| {
                    Error::Internal("a dart's child 1-ring reads outside its 1-ring".into())
                })?;
                s[k][l] += x;
            }
        }
        let position = dominant_left(&s)?;
        let [t1, t2] = tangent_subspace(&s, &position, n)?;
        let total = self.points.len();
        Ok([position, t1, t2].map(|w| {
            let mut out = vec![0.0; total];
            for (k, &p) in here.iter().enumerate() {
                out[p as usize] += w[k];
            }
            out
        }))
    }
}

/// The 1-ring of `v` in slot order: the far ends of its edges, then the far corners of
/// its faces (quads), in ring order.
fn ring_slots(t: &Topology, v: usize) -> Vec<u32> {
    let ring = t.ring(v);
    let mut out: Vec<u32> = ring
        .edges
        .iter()
        .map(|&e| t.other_end(e as usize, v as u32))
        .collect();
    out.extend(ring.faces.iter().zip(ring.corners).map(|(&f, &c)| {
        let face = t.face(f as usize);
        face[(c as usize + 2) % face.len()]
    }));
    out
}

/// The vertex and its 1-ring slots rotated to start at ring edge `first`.
fn dart_slots(t: &Topology, v: usize, first: usize) -> Vec<u32> {
    let n = t.ring(v).valence();
    let slots = ring_slots(t, v);
    let mut out = vec![v as u32];
    out.extend((0..n).map(|i| slots[(first + i) % n]));
    out.extend((0..n).map(|i| slots[n + (first + i) % n]));
    out
}

/// r S for a row vector r.
fn left_apply(r: &[f64], s: &[Vec<f64>]) -> Vec<f64> {
    let mut out = vec![0.0; r.len()];
    for (k, &x) in r.iter().enumerate() {
        if x != 0.0 {
            out.iter_mut().zip(&s[k]).for_each(|(o, &y)| *o += x * y);
        }
    }
    out
}

/// The left eigenvector of eigenvalue 1 (weights summing to 1): the limit of the
/// centre's row under repeated steps.
fn dominant_left(s: &[Vec<f64>]) -> Result<Vec<f64>> {
    let mut r = unit(s.len(), 0);
    let mut settled = 0;
    for _ in 0..DART_ITERATIONS {
        let next = left_apply(&r, s);
        let change = next
            .iter()
            .zip(&r)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        r = next;
        settled = if change < 1e-17 { settled + 1 } else { 0 };
        if settled == 3 {
            return Ok(r);
        }
    }
    Err(Error::Internal(
        "the limit stencil at a dart did not converge".into(),
    ))
}

/// A basis of the dominant two-dimensional left invariant subspace of `s` beyond the
/// limit stencil `l0`, oriented like the smooth tangents of valence `n` (so that
/// t1 × t2 points the same way as at a smooth vertex).
fn tangent_subspace(s: &[Vec<f64>], l0: &[f64], n: usize) -> Result<[Vec<f64>; 2]> {
    let m = s.len();
    // Start from the spokes (sum-zero rows, so the eigenvalue-1 part is absent).
    let mut basis = [unit(m, 1), unit(m, 2.min(m - 1))];
    for b in &mut basis {
        b[0] -= 1.0;
    }
    orthonormalise(&mut basis, l0);
    let mut settled = 0;
    for _ in 0..DART_ITERATIONS {
        let mut next = [left_apply(&basis[0], s), left_apply(&basis[1], s)];
        orthonormalise(&mut next, l0);
        let change = next
            .iter()
            .map(|x| distance_to_span(x, &basis))
            .fold(0.0f64, f64::max);
        basis = next;
        settled = if change < 1e-14 { settled + 1 } else { 0 };
        if settled == 3 {
            return Ok(orient(basis, n));
        }
    }
    Err(Error::Internal(
        "the tangent plane at a dart did not converge".into(),
    ))
}

/// Remove the eigenvalue-1 part (rows of S sum to 1, so the right eigenvector is all
/// ones and x − (x·1) l0 has none) and Gram-Schmidt the pair.
fn orthonormalise(pair: &mut [Vec<f64>; 2], l0: &[f64]) {
    for x in pair.iter_mut() {
        let sum: f64 = x.iter().sum();
        x.iter_mut().zip(l0).for_each(|(a, &b)| *a -= sum * b);
    }
    let norm = |x: &[f64]| x.iter().map(|a| a * a).sum::<f64>().sqrt();
    let n0 = norm(&pair[0]);
    pair[0].iter_mut().for_each(|a| *a /= n0);
    let dot: f64 = pair[0].iter().zip(&pair[1]).map(|(a, b)| a * b).sum();
    let first = pair[0].clone();
    pair[1]
        .iter_mut()
        .zip(&first)
        .for_each(|(a, &b)| *a -= dot * b);
    let n1 = norm(&pair[1]);
    pair[1].iter_mut().for_each(|a| *a /= n1);
}

fn distance_to_span(x: &[f64], basis: &[Vec<f64>; 2]) -> f64 {
    let mut r = x.to_vec();
    for b in basis {
        let d: f64 = r.iter().zip(b).map(|(a, c)| a * c).sum();
        r.iter_mut().zip(b).for_each(|(a, &c)| *a -= d * c);
    }
    r.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Flip the second tangent if the pair's orientation differs from the smooth tangents'
/// on a planar, counter-clockwise ring (slots in dart order: vertex, n spokes, n
/// diagonals).
fn orient(mut basis: [Vec<f64>; 2], n: usize) -> [Vec<f64>; 2] {
    let angle = |i: usize| std::f64::consts::TAU * i as f64 / n as f64;
    let mut plane = vec![[0.0, 0.0]];
    plane.extend((0..n).map(|i| [angle(i).cos(), angle(i).sin()]));
    plane.extend((0..n).map(|i| {
        let (a, b) = (angle(i), angle(i + 1));
        [a.cos() + b.cos(), a.sin() + b.sin()]
    }));
    let image = |w: &[f64]| {
        w.iter().zip(&plane).fold([0.0, 0.0], |acc, (&x, p)| {
            [acc[0] + x * p[0], acc[1] + x * p[1]]
        })
    };
    let (a, b) = (image(&basis[0]), image(&basis[1]));
    if a[0] * b[1] - a[1] * b[0] < 0.0 {
        basis[1].iter_mut().for_each(|x| *x = -*x);
    }
    basis
}
