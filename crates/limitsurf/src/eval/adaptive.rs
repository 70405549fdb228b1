//! Feature-adaptive isolation: refine only around the features still being separated.
//!
//! Uniform isolation refines the whole cage until every irregular vertex is isolated, so
//! a 100 000-face cage with one pair of close EVs costs 4^levels times its size. Here
//! each level settles what it can and refines only the rest:
//!
//! * an irregular vertex **settles** at a level when the uniform rule would accept it
//!   there (no other irregular vertex within four rings, five rings of quads around it,
//!   a template that reproduces itself, a region that overlaps no other), and no
//!   feature still being separated lies near ([`Spacing`]): its region's faces are
//!   done at this level;
//! * a face is a **B-spline patch** at this level when it has a regular net and no
//!   feature still being separated (an unsettled irregular vertex, or a corner of an
//!   n-gon) is one of its corners (under Catmull-Clark) or lies within three rings of
//!   them (under tuned rules, which change new points within two rings of an EV): its
//!   refinement is then the B-spline's at every later level, and no region will ever
//!   claim it ([`Spacing`]);
//! * every other face is **refined**: the faces within two or three rings of the
//!   refined ones are cut out, refined one step, and the children of the refined faces
//!   are the next level's faces to classify.
//!
//! Exactness: the cut's artificial border changes the points on it, and each later
//! step carries the error at most one (finer) ring inwards, so less than one ring of
//! the cut level in all; the children of the refined faces and of the faces touching
//! them, hence every net and region point the next level reads, are exactly the uniform
//! refinement's. Region topology (five rings) stays inside the cut; as a safeguard a
//! vertex whose region reaches beyond those trusted faces does not settle. So every face of every level is evaluated as the uniform isolation
//! would evaluate its descendants: the same surface, to rounding (not bit for bit: a
//! patch evaluated at a coarser level rounds differently).
//!
//! Cages with sharpness, holes, the boundary rule `none` or smooth triangles use the
//! uniform isolation ([`super::Evaluator`] decides).

use super::isolation::{
    crowded, instance_of, is_irregular, spline_nets, FaceKind, Instance, Shared, TemplateCache,
    UNNUMBERED,
};
use super::layer::Layer;
use super::template::RINGS;
use crate::mesh::{manifold_topology, PolyMesh, Region, Topology};
use crate::refine::internal::level_stencils;
use crate::refine::{child_topology, RefineOptions};
use crate::scheme::Scheme;
use crate::{Error, Result};
use rayon::prelude::*;
use std::borrow::Cow;

/// How far apart things must be, in vertex rings of the level at hand.
#[derive(Debug, Clone, Copy)]
struct Spacing {
    /// A face refines when a corner is within `near` rings of a feature still being
    /// separated.
    near: u8,
    /// Rings of faces cut out around the refined faces.
    margin: u8,
    /// No irregular vertex settles within `apart` rings of a feature still being
    /// separated.
    apart: u8,
}

/// Standard rules everywhere (Catmull-Clark): a quad whose four corners are regular is
/// a B-spline patch of its 16 points whatever lies beyond, so only the faces at a
/// feature refine (as OpenSubdiv's feature-adaptive refinement). Two rings of margin
/// put the cut's border six rings (one level down) from the features, beyond their
/// five-ring regions, and keep four rings of exact points around them (regions read
/// three); settled vertices stay clear of the cut and its border.
const STANDARD: Spacing = Spacing {
    near: 0,
    margin: 2,
    apart: 8,
};

/// Tuned rules (any scheme with neighbourhood rules at the cage's valences): they
/// change new points within two rings of an EV, so a patch needs its net, one ring
/// around it, three rings clear of the EV. Two rings of margin keep the cut's border
/// twelve rings (one level down) from the features; settled vertices stay far enough
/// that their own rules and regions never meet the cut.
const TUNED: Spacing = Spacing {
    near: 3,
    margin: 2,
    apart: 12,
};

/// The levels of a feature-adaptive isolation and its irregular vertices.
pub(super) struct Adaptive {
    pub layers: Vec<Layer>,
    pub instances: Vec<Instance>,
}

