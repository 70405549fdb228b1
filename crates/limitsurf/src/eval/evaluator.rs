//! The reusable evaluator: built once per surface, then queried at any (face, u, v).

use super::bspline;
use super::characteristic::{characteristic_net, widened};
use super::edge_tangents::{edge_tangents, eigen_edge_tangents};
use super::iteration::{combine, step, widen, DepthCache};
use super::net::{control_net, Net};
use super::param::{Jacobian, QuadMap, SubFaces};
use super::template::{Row, Step, Template, RINGS};
use crate::limit::unit_cross;
use crate::mesh::{PolyMesh, Region, Topology};
use crate::refine::{RefineOptions, RefinementPlan};
use crate::scheme::{BoundaryInterpolation, Scheme};
use crate::{Error, Result};
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::{Arc, OnceLock};

/// Most uniform steps the evaluator takes to separate irregular vertices.
pub const MAX_ISOLATION_LEVELS: usize = 6;

/// Deepest level a point is refined to. Below 2⁻¹⁰²⁰ from an irregular vertex the
/// point is evaluated at the corner of its level-1020 patch: the subnormal range of f64
/// carries no further parameter information that a position could resolve.
pub const MAX_DEPTH: u32 = 1100;

/// Fewest points per parallel task in [`Evaluator::evaluate_many`].
const CHUNK: usize = 256;

/// Options of an [`Evaluator`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct EvalOptions {
    /// Boundary rule. Default: [`BoundaryInterpolation::EdgeOnly`].
    pub boundary: BoundaryInterpolation,
    /// Most faces the isolating refinement may make. Default:
    /// [`RefineOptions::DEFAULT_MAX_FACES`].
    pub max_faces: u64,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions {
            boundary: BoundaryInterpolation::default(),
            max_faces: RefineOptions::DEFAULT_MAX_FACES,
        }
    }
}

impl EvalOptions {
    /// These options with boundary rule `boundary`.
    pub fn with_boundary(mut self, boundary: BoundaryInterpolation) -> Self {
        self.boundary = boundary;
        self
    }

    /// These options with at most `max_faces` faces in the isolating refinement.
    pub fn with_max_faces(mut self, max_faces: u64) -> Self {
        self.max_faces = max_faces;
        self
    }

    fn refine_options(&self) -> RefineOptions {
        RefineOptions::default()
            .with_boundary(self.boundary)
            .with_max_faces(self.max_faces)
    }
}

/// The limit surface at one point: position, derivatives with respect to the base
/// face's (u, v), and the unit normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitSample {
    /// Limit position.
    pub position: [f64; 3],
    /// ∂P/∂u.
    pub du: [f64; 3],
    /// ∂P/∂v.
    pub dv: [f64; 3],
    /// ∂²P/∂u².
    pub duu: [f64; 3],
    /// ∂²P/∂u∂v.
    pub duv: [f64; 3],
    /// ∂²P/∂v².
    pub dvv: [f64; 3],
    /// Unit normal, `du × dv` normalised (outward for counter-clockwise faces).
    pub normal: [f64; 3],
    /// Subdivision levels below the base mesh the point needed.
    pub depth: u32,
    /// True at an irregular vertex itself, where `du` and `dv` are the unit tangents of
    /// the face's two edges (the derivatives do not exist there unless λ = ½) and the
    /// second derivatives are zero.
    pub at_irregular_vertex: bool,
}

impl LimitSample {
    /// Gaussian curvature K and mean curvature H (positive where the surface bends
    /// towards its normal), from the first and second fundamental forms of the
    /// derivatives. NaN at an irregular vertex itself (no second derivatives there) and
    /// where the parameterization is singular.
    pub fn curvatures(&self) -> (f64, f64) {
        if self.at_irregular_vertex {
            return (f64::NAN, f64::NAN);
        }
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let (e, f, g) = (
            dot(self.du, self.du),
            dot(self.du, self.dv),
            dot(self.dv, self.dv),
        );
        let n = self.normal;
        let (l, m, nn) = (dot(self.duu, n), dot(self.duv, n), dot(self.dvv, n));
        let det = e * g - f * f;
        if det.is_nan() || det <= 1e-300 * (e * g).max(1e-300) {
            return (f64::NAN, f64::NAN);
        }
        let k = (l * nn - m * m) / det;
        let h = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
        (k, h)
    }
}

