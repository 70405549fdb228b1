//! Polygonizations of a subdivision surface: triangle meshes with per-vertex normals and
//! provenance, crack-free by construction (TR-689 §2 and Figure 1; DESIGN.md §5).
//!
//! Every method is built in parameter space ([`domain`]): it lists quad cells of the base
//! faces' domains, the builder ([`builder`]) turns them into triangles whose shared
//! points are shared vertices (across cells, base edges and n-gon seams alike) and
//! whose level transitions use a fixed template, and the method then places each vertex
//! in space. A closed manifold base mesh therefore gives a closed manifold triangle
//! mesh, every edge shared by exactly two triangles, with no T-junctions.
//!
//! Methods (the CLI's `--method` names):
//! * [`Method::Uniform`]: the level-n polyhedron of uniform refinement, each quad split
//!   along a diagonal; vertices where refinement puts them (TR-689's faceted artifact).
//! * [`Method::Limit`]: the same triangles, every vertex at its exact limit position.
//! * [`Method::Adaptive`]: the level-n grid, and around each extraordinary vertex further
//!   local steps in rings (the cell at the vertex split again and again) until the
//!   spoke pieces at the vertex are no longer than the regular edge length of level n
//!   (measured between exact limit points; about ⌈ln γ / ln λ⌉ steps, 21 at λ = 0.9),
//!   at most [`MAX_EXTRA_LEVELS`] more; vertices at the limit.
//! * [`Method::Exact`]: the level-n faces around each EV polygonized uniformly in the
//!   characteristic-map domain (rings at equal steps of at most γ = (1 − λ)/λ of the
//!   spoke, pieces no longer than the step along them; see `tessellate/exact.rs`). The
//!   EV region is the level-n faces at the EV, not TR-689's 2-ring. Every vertex evaluated
//!   exactly; elsewhere as `limit`. Where an EV has no characteristic map (its
//!   subdominant eigenvalue is not real and double) its faces stay level-n cells.
//! * [`Method::BezierSpokes`]: the EV sectors sampled only along their spokes, at the
//!   same radii as `exact`, each spoke point moved onto the spoke's quadratic Bézier
//!   curve (end points at the limit, middle control point on the intersection line of
//!   the end tangent planes, closest to the chord); between two spokes a strip, and one
//!   triangle to the level-n face's far corner (TR-689: "too coarse between spokes").
//! * [`Method::BezierTriangles`]: the polygonization of `exact`, every point inside a
//!   sector's cell moved onto one of TR-689's quadratic Bézier triangles. Their corners
//!   are the limit points of the EV and of two consecutive vertices of the cell's outer
//!   boundary (TR-689's "two adjacent vertices in the 2-ring ... so that the Bézier
//!   triangles cover the entirety of the quadrilaterals"): (EV, spoke end a, far corner)
//!   and (EV, far corner, spoke end b), split along the diagonal in the characteristic
//!   map. Edge control points as for `bezier-spokes`. Adjacent triangles share their
//!   edge curves (C0). The cell's outer boundary stays on the limit surface, since it is
//!   shared with the regular faces.
//!
//! Normals are the exact limit normals at each vertex's (face, u, v) for every method
//! (for `uniform` too: its vertices are not on the surface, but their parameters are).
//!
//! Tagged and non-manifold cages: holes (and boundary faces under `none`) produce no
//! triangles; a vertex on an infinitely sharp crease or at a sharp corner is written
//! once per base face with that side's exact normal (`sharp_normals.rs`; the copies
//! share their position bit for bit and [`TriMesh::same_point`] ties them together),
//! so creases stay sharp and the surface stays watertight; a non-manifold cage is
//! polygonized through its manifold copy ([`crate::mesh::unglue`]).

pub mod builder;
pub mod domain;
mod exact;
mod fast_hash;
mod mesh;
mod sharp_normals;
mod uvs;

