//! Exact: the masks are the left eigenvectors of the scheme's local subdivision matrix
//! (closed forms for Catmull-Clark, see [`crate::scheme::CatmullClark`]), so the results
//! are the limit surface's points and tangent planes at the vertices, to rounding.
//! Limit masks need quads around a vertex; where a level still has other faces (a base
//! mesh with triangles or n-gons), or where a tuned scheme's EVs are not yet isolated
//! enough for its rules to apply, the plan takes refinement steps first (at most
//! [`MAX_PRE_STEPS`]) and applies the masks to each vertex's descendant vertex point,
//! whose limit is the same point. A tuned EV whose rules carry their own limit stencils
//! ([`crate::scheme::NeighbourhoodRules::limit`]) gets those.

use super::frame_stencils::{FrameStencils, WeightSet};
use crate::mesh::{PolyMesh, Region, Topology};
use crate::refine::internal::{
    has_conflicts, level_stencils, mesh_of, tuned_evs, ConfigCache, LevelSharpness, LevelStencils,
};
use crate::refine::{child_topology, ChildLayout, RefineOptions, RefinementPlan};
use crate::scheme::{LimitMasks, Scheme, VertexConfig};
use crate::{Error, Result};
use rayon::prelude::*;
use std::collections::HashMap;

/// Most refinement steps a [`LimitPlan`] takes before applying limit masks.
pub const MAX_PRE_STEPS: usize = 4;

/// Limit positions and frames of every vertex of a level.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitFrame {
    /// Limit positions, xyz per vertex.
    pub positions: Vec<f64>,
    /// First limit tangents, xyz per vertex (scale without meaning).
    pub tangents1: Vec<f64>,
    /// Second limit tangents, xyz per vertex.
    pub tangents2: Vec<f64>,
    /// Unit normals `t1 × t2 / |t1 × t2|`, outward; zero where the frame degenerates.
    pub normals: Vec<f64>,
}

/// Limit stencils of one topology, built once and applied to any positions.
#[derive(Debug, Clone)]
pub struct LimitPlan {
    vertex_count: usize,
    pre_steps: Vec<LevelStencils>,
    stencils: FrameStencils,
}

impl LimitPlan {
    /// Limit stencils of every vertex of `topology` under `scheme`.
    pub fn new(topology: &Topology, scheme: &dyn Scheme, options: &RefineOptions) -> Result<Self> {
        let state = LevelSharpness::base(topology, options.boundary);
        let smooth_triangles = options.triangles == crate::mesh::TriangleSubdivision::Smooth
            && !topology.is_all_quads();
        if !state.is_plain(topology) || smooth_triangles {
            return Self::sharp(topology, state, scheme, options);
        }
        let mut rows: Vec<usize> = (0..topology.vertex_count()).collect();
        let mut pre_steps = Vec::new();
        let mut child: Topology;
        let mut level = topology;
        while needs_step(level, scheme, options)? {
            if pre_steps.len() == MAX_PRE_STEPS {
                return Err(too_many_steps(scheme));
            }
            pre_steps.push(level_stencils(level, scheme, options)?);
            let layout = ChildLayout::of(level);
            rows.iter_mut()
                .for_each(|r| *r = layout.vertex_point(*r) as usize);
            child = child_topology(level)?;
            level = &child;
        }
        let stencils = limit_tables(level, &rows, scheme, options)?;
        Ok(LimitPlan {
            vertex_count: topology.vertex_count(),
            pre_steps,
            stencils,
        })
    }

    /// Limit stencils of every vertex of level `level` of `plan`, with the sharpness
    /// that level has there (a refined level of a tagged cage carries no tags of its
    /// own: [`LimitPlan::new`] on its topology would see it smooth).
    pub fn for_level(
        plan: &RefinementPlan,
        level: usize,
        scheme: &dyn Scheme,
        options: &RefineOptions,
    ) -> Result<Self> {
        if level > plan.levels() {
            return Err(Error::invalid(
                "level",
                format!("{level}: the plan has {} levels", plan.levels()),
            ));
        }
        match plan.sharpness(level) {
            Some(state) => Self::sharp(plan.topology(level), state.clone(), scheme, options),
            None => Self::new(plan.topology(level), scheme, options),
        }
    }

