//! A refinement plan: the topology and stencils of every level, computed once, then
//! applied to any number of position sets (animation).

use super::config::ConfigCache;
use super::layout::ChildLayout;
use super::level::child_topology;
use super::override_rules::{neighbourhood_overrides, neighbourhood_overrides_where};
use super::sharpness::LevelSharpness;
use super::stencil::{Source, StencilTable};
use super::RefineOptions;
use crate::mesh::{PolyMesh, Topology, TriangleSubdivision};
use crate::scheme::{Scheme, VertexConfig, VertexMask};
use crate::{Error, Result};

/// The stencils that take one level to the next. Face points read the old points;
/// edge and vertex points read the old points followed by the new face points.
#[derive(Debug, Clone)]
pub(crate) struct LevelStencils {
    pub(crate) layout: ChildLayout,
    pub(crate) face_points: StencilTable,
    pub(crate) edge_points: StencilTable,
    pub(crate) vertex_points: StencilTable,
}

impl LevelStencils {
    /// The stencil of child vertex `w` over the parent's vertices, face points
    /// expanded, sorted by parent vertex.
    pub(crate) fn child_row(&self, w: usize) -> Vec<(u32, f64)> {
        let layout = &self.layout;
        let nv = layout.vertices;
        let mut acc: Vec<(u32, f64)> = Vec::new();
        let face_point = |acc: &mut Vec<(u32, f64)>, f: usize, scale: f64| {
            let (idx, wts) = self.face_points.row(f);
            acc.extend(idx.iter().zip(wts).map(|(&i, &x)| (i, scale * x)));
        };
        if w < layout.faces {
            face_point(&mut acc, w, 1.0);
        } else {
            let (table, r) = if w < layout.faces + layout.edges {
                (&self.edge_points, w - layout.faces)
            } else {
                (&self.vertex_points, w - layout.faces - layout.edges)
            };
            let (idx, wts) = table.row(r);
            for (&i, &x) in idx.iter().zip(wts) {
                if (i as usize) < nv {
                    acc.push((i, x));
                } else {
                    face_point(&mut acc, i as usize - nv, x);
                }
            }
        }
        acc.sort_unstable_by_key(|e| e.0);
        let mut row: Vec<(u32, f64)> = Vec::with_capacity(acc.len());
        for (i, x) in acc {
            match row.last_mut() {
                Some(last) if last.0 == i => last.1 += x,
                _ => row.push((i, x)),
            }
        }
        row.retain(|e| e.1 != 0.0);
        row
    }

    /// Positions of the child level from the parent's.
    pub(crate) fn apply(&self, parent: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; 3 * self.layout.total()];
        self.apply_into(parent, &mut out);
        out
    }

    /// As [`LevelStencils::apply`], into `out` (3 values per child vertex). The face
    /// points are written first, into the head of `out`, and the edge and vertex points
    /// read them from there: no copy of the parent is made.
    pub(crate) fn apply_into(&self, parent: &[f64], out: &mut [f64]) {
        let l = &self.layout;
        let (face_out, rest) = out.split_at_mut(3 * l.faces);
        self.face_points.apply(parent, face_out);
        let (edge_out, vertex_out) = rest.split_at_mut(3 * l.edges);
        let source = Source::Split {
            first: parent,
            second: face_out,
        };
        self.edge_points.apply_from(&source, edge_out);
        self.vertex_points.apply_from(&source, vertex_out);
    }
}

/// Uniform refinement of one topology with one scheme, to a fixed number of levels.
///
/// Building the plan does all topological work and asks the scheme for every mask;
/// [`RefinementPlan::refine_positions`] then only evaluates stencils (in parallel for
/// large levels), so re-applying the plan to new positions is cheap.
#[derive(Debug, Clone)]
pub struct RefinementPlan {
    topologies: Vec<Topology>,
    stencils: Vec<LevelStencils>,
    scheme_name: String,
    /// Per level, the sharpness state, when the base has sharp features, holes or
    /// options that need them (`None`: the plain rules apply everywhere).
    sharpness: Option<Vec<LevelSharpness>>,
}