/// Isolate the irregular vertices of an untagged cage in at most `max_levels` levels;
/// `None` when some remain unseparated then.
pub(super) fn isolate_adaptive(
    base: &Topology,
    positions: &[f64],
    scheme: &dyn Scheme,
    options: &RefineOptions,
    max_levels: usize,
) -> Result<Option<Adaptive>> {
    let mut topology: Cow<Topology> = Cow::Borrowed(base);
    let mut points = positions.to_vec();
    let spacing = spacing_of(base, scheme);
    let mut candidate = vec![true; base.face_count()];
    let mut trusted = vec![true; base.face_count()];
    let mut artificial = vec![false; base.vertex_count()];
    let mut cache = TemplateCache::default();
    let mut out = Adaptive {
        layers: Vec::new(),
        instances: Vec::new(),
    };
    for level in 0..=max_levels {
        let t: &Topology = &topology;
        let mut kinds: Vec<FaceKind> = candidate
            .iter()
            .map(|&c| {
                if c {
                    FaceKind::Regular
                } else {
                    FaceKind::Unused
                }
            })
            .collect();
        let cx = LevelContext {
            t,
            points: &points,
            scheme,
            options,
            level: level as u32,
            spacing,
            candidate: &candidate,
            trusted: &trusted,
            artificial: &artificial,
        };
        let unsettled = cx.settle(&mut kinds, &mut cache, &mut out.instances)?;
        let distance = distances(t, &unsettled, spacing.near);
        for (f, kind) in kinds.iter_mut().enumerate() {
            let near = || {
                t.face(f)
                    .iter()
                    .any(|&v| distance[v as usize] <= spacing.near)
            };
            if *kind == FaceKind::Regular && near() {
                *kind = FaceKind::Refined { first: UNNUMBERED };
            }
        }
        let (nets, phantom_nets) = spline_nets(t, &mut kinds, options.boundary, None, true)?;
        let refined: Vec<usize> = (0..kinds.len())
            .filter(|&f| matches!(kinds[f], FaceKind::Refined { .. }))
            .collect();
        let mut layer = Layer {
            level: level as u32,
            positions: Vec::new(),
            kinds,
            nets,
            phantom_nets,
            holes: Vec::new(),
        };
        if refined.is_empty() {
            layer.positions = points;
            out.layers.push(layer);
            return Ok(Some(out));
        }
        if level == max_levels {
            return Ok(None);
        }
        let next = refine_around(&cx, &refined, &mut layer.kinds)?;
        layer.positions = std::mem::replace(&mut points, next.points);
        out.layers.push(layer);
        candidate = next.candidate;
        trusted = next.trusted;
        artificial = next.artificial;
        topology = Cow::Owned(next.topology);
    }
    Ok(None)
}

/// What one level's classification reads.
struct LevelContext<'a> {
    t: &'a Topology,
    points: &'a [f64],
    scheme: &'a dyn Scheme,
    options: &'a RefineOptions,
    level: u32,
    spacing: Spacing,
    /// Per face, a child of a face refined at the level above (all, at the base).
    candidate: &'a [bool],
    /// Per face, a face whose points are exactly the uniform refinement's.
    trusted: &'a [bool],
    /// Per vertex, on the cut's artificial border (or a child of it).
    artificial: &'a [bool],
}