/// How a face of the isolated level is evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
enum FaceKind {
    /// Not yet classified (only while building).
    Regular,
    /// A bicubic B-spline patch of its own net, `nets[net]` (all points real).
    Spline { net: u32 },
    /// A B-spline patch whose net has phantom points beyond a boundary,
    /// `phantom_nets[net]`.
    Phantom { net: u32 },
    /// Face `face` of the region of irregular vertex `instance`, its canonical first
    /// corner being its own corner `rot`.
    Region { instance: u32, face: u32, rot: u8 },
}

/// One irregular vertex: its template and its points.
#[derive(Debug, Clone)]
struct Instance {
    template: Arc<Template>,
    limit: [f64; 3],
    normal: [f64; 3],
    /// Points within two rings minus the limit point.
    offsets: Vec<[f64; 3]>,
    /// Points within three rings.
    points: Vec<[f64; 3]>,
    /// Unit tangents at the vertex of its edges, per 1-ring vertex (computed on first
    /// use: [`super::edge_tangents`]).
    tangents: OnceLock<Vec<[f64; 3]>>,
    /// The instance of the characteristic net (computed on first use). It depends on
    /// the template alone, so every instance of one template shares it (and its
    /// iterated nets).
    chart: Chart,
    /// Its iterated nets by depth (kept for high valences only).
    depths: DepthCache,
}

/// A characteristic-net instance shared by the instances of one template.
type Chart = Arc<OnceLock<Option<Box<Instance>>>>;

impl Instance {
    /// The characteristic map's net as an instance of the same template: offsets are the
    /// eigenvectors (the limit point is the origin), three-ring points the widened net.
    fn characteristic(&self) -> Result<Option<&Instance>> {
        if let Some(chart) = self.chart.get() {
            return Ok(chart.as_deref());
        }
        let built = characteristic_net(&self.template)?.map(|net| {
            Box::new(Instance {
                template: self.template.clone(),
                limit: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
                points: widened(&self.template, &net),
                offsets: net.rows,
                tangents: OnceLock::new(),
                chart: Chart::default(),
                depths: DepthCache::default(),
            })
        });
        Ok(self.chart.get_or_init(|| built).as_deref())
    }
}

/// Exact limit evaluation of one surface (mesh, scheme, boundary rule).
///
/// Building refines the mesh uniformly until its irregular vertices are far enough
/// apart that each sees only regular quads within five rings (one step for quad
/// meshes with separated EVs, up to [`MAX_ISOLATION_LEVELS`]), and precomputes one
/// template per distinct configuration (the module docs say what a template is). Queries never refine anything: regular
/// faces are B-spline patches, and near an irregular vertex a point at depth k costs k
/// products with a small sparse matrix.
#[derive(Debug, Clone)]
pub struct Evaluator {
    base_offsets: Vec<u32>,
    level: usize,
    positions: Vec<f64>,
    kinds: Vec<FaceKind>,
    nets: Vec<[u32; 16]>,
    phantom_nets: Vec<Net>,
    instances: Vec<Instance>,
}

impl Evaluator {
    /// The evaluator of `mesh` under `scheme`.
    pub fn new(mesh: &PolyMesh, scheme: &dyn Scheme, options: &EvalOptions) -> Result<Self> {
        let base = Topology::new(mesh)?;
        crate::refine::require_untagged(&base, options.boundary, "exact evaluation")?;
        let refine = options.refine_options();
        for level in 1..=MAX_ISOLATION_LEVELS {
            let plan = RefinementPlan::new(&base, scheme, level, &refine)?;
            let positions = plan.refine_positions(&mesh.positions)?;
            let topology = plan.topology(level);
            if let Some((mut kinds, instances)) = isolate(topology, &positions, scheme, &refine)? {
                let (nets, phantom_nets) = spline_nets(topology, &mut kinds, options.boundary)?;
                return Ok(Evaluator {
                    base_offsets: base.face_offsets().to_vec(),
                    level,
                    positions,
                    kinds,
                    nets,
                    phantom_nets,
                    instances,
                });
            }
        }
        Err(Error::Unsupported(format!(
            "irregular vertices are still within {RINGS} rings of each other after \
             {MAX_ISOLATION_LEVELS} uniform steps; exact evaluation needs them apart"
        )))
    }

