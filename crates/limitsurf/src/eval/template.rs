//! The self-similar structure around one irregular vertex, precomputed once per
//! configuration: Stam's construction, derived from the scheme's own refinement code so
//! that it holds for any scheme (tuned 1-ring or 2-ring rules, custom stencil files),
//! interior and boundary vertices and corners alike.
//!
//! The region is the faces within [`RINGS`] rings of the vertex, numbered canonically
//! ([`Region`]). One refinement step of the region's own mesh maps it onto the region
//! around the vertex's child point; when the two numberings agree (checked here) the
//! configuration is self-similar and one matrix `A` takes the region's points from any
//! level to the next. The vertices within two rings are closed under `A` (their new
//! points depend on them alone — checked), so a point at depth k needs k steps of that
//! small block (Stam's 6n + 1 net for an interior vertex), and two last steps that widen
//! it to the 4 × 4 net of the regular quad the point lands in. Quads at ring 3 and
//! beyond of a level are regular B-spline patches because every rule a scheme may tune
//! sits within two rings of the vertex.

use super::net::{control_net, Net};
use super::param::QuadMap;
use super::tagged_region::{tag_key, tagged_local_mesh};
use crate::limit::LimitPlan;
use crate::mesh::{Region, Topology};
use crate::refine::internal::{level_stencils, LevelSharpness, Rule};
use crate::refine::{child_topology, ChildLayout, RefineOptions, RefinementPlan};
use crate::scheme::Scheme;
use crate::{Error, Result};
use std::collections::HashMap;

/// Rings of faces in a template's region: enough that the 4 × 4 nets of the quads a point
/// can land in (rings 3 and 4 one level down) lie inside, with one ring to spare for the
/// region's artificial border, whose rules are wrong and must not reach them.
pub(crate) const RINGS: u8 = 5;

/// A sparse row: (canonical vertex, weight).
pub(crate) type Row = Vec<(u32, f64)>;

/// One step of the descent from a region quad at ring ≤ 2 into one of its children.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Step {
    /// The child is again a quad within two rings (of the next level's region).
    Next { face: u32, map: QuadMap },
    /// The child is a regular quad: exit `exit` of the template.
    Exit { exit: u32, map: QuadMap },
}

/// A regular quad one level below a region quad, as nets over the coarser levels.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Exit {
    /// Its 16 net points over the parent level's vertices within 3 rings.
    pub from3: [Row; 16],
}

/// Everything the evaluator needs about one configuration.
#[derive(Debug, Clone)]
pub(crate) struct Template {
    /// Vertices within 1, 2 and 3 rings (prefixes of the canonical numbering).
    pub n1: usize,
    pub n2: usize,
    pub n3: usize,
    /// The step matrix's rows of the vertices within three rings (columns < n2): the
    /// first n2 rows are the step on the 2-ring net, the rest widen it to 3 rings.
    pub a32: Vec<Row>,
    /// Limit position and the two tangent stencils of the centre, over columns < n2.
    pub limit: [Row; 3],
    /// For each region face within two rings (a prefix of the faces), its four children.
    pub steps: Vec<[Step; 4]>,
    /// Ring of each region face within two rings.
    pub face_ring: Vec<u8>,
    /// Corners (canonical vertices, from the face's first corner) of those faces.
    pub corners: Vec<[u32; 4]>,
    /// True when the centre is an interior vertex without sharp features (the only
    /// kind with a characteristic map).
    pub interior: bool,
    /// True when the centre is a crease or corner with sides of its own (an infinitely
    /// sharp crease through it, or a sharp vertex): the surface has a tangent plane per
    /// side there, so a sample at the centre takes its normal from its face's edges.
    pub per_face_normals: bool,
    /// The regular quads reachable in one step.
    pub exits: Vec<Exit>,
}

impl Template {
    /// True when the child of region face `phi` at its first corner (the centre's
    /// side for a ring-1 face) is `phi` itself, with its own corner order: a point
    /// near the centre then stays in `phi` level after level.
    pub fn stays_at_centre(&self, phi: usize) -> bool {
        self.steps[phi][0]
            == Step::Next {
                face: phi as u32,
                map: QuadMap::aligned(0),
            }
    }