impl RefinementPlan {
    /// Plan `levels` uniform steps of `scheme` on `topology`.
    pub fn new(
        topology: &Topology,
        scheme: &dyn Scheme,
        levels: usize,
        options: &RefineOptions,
    ) -> Result<Self> {
        if levels > RefineOptions::MAX_LEVELS {
            return Err(Error::Unsupported(format!(
                "{levels} levels; at most {} uniform levels are supported (each multiplies \
                 the face count by about 4)",
                RefineOptions::MAX_LEVELS
            )));
        }
        check_output_size(topology, levels, options.max_faces)?;
        if levels > 0 {
            check_valences(topology, scheme)?;
        }
        let base = LevelSharpness::base(topology, options.boundary);
        let plain = base.is_plain(topology)
            && (options.triangles == TriangleSubdivision::CatmullClark || topology.is_all_quads());
        Self::from_state(topology, (!plain).then_some(base), scheme, levels, options)
    }

    /// Plan `levels` steps from a level whose sharpness state is `state` (`None`: the
    /// plain rules), as [`RefinementPlan::new`] would continue from it.
    pub(crate) fn from_state(
        topology: &Topology,
        state: Option<LevelSharpness>,
        scheme: &dyn Scheme,
        levels: usize,
        options: &RefineOptions,
    ) -> Result<Self> {
        check_output_size(topology, levels, options.max_faces)?;
        let mut topologies = vec![topology.clone()];
        let mut stencils = Vec::with_capacity(levels);
        let mut sharpness = state.map(|s| vec![s]);
        for _ in 0..levels {
            let parent = topologies.last().expect("level 0 exists");
            let level = match sharpness.as_mut() {
                None => level_stencils(parent, scheme, options)?,
                Some(states) => {
                    let state = states.last().expect("the base state exists");
                    let child = state.child(parent, options.crease_method);
                    let level = sharp_level_stencils(parent, scheme, options, state, &child)?;
                    states.push(child);
                    level
                }
            };
            let child = child_topology(parent)?;
            stencils.push(level);
            topologies.push(child);
        }
        Ok(RefinementPlan {
            topologies,
            stencils,
            scheme_name: scheme.name(),
            sharpness,
        })
    }

    /// True when the base mesh has sharp features or holes, or options that change the
    /// plain rules (boundary faces made holes under `none`, smooth triangles): the plan
    /// then tracks sharpness level by level ([`RefinementPlan::vertex_rule`]), and a
    /// level's limit stencils need [`crate::limit::LimitPlan::for_level`].
    pub fn is_tagged(&self) -> bool {
        self.sharpness.is_some()
    }

    /// The sharpness state of `level`, or `None` when the plan applies the plain rules.
    pub(crate) fn sharpness(&self, level: usize) -> Option<&LevelSharpness> {
        self.sharpness.as_ref()?.get(level)
    }

    /// The rule of vertex `v` of `level` and whether semi-sharp sharpness (finite, not
    /// yet run out) is left at it or its edges; `None` when the plan applies the plain
    /// rules (every vertex smooth, or a crease along the boundary) or `v` is out of range.
    pub fn vertex_rule(&self, level: usize, v: usize) -> Option<(super::SharpRule, bool)> {
        let state = self.sharpness(level)?;
        let t = self.topologies.get(level)?;
        let rule = *state.rules.get(v)?;
        let semi = super::creasing::is_semi_sharp(state.vertices[v])
            || t.ring(v)
                .edges
                .iter()
                .any(|&e| super::creasing::is_semi_sharp(state.edges[e as usize]));
        Some((rule, semi))
    }

    /// The stencils of step `step` (0-based).
    pub(crate) fn level_step(&self, step: usize) -> &LevelStencils {
        &self.stencils[step]
    }

    /// The faces of `level` that are holes (produce no surface), or `None` when none is.
    pub fn holes(&self, level: usize) -> Option<&[bool]> {
        let state = self.sharpness.as_ref()?.get(level)?;
        state
            .holes
            .contains(&true)
            .then_some(state.holes.as_slice())
    }

    /// Number of refinement steps.
    pub fn levels(&self) -> usize {
        self.stencils.len()
    }

    /// The topology of `level` (0 is the base mesh).
    pub fn topology(&self, level: usize) -> &Topology {
        &self.topologies[level]
    }

