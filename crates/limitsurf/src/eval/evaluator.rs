//! The reusable evaluator: built once per surface, then queried at any (face, u, v).

use super::adaptive::isolate_adaptive;
use super::face_point::{Coord, FacePoint};
use super::isolation::{isolate, spline_nets, FaceKind, Instance};
use super::layer::Layer;
use super::locate::Cells;
use super::param::{Jacobian, QuadMap, SubFaces};
use super::sampling::{finish_pending, finish_shallow, sample_from, vertex_sample, Pending};
use super::template::{Step, Template, RINGS};
use super::{Derivatives, EvalOptions, Isolation, LimitSample};
use crate::limit::pow2;
use crate::mesh::{PolyMesh, Topology};
use crate::refine::internal::{is_semi_sharp, LevelSharpness};
use crate::refine::RefinementPlan;
use crate::scheme::{BoundaryInterpolation, Scheme};
use crate::{Error, Result};
use std::sync::Arc;

/// Most uniform steps the evaluator takes to separate irregular vertices.
pub const MAX_ISOLATION_LEVELS: usize = 6;

/// Deepest level a point is refined to. Below 2⁻¹⁰²⁰ from an irregular vertex the
/// point is evaluated at the corner of its level-1020 patch: the subnormal range of f64
/// carries no further parameter information that a position could resolve.
pub const MAX_DEPTH: u32 = 1100;

/// Exact limit evaluation of one surface (mesh, scheme, rules).
///
/// Building refines the mesh until its irregular vertices are far enough apart that
/// each sees only regular quads within five rings (up to [`MAX_ISOLATION_LEVELS`]
/// steps), and precomputes one template per distinct configuration (the module docs
/// say what a template is). On an untagged cage the refinement is feature-adaptive:
/// each level refines only the faces near features still being separated
/// (`eval/adaptive.rs`), so memory grows with the features, not with the cage. With
/// sharpness, holes, the boundary rule `none` or smooth triangles it is uniform (on a
/// cage with semi-sharp creases or corners, first until their sharpness has run out).
/// Queries never refine anything: regular faces are B-spline patches, and near an
/// irregular vertex a point at depth k costs k products with a small sparse matrix.
#[derive(Debug, Clone)]
pub struct Evaluator {
    base_offsets: Vec<u32>,
    /// Every level of a feature-adaptive isolation (indexed by level), or the one
    /// level of a uniform isolation.
    pub(super) layers: Vec<Layer>,
    /// With a uniform isolation, the paths to its level.
    pub(super) uniform: Option<UniformRoute>,
    pub(super) instances: Vec<Instance>,
    /// Second derivatives wanted ([`Derivatives::Second`]).
    pub(super) second: bool,
}

/// Paths to a uniformly isolated level from a base quad and from an n-gon's sub-face.
#[derive(Debug, Clone)]
pub(super) struct UniformRoute {
    pub quad_cells: Cells,
    pub sub_cells: Cells,
}