pub use mesh::{EdgeCounts, Provenance, TriMesh};

use crate::eval::{Derivatives, EvalOptions, Evaluator};
use crate::mesh::{CreaseMethod, PolyMesh, Topology, TriangleSubdivision};
use crate::refine::internal::LevelSharpness;
use crate::refine::{RefineOptions, RefinementPlan};
use crate::scheme::{BoundaryInterpolation, Scheme};
use crate::{Error, Result};
use builder::{triangulate, Cell, ParamMesh};
use domain::{Domains, Fixed, FULL};
use rayon::prelude::*;
use sharp_normals::SharpFeatures;

/// Most local levels [`Method::Adaptive`] adds below level n.
pub const MAX_EXTRA_LEVELS: u32 = 40;

/// A polygonization method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    Uniform,
    Limit,
    Adaptive,
    BezierSpokes,
    Exact,
    BezierTriangles,
}

impl Method {
    /// All methods in TR-689's order (Figure 1 a–e).
    pub const ALL: [Method; 6] = [
        Method::Uniform,
        Method::Limit,
        Method::Adaptive,
        Method::BezierSpokes,
        Method::Exact,
        Method::BezierTriangles,
    ];

    /// The CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Method::Uniform => "uniform",
            Method::Limit => "limit",
            Method::Adaptive => "adaptive",
            Method::BezierSpokes => "bezier-spokes",
            Method::Exact => "exact",
            Method::BezierTriangles => "bezier-triangles",
        }
    }

    /// The method of a CLI name.
    pub fn parse(text: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == text)
    }
}

/// Options of [`tessellate`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct TessellateOptions {
    /// Uniform levels n. Default: 3.
    pub levels: u32,
    /// Boundary rule. Default: [`BoundaryInterpolation::EdgeOnly`].
    pub boundary: BoundaryInterpolation,
    /// How semi-sharp creases decay. Default: [`CreaseMethod::Uniform`].
    pub crease_method: CreaseMethod,
    /// Rule for triangles. Default: [`TriangleSubdivision::CatmullClark`].
    pub triangles: TriangleSubdivision,
    /// Rings per step of γ = (1 − λ)/λ of the spoke in the characteristic-map methods
    /// (`exact`, `bezier-spokes`, `bezier-triangles`), 1 to [`MAX_RING_DENSITY`].
    /// Default: 1 (TR-689's steps of γ); more follows surfaces that turn within one
    /// level, at more triangles.
    pub ring_density: u32,
    /// Face-varying rule for the cage's texture coordinates. Default:
    /// [`crate::mesh::FvarInterpolation::Boundaries`], OpenSubdiv's.
    pub fvar: crate::mesh::FvarInterpolation,
}

/// Most rings per step of γ.
pub const MAX_RING_DENSITY: u32 = 16;

impl Default for TessellateOptions {
    fn default() -> Self {
        TessellateOptions {
            levels: 3,
            boundary: BoundaryInterpolation::default(),
            crease_method: CreaseMethod::default(),
            triangles: TriangleSubdivision::default(),
            ring_density: 1,
            fvar: Default::default(),
        }
    }
}

impl TessellateOptions {
    /// These options with `levels` uniform levels.
    pub fn with_levels(mut self, levels: u32) -> Self {
        self.levels = levels;
        self
    }

    /// These options with `density` rings per step of γ.
    pub fn with_ring_density(mut self, density: u32) -> Self {
        self.ring_density = density;
        self
    }

    /// These options with boundary rule `boundary`.
    pub fn with_boundary(mut self, boundary: BoundaryInterpolation) -> Self {
        self.boundary = boundary;
        self
    }

    /// These options with the boundary, crease and triangle rules of `refine`.
    pub fn with_rules(mut self, refine: &RefineOptions) -> Self {
        self.boundary = refine.boundary;
        self.crease_method = refine.crease_method;
        self.triangles = refine.triangles;
        self.fvar = refine.fvar;
        self
    }