impl LevelContext<'_> {
    /// Settle the irregular vertices of the candidate faces that can be settled here:
    /// their regions' faces become [`FaceKind::Region`] and their instances are added.
    /// Returns the features still being separated (unsettled irregular vertices and the
    /// corners of n-gons).
    fn settle(
        &self,
        kinds: &mut [FaceKind],
        cache: &mut TemplateCache,
        instances: &mut Vec<Instance>,
    ) -> Result<Vec<u32>> {
        let t = self.t;
        let mut at_candidate = vec![false; t.vertex_count()];
        let mut unsettled = Vec::new();
        for f in (0..t.face_count()).filter(|&f| self.candidate[f]) {
            let face = t.face(f);
            for &v in face {
                at_candidate[v as usize] = true;
            }
            if face.len() != 4 {
                unsettled.extend_from_slice(face);
            }
        }
        let irregular: Vec<bool> = (0..t.vertex_count())
            .into_par_iter()
            .map(|v| at_candidate[v] && is_irregular(t, v, self.options.boundary))
            .collect();
        let vertices: Vec<usize> = (0..t.vertex_count()).filter(|&v| irregular[v]).collect();
        let regions: Vec<Option<Region>> = vertices
            .par_iter()
            .map(|&v| {
                if crowded(t, v, &irregular, RINGS - 1) {
                    return None;
                }
                Region::around(t, v, 0, RINGS).filter(|r| self.is_true(r))
            })
            .collect();
        let tried: Vec<&Region> = regions.iter().flatten().collect();
        let mut built = cache
            .templates(&tried, t, self.scheme, self.options, None)?
            .into_iter();
        let mut settled: Vec<Option<(&Region, Shared)>> = regions
            .iter()
            .map(|r| {
                r.as_ref()
                    .and_then(|r| built.next().flatten().map(|s| (r, s)))
            })
            .collect();
        self.drop_overlaps(&mut settled);
        for (k, &v) in vertices.iter().enumerate() {
            if settled[k].is_none() {
                unsettled.push(v as u32);
            }
        }
        // Settling is withdrawn near anything still being separated, which may in turn
        // withdraw others: repeat until nothing changes.
        loop {
            let apart = self.spacing.apart;
            let distance = distances(t, &unsettled, apart);
            let before = unsettled.len();
            for (k, &v) in vertices.iter().enumerate() {
                if settled[k].is_some() && distance[v] <= apart {
                    settled[k] = None;
                    unsettled.push(v as u32);
                }
            }
            if unsettled.len() == before {
                break;
            }
        }
        for (region, (template, chart)) in settled.into_iter().flatten() {
            let instance = instances.len() as u32;
            for phi in 0..template.steps.len() {
                kinds[region.faces[phi] as usize] = FaceKind::Region {
                    instance,
                    face: phi as u32,
                    rot: region.face_rot[phi],
                };
            }
            instances.push(instance_of(
                template,
                &chart,
                region,
                self.points,
                self.level,
            ));
        }
        Ok(unsettled)
    }

    /// A safeguard (the spacing already ensures it): `region` sees the uniform
    /// refinement's topology (no vertex on a cut's artificial border) and its points
    /// (faces within three rings trusted).
    fn is_true(&self, region: &Region) -> bool {
        let faces = region.faces.iter().zip(&region.face_ring);
        region
            .vertices
            .iter()
            .all(|&v| !self.artificial[v as usize])
            && faces
                .filter(|&(_, &ring)| ring <= 3)
                .all(|(&f, _)| self.trusted[f as usize])
    }

    /// Withdraw every settled region that claims a face another one claims, or a face
    /// that is not a candidate.
    fn drop_overlaps(&self, settled: &mut [Option<(&Region, Shared)>]) {
        let candidate = self.candidate;
        let mut claims = vec![0u8; self.t.face_count()];
        let claimed = |(r, (tpl, _)): &(&Region, Shared)| -> Vec<usize> {
            r.faces[..tpl.steps.len()]
                .iter()
                .map(|&f| f as usize)
                .collect()
        };
        for s in settled.iter().flatten() {
            for f in claimed(s) {
                claims[f] = claims[f].saturating_add(1);
            }
        }
        for s in settled.iter_mut() {
            let clash = s
                .as_ref()
                .is_some_and(|s| claimed(s).iter().any(|&f| claims[f] > 1 || !candidate[f]));
            if clash {
                *s = None;
            }
        }
    }
}

/// The next level of a feature-adaptive isolation.
struct Cut {
    topology: Topology,
    points: Vec<f64>,
    /// Per face of the next level, a child of a refined face.
    candidate: Vec<bool>,
    /// Per face of the next level, a child of a kept face clear of the cut's border.
    trusted: Vec<bool>,
    /// Per vertex of the next level, a child of the cut's artificial border.
    artificial: Vec<bool>,
}

