//! Isolation: the irregular vertices of a refined level, the templates of their
//! regions, and the B-spline nets of every other face. On a level with infinitely
//! sharp features (and no semi-sharp ones left), a vertex is irregular unless every
//! face has a regular patch corner there ([`super::sectors`]), and nets and templates
//! follow the sharp rules.

use super::characteristic::{characteristic_net, widened};
use super::iteration::{combine, DepthCache};
use super::net::{control_net, Net};
use super::sectors;
use super::tagged_region::tag_key;
use super::template::{Row, Template, RINGS};
use crate::limit::unit_cross;
use crate::mesh::{Region, Topology};
use crate::refine::internal::LevelSharpness;
use crate::refine::RefineOptions;
use crate::scheme::{BoundaryInterpolation, Scheme};
use crate::{Error, Result};
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::{Arc, OnceLock};

/// How a face of the isolated level is evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum FaceKind {
    /// Not yet classified (only while building).
    Regular,
    /// A hole: no surface.
    Hole,
    /// A bicubic B-spline patch of its own net, `nets[net]` (all points real).
    Spline { net: u32 },
    /// A B-spline patch whose net has phantom points beyond a boundary,
    /// `phantom_nets[net]`.
    Phantom { net: u32 },
    /// Face `face` of the region of irregular vertex `instance`, its canonical first
    /// corner being its own corner `rot`.
    Region { instance: u32, face: u32, rot: u8 },
    /// Refined further (feature-adaptive isolation): its child at corner c is face
    /// `first + c` of the next level.
    Refined { first: u32 },
    /// Kept for its neighbours' sake only (feature-adaptive isolation): no point lands
    /// here.
    Unused,
}

/// A `first` not yet known: the face's children are numbered once the level is cut.
pub(super) const UNNUMBERED: u32 = u32::MAX;

/// One irregular vertex: its template and its points.
#[derive(Debug, Clone)]
pub(super) struct Instance {
    pub template: Arc<Template>,
    pub limit: [f64; 3],
    pub normal: [f64; 3],
    /// Points within two rings minus the limit point.
    pub offsets: Vec<[f64; 3]>,
    /// Points within three rings.
    pub points: Vec<[f64; 3]>,
    /// Unit tangents at the vertex of its edges, per 1-ring vertex (computed on first
    /// use: [`super::edge_tangents`]).
    pub tangents: OnceLock<Vec<[f64; 3]>>,
    /// The instance of the characteristic net (computed on first use). It depends on
    /// the template alone, so every instance of one template shares it (and its
    /// iterated nets).
    pub chart: Chart,
    /// Its iterated nets by depth (kept for high valences only).
    pub depths: DepthCache,
    /// The level whose vertex it is (its samples' depths count from there).
    pub level: u32,
}

/// A characteristic-net instance shared by the instances of one template.
pub(super) type Chart = Arc<OnceLock<Option<Box<Instance>>>>;

impl Instance {
    /// The characteristic map's net as an instance of the same template: offsets are the
    /// eigenvectors (the limit point is the origin), three-ring points the widened net.
    pub(super) fn characteristic(&self) -> Result<Option<&Instance>> {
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
                level: self.level,
            })
        });
        Ok(self.chart.get_or_init(|| built).as_deref())
    }
}

/// The irregular vertices of `t`, their templates and the faces they claim; `None`
/// when they are not yet isolated.
/// With `sharp`, `t`'s sharpness (all infinite or zero).
#[allow(clippy::type_complexity)]
pub(super) fn isolate(
    t: &Topology,
    positions: &[f64],
    scheme: &dyn Scheme,
    options: &RefineOptions,
    sharp: Option<&LevelSharpness>,
    level: u32,
) -> Result<Option<(Vec<FaceKind>, Vec<Instance>)>> {
    let marked: Vec<bool> = (0..t.vertex_count())
        .into_par_iter()
        .map(|v| match sharp {
            Some(state) => sectors::is_irregular(t, state, v),
            None => is_irregular(t, v, options.boundary),
        })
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
    let mut cache = TemplateCache::default();
    let refs: Vec<&Region> = regions.iter().collect();
    let templates = cache.templates(&refs, t, scheme, options, sharp)?;
    if templates.iter().any(Option::is_none) {
        return Ok(None);
    }
    let mut kinds = vec![FaceKind::Regular; t.face_count()];
    let mut instances = Vec::with_capacity(regions.len());
    for (k, (region, built)) in regions.iter().zip(templates).enumerate() {
        let (template, chart) = built.expect("checked above");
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
        instances.push(instance_of(template, &chart, region, positions, level));
    }
    Ok(Some((kinds, instances)))
}

/// A template with the characteristic-net slot its instances share.
pub(super) type Shared = (Arc<Template>, Chart);

/// Templates by configuration, built once each (also across the levels of a
/// feature-adaptive isolation).
#[derive(Default)]
pub(super) struct TemplateCache {
    built: HashMap<Vec<u32>, Option<Shared>>,
}