    /// The linear operator of step `step` (0-based), as three stencil tables: the face
    /// points over the parent's points, then the edge points and the vertex points over
    /// the parent's points followed by the new face points. Child vertex order is face
    /// points, edge points, vertex points ([`super::ChildLayout`]).
    pub fn step_stencils(&self, step: usize) -> [&StencilTable; 3] {
        let s = &self.stencils[step];
        [&s.face_points, &s.edge_points, &s.vertex_points]
    }

    /// The stencil of child vertex `w` of step `step` over the parent's vertices (face
    /// points expanded), sorted by parent vertex.
    pub(crate) fn child_row(&self, step: usize, w: usize) -> Vec<(u32, f64)> {
        self.stencils[step].child_row(w)
    }

    /// The name of the scheme the plan was built with.
    pub fn scheme_name(&self) -> &str {
        &self.scheme_name
    }

    /// Positions of every level, from the base positions (xyz per base vertex).
    pub fn refine_all(&self, base: &[f64]) -> Result<Vec<Vec<f64>>> {
        self.check_base(base)?;
        let mut out = vec![base.to_vec()];
        for level in &self.stencils {
            let next = level.apply(out.last().expect("base level"));
            out.push(next);
        }
        Ok(out)
    }

    /// Positions of the last level, from the base positions.
    pub fn refine_positions(&self, base: &[f64]) -> Result<Vec<f64>> {
        let mut buffers = RefineBuffers::default();
        self.refine_into(base, &mut buffers)?;
        Ok(buffers.take_last())
    }

    /// As [`RefinementPlan::refine_positions`], reusing `buffers` from a previous call:
    /// the way to re-apply a plan every frame without allocating. Returns the positions
    /// of the last level (3 values per vertex).
    pub fn refine_into<'a>(
        &self,
        base: &[f64],
        buffers: &'a mut RefineBuffers,
    ) -> Result<&'a [f64]> {
        self.check_base(base)?;
        buffers.levels.resize_with(self.levels().max(1), Vec::new);
        if self.levels() == 0 {
            buffers.levels[0].clear();
            buffers.levels[0].extend_from_slice(base);
            return Ok(&buffers.levels[0]);
        }
        for (k, level) in self.stencils.iter().enumerate() {
            let (done, todo) = buffers.levels.split_at_mut(k);
            let parent: &[f64] = if k == 0 { base } else { &done[k - 1] };
            let out = &mut todo[0];
            out.resize(3 * level.layout.total(), 0.0);
            level.apply_into(parent, out);
        }
        Ok(&buffers.levels[self.levels() - 1])
    }

    /// The refined mesh of the last level, from the base positions. Faces that are
    /// holes are left out; every vertex is kept (OpenSubdiv's numbering).
    pub fn refine(&self, base: &[f64]) -> Result<PolyMesh> {
        let positions = self.refine_positions(base)?;
        let mut mesh = mesh_of(self.topology(self.levels()), positions);
        if let Some(holes) = self.holes(self.levels()) {
            mesh = without_faces(&mesh, holes);
        }
        Ok(mesh)
    }

    fn check_base(&self, base: &[f64]) -> Result<()> {
        let expected = 3 * self.topologies[0].vertex_count();
        if base.len() != expected {
            return Err(Error::invalid(
                "positions",
                format!(
                    "{} values given, the plan's base mesh needs {expected}",
                    base.len()
                ),
            ));
        }
        if let Some(i) = base.iter().position(|x| !x.is_finite()) {
            return Err(Error::invalid(
                format!("vertex {}", i / 3),
                "coordinate is not finite",
            ));
        }
        Ok(())
    }
}

/// Reusable position buffers for [`RefinementPlan::refine_into`], one per level.
#[derive(Debug, Clone, Default)]
pub struct RefineBuffers {
    levels: Vec<Vec<f64>>,
}

impl RefineBuffers {
    fn take_last(mut self) -> Vec<f64> {
        self.levels.pop().unwrap_or_default()
    }
}

/// A `PolyMesh` from a topology and positions.
pub(crate) fn mesh_of(topology: &Topology, positions: Vec<f64>) -> PolyMesh {
    let offsets = topology.face_offsets();
    PolyMesh {
        positions,
        face_sizes: offsets.windows(2).map(|w| w[1] - w[0]).collect(),
        face_vertices: topology.face_vertices().to_vec(),
        normals: None,
        tags: Default::default(),
        uvs: None,
    }
}