    /// The refinement rules these options name.
    pub fn refine_options(&self) -> RefineOptions {
        RefineOptions::default()
            .with_boundary(self.boundary)
            .with_crease_method(self.crease_method)
            .with_triangles(self.triangles)
            .with_fvar(self.fvar)
    }
}

/// The polygonization of `mesh` under `scheme` by `method`.
pub fn tessellate(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    method: Method,
    options: &TessellateOptions,
) -> Result<TriMesh> {
    // A non-manifold cage: its manifold copy has the same faces and surface.
    let (copy, topology) = crate::mesh::manifold_topology(mesh)?;
    let mesh = copy.as_ref().unwrap_or(mesh);
    let state = LevelSharpness::base(&topology, options.boundary);
    let domains = Domains::new(&topology);
    let n = options.levels;
    if !(1..=MAX_RING_DENSITY).contains(&options.ring_density) {
        return Err(Error::invalid(
            "ring density",
            format!(
                "{} rings per step of γ: give 1 to {MAX_RING_DENSITY}",
                options.ring_density
            ),
        ));
    }
    if n == 0 && domains.list.iter().any(|d| d.sub.is_some()) {
        return Err(Error::invalid(
            "levels",
            "0 levels on a mesh with non-quad faces: their quads start at level 1",
        ));
    }
    if n > 12 {
        return Err(Error::invalid(
            "levels",
            format!("{n} levels: at most 12 uniform levels (each multiplies the triangles by 4)"),
        ));
    }
    // Positions, normals and tangents are all a polygonization reads.
    let eval_options = EvalOptions::default()
        .with_rules(&options.refine_options())
        .with_derivatives(Derivatives::First);
    let evaluator = Evaluator::new(mesh, scheme, &eval_options)?;
    let mut cells = grid_cells(&domains, n);
    // Holes (and boundary faces under `none`) have no surface.
    if state.holes.contains(&true) {
        cells.retain(|c| !state.holes[domains.list[c.domain as usize].face as usize]);
    }
    let mut moved = Vec::new();
    let (cells, patches) = match method {
        Method::Adaptive => (refine_near_ev(&domains, &evaluator, cells, n)?, Vec::new()),
        Method::Exact | Method::BezierSpokes | Method::BezierTriangles => {
            if n < 2 && domains.list.iter().any(|d| d.sub.is_some()) || n == 0 {
                return Err(Error::invalid(
                    "levels",
                    "the characteristic-map methods need at least 1 level (2 with non-quad faces) so that every \
                     level-n face touches at most one EV",
                ));
            }
            refuse_folded_maps(scheme, &topology, method)?;
            let style = match method {
                Method::Exact => exact::Style::Exact,
                Method::BezierSpokes => exact::Style::Spokes,
                _ => exact::Style::Triangles,
            };
            let (cells, patches, spokes) =
                exact::exact_patches(&domains, &evaluator, cells, style, options.ring_density)?;
            moved = spokes;
            (cells, patches)
        }
        _ => (cells, Vec::new()),
    };
    let param = triangulate(&domains, &cells, &patches);
    let samples = evaluate_vertices(&domains, &evaluator, &param)?;
    let blended = onto_bezier(&domains, &param, &samples, &moved);
    let mut out = TriMesh::from_param(&domains, &param, samples, n);
    for (i, p) in blended {
        out.positions[3 * i..3 * i + 3].copy_from_slice(&p);
    }
    if method == Method::Uniform {
        out.positions = refined_positions(mesh, &topology, scheme, options, &domains, &param)?;
    }
    if let Some(features) = SharpFeatures::of(&topology, &state) {
        sharp_normals::split(&mut out, &domains, &param, &features, &evaluator)?;
    }
    uvs::attach(&mut out, mesh, &topology, scheme, &options.refine_options())?;
    Ok(out)
}