    /// The template of `region` (numbered around its centre), or `None` when one step
    /// does not reproduce the region (the configuration is not yet self-similar: another
    /// irregular vertex or a boundary corner is too close).
    /// With `sharp`, the region lies on level `sharp.0` whose sharpness (all infinite or
    /// zero) is `sharp.1`, and the step applies the sharp rules.
    pub fn build(
        region: &Region,
        scheme: &dyn Scheme,
        options: &RefineOptions,
        sharp: Option<(&Topology, &LevelSharpness)>,
    ) -> Result<Option<Template>> {
        let (mesh, canonical) = match sharp {
            Some((t, state)) => tagged_local_mesh(region, t, state),
            None => region.local_mesh(),
        };
        let local = Topology::new(&mesh)?;
        let (step, child, child_state) = match sharp {
            None => (
                level_stencils(&local, scheme, options)?,
                child_topology(&local)?,
                None,
            ),
            Some(_) => {
                let plan = RefinementPlan::new(&local, scheme, 1, options)?;
                let state = plan
                    .sharpness(1)
                    .cloned()
                    .unwrap_or_else(|| LevelSharpness::base(plan.topology(1), options.boundary));
                (
                    plan.level_step(0).clone(),
                    plan.topology(1).clone(),
                    Some(state),
                )
            }
        };
        let layout = ChildLayout::of(&local);
        let centre = layout.vertex_point(0) as usize;
        // Child face 4φ + c is the quad at corner c of region face φ (all quads).
        let start = child
            .ring(centre)
            .faces
            .iter()
            .position(|&f| f == 0)
            .ok_or_else(|| internal("the centre's first child face is not at the centre"))?;
        let Some(next) = Region::around(&child, centre, start, RINGS) else {
            return Ok(None);
        };
        if next.key() != region.key() {
            return Ok(None);
        }
        if let (Some((t, state)), Some(child_state)) = (sharp, &child_state) {
            if tag_key(&next, &child, child_state) != tag_key(region, t, state) {
                return Ok(None);
            }
        }
        let (n2, n3) = (region.within(2), region.within(3));
        let rows: Vec<Row> = next
            .vertices
            .iter()
            .map(|&w| to_canonical(step.child_row(w as usize), &canonical))
            .collect();
        check_reach(&rows, region, scheme)?;
        let a32: Vec<Row> = rows[..n3].to_vec();
        let limit = centre_limit(&local, &canonical, region, &a32[..n2], scheme, options)?;
        let centre_state = LevelSharpness::base(&local, options.boundary);
        let sharp_centre = centre_state.is_sharp_at(&local, 0, options.boundary);
        let index_of_face = next.face_index_of();
        let index_of_vertex = next.index_of();
        let mut steps = Vec::new();
        let mut exits = Vec::new();
        let inner = region.face_ring.iter().take_while(|&&r| r <= 2).count();
        if region.face_ring[inner..].iter().any(|&r| r <= 2) {
            return Err(internal("region faces are not sorted by ring"));
        }
        for phi in 0..inner {
            let mut four = [Step::Next {
                face: 0,
                map: QuadMap::new(0, 0),
            }; 4];
            for (c, slot) in four.iter_mut().enumerate() {
                let child_face = 4 * phi + c;
                let psi = *index_of_face
                    .get(&(child_face as u32))
                    .ok_or_else(|| internal("a child quad left the region"))?;
                let rot = next.face_rot[psi as usize];
                let map = QuadMap::new(c as u8, rot);
                *slot = if next.face_ring[psi as usize] <= 2 {
                    Step::Next { face: psi, map }
                } else {
                    let net = control_net(
                        &child,
                        child_face,
                        rot as usize,
                        options.boundary,
                        child_state.as_ref(),
                    )
                    .ok_or_else(|| internal("a quad beyond two rings is not regular"))?;
                    exits.push(exit_of(&net, &index_of_vertex, &rows, n3)?);
                    Step::Exit {
                        exit: (exits.len() - 1) as u32,
                        map,
                    }
                };
            }
            steps.push(four);
        }
        Ok(Some(Template {
            n1: region.within(1),
            n2,
            n3,
            a32,
            limit,
            steps,
            face_ring: region.face_ring[..inner].to_vec(),
            corners: region.face_verts[..inner].to_vec(),
            interior: !local.is_boundary_vertex(0) && !sharp_centre,
            per_face_normals: sharp_centre
                && matches!(centre_state.rules[0], Rule::Crease | Rule::Corner),
            exits,
        }))
    }
}