/// `mesh` without the faces flagged in `drop`.
fn without_faces(mesh: &PolyMesh, drop: &[bool]) -> PolyMesh {
    let mut out = PolyMesh {
        positions: mesh.positions.clone(),
        normals: mesh.normals.clone(),
        ..PolyMesh::default()
    };
    for (face, &gone) in mesh.faces().zip(drop) {
        if !gone {
            out.face_sizes.push(face.len() as u32);
            out.face_vertices.extend_from_slice(face);
        }
    }
    out
}

/// The stencils of one step of a level with sharp features (`refine/sharp_stencils.rs`);
/// a tuned scheme's overrides apply only at EVs whose neighbourhood is entirely smooth.
fn sharp_level_stencils(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
    state: &LevelSharpness,
    child: &LevelSharpness,
) -> Result<LevelStencils> {
    let layout = ChildLayout::of(parent);
    let face_points = face_stencils(parent, scheme)?;
    let edge_points = super::sharp_stencils::edge_stencils(parent, scheme, options, state, child)?;
    let vertex_points =
        super::sharp_stencils::vertex_stencils(parent, scheme, options, state, child)?;
    // As in a plain plan wherever nothing but the boundary is sharp, so that a tag far
    // away changes no EV's rules.
    let overrides = neighbourhood_overrides_where(parent, scheme, options, &|v| {
        !state.is_sharp_at(parent, v, options.boundary)
    })?;
    Ok(with_overrides(
        layout,
        [face_points, edge_points, vertex_points],
        &overrides,
    ))
}

/// Ask the scheme for its rules at every EV valence the refinement will meet (the
/// interior valences of the base mesh and the sizes of its non-quad faces, whose face
/// points become EVs), so that a scheme that cannot serve one fails before any work.
fn check_valences(topology: &Topology, scheme: &dyn Scheme) -> Result<()> {
    let mut valences: Vec<usize> = (0..topology.vertex_count())
        .filter(|&v| !topology.is_boundary_vertex(v))
        .map(|v| topology.valence(v))
        .chain((0..topology.face_count()).map(|f| topology.face(f).len()))
        .filter(|&n| n >= 3 && n != 4)
        .collect();
    valences.sort_unstable();
    valences.dedup();
    for n in valences {
        scheme.neighbourhood_rules(n)?;
    }
    Ok(())
}

/// Refuse a plan whose last level would exceed `max_faces` faces: after the first step
/// every face is a quad, so level n has (base corners) × 4ⁿ⁻¹ faces.
fn check_output_size(topology: &Topology, levels: usize, max_faces: u64) -> Result<()> {
    if levels == 0 {
        return Ok(());
    }
    let faces = (topology.corner_count() as f64) * 4f64.powi(levels as i32 - 1);
    if faces > max_faces as f64 {
        return Err(Error::Unsupported(format!(
            "{levels} levels of a mesh with {} faces would make {faces:.3e} faces; the \
             limit is {max_faces} (RefineOptions::max_faces): use fewer levels",
            topology.face_count()
        )));
    }
    let corners = faces * 4.0;
    if corners >= (u32::MAX / 4) as f64 {
        return Err(Error::Unsupported(format!(
            "{levels} levels would make {corners:.3e} face corners; limitsurf indexes \
             with 32 bits: use fewer levels"
        )));
    }
    Ok(())
}