    /// Number of base faces.
    pub fn face_count(&self) -> usize {
        self.base_offsets.len() - 1
    }

    /// Uniform levels taken to isolate irregular vertices.
    pub fn isolation_level(&self) -> usize {
        self.level
    }

    /// Number of irregular vertices at the isolation level.
    pub fn irregular_vertex_count(&self) -> usize {
        self.instances.len()
    }

    /// Number of distinct configurations (templates) among them.
    pub fn template_count(&self) -> usize {
        let mut seen: Vec<*const Template> = self
            .instances
            .iter()
            .map(|i| Arc::as_ptr(&i.template))
            .collect();
        seen.sort();
        seen.dedup();
        seen.len()
    }

    /// The limit surface at (face, u, v) of the base mesh.
    pub fn evaluate(&self, face: usize, u: f64, v: f64) -> Result<LimitSample> {
        match self.descend(face, u, v)? {
            Descent::Done(sample) => Ok(sample),
            Descent::Pending(p) => {
                let inst = &self.instances[p.instance as usize];
                Ok(finish_pending(inst, &p))
            }
        }
    }

    /// The characteristic map of the extraordinary vertex whose region holds
    /// (face, u, v): `position` is (x, y, 0) in the map's plane (spoke neighbours of the
    /// net on the unit circle at 2πi/n), `du`, `dv` its derivatives. `None` outside the
    /// regions of interior EVs (the faces within two rings of them at the isolation
    /// level) and where the subdominant eigenvalue is not real and double.
    pub fn characteristic_map(&self, face: usize, u: f64, v: f64) -> Result<Option<LimitSample>> {
        let (f, s, t, jac) = self.locate(face, u, v)?;
        let FaceKind::Region {
            instance,
            face: phi,
            rot,
        } = self.kinds[f]
        else {
            return Ok(None);
        };
        let Some(chart) = self.instances[instance as usize].characteristic()? else {
            return Ok(None);
        };
        let (s, t, jac) = rotate(rot, s, t, jac);
        Ok(Some(
            match self.descend_in(chart, instance, phi as usize, s, t, jac) {
                Descent::Done(sample) => sample,
                Descent::Pending(p) => finish_pending(chart, &p),
            },
        ))
    }

    /// [`Evaluator::evaluate`] at many points, in parallel; points near the same
    /// irregular vertex share the subdivision work (sorted by depth, each chunk iterates
    /// once to its deepest point).
    pub fn evaluate_many(&self, points: &[(usize, f64, f64)]) -> Vec<Result<LimitSample>> {
        // Finished samples in place; the rest wait, with a placeholder, for their
        // iteration.
        let (mut out, waiting): (Vec<Result<LimitSample>>, Vec<Option<Pending>>) = points
            .par_iter()
            .map(|&(f, u, v)| match self.descend(f, u, v) {
                Ok(Descent::Done(s)) => (Ok(s), None),
                Ok(Descent::Pending(p)) => (Ok(PLACEHOLDER), Some(p)),
                Err(e) => (Err(e), None),
            })
            .unzip();
        // (instance, steps, exit, point) of every waiting point.
        let mut pending: Vec<(u32, u32, u32, u32)> = waiting
            .iter()
            .enumerate()
            .filter_map(|(i, p)| p.map(|p| (p.instance, p.steps, p.exit, i as u32)))
            .collect();
        if pending.is_empty() {
            return out;
        }
        pending.par_sort_unstable();
        // Chunks share one iteration each: as large as possible while every thread
        // still gets a few.
        let chunk = (pending.len() / (4 * rayon::current_num_threads())).clamp(CHUNK, 16 * CHUNK);
        let mut chunks: Vec<&[(u32, u32, u32, u32)]> = Vec::new();
        for run in pending.chunk_by(|a, b| a.0 == b.0) {
            chunks.extend(run.chunks(chunk));
        }
        let finished: Vec<Vec<(u32, LimitSample)>> = chunks
            .par_iter()
            .map(|chunk| self.finish_chunk(chunk, &waiting))
            .collect();
        for (i, s) in finished.into_iter().flatten() {
            out[i as usize] = Ok(s);
        }
        out
    }