    /// Limit stencils of a level with sharp features or holes (`limit/sharp.rs`).
    fn sharp(
        topology: &Topology,
        state: LevelSharpness,
        scheme: &dyn Scheme,
        options: &RefineOptions,
    ) -> Result<Self> {
        let mut rows: Vec<usize> = (0..topology.vertex_count()).collect();
        let mut pre_steps = Vec::new();
        let (mut level, mut state) = (topology.clone(), state);
        while needs_step(&level, scheme, options)? {
            if pre_steps.len() == MAX_PRE_STEPS {
                return Err(too_many_steps(scheme));
            }
            let plan = RefinementPlan::from_state(&level, Some(state), scheme, 1, options)?;
            pre_steps.push(plan.level_step(0).clone());
            let layout = ChildLayout::of(&level);
            rows.iter_mut()
                .for_each(|r| *r = layout.vertex_point(*r) as usize);
            state = plan
                .sharpness(1)
                .ok_or_else(|| Error::Internal("a sharp step lost its sharpness".into()))?
                .clone();
            level = plan.topology(1).clone();
        }
        let sharp: Vec<bool> = (0..level.vertex_count())
            .into_par_iter()
            .map(|v| state.is_sharp_at(&level, v, options.boundary))
            .collect();
        refuse_tuned_near_sharp(&level, &state, &sharp, scheme, options)?;
        let mut stencils = limit_tables(&level, &rows, scheme, options)?;
        let replacements = rows
            .par_iter()
            .enumerate()
            .filter(|&(_, &v)| sharp[v])
            .map(|(r, &v)| {
                let (points, set) = super::sharp::sharp_row(&level, &state, v, scheme, options)?;
                Ok((r, points, set))
            })
            .collect::<Result<Vec<_>>>()?;
        stencils.replace_rows(replacements);
        Ok(LimitPlan {
            vertex_count: topology.vertex_count(),
            pre_steps,
            stencils,
        })
    }

    /// The position and tangent stencils of vertex `v` over the plan's own level, or
    /// `None` when the plan takes refinement steps first.
    pub(crate) fn frame_row(&self, v: usize) -> Option<(Vec<u32>, WeightSet)> {
        if !self.pre_steps.is_empty() || v >= self.stencils.rows() {
            return None;
        }
        let (points, set) = self.stencils.row(v);
        Some((points.to_vec(), set.clone()))
    }

    /// Limit positions, tangents and normals for `positions` (xyz per vertex).
    pub fn apply(&self, positions: &[f64]) -> Result<LimitFrame> {
        if positions.len() != 3 * self.vertex_count {
            return Err(Error::invalid(
                "positions",
                format!(
                    "{} values given, the level has {} vertices",
                    positions.len(),
                    self.vertex_count
                ),
            ));
        }
        let mut stepped: Option<Vec<f64>> = None;
        for step in &self.pre_steps {
            stepped = Some(step.apply(stepped.as_deref().unwrap_or(positions)));
        }
        let source = stepped.as_deref().unwrap_or(positions);
        let [positions, tangents1, tangents2, normals] = self.stencils.apply(source);
        let frame = LimitFrame {
            positions,
            tangents1,
            tangents2,
            normals,
        };
        Ok(frame)
    }
}