/// All stencils of one step: standard masks, then the scheme's overrides near EVs.
pub(crate) fn level_stencils(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<LevelStencils> {
    let layout = ChildLayout::of(parent);
    let face_points = face_stencils(parent, scheme)?;
    let edge_points = edge_stencils(parent, scheme)?;
    let vertex_points = vertex_stencils(parent, scheme, options)?;
    let overrides = neighbourhood_overrides(parent, scheme, options)?;
    Ok(with_overrides(
        layout,
        [face_points, edge_points, vertex_points],
        &overrides,
    ))
}

fn face_stencils(parent: &Topology, scheme: &dyn Scheme) -> Result<StencilTable> {
    StencilTable::build_blocks(parent.face_count(), |range| {
        let mut sets: Vec<(usize, u32)> = Vec::new();
        let mut table = StencilTable::new();
        for f in range {
            let face = parent.face(f);
            let set = match sets.iter().find(|(k, _)| *k == face.len()) {
                Some(&(_, id)) => id,
                None => {
                    let id = table.add_set(&scheme.face_mask(face.len()));
                    sets.push((face.len(), id));
                    id
                }
            };
            table.push_row(set, face);
        }
        Ok(table)
    })
}

fn edge_stencils(parent: &Topology, scheme: &dyn Scheme) -> Result<StencilTable> {
    let nv = parent.vertex_count() as u32;
    let flat = |m: crate::scheme::EdgeMask| [m.ends[0], m.ends[1], m.faces[0], m.faces[1]];
    let (interior, boundary) = (flat(scheme.edge_mask(false)), flat(scheme.edge_mask(true)));
    StencilTable::build_blocks(parent.edge_count(), |range| {
        let mut table = StencilTable::new();
        let sets = [table.add_set(&interior), table.add_set(&boundary[..2])];
        for e in range {
            let [a, b] = parent.edge(e);
            let [f0, f1] = parent.edge_faces(e);
            if parent.is_boundary_edge(e) {
                table.push_row(sets[1], &[a, b]);
            } else {
                table.push_row(sets[0], &[a, b, nv + f0, nv + f1]);
            }
        }
        Ok(table)
    })
}

fn vertex_stencils(
    parent: &Topology,
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<StencilTable> {
    let all_quads = parent.is_all_quads();
    StencilTable::build_blocks(parent.vertex_count(), |range| {
        let mut sets: ConfigCache<u32> =
            ConfigCache::with_quads(parent, options.boundary, all_quads);
        let mut table = StencilTable::new();
        let mut points = Vec::with_capacity(32);
        for v in range {
            let set = *sets.get(v, |config| {
                Ok(table.add_set(&flat_vertex_mask(scheme, config)?))
            })?;
            vertex_neighbourhood(parent, v, &mut points);
            table.push_row(set, &points);
        }
        Ok(table)
    })
}

/// The stencil tables with the scheme's override rows put in.
fn with_overrides(
    layout: ChildLayout,
    tables: [StencilTable; 3],
    overrides: &super::override_rules::Overrides,
) -> LevelStencils {
    let [mut face_points, mut edge_points, mut vertex_points] = tables;
    face_points.replace_rows(&overrides.faces);
    edge_points.replace_rows(&overrides.edges);
    vertex_points.replace_rows(&overrides.vertices);
    LevelStencils {
        layout,
        face_points,
        edge_points,
        vertex_points,
    }
}

/// The points a vertex mask of `v` is laid over: `v`, its edge neighbours in ring
/// order, then its faces' new points (numbered after the parent's vertices).
pub(super) fn vertex_neighbourhood(parent: &Topology, v: usize, points: &mut Vec<u32>) {
    let nv = parent.vertex_count() as u32;
    let ring = parent.ring(v);
    points.clear();
    points.push(v as u32);
    points.extend(
        ring.edges
            .iter()
            .map(|&e| parent.other_end(e as usize, v as u32)),
    );
    points.extend(ring.faces.iter().map(|&f| nv + f));
}

/// The scheme's vertex mask as one weight list (vertex, edges, faces), checked.
pub(super) fn flat_vertex_mask(scheme: &dyn Scheme, config: &VertexConfig) -> Result<Vec<f64>> {
    let mask = checked_vertex_mask(scheme, config)?;
    let mut flat = vec![mask.vertex];
    flat.extend(&mask.edges);
    flat.extend(&mask.faces);
    Ok(flat)
}

/// The scheme's vertex mask, refused if its shape does not fit the configuration.
fn checked_vertex_mask(scheme: &dyn Scheme, config: &VertexConfig) -> Result<VertexMask> {
    let mask = scheme.vertex_mask(config)?;
    if mask.edges.len() != config.edges || mask.faces.len() != config.faces {
        return Err(Error::Internal(format!(
            "scheme {} returned a vertex mask of the wrong shape for {config:?}",
            scheme.name()
        )));
    }
    Ok(mask)
}