    /// One iteration chain for points of one instance sorted by depth.
    fn finish_chunk(
        &self,
        chunk: &[(u32, u32, u32, u32)],
        waiting: &[Option<Pending>],
    ) -> Vec<(u32, LimitSample)> {
        let inst = &self.instances[chunk[0].0 as usize];
        let mut d = inst.offsets.clone();
        let mut exponent = 0i32;
        let mut done = 0usize;
        let mut out = Vec::with_capacity(chunk.len());
        // Widened offsets of the current depth, and the last net (points sorted by
        // depth then exit quad share both).
        let mut wide: Option<Vec<[f64; 3]>> = None;
        let mut last: Option<(u32, u32, [[f64; 3]; 16])> = None;
        for &(_, steps, _, i) in chunk {
            let Some(p) = &waiting[i as usize] else {
                continue;
            };
            let target = steps.saturating_sub(2) as usize;
            while done < target {
                exponent += step(&inst.template, &mut d);
                done += 1;
                wide = None;
            }
            let net = match last {
                Some((s, e, net)) if s == steps && e == p.exit => net,
                _ => {
                    let d3 = wide.get_or_insert_with(|| widen(&inst.template, &d));
                    let net = deep_net(inst, p, d3);
                    last = Some((steps, p.exit, net));
                    net
                }
            };
            out.push((i, finish_deep(inst, p, &net, exponent)));
        }
        out
    }

    /// The sample of a B-spline patch of the isolated level with control points `pts`.
    fn patch_sample(&self, pts: &[[f64; 3]; 16], s: f64, t: f64, jac: Jacobian) -> LimitSample {
        let values = bspline::evaluate(pts, s, t);
        sample_from([0.0; 3], &values, jac, 0, self.level as u32)
    }

    /// Locate the point on the isolated level and descend through its region.
    fn descend(&self, face: usize, u: f64, v: f64) -> Result<Descent> {
        let (f, s, t, jac) = self.locate(face, u, v)?;
        match self.kinds[f] {
            FaceKind::Spline { net } => {
                let pts = self.nets[net as usize].map(|p| {
                    let q = 3 * p as usize;
                    [
                        self.positions[q],
                        self.positions[q + 1],
                        self.positions[q + 2],
                    ]
                });
                Ok(Descent::Done(self.patch_sample(&pts, s, t, jac)))
            }
            FaceKind::Regular => Err(Error::Internal(format!(
                "face {f} of the isolated level was never classified"
            ))),
            FaceKind::Phantom { net } => {
                let net = &self.phantom_nets[net as usize];
                let mut pts = [[0.0; 3]; 16];
                for (slot, cell) in pts.iter_mut().zip(net.iter().flatten()) {
                    for (p, w) in cell.entries() {
                        let q = &self.positions[3 * p as usize..3 * p as usize + 3];
                        slot.iter_mut().zip(q).for_each(|(a, b)| *a += w * b);
                    }
                }
                Ok(Descent::Done(self.patch_sample(&pts, s, t, jac)))
            }
            FaceKind::Region {
                instance,
                face: phi,
                rot,
            } => {
                let (s, t, jac) = rotate(rot, s, t, jac);
                Ok(self.descend_region(instance, phi as usize, s, t, jac))
            }
        }
    }

    fn descend_region(&self, instance: u32, phi: usize, s: f64, t: f64, jac: Jacobian) -> Descent {
        self.descend_in(&self.instances[instance as usize], instance, phi, s, t, jac)
    }