/// Push every vertex of `mesh` to its limit position and attach limit normals.
pub fn limit_points(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<PolyMesh> {
    let topology = Topology::new(mesh)?;
    let frame = LimitPlan::new(&topology, scheme, options)?.apply(&mesh.positions)?;
    let mut out = mesh_of(&topology, frame.positions);
    out.normals = Some(frame.normals);
    Ok(out)
}

fn too_many_steps(scheme: &dyn Scheme) -> Error {
    Error::Unsupported(format!(
        "scheme {}: extraordinary vertices still share neighbourhoods after \
         {MAX_PRE_STEPS} steps; limit masks cannot be applied",
        scheme.name()
    ))
}

/// Rings around a tuned EV that must be clear of sharp features for its limit stencils
/// (and those of the vertices its rules reach) to hold: the tuned rules reach two
/// rings, and a sharp vertex's own stencil its 1-ring, with one ring to spare.
const TUNED_CLEARANCE: u8 = 5;

/// A tuned EV near a sharp feature gets the scheme's rules only once the sharpness
/// around it has run out, or once refinement has moved it away from an infinitely
/// sharp one: its limit would be neither the tuned nor the standard stencil's. Refuse
/// rather than approximate. (An EV that is itself on an infinitely sharp crease or
/// corner keeps Catmull-Clark's rules for good and is served.)
fn refuse_tuned_near_sharp(
    level: &Topology,
    state: &LevelSharpness,
    sharp: &[bool],
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<()> {
    if !sharp.contains(&true) {
        return Ok(());
    }
    for (hood, _) in tuned_evs(level, scheme, options)? {
        let ev = hood.points[0];
        let semi = crate::refine::internal::is_semi_sharp;
        let decided = !semi(state.vertices[ev as usize])
            && level
                .ring(ev as usize)
                .edges
                .iter()
                .all(|&e| !semi(state.edges[e as usize]));
        if sharp[ev as usize] && decided {
            // On a crease or at a corner for good: its rules are Catmull-Clark's forever.
            continue;
        }
        let mut seen = std::collections::HashSet::from([ev]);
        let mut frontier = vec![ev];
        for _ in 0..TUNED_CLEARANCE {
            let mut next = Vec::new();
            for &w in &frontier {
                if sharp[w as usize] {
                    return Err(Error::Unsupported(format!(
                        "scheme {}: limit positions within {TUNED_CLEARANCE} rings of both \
                         a tuned extraordinary vertex and a sharp feature are not supported \
                         yet (refine a few more levels first, or use catmull-clark)",
                        scheme.name()
                    )));
                }
                for &f in level.ring(w as usize).faces {
                    next.extend(level.face(f as usize).iter().filter(|&&x| seen.insert(x)));
                }
            }
            frontier = next;
        }
    }
    Ok(())
}

/// Limit masks apply directly only to all-quad levels whose tuned EVs are isolated.
fn needs_step(level: &Topology, scheme: &dyn Scheme, options: &RefineOptions) -> Result<bool> {
    Ok(!level.is_all_quads() || has_conflicts(level, scheme, options)?)
}

/// Position and tangent stencils of the listed vertices of an all-quad neighbourhood.
fn limit_tables(
    topology: &Topology,
    vertices: &[usize],
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<FrameStencils> {
    let all_quads = topology.is_all_quads();
    const BLOCK: usize = 16384;
    let blocks: Vec<&[usize]> = vertices.chunks(BLOCK).collect();
    let parts = blocks
        .into_par_iter()
        .map(|block| {
            let mut cache = ConfigCache::with_quads(topology, options.boundary, all_quads);
            let mut table = FrameStencils::new();
            let mut neighbours = Vec::with_capacity(32);
            for &v in block {
                let set = *cache.get(v, |config| {
                    let masks = scheme.limit_masks(config)?;
                    check_limit_masks(&masks, config, &scheme.name())?;
                    Ok(table.add_set(weight_set(&masks)))
                })?;
                ring_points(topology, v, &mut neighbours);
                table.push_row(&neighbours, set);
            }
            Ok(table)
        })
        .collect::<Result<Vec<_>>>()?;
    let mut table = FrameStencils::concatenate(parts);
    let tuned = tuned_evs(topology, scheme, options)?;
    apply_neighbourhood_limits(&mut table, &tuned, vertices)?;
    apply_tuned_surroundings(&mut table, topology, &tuned, vertices, scheme, options)?;
    Ok(table)
}

/// Masks flattened in the order of [`ring_points`].
fn weight_set(masks: &LimitMasks) -> WeightSet {
    [
        masks.position.flat(),
        masks.tangents[0].flat(),
        masks.tangents[1].flat(),
    ]
}

/// Replace the rows of tuned EVs whose rules bring their own limit stencils.
fn apply_neighbourhood_limits(
    table: &mut FrameStencils,
    tuned: &[TunedEv],
    vertices: &[usize],
) -> Result<()> {
    if tuned.iter().all(|(_, rules)| rules.limit.is_none()) {
        return Ok(());
    }
    let row_of: HashMap<usize, usize> = vertices.iter().enumerate().map(|(r, &v)| (v, r)).collect();
    let mut replacements = Vec::new();
    for (hood, rules) in tuned {
        if let (Some(limit), Some(&row)) = (&rules.limit, row_of.get(&(hood.points[0] as usize))) {
            let set = [
                limit.position.clone(),
                limit.tangents[0].clone(),
                limit.tangents[1].clone(),
            ];
            replacements.push((row, hood.points.clone(), set));
        }
    }
    table.replace_rows(replacements);
    Ok(())
}

/// Rings around a tuned EV whose vertices get one local step before their masks.
const TUNED_SURROUNDING: u8 = 2;
/// Rings of the local mesh that step is taken on (its border's rules are wrong, and two
/// rings keep them away from the new points the masks read).
const LOCAL_RINGS: u8 = TUNED_SURROUNDING + 2;

/// The vertices around a tuned EV: their standard masks assume standard rules in their
/// neighbourhood forever, but the EV's tuned rules (spoke edges, and for 2-ring rules
/// the 1-ring's vertices and outer edges) change the next level's points there. One
/// step later the vertices' descendants are clear of the tuned rules, so each gets the
/// standard mask of its vertex point one level down, composed with that step (taken
/// on a local mesh of the faces within [`LOCAL_RINGS`] rings of the EV).
fn apply_tuned_surroundings(
    table: &mut FrameStencils,
    topology: &Topology,
    tuned: &[TunedEv],
    vertices: &[usize],
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<()> {
    if tuned.is_empty() {
        return Ok(());
    }
    let row_of: HashMap<usize, usize> = vertices.iter().enumerate().map(|(r, &v)| (v, r)).collect();
    let mut replacements = Vec::new();
    let mut neighbours = Vec::with_capacity(32);
    for (hood, _) in tuned {
        let ev = hood.points[0] as usize;
        let region = Region::around(topology, ev, 0, LOCAL_RINGS).ok_or_else(|| {
            Error::Internal(format!("tuned EV {ev}: its surroundings are not all quads"))
        })?;
        let (mesh, canonical) = region.local_mesh();
        let local = Topology::new(&mesh)?;
        let step = level_stencils(&local, scheme, options)?;
        let child = child_topology(&local)?;
        let layout = ChildLayout::of(&local);
        let mut cache = ConfigCache::with_quads(&child, options.boundary, true);
        for i in 1..region.within(TUNED_SURROUNDING) {
            let Some(&row) = row_of.get(&(region.vertices[i] as usize)) else {
                continue;
            };
            let w = layout.vertex_point(i) as usize;
            let masks = cache
                .get(w, |config| {
                    let masks = scheme.limit_masks(config)?;
                    check_limit_masks(&masks, config, &scheme.name())?;
                    Ok(weight_set(&masks))
                })?
                .clone();
            ring_points(&child, w, &mut neighbours);
            let mut acc: HashMap<u32, [f64; 3]> = HashMap::new();
            for (k, &p) in neighbours.iter().enumerate() {
                for (j, x) in step.child_row(p as usize) {
                    let source = region.vertices[canonical[j as usize] as usize];
                    let slot = acc.entry(source).or_insert([0.0; 3]);
                    (0..3).for_each(|m| slot[m] += masks[m][k] * x);
                }
            }
            let mut entries: Vec<(u32, [f64; 3])> = acc.into_iter().collect();
            entries.sort_unstable_by_key(|e| e.0);
            let points = entries.iter().map(|e| e.0).collect();
            let set = std::array::from_fn(|m| entries.iter().map(|e| e.1[m]).collect());
            replacements.push((row, points, set));
        }
    }
    table.replace_rows(replacements);
    Ok(())
}

/// A tuned EV's neighbourhood and rules.
type TunedEv = (
    crate::refine::Neighbourhood,
    std::sync::Arc<crate::scheme::NeighbourhoodRules>,
);

/// The vertex, the far ends of its edges, then the far corners of its faces.
fn ring_points(topology: &Topology, v: usize, out: &mut Vec<u32>) {
    out.clear();
    let ring = topology.ring(v);
    out.push(v as u32);
    out.extend(
        ring.edges
            .iter()
            .map(|&e| topology.other_end(e as usize, v as u32)),
    );
    out.extend(ring.faces.iter().zip(ring.corners).map(|(&f, &c)| {
        let face = topology.face(f as usize);
        face[(c as usize + 2) % face.len()]
    }));
}

fn check_limit_masks(masks: &LimitMasks, config: &VertexConfig, scheme: &str) -> Result<()> {
    let all = [&masks.position, &masks.tangents[0], &masks.tangents[1]];
    for (k, m) in all.iter().enumerate() {
        let expected = if k == 0 { 1.0 } else { 0.0 };
        if m.edges.len() != config.edges
            || m.faces.len() != config.faces
            || (m.sum() - expected).abs() > 1e-9
        {
            return Err(Error::Internal(format!(
                "scheme {scheme} returned a malformed limit mask for {config:?}"
            )));
        }
    }
    Ok(())
}