/// Cut out the faces within `cx.spacing.margin` rings of `refined`, refine them one
/// step, and number the refined faces' children in `kinds`.
fn refine_around(cx: &LevelContext, refined: &[usize], kinds: &mut [FaceKind]) -> Result<Cut> {
    let (t, points, options) = (cx.t, cx.points, cx.options);
    let mut seeds: Vec<u32> = refined.iter().flat_map(|&f| t.face(f).to_vec()).collect();
    seeds.sort_unstable();
    seeds.dedup();
    let margin = cx.spacing.margin;
    let distance = distances(t, &seeds, margin - 1);
    // Ring r faces have a corner r − 1 steps from the refined faces' corners.
    let ring = |f: usize| t.face(f).iter().map(|&v| distance[v as usize]).min();
    let kept: Vec<usize> = (0..t.face_count())
        .filter(|&f| ring(f).is_some_and(|d| d < margin))
        .collect();
    let mut index = vec![u32::MAX; t.vertex_count()];
    let mut cut = PolyMesh::default();
    for &f in &kept {
        let face = t.face(f);
        cut.face_sizes.push(face.len() as u32);
        for &v in face {
            if index[v as usize] == u32::MAX {
                index[v as usize] = (cut.positions.len() / 3) as u32;
                cut.positions
                    .extend_from_slice(&points[3 * v as usize..3 * v as usize + 3]);
            }
            cut.face_vertices.push(index[v as usize]);
        }
    }
    // The cut's border may pinch a vertex between two fans of kept faces; its manifold
    // copy splits such a vertex and keeps the faces in order.
    let (copy, local) = manifold_topology(&cut)?;
    if copy
        .as_ref()
        .is_some_and(|c| c.face_sizes != cut.face_sizes)
    {
        return Err(crate::Error::Internal(
            "feature-adaptive isolation: the cut's manifold copy reordered its faces".into(),
        ));
    }
    let cut = copy.unwrap_or(cut);
    let faces = local.corner_count() as u64;
    if faces > options.max_faces {
        return Err(Error::Unsupported(format!(
            "exact evaluation isolates irregular vertices by refining around them: level \
             {} would keep {faces} faces, over the limit of {} (EvalOptions::max_faces); \
             evaluate a coarser cage",
            cx.level + 1,
            options.max_faces
        )));
    }
    // One step straight from the level's stencils: a plan would copy both topologies.
    let next_points = level_stencils(&local, cx.scheme, options)?.apply(&cut.positions);
    let next = child_topology(&local)?;
    let offsets = local.face_offsets();
    let mut candidate = vec![false; next.face_count()];
    let mut trusted = vec![false; next.face_count()];
    for (k, &f) in kept.iter().enumerate() {
        let children = offsets[k] as usize..offsets[k + 1] as usize;
        if let FaceKind::Refined { first } = &mut kinds[f] {
            *first = offsets[k];
            candidate[children.clone()].fill(true);
        }
        // Only points on the cut's border (and their edges) come out wrong one level
        // down: the children of faces clear of it are exact.
        if ring(f).is_some_and(|d| d + 2 <= margin) {
            trusted[children].fill(true);
        }
    }
    let artificial = artificial_border(t, &kept, &local, &next);
    Ok(Cut {
        topology: next,
        points: next_points,
        candidate,
        trusted,
        artificial,
    })
}

/// The vertices of `next` (the child of cut `local`, whose face k is face `kept[k]` of
/// `t`) that lie on the cut's artificial border: the points of its boundary edges that
/// are interior edges of `t`, and of their ends.
fn artificial_border(t: &Topology, kept: &[usize], local: &Topology, next: &Topology) -> Vec<bool> {
    let (faces, edges) = (local.face_count(), local.edge_count());
    let mut out = vec![false; next.vertex_count()];
    for (k, &f) in kept.iter().enumerate() {
        for (&e, &orig) in local.face_edges(k).iter().zip(t.face_edges(f)) {
            if local.is_boundary_edge(e as usize) && !t.is_boundary_edge(orig as usize) {
                out[faces + e as usize] = true;
                for v in local.edge(e as usize) {
                    out[faces + edges + v as usize] = true;
                }
            }
        }
    }
    out
}

/// The spacing `scheme` needs on `base`: tuned when it has neighbourhood rules at a
/// valence of an interior EV or at an n-gon's size (its centre's valence one level
/// down), or cannot say.
fn spacing_of(base: &Topology, scheme: &dyn Scheme) -> Spacing {
    let mut valences: Vec<usize> = (0..base.vertex_count())
        .filter(|&v| !base.is_boundary_vertex(v))
        .map(|v| base.valence(v))
        .chain((0..base.face_count()).map(|f| base.face(f).len()))
        .filter(|&n| n != 4 && n > 0)
        .collect();
    valences.sort_unstable();
    valences.dedup();
    let tuned = valences
        .iter()
        .any(|&n| !matches!(scheme.neighbourhood_rules(n), Ok(None)));
    if tuned {
        TUNED
    } else {
        STANDARD
    }
}

/// Vertex distances (steps between corners of one face) from `sources`, up to `limit`;
/// `u8::MAX` beyond.
fn distances(t: &Topology, sources: &[u32], limit: u8) -> Vec<u8> {
    let mut distance = vec![u8::MAX; t.vertex_count()];
    let mut frontier: Vec<u32> = Vec::new();
    for &v in sources {
        if distance[v as usize] != 0 {
            distance[v as usize] = 0;
            frontier.push(v);
        }
    }
    for d in 1..=limit {
        let mut next = Vec::new();
        for &w in &frontier {
            for &f in t.ring(w as usize).faces {
                for &x in t.face(f as usize) {
                    if distance[x as usize] == u8::MAX {
                        distance[x as usize] = d;
                        next.push(x);
                    }
                }
            }
        }
        frontier = next;
    }
    distance
}