    /// The descent through a region with the points of `inst` (the instance's own, or
    /// its characteristic net).
    fn descend_in(
        &self,
        inst: &Instance,
        instance: u32,
        mut phi: usize,
        mut s: f64,
        mut t: f64,
        mut jac: Jacobian,
    ) -> Descent {
        let tpl = &inst.template;
        let mut steps = 0u32;
        loop {
            if tpl.face_ring[phi] == 1 && s == 0.0 && t == 0.0 || steps >= MAX_DEPTH {
                return Descent::Done(vertex_sample(inst, phi, jac, self.level as u32 + steps));
            }
            let c = QuadMap::quadrant(s, t) as usize;
            let (map, next) = match tpl.steps[phi][c] {
                Step::Next { face, map } => (map, Ok(face as usize)),
                Step::Exit { exit, map } => (map, Err(exit as usize)),
            };
            (s, t) = map.apply(s, t);
            jac = jac.then(map.matrix());
            steps += 1;
            match next {
                Ok(face) => phi = face,
                Err(exit) => {
                    let pending = Pending {
                        instance,
                        exit: exit as u32,
                        steps,
                        s,
                        t,
                        jac,
                        depth: self.level as u32 + steps,
                    };
                    if steps == 1 {
                        return Descent::Done(finish_shallow(inst, &pending));
                    }
                    return Descent::Pending(pending);
                }
            }
        }
    }

    /// The face of the isolated level holding (face, u, v), the point's parameters
    /// there, and d(local)/d(base).
    fn locate(&self, face: usize, u: f64, v: f64) -> Result<(usize, f64, f64, Jacobian)> {
        let n = self.face_count();
        if face >= n {
            return Err(Error::invalid(
                format!("face {face}"),
                format!("no such face: the mesh has {n} faces (0-based)"),
            ));
        }
        let size = (self.base_offsets[face + 1] - self.base_offsets[face]) as usize;
        let (mut f, mut s, mut t, mut jac, mut level) = if size == 4 {
            if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
                return Err(Error::invalid(
                    format!("face {face}"),
                    format!("(u, v) = ({u}, {v}) is outside [0, 1]²"),
                ));
            }
            (face, u, v, Jacobian::IDENTITY, 0)
        } else {
            let layout = SubFaces::new(size);
            let (sub, s, t) = layout.locate(u, v).ok_or_else(|| {
                Error::invalid(
                    format!("face {face}"),
                    format!(
                        "(u, v) = ({u}, {v}) is outside the {size}-sided face's domain \
                         (OpenSubdiv's quad sub-faces: [i, i + ½] × [j, j + ½] for sub-face \
                         {}·j + i)",
                        layout.dim
                    ),
                )
            })?;
            // Sub-face coordinates are twice the face's: one level down already.
            let jac = Jacobian {
                exponent: 1,
                matrix: [[1, 0], [0, 1]],
            };
            (self.base_offsets[face] as usize + sub, s, t, jac, 1)
        };
        while level < self.level {
            let c = QuadMap::quadrant(s, t);
            let map = QuadMap::aligned(c);
            (s, t) = map.apply(s, t);
            jac = jac.then(map.matrix());
            // Child c of a face is numbered after its parent's earlier corners.
            let first = if level == 0 {
                self.base_offsets[f] as usize
            } else {
                4 * f
            };
            f = first + c as usize;
            level += 1;
        }
        Ok((f, s, t, jac))
    }
}

/// Stands in for a sample until its iteration has run.
const PLACEHOLDER: LimitSample = LimitSample {
    position: [0.0; 3],
    du: [0.0; 3],
    dv: [0.0; 3],
    duu: [0.0; 3],
    duv: [0.0; 3],
    dvv: [0.0; 3],
    normal: [0.0; 3],
    depth: 0,
    at_irregular_vertex: false,
};

/// Separate descents: done, or waiting for the subdivision iteration.
enum Descent {
    Done(LimitSample),
    Pending(Pending),
}

/// A point whose exit quad is known, waiting for the net `steps − 2` levels down.
#[derive(Debug, Clone, Copy)]
struct Pending {
    instance: u32,
    exit: u32,
    steps: u32,
    s: f64,
    t: f64,
    jac: Jacobian,
    depth: u32,
}