fn internal(what: &str) -> Error {
    Error::Internal(format!("evaluation template: {what}"))
}

/// New points within 2 and 3 rings must come from old ones within 2; within 5 from
/// within 3; and nothing may read the region's last ring (whose rules are the artificial
/// border's).
fn check_reach(rows: &[Row], region: &Region, scheme: &dyn Scheme) -> Result<()> {
    for (i, row) in rows.iter().enumerate() {
        let need = match region.rho[i] {
            0..=3 => 2,
            4..=5 => 3,
            _ => RINGS - 1,
        };
        if let Some(&(j, _)) = row.iter().find(|&&(j, _)| region.rho[j as usize] > need) {
            return Err(Error::Unsupported(format!(
                "scheme {}: a new point {} rings from an irregular vertex reads an old point \
                 {} rings away (vertex {j} of its region); exact evaluation supports rules \
                 that reach at most two rings",
                scheme.name(),
                region.rho[i],
                region.rho[j as usize]
            )));
        }
    }
    Ok(())
}

/// The centre's limit stencils, checked to be invariant under the step (a left
/// eigenvector of eigenvalue 1, as a limit stencil must be).
fn centre_limit(
    local: &Topology,
    canonical: &[u32],
    region: &Region,
    a22: &[Row],
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<[Row; 3]> {
    let plan = LimitPlan::new(local, scheme, options)?;
    let (points, weights) = plan
        .frame_row(0)
        .ok_or_else(|| internal("the centre's limit stencil needs refinement first"))?;
    let n2 = a22.len();
    let rows: [Row; 3] = std::array::from_fn(|k| {
        points
            .iter()
            .zip(&weights[k])
            .filter(|&(_, &w)| w != 0.0)
            .map(|(&p, &w)| (canonical[p as usize], w))
            .collect()
    });
    if rows.iter().flatten().any(|&(p, _)| p as usize >= n2) {
        return Err(internal(
            "the centre's limit stencil reaches past two rings",
        ));
    }
    let mut image = vec![0.0; n2];
    for &(i, w) in &rows[0] {
        for &(j, x) in &a22[i as usize] {
            image[j as usize] += w * x;
        }
    }
    let mut dense = vec![0.0; n2];
    rows[0].iter().for_each(|&(i, w)| dense[i as usize] = w);
    let err = image
        .iter()
        .zip(&dense)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    if err > 1e-9 {
        return Err(Error::Internal(format!(
            "scheme {}: the limit stencil of an irregular vertex ({} faces, region of {} \
             vertices) is not invariant under the scheme's own step (off by {err:.1e})",
            scheme.name(),
            local.ring(0).face_count(),
            region.vertices.len()
        )));
    }
    Ok(rows)
}

/// The net of an exit quad composed down to the coarser levels.
fn exit_of(net: &Net, index_of: &HashMap<u32, u32>, rows: &[Row], n3: usize) -> Result<Exit> {
    let mut from3: [Row; 16] = Default::default();
    for (k, cell) in net.iter().flatten().enumerate() {
        let mut acc: HashMap<u32, f64> = HashMap::new();
        for (p, w) in cell.entries() {
            let i = *index_of
                .get(&p)
                .ok_or_else(|| internal("an exit net point is outside the region"))?;
            for &(j, x) in &rows[i as usize] {
                *acc.entry(j).or_insert(0.0) += w * x;
            }
        }
        from3[k] = sorted(acc);
        if from3[k].iter().any(|&(j, _)| j as usize >= n3) {
            return Err(internal("an exit net reaches past three rings"));
        }
    }
    Ok(Exit { from3 })
}

/// A local-mesh row over canonical vertices (copies of a border vertex merged).
fn to_canonical(row: Row, canonical: &[u32]) -> Row {
    let mut acc: HashMap<u32, f64> = HashMap::new();
    for (j, x) in row {
        *acc.entry(canonical[j as usize]).or_insert(0.0) += x;
    }
    sorted(acc)
}

fn sorted(acc: HashMap<u32, f64>) -> Row {
    let mut row: Row = acc.into_iter().filter(|&(_, x)| x != 0.0).collect();
    row.sort_unstable_by_key(|e| e.0);
    row
}