impl Evaluator {
    /// The evaluator of `mesh` under `scheme`.
    pub fn new(mesh: &PolyMesh, scheme: &dyn Scheme, options: &EvalOptions) -> Result<Self> {
        // A non-manifold cage: its manifold copy has the same faces and surface.
        let (copy, base) = crate::mesh::manifold_topology(mesh)?;
        let mesh = copy.as_ref().unwrap_or(mesh);
        let refine = options.refine_options();
        let state = LevelSharpness::base(&base, options.boundary);
        let smooth_triangles =
            options.triangles == crate::mesh::TriangleSubdivision::Smooth && !base.is_all_quads();
        let tagged = !state.is_plain(&base) || smooth_triangles;
        let second = options.derivatives == Derivatives::Second;
        // Semi-sharp sharpness must run out before the surface is self-similar anywhere.
        // An all-quad cage may already be isolated as it is (a regular torus, or EVs five
        // rings apart): then no level is refined at all, a quarter of the memory and
        // patches four times larger, so fewer cache misses per point.
        let first = if tagged {
            decay_levels(&state).max(1)
        } else if base.is_all_quads() {
            0
        } else {
            1
        };
        // Templates and nets read `none` as edge-only: it only makes faces holes.
        let local = match options.boundary {
            BoundaryInterpolation::None => refine
                .clone()
                .with_boundary(BoundaryInterpolation::EdgeOnly),
            _ => refine.clone(),
        };
        let adaptive = options.isolation == Isolation::Adaptive;
        if adaptive && !tagged && options.boundary != BoundaryInterpolation::None {
            let adaptive = isolate_adaptive(
                &base,
                &mesh.positions,
                scheme,
                &refine,
                MAX_ISOLATION_LEVELS,
            )?;
            if let Some(a) = adaptive {
                return Ok(Evaluator {
                    base_offsets: base.face_offsets().to_vec(),
                    layers: a.layers,
                    uniform: None,
                    instances: a.instances,
                    second,
                });
            }
        }
        for level in first..first + MAX_ISOLATION_LEVELS {
            check_isolation_size(&base, level, first, options.max_faces)?;
            let plan = RefinementPlan::new(&base, scheme, level, &refine)?;
            let sharp = plan.sharpness(level);
            if sharp.is_some_and(has_semi_sharp) {
                continue;
            }
            let positions = plan.refine_positions(&mesh.positions)?;
            let topology = plan.topology(level);
            if let Some((mut kinds, instances)) =
                isolate(topology, &positions, scheme, &local, sharp, level as u32)?
            {
                let (nets, phantom_nets) =
                    spline_nets(topology, &mut kinds, local.boundary, sharp, false)?;
                let layer = Layer {
                    level: level as u32,
                    positions,
                    kinds,
                    nets,
                    phantom_nets,
                    holes: plan.holes(level).map(<[bool]>::to_vec).unwrap_or_default(),
                };
                return Ok(Evaluator {
                    base_offsets: base.face_offsets().to_vec(),
                    layers: vec![layer],
                    uniform: Some(UniformRoute {
                        quad_cells: Cells::new(level),
                        sub_cells: Cells::new(level.saturating_sub(1)),
                    }),
                    instances,
                    second,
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

    /// Levels taken to isolate irregular vertices (the deepest, under feature-adaptive
    /// isolation).
    pub fn isolation_level(&self) -> usize {
        self.layers.last().map_or(0, |l| l.level as usize)
    }

    /// Faces kept over all levels of the isolation (the base cage's included), a
    /// measure of its memory.
    pub fn isolation_faces(&self) -> usize {
        self.layers.iter().map(|l| l.kinds.len()).sum()
    }

    /// Vertices kept over all levels of the isolation (the base cage's included).
    pub fn isolation_vertices(&self) -> usize {
        self.layers.iter().map(|l| l.positions.len() / 3).sum()
    }

    /// True when the isolation was feature-adaptive rather than uniform.
    pub fn is_adaptive(&self) -> bool {
        self.uniform.is_none()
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
        self.evaluate_at(&self.face_point(face, u, v)?)
    }

    /// The limit surface at a point given relative to a corner of its face (exact at
    /// any depth next to any corner; [`FacePoint`]).
    pub fn evaluate_at(&self, point: &FacePoint) -> Result<LimitSample> {
        match self.descend(point)? {
            Descent::Done(sample) => Ok(sample),
            Descent::Pending(p) => {
                let inst = &self.instances[p.instance as usize];
                Ok(finish_pending(inst, &p, self.second))
            }
        }
    }

    /// The characteristic map of the extraordinary vertex whose region holds
    /// (face, u, v): `position` is (x, y, 0) in the map's plane (spoke neighbours of the
    /// net on the unit circle at 2πi/n), `du`, `dv` its derivatives. `None` outside the
    /// regions of interior EVs (the faces within two rings of them at the isolation
    /// level) and where the subdominant eigenvalue is not real and double.
    pub fn characteristic_map(&self, face: usize, u: f64, v: f64) -> Result<Option<LimitSample>> {
        self.characteristic_map_at(&self.face_point(face, u, v)?)
    }

    /// [`Evaluator::characteristic_map`] at a [`FacePoint`].
    pub fn characteristic_map_at(&self, point: &FacePoint) -> Result<Option<LimitSample>> {
        let (layer, f, s, t, jac) = self.locate(point)?;
        let FaceKind::Region {
            instance,
            face: phi,
            rot,
        } = self.layers[layer].kinds[f]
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
                Descent::Pending(p) => finish_pending(chart, &p, self.second),
            },
        ))
    }

    /// Locate the point on its level and descend through its region.
    #[inline]
    pub(super) fn descend(&self, point: &FacePoint) -> Result<Descent> {
        let (layer, f, s, t, jac) = self.locate(point)?;
        let layer = &self.layers[layer];
        if layer.is_hole(f) {
            return Err(Error::invalid(
                format!("face {}", point.face),
                "is a hole (a tagged hole, or a boundary face under the boundary rule \
                 none): it has no limit surface",
            ));
        }
        let kind = layer.kinds[f];
        if let Some(values) = layer.patch_values(kind, s.value(), t.value(), self.second) {
            return Ok(Descent::Done(sample_from(
                [0.0; 3],
                &values,
                jac,
                0,
                layer.level,
                self.second,
            )));
        }
        match kind {
            FaceKind::Region {
                instance,
                face: phi,
                rot,
            } => {
                let (s, t, jac) = rotate(rot, s, t, jac);
                Ok(self.descend_region(instance, phi as usize, s, t, jac))
            }
            _ => Err(Error::Internal(format!(
                "face {f} of level {} was never classified",
                layer.level
            ))),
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
                return Descent::Done(vertex_sample(
                    inst,
                    phi,
                    jac,
                    inst.level + steps,
                    self.second,
                ));
            }
            // A face that is its own child at the vertex: the k steps that stay there
            // at once (each doubles s and t exactly and keeps the Jacobian's matrix, so
            // this is bit for bit the same as k single steps, without the loop).
            if tpl.stays_at_centre(phi) {
                let k = corner_steps(s, t).min(MAX_DEPTH - steps);
                if k > 0 {
                    // Two exact factors: 2^k alone overflows for subnormal points.
                    let (a, b) = (pow2((k / 2) as i32), pow2((k - k / 2) as i32));
                    (s, t) = (s * a * b, t * a * b);
                    jac.exponent += k as i32;
                    steps += k;
                    continue;
                }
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
                        depth: inst.level + steps,
                    };
                    if steps == 1 {
                        return Descent::Done(finish_shallow(inst, &pending, self.second));
                    }
                    return Descent::Pending(pending);
                }
            }
        }
    }

    /// (face, u, v) as a [`FacePoint`]: a quad's square, or the n-gon sub-face that
    /// holds it.
    pub(super) fn face_point(&self, face: usize, u: f64, v: f64) -> Result<FacePoint> {
        let size = self.face_size(face)?;
        if size == 4 {
            if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
                return Err(Error::invalid(
                    format!("face {face}"),
                    format!("(u, v) = ({u}, {v}) is outside [0, 1]²"),
                ));
            }
            return Ok(FacePoint::near_corner(face, None, 0, u, v));
        }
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
        Ok(FacePoint::near_corner(face, Some(sub), 0, s, t))
    }

    /// First face of the level below base face `face` (its children, or its n-gon's
    /// sub-faces).
    pub(super) fn base_offset(&self, face: usize) -> usize {
        self.base_offsets[face] as usize
    }

    /// Number of sides of base face `face`, or an error naming it.
    pub(super) fn face_size(&self, face: usize) -> Result<usize> {
        let n = self.face_count();
        if face >= n {
            return Err(Error::invalid(
                format!("face {face}"),
                format!("no such face: the mesh has {n} faces (0-based)"),
            ));
        }
        Ok((self.base_offsets[face + 1] - self.base_offsets[face]) as usize)
    }
}