/// The characteristic-map methods place their rings through the map: where it is not
/// injective (a tuned scheme beyond its regular range, e.g. valence 3 from λ ≈ 0.93
/// in the 1-ring family) the rings cross and the polygonization folds or cracks, so it
/// is refused with the analysis that shows it.
fn refuse_folded_maps(scheme: &dyn Scheme, topology: &Topology, method: Method) -> Result<()> {
    for n in crate::analysis::extraordinary_valences(topology) {
        // Catmull-Clark's own rules have an injective map at every valence (Peters and
        // Reif); only tuned valences need the (dense, O(n³)) analysis.
        if !matches!(scheme.neighbourhood_rules(n), Ok(Some(_))) {
            continue;
        }
        let Ok(c) = crate::analysis::characteristic(scheme, n) else {
            continue;
        };
        if !c.injective {
            return Err(Error::Unsupported(format!(
                "{method}: the characteristic map of {scheme} at valence {n} is not \
                 injective (its Jacobian changes sign: limitsurf scheme analyze --valence \
                 {n} --scheme {scheme}), so rings placed through it would cross; use \
                 uniform, limit or adaptive, or a λ at which the map is injective",
                method = method.name(),
                scheme = scheme.name(),
            )));
        }
    }
    Ok(())
}

/// The Bézier methods: their points onto the sector's Bézier curves and triangles
/// (corners and corner normals the exact limit ones). Their normals stay the exact
/// limit normals at their parameters.
fn onto_bezier(
    domains: &Domains,
    param: &ParamMesh,
    samples: &VertexSamples,
    moved: &[exact::BezierPoint],
) -> Vec<(usize, [f64; 3])> {
    let mut out = Vec::new();
    if moved.is_empty() {
        return out;
    }
    let id: std::collections::HashMap<domain::PointKey, usize> = param
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| (domains.list[v.domain as usize].key(v.domain, v.a, v.b), i))
        .collect();
    let key = |d: u32, (a, b): (Fixed, Fixed)| domains.list[d as usize].key(d, a, b);
    for m in moved {
        let Some(&i) = id.get(&key(m.domain, m.point)) else {
            continue;
        };
        let corners = m.corners.map(|c| id.get(&key(m.domain, c)).copied());
        let [Some(c0), Some(c1), Some(c2)] = corners else {
            continue;
        };
        let p = [c0, c1, c2].map(|c| samples.position(c));
        let n = [c0, c1, c2].map(|c| samples.normal(c));
        let q = exact::bezier_triangle(p, n, m.beta);
        let e = samples.position(i);
        let w = m.exact;
        out.push((i, std::array::from_fn(|k| q[k] + w * (e[k] - q[k]))));
    }
    out
}

/// The level-n grid of every domain.
fn grid_cells(domains: &Domains, n: u32) -> Vec<Cell> {
    let mut cells = Vec::new();
    for (d, dom) in domains.list.iter().enumerate() {
        let level = n.saturating_sub(dom.level());
        let size = FULL >> level;
        for j in 0..1 << level {
            for i in 0..1 << level {
                cells.push(Cell {
                    domain: d as u32,
                    level,
                    a: i * size,
                    b: j * size,
                });
            }
        }
    }
    cells
}

/// Exact limit positions and normals of the parameter mesh's vertices, flat (x, y, z per
/// vertex), as the output mesh keeps them.
pub(crate) struct VertexSamples {
    pub positions: Vec<f64>,
    pub normals: Vec<f64>,
}

impl VertexSamples {
    fn position(&self, i: usize) -> [f64; 3] {
        [
            self.positions[3 * i],
            self.positions[3 * i + 1],
            self.positions[3 * i + 2],
        ]
    }
    fn normal(&self, i: usize) -> [f64; 3] {
        [
            self.normals[3 * i],
            self.normals[3 * i + 1],
            self.normals[3 * i + 2],
        ]
    }
}