impl TemplateCache {
    /// The template of each region of `t` (`None` where the configuration does not
    /// reproduce itself one level down).
    pub(super) fn templates(
        &mut self,
        regions: &[&Region],
        t: &Topology,
        scheme: &dyn Scheme,
        options: &RefineOptions,
        sharp: Option<&LevelSharpness>,
    ) -> Result<Vec<Option<Shared>>> {
        let keys: Vec<Vec<u32>> = regions
            .par_iter()
            .map(|r| {
                // Regions share a template only with the same sharp features too.
                let mut key = r.key();
                if let Some(state) = sharp {
                    key.extend(tag_key(r, t, state));
                }
                key
            })
            .collect();
        let mut missing: Vec<(&Vec<u32>, &Region)> = Vec::new();
        let mut queued = std::collections::HashSet::new();
        for (key, r) in keys.iter().zip(regions) {
            if !self.built.contains_key(key) && queued.insert(key) {
                missing.push((key, r));
            }
        }
        let built: Vec<Option<Template>> = missing
            .par_iter()
            .map(|(_, r)| Template::build(r, scheme, options, sharp.map(|s| (t, s))))
            .collect::<Result<_>>()?;
        for ((key, _), template) in missing.into_iter().zip(built) {
            let shared = template.map(|tpl| (Arc::new(tpl), Chart::default()));
            self.built.insert(key.clone(), shared);
        }
        Ok(keys.iter().map(|k| self.built[k].clone()).collect())
    }
}

/// The nets of every face not claimed by an irregular vertex, built once: plain indices
/// where all 16 points are mesh vertices, combinations where some are phantoms.
/// With `sharp`, `t`'s sharpness: its holes get no net. A face without a regular net is
/// an error, or with `refine_others` marked [`FaceKind::Refined`] (children unnumbered).
pub(super) fn spline_nets(
    t: &Topology,
    kinds: &mut [FaceKind],
    boundary: BoundaryInterpolation,
    sharp: Option<&LevelSharpness>,
    refine_others: bool,
) -> Result<(Vec<[u32; 16]>, Vec<Net>)> {
    if let Some(state) = sharp {
        for (kind, &hole) in kinds.iter_mut().zip(&state.holes) {
            if hole && *kind == FaceKind::Regular {
                *kind = FaceKind::Hole;
            }
        }
    }
    // Built compactly, in parallel: a plain net is 16 indices (a general one, ten
    // times that size, is boxed), so the transient list stays small beside the mesh.
    let built: Vec<Option<Built>> = kinds
        .par_iter()
        .enumerate()
        .map(|(f, kind)| match kind {
            FaceKind::Regular => match control_net(t, f, 0, boundary, sharp) {
                Some(net) => Ok(Some(Built::of(net))),
                None if refine_others => Ok(Some(Built::Irregular)),
                None => Err(Error::Internal(format!(
                    "face {f} of the isolated level is not regular"
                ))),
            },
            _ => Ok(None),
        })
        .collect::<Result<_>>()?;
    let mut nets = Vec::new();
    let mut phantom_nets = Vec::new();
    for (kind, net) in kinds.iter_mut().zip(built) {
        match net {
            None => {}
            Some(Built::Plain(points)) => {
                nets.push(points);
                *kind = FaceKind::Spline {
                    net: (nets.len() - 1) as u32,
                };
            }
            Some(Built::Phantom(net)) => {
                phantom_nets.push(*net);
                *kind = FaceKind::Phantom {
                    net: (phantom_nets.len() - 1) as u32,
                };
            }
            Some(Built::Irregular) => *kind = FaceKind::Refined { first: UNNUMBERED },
        }
    }
    Ok((nets, phantom_nets))
}

/// A regular face's net: plain control points, or combinations (phantom points); or
/// none (a face to refine further).
enum Built {
    Plain([u32; 16]),
    Phantom(Box<Net>),
    Irregular,
}

impl Built {
    fn of(net: Net) -> Built {
        let plain = net
            .iter()
            .flatten()
            .all(|c| c.len == 1 && c.weights[0] == 1.0);
        if plain {
            Built::Plain(std::array::from_fn(|k| net[k / 4][k % 4].points[0]))
        } else {
            Built::Phantom(Box::new(net))
        }
    }
}

/// True when a vertex marked in `marked` other than `v` lies within `rings` vertex rings
/// of `v` (ring r: the corners of faces at ring r, ring 1 being `v`'s own faces).
pub(super) fn crowded(t: &Topology, v: usize, marked: &[bool], rings: u8) -> bool {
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

/// A vertex that is not the regular corner of B-spline patches (untagged rules).
pub(super) fn is_irregular(t: &Topology, v: usize, boundary: BoundaryInterpolation) -> bool {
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

/// The instance of `template` at `region`'s centre, a vertex of `level`.
pub(super) fn instance_of(
    template: Arc<Template>,
    chart: &Chart,
    region: &Region,
    positions: &[f64],
    level: u32,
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
        level,
    }
}