/// Refuse an isolating refinement of `level` levels beyond `max_faces`, saying why the
/// evaluator needs that many (`first`: the levels semi-sharp sharpness needs).
fn check_isolation_size(base: &Topology, level: usize, first: usize, max_faces: u64) -> Result<()> {
    let faces = base.corner_count() as f64 * 4f64.powi(level as i32 - 1);
    if faces <= max_faces as f64 {
        return Ok(());
    }
    let why = if first > 1 {
        format!(
            "semi-sharp sharpness runs out after {first} uniform levels, and exact \
             evaluation isolates after that"
        )
    } else {
        "exact evaluation isolates its irregular vertices by uniform refinement".to_string()
    };
    Err(Error::Unsupported(format!(
        "{why}: {level} levels of this {}-face cage would make {faces:.3e} faces, over the \
         limit of {max_faces} (EvalOptions::max_faces); evaluate a coarser cage or lower the \
         sharpness",
        base.face_count()
    )))
}

/// Levels after which no semi-sharp sharpness of `state` is left: every step takes at
/// least 1 from each (under both crease methods).
fn decay_levels(state: &LevelSharpness) -> usize {
    let finite = |s: f32| {
        if is_semi_sharp(s) {
            s.ceil() as usize
        } else {
            0
        }
    };
    state
        .edges
        .iter()
        .chain(&state.vertices)
        .map(|&s| finite(s))
        .max()
        .unwrap_or(0)
}