/// Points evaluated per batch: the full samples (with second derivatives) of one batch
/// at a time, instead of a sample per vertex of the whole mesh.
const BATCH: usize = 1 << 16;

/// Exact limit samples at every vertex of the parameter mesh.
fn evaluate_vertices(
    domains: &Domains,
    evaluator: &Evaluator,
    param: &ParamMesh,
) -> Result<VertexSamples> {
    let n = param.vertices.len();
    let mut out = VertexSamples {
        positions: Vec::with_capacity(3 * n),
        normals: Vec::with_capacity(3 * n),
    };
    let mut points = Vec::with_capacity(BATCH.min(n));
    let mut batch = Vec::new();
    for chunk in param.vertices.chunks(BATCH) {
        points.clear();
        points.extend(
            chunk
                .iter()
                .map(|v| domains.list[v.domain as usize].face_point(v.a, v.b)),
        );
        evaluator.evaluate_many_at_into(&points, &mut batch);
        for s in batch.drain(..) {
            let s = s?;
            out.positions.extend_from_slice(&s.position);
            out.normals.extend_from_slice(&s.normal);
        }
    }
    Ok(out)
}

/// The regular edge length of level n: the median limit edge of the level-n grid away
/// from EV corners.
fn regular_edge_length(domains: &Domains, evaluator: &Evaluator, cells: &[Cell]) -> Result<f64> {
    let mut lengths: Vec<f64> = cells
        .par_iter()
        .filter(|c| !touches_ev(domains, c))
        .map(|c| {
            let [p, q, _] = corner_points(domains, evaluator, c)?;
            Ok(dist(p, q))
        })
        .collect::<Result<_>>()?;
    if lengths.is_empty() {
        return Err(Error::Unsupported(
            "adaptive: every level-n face touches an extraordinary vertex, so there is no \
             regular edge length to refine to; use more levels"
                .into(),
        ));
    }
    let mid = lengths.len() / 2;
    lengths.select_nth_unstable_by(mid, f64::total_cmp);
    Ok(lengths[mid])
}

/// Limit points at corners 0, 1 and 3 of a cell.
fn corner_points(domains: &Domains, evaluator: &Evaluator, c: &Cell) -> Result<[[f64; 3]; 3]> {
    let d = &domains.list[c.domain as usize];
    let at = |(a, b): (Fixed, Fixed)| -> Result<[f64; 3]> {
        Ok(evaluator.evaluate_at(&d.face_point(a, b))?.position)
    };
    let k = c.corners();
    Ok([at(k[0])?, at(k[1])?, at(k[3])?])
}

fn touches_ev(domains: &Domains, c: &Cell) -> bool {
    ev_corner(domains, c).is_some()
}

/// [`Method::Adaptive`]: TR-689's further local steps in rings around each irregular
/// vertex. The cell at an EV corner is split, and then its child at that corner,
/// and so on, while the cell's edges at the corner (its two spoke pieces, between exact
/// limit points) are longer than the regular edge length of level n. Each step adds one
/// ring of three cells per face around the vertex; the join with the coarser cells
/// outside is the builder's transition template.
fn refine_near_ev(
    domains: &Domains,
    evaluator: &Evaluator,
    cells: Vec<Cell>,
    n: u32,
) -> Result<Vec<Cell>> {
    let target = regular_edge_length(domains, evaluator, &cells)?;
    let mut done = Vec::with_capacity(cells.len());
    // (cell, the EV corner of its domain it touches)
    let mut open: Vec<(Cell, usize)> = Vec::new();
    for c in cells {
        match ev_corner(domains, &c) {
            Some(k) => open.push((c, k)),
            None => done.push(c),
        }
    }
    let limit = n + MAX_EXTRA_LEVELS;
    while !open.is_empty() {
        // Each open cell's corner and its two neighbours along the cell's edges.
        let points: Vec<crate::eval::FacePoint> = open
            .iter()
            .flat_map(|(c, k)| {
                let d = &domains.list[c.domain as usize];
                let corners = c.corners();
                [corners[*k], corners[(k + 1) % 4], corners[(k + 3) % 4]]
                    .map(|(a, b)| d.face_point(a, b))
            })
            .collect();
        let samples: Vec<crate::eval::LimitSample> = evaluator
            .evaluate_many_at(&points)
            .into_iter()
            .collect::<Result<_>>()?;
        let mut next = Vec::new();
        for (i, (c, k)) in open.iter().enumerate() {
            let p = &samples[3 * i..3 * i + 3];
            let spoke = dist(p[0].position, p[1].position).max(dist(p[0].position, p[2].position));
            if spoke > target && c.level < limit {
                let children = c.children();
                for (j, child) in children.into_iter().enumerate() {
                    if j == *k {
                        next.push((child, *k));
                    } else {
                        done.push(child);
                    }
                }
            } else {
                done.push(*c);
            }
        }
        open = next;
    }
    Ok(done)
}