/// The irregular vertices of `t`, their templates and the faces they claim; `None`
/// when they are not yet isolated.
#[allow(clippy::type_complexity)]
fn isolate(
    t: &Topology,
    positions: &[f64],
    scheme: &dyn Scheme,
    options: &RefineOptions,
) -> Result<Option<(Vec<FaceKind>, Vec<Instance>)>> {
    let marked: Vec<bool> = (0..t.vertex_count())
        .into_par_iter()
        .map(|v| is_irregular(t, v, options.boundary))
        .collect();
    let irregular: Vec<usize> = (0..t.vertex_count()).filter(|&v| marked[v]).collect();
    // A region holding another irregular vertex within RINGS − 1 rings (where all its
    // faces, hence its irregularity, lie inside) cannot reproduce itself one level down,
    // so its template would be refused. Finding that out first, by a search that stops
    // at the first such vertex, keeps an unisolated level cheap: otherwise a valence-360
    // pole ringed by 720 valence-3 vertices builds 722 regions of O(n) faces per level.
    if irregular
        .par_iter()
        .any(|&v| crowded(t, v, &marked, RINGS - 1))
    {
        return Ok(None);
    }
    let regions: Vec<Region> = irregular
        .par_iter()
        .map(|&v| {
            Region::around(t, v, 0, RINGS).ok_or_else(|| {
                Error::Internal(format!("vertex {v} of a refined level has non-quads"))
            })
        })
        .collect::<Result<_>>()?;
    let mut keys: HashMap<Vec<u32>, usize> = HashMap::new();
    let mut unique: Vec<&Region> = Vec::new();
    let key_of: Vec<usize> = regions
        .iter()
        .map(|r| {
            *keys.entry(r.key()).or_insert_with(|| {
                unique.push(r);
                unique.len() - 1
            })
        })
        .collect();
    let templates: Vec<Option<Template>> = unique
        .par_iter()
        .map(|r| Template::build(r, scheme, options))
        .collect::<Result<_>>()?;
    if templates.iter().any(Option::is_none) {
        return Ok(None);
    }
    let templates: Vec<Arc<Template>> = templates.into_iter().flatten().map(Arc::new).collect();
    let charts: Vec<Chart> = templates.iter().map(|_| Chart::default()).collect();
    let mut kinds = vec![FaceKind::Regular; t.face_count()];
    let mut instances = Vec::with_capacity(regions.len());
    for (k, region) in regions.iter().enumerate() {
        let template = templates[key_of[k]].clone();
        for phi in 0..template.steps.len() {
            let f = region.faces[phi] as usize;
            if kinds[f] != FaceKind::Regular {
                return Ok(None);
            }
            kinds[f] = FaceKind::Region {
                instance: k as u32,
                face: phi as u32,
                rot: region.face_rot[phi],
            };
        }
        instances.push(instance_of(template, &charts[key_of[k]], region, positions));
    }
    Ok(Some((kinds, instances)))
}

/// The nets of every face not claimed by an irregular vertex, built once: plain indices
/// where all 16 points are mesh vertices, combinations where some are phantoms.
fn spline_nets(
    t: &Topology,
    kinds: &mut [FaceKind],
    boundary: BoundaryInterpolation,
) -> Result<(Vec<[u32; 16]>, Vec<Net>)> {
    let built: Vec<Option<Net>> = kinds
        .par_iter()
        .enumerate()
        .map(|(f, kind)| match kind {
            FaceKind::Regular => control_net(t, f, 0, boundary).map(Some).ok_or_else(|| {
                Error::Internal(format!("face {f} of the isolated level is not regular"))
            }),
            _ => Ok(None),
        })
        .collect::<Result<_>>()?;
    let mut nets = Vec::new();
    let mut phantom_nets = Vec::new();
    for (kind, net) in kinds.iter_mut().zip(built) {
        let Some(net) = net else { continue };
        let plain = net
            .iter()
            .flatten()
            .all(|c| c.len == 1 && c.weights[0] == 1.0);
        if plain {
            nets.push(std::array::from_fn(|k| net[k / 4][k % 4].points[0]));
            *kind = FaceKind::Spline {
                net: (nets.len() - 1) as u32,
            };
        } else {
            phantom_nets.push(net);
            *kind = FaceKind::Phantom {
                net: (phantom_nets.len() - 1) as u32,
            };
        }
    }
    Ok((nets, phantom_nets))
}