fn has_semi_sharp(state: &LevelSharpness) -> bool {
    state
        .edges
        .iter()
        .chain(&state.vertices)
        .any(|&s| is_semi_sharp(s))
}

/// Quadrant-0 steps before (s, t) leaves the quadrant at the corner: the k with
/// max(s, t)·2^k in [½, 1) (zero when it is already there; [`MAX_DEPTH`] at the corner
/// itself).
fn corner_steps(s: f64, t: f64) -> u32 {
    let m = s.max(t);
    if m >= 0.5 {
        return 0;
    }
    if m >= f64::MIN_POSITIVE {
        // m = f·2^e with f in [1, 2): m·2^(−e−1) is in [½, 1).
        let e = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
        return (-e - 1) as u32;
    }
    if m <= 0.0 {
        return MAX_DEPTH;
    }
    // Subnormal: count the doublings (exact, and rare enough not to matter).
    let (mut m, mut k) = (m, 0);
    while m < 0.5 {
        m *= 2.0;
        k += 1;
    }
    k
}

/// Stands in for a sample until its iteration has run.
pub(super) const PLACEHOLDER: LimitSample = LimitSample {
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
pub(super) enum Descent {
    Done(LimitSample),
    Pending(Pending),
}

/// Canonical parameters of a region face whose canonical first corner is its own
/// corner `rot`, and the Jacobian composed with that rotation.
fn rotate(rot: u8, s: Coord, t: Coord, jac: Jacobian) -> (f64, f64, Jacobian) {
    let (p, m): ((Coord, Coord), [[i8; 2]; 2]) = match rot % 4 {
        0 => ((s, t), [[1, 0], [0, 1]]),
        1 => ((t, s.flip()), [[0, 1], [-1, 0]]),
        2 => ((s.flip(), t.flip()), [[-1, 0], [0, -1]]),
        _ => ((t.flip(), s), [[0, -1], [1, 0]]),
    };
    let mut out = jac.then(m);
    out.exponent -= 1;
    // The region's EV is at its origin: the values next to it are exact.
    (p.0.value(), p.1.value(), out)
}

#[cfg(test)]
mod tests {
    use super::super::edge_tangents::{edge_tangents, eigen_edge_tangents};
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