/// The EV corner of its domain a cell touches, if any.
fn ev_corner(domains: &Domains, c: &Cell) -> Option<usize> {
    let d = &domains.list[c.domain as usize];
    let corners = c.corners();
    const DOMAIN: [(Fixed, Fixed); 4] = [(0, 0), (FULL, 0), (FULL, FULL), (0, FULL)];
    (0..4).find(|&k| d.extraordinary[k] && corners[k] == DOMAIN[k])
}

/// Positions of the level-n polyhedron at the grid's vertices: each vertex is a vertex
/// of uniform refinement, found by descending the refinement's topologies.
fn refined_positions(
    mesh: &PolyMesh,
    topology: &Topology,
    scheme: &dyn Scheme,
    options: &TessellateOptions,
    domains: &Domains,
    param: &ParamMesh,
) -> Result<Vec<f64>> {
    let n = options.levels as usize;
    let plan = RefinementPlan::new(topology, scheme, n, &options.refine_options())?;
    let refined = plan.refine_positions(&mesh.positions)?;
    let mut out = Vec::with_capacity(3 * param.vertices.len());
    for v in &param.vertices {
        let d = &domains.list[v.domain as usize];
        let (start, face) = match d.sub {
            None => (0, d.face as usize),
            Some(i) => (
                1,
                topology.face_offsets()[d.face as usize] as usize + i as usize,
            ),
        };
        let w = refined_vertex(&plan, start, face, v.a, v.b, n - start);
        out.extend_from_slice(&refined[3 * w..3 * w + 3]);
    }
    Ok(out)
}

/// The vertex of uniform refinement at domain point (a, b) of `face` of level `start`,
/// `steps` levels further down (the point must be a grid point of that level). Child c
/// of a face is the quad at its corner c with its corner 0 there and corner 1 towards
/// the next corner (see [`crate::refine::ChildLayout`]).
fn refined_vertex(
    plan: &RefinementPlan,
    start: usize,
    face: usize,
    a: Fixed,
    b: Fixed,
    steps: usize,
) -> usize {
    let (mut f, mut x, mut y) = (face, a, b);
    let mut full = FULL;
    for step in 0..steps {
        let half = full / 2;
        let c = match (x >= half, y >= half) {
            (false, false) => 0,
            (true, false) => 1,
            (true, true) => 2,
            (false, true) => 3,
        };
        (x, y) = match c {
            0 => (x, y),
            1 => (y, full - x),
            2 => (full - x, full - y),
            _ => (full - y, x),
        };
        f = plan.topology(start + step).face_offsets()[f] as usize + c;
        full = half;
    }
    let corner = match (x == 0, y == 0) {
        (true, true) => 0,
        (false, true) => 1,
        (false, false) => 2,
        (true, false) => 3,
    };
    plan.topology(start + steps).face(f)[corner] as usize
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