/// A vertex that is not the regular corner of B-spline patches.
/// True when a vertex marked in `marked` other than `v` lies within `rings` vertex rings
/// of `v` (ring r: the corners of faces at ring r, ring 1 being `v`'s own faces).
fn crowded(t: &Topology, v: usize, marked: &[bool], rings: u8) -> bool {
    let mut seen: std::collections::HashSet<u32> = std::collections::HashSet::from([v as u32]);
    let mut frontier = vec![v as u32];
    for _ in 0..rings {
        let mut next = Vec::new();
        for &w in &frontier {
            for &f in t.ring(w as usize).faces {
                for &x in t.face(f as usize) {
                    if seen.insert(x) {
                        if marked[x as usize] {
                            return true;
                        }
                        next.push(x);
                    }
                }
            }
        }
        frontier = next;
    }
    false
}

fn is_irregular(t: &Topology, v: usize, boundary: BoundaryInterpolation) -> bool {
    let ring = t.ring(v);
    if ring.is_isolated() {
        return false;
    }
    match (ring.boundary, ring.face_count()) {
        (false, 4) => false,
        (true, 2) => false,
        (true, 1) => boundary != BoundaryInterpolation::EdgeAndCorner,
        _ => true,
    }
}

fn instance_of(
    template: Arc<Template>,
    chart: &Chart,
    region: &Region,
    positions: &[f64],
) -> Instance {
    let point = |i: usize| -> [f64; 3] {
        let v = region.vertices[i] as usize;
        [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]]
    };
    let points: Vec<[f64; 3]> = (0..template.n3).map(point).collect();
    let apply = |row: &Row| combine(row, &points);
    let limit = apply(&template.limit[0]);
    let normal = unit_cross(&apply(&template.limit[1]), &apply(&template.limit[2]));
    let offsets = points[..template.n2]
        .iter()
        .map(|p| [p[0] - limit[0], p[1] - limit[1], p[2] - limit[2]])
        .collect();
    Instance {
        template,
        limit,
        normal,
        offsets,
        points,
        tangents: OnceLock::new(),
        chart: chart.clone(),
        depths: DepthCache::default(),
    }
}

/// A waiting point on its own: its exit net from the instance's iterated levels.
fn finish_pending(inst: &Instance, p: &Pending) -> LimitSample {
    let steps = p.steps.saturating_sub(2) as usize;
    let (wide, exponent) = inst.depths.widened(&inst.template, &inst.offsets, steps);
    let net = deep_net(inst, p, &wide);
    finish_deep(inst, p, &net, exponent)
}

/// A point whose exit quad lies one level below the isolated level: its net straight
/// from the level's points.
fn finish_shallow(inst: &Instance, p: &Pending) -> LimitSample {
    let exit = &inst.template.exits[p.exit as usize];
    let net = gather(&exit.from3, &inst.points);
    let values = bspline::evaluate(&net, p.s, p.t);
    sample_from([0.0; 3], &values, p.jac, 0, p.depth)
}

/// The net offsets of a deeper point's exit quad from the widened offsets one level up.
fn deep_net(inst: &Instance, p: &Pending, d3: &[[f64; 3]]) -> [[f64; 3]; 16] {
    gather(&inst.template.exits[p.exit as usize].from3, d3)
}

/// A deeper point from its net of offsets, plus the limit point.
fn finish_deep(inst: &Instance, p: &Pending, net: &[[f64; 3]; 16], exponent: i32) -> LimitSample {
    let values = bspline::evaluate(net, p.s, p.t);
    sample_from(inst.limit, &values, p.jac, exponent, p.depth)
}

fn gather(rows: &[Row; 16], points: &[[f64; 3]]) -> [[f64; 3]; 16] {
    std::array::from_fn(|k| combine(&rows[k], points))
}

/// Sample from patch values of offsets scaled by 2^exponent, added to `origin`.
fn sample_from(
    origin: [f64; 3],
    values: &[[f64; 3]; 6],
    jac: Jacobian,
    exponent: i32,
    depth: u32,
) -> LimitSample {
    let down = 2f64.powi(-exponent);
    let position = std::array::from_fn(|k| origin[k] + values[0][k] * down);
    // Derivative scale 2^(levels − exponent), computed in one power so that it
    // overflows only when the derivative itself exceeds f64.
    let first = jac.exponent - exponent;
    let [du, dv] = jac.first(values[1], values[2], 2f64.powi(first));
    let second = jac.second(
        [values[3], values[4], values[5]],
        2f64.powi(2 * jac.exponent - exponent),
    );
    // The normal from unscaled derivatives: finite however deep the point.
    let [nu, nv] = jac.first(values[1], values[2], 1.0);
    LimitSample {
        position,
        du,
        dv,
        duu: second[0],
        duv: second[1],
        dvv: second[2],
        normal: unit_cross(&nu, &nv),
        depth,
        at_irregular_vertex: false,
    }
}

/// The sample at the irregular vertex itself.
fn vertex_sample(inst: &Instance, phi: usize, jac: Jacobian, depth: u32) -> LimitSample {
    let corners = inst.template.corners[phi];
    let tangents = inst.tangents.get_or_init(|| {
        let (tpl, offsets, normal) = (&inst.template, &inst.offsets, inst.normal);
        let chi = inst
            .characteristic()
            .ok()
            .flatten()
            .map(|c| c.offsets.as_slice());
        chi.and_then(|chi| eigen_edge_tangents(tpl, offsets, normal, chi))
            .unwrap_or_else(|| edge_tangents(tpl, offsets, normal))
    });
    let (ds, dt) = (tangents[corners[1] as usize], tangents[corners[3] as usize]);
    let [du, dv] = jac.first(ds, dt, 1.0);
    LimitSample {
        position: inst.limit,
        du,
        dv,
        duu: [0.0; 3],
        duv: [0.0; 3],
        dvv: [0.0; 3],
        normal: inst.normal,
        depth,
        at_irregular_vertex: true,
    }
}

/// Canonical parameters of a region face whose canonical first corner is its own
/// corner `rot`, and the Jacobian composed with that rotation.
fn rotate(rot: u8, s: f64, t: f64, jac: Jacobian) -> (f64, f64, Jacobian) {
    let (p, m): ((f64, f64), [[i8; 2]; 2]) = match rot % 4 {
        0 => ((s, t), [[1, 0], [0, 1]]),
        1 => ((t, 1.0 - s), [[0, 1], [-1, 0]]),
        2 => ((1.0 - s, 1.0 - t), [[-1, 0], [0, -1]]),
        _ => ((1.0 - t, s), [[0, -1], [1, 0]]),
    };
    let mut out = jac.then(m);
    out.exponent -= 1;
    (p.0, p.1, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Edge tangents from the λ eigenspace equal the converged iteration wherever the
    /// iteration converges (valences where μ/λ is well below 1).
    #[test]
    fn eigen_edge_tangents_equal_the_iteration() {
        let schemes: Vec<Box<dyn Scheme>> = vec![
            Box::new(crate::scheme::CatmullClark),
            Box::new(crate::scheme::Bounded::new(0.8).unwrap()),
        ];
        for scheme in &schemes {
            for n in [3, 5, 8, 12] {
                let mesh = crate::shapes::pole(n, 2);
                let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
                for inst in &eval.instances {
                    let chi = inst.characteristic().unwrap().map(|c| c.offsets.clone());
                    let (tpl, offsets, normal) = (&inst.template, &inst.offsets, inst.normal);
                    let Some(fast) =
                        chi.and_then(|chi| eigen_edge_tangents(tpl, offsets, normal, &chi))
                    else {
                        continue;
                    };
                    let slow = edge_tangents(tpl, offsets, normal);
                    for (a, b) in fast.iter().zip(&slow).skip(1) {
                        let d = (0..3).fold(0.0f64, |m, k| m.max((a[k] - b[k]).abs()));
                        assert!(d < 1e-9, "{} n = {n}: {a:?} vs {b:?}", scheme.name());
                    }
                }
            }
        }
    }
}
