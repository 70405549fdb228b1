//! From limitsurf's meshes and surfaces to pictures: the control mesh, a polygonization
//! with its polygon edges, colour values (normal deviation, Gaussian curvature), the
//! close-up view of an extraordinary vertex, and [`picture`], the whole of
//! `limitsurf render` (which the Python package's `render` calls too).

use crate::{render, ColorScale, Image, RenderOptions, Scene, Shading, Values, View};
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::limit::{LimitFrame, LimitPlan};
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::RefineOptions;
use limitsurf::scheme::Scheme;
use limitsurf::tessellate::{tessellate, Method, TessellateOptions, TriMesh};
use limitsurf::Result;

/// What a colour map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Colouring {
    /// Each triangle's normal deviation from the exact limit normal, degrees.
    Deviation,
    /// Gaussian curvature of the exact limit surface at each vertex.
    Curvature,
}

impl Colouring {
    pub fn parse(text: &str) -> Result<Colouring> {
        match text {
            "deviation" => Ok(Colouring::Deviation),
            "curvature" => Ok(Colouring::Curvature),
            _ => Err(limitsurf::Error::invalid(
                "--color",
                format!("unknown colour map {text:?}; one of deviation, curvature"),
            )),
        }
    }
}

/// The control mesh: its faces as triangle fans, its polygon edges.
pub fn control_mesh(mesh: &PolyMesh) -> Scene {
    let positions = mesh
        .positions
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    Scene::from_polygons(positions, &mesh.face_sizes, &mesh.face_vertices)
}

/// A polygonization with its per-vertex normals and polygon edges.
pub fn polygonization(t: &TriMesh) -> Scene {
    let positions = (0..t.vertex_count()).map(|i| t.position(i)).collect();
    let normals = t
        .normals
        .chunks_exact(3)
        .map(|n| [n[0], n[1], n[2]])
        .collect();
    let mut scene = Scene::new(positions, t.triangles.clone());
    scene.normals = Some(normals);
    scene.edges = t.polygon_edges();
    scene
}

/// The values and colour scale of `colouring` on polygonization `t`.
pub fn colour_values(
    colouring: Colouring,
    t: &TriMesh,
    surface: &Evaluator,
) -> Result<(Values, ColorScale)> {
    match colouring {
        Colouring::Deviation => {
            let d = limitsurf::metrics::normal_deviations(t, surface)?;
            let top = d.iter().copied().fold(0.0f64, f64::max).max(1e-3);
            let scale = ColorScale {
                label: "normal deviation (°)".into(),
                min: 0.0,
                max: top,
            };
            Ok((Values::PerTriangle(d), scale))
        }
        Colouring::Curvature => {
            let points: Vec<(usize, f64, f64)> = t
                .provenance
                .iter()
                .map(|p| (p.face as usize, p.u, p.v))
                .collect();
            let k: Vec<f64> = surface
                .evaluate_many(&points)
                .into_iter()
                .map(|s| s.map(|s| s.curvatures().0))
                .collect::<limitsurf::Result<_>>()?;
            let scale = symmetric_scale("Gaussian curvature K", &k);
            Ok((Values::PerVertex(k), scale))
        }
    }
}

/// A range over the 1st to 99th percentiles of the finite values.
fn symmetric_scale(label: &str, values: &[f64]) -> ColorScale {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return ColorScale {
            label: label.into(),
            min: 0.0,
            max: 1.0,
        };
    }
    let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    let (lo, hi) = (at(0.01), at(0.99));
    ColorScale {
        label: label.into(),
        min: lo,
        max: if hi > lo { hi } else { lo + 1.0 },
    }
}

/// An extraordinary vertex to look at: the first interior vertex of valence other
/// than 4, else the first irregular boundary vertex, else vertex 0.
pub fn focus_vertex(topology: &Topology) -> usize {
    let n = topology.vertex_count();
    let interior = (0..n).find(|&v| !topology.is_boundary_vertex(v) && topology.valence(v) != 4);
    let boundary = (0..n).find(|&v| topology.is_boundary_vertex(v) && topology.valence(v) != 3);
    interior.or(boundary).unwrap_or(0)
}

/// The close-up of vertex `v`'s limit point along its limit normal, `zoom` times the
/// size of its level-`levels` faces (their farthest far corner's limit point; for
/// non-quad faces, 2⁻ⁿ of the farthest limit point of its neighbours).
pub fn close_up(
    mesh: &PolyMesh,
    topology: &Topology,
    scheme: &dyn Scheme,
    surface: &Evaluator,
    v: usize,
    levels: u32,
    zoom: f64,
) -> Result<View> {
    let frame = limit_frame(mesh, topology, scheme)?;
    close_up_in(&frame, topology, surface, v, levels, zoom)
}

/// The limit positions and normals of `mesh`'s vertices, what [`close_up_in`] frames.
pub fn limit_frame(
    mesh: &PolyMesh,
    topology: &Topology,
    scheme: &dyn Scheme,
) -> Result<LimitFrame> {
    LimitPlan::new(topology, scheme, &RefineOptions::default())?.apply(&mesh.positions)
}

/// [`close_up`] in a [`limit_frame`] computed once, for many vertices.
pub fn close_up_in(
    frame: &LimitFrame,
    topology: &Topology,
    surface: &Evaluator,
    v: usize,
    levels: u32,
    zoom: f64,
) -> Result<View> {
    let at = |i: usize| {
        [
            frame.positions[3 * i],
            frame.positions[3 * i + 1],
            frame.positions[3 * i + 2],
        ]
    };
    let target = at(v);
    let direction = [
        frame.normals[3 * v],
        frame.normals[3 * v + 1],
        frame.normals[3 * v + 2],
    ];
    // Scaled by the largest component, so that cages at 1e-200 or 1e200 neither
    // underflow nor overflow the squares.
    let dist = |p: [f64; 3]| {
        let d: [f64; 3] = std::array::from_fn(|i| p[i] - target[i]);
        let m = d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if m == 0.0 || !m.is_finite() {
            return m;
        }
        m * d.iter().map(|x| (x / m).powi(2)).sum::<f64>().sqrt()
    };
    let h = 0.5f64.powi(levels as i32);
    let mut reach = 0.0f64;
    for f in 0..topology.face_count() {
        let face = topology.face(f);
        let Some(k) = face.iter().position(|&x| x as usize == v) else {
            continue;
        };
        if face.len() == 4 {
            let corner = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)][k];
            let toward = |c: f64| if c == 0.0 { h } else { 1.0 - h };
            let far = surface.evaluate(f, toward(corner.0), toward(corner.1))?;
            reach = reach.max(dist(far.position));
        } else {
            for &w in face {
                reach = reach.max(h * dist(at(w as usize)));
            }
        }
    }
    // A degenerate neighbourhood (every far point on the target) still gets a view,
    // at a size relative to the cage's.
    if reach <= 0.0 {
        reach = 1e-9
            * (0..frame.positions.len() / 3)
                .map(|i| dist(at(i)))
                .fold(0.0, f64::max);
    }
    Ok(View::CloseUp {
        target,
        direction,
        radius: zoom * reach.max(f64::MIN_POSITIVE),
    })
}

/// What [`picture`] draws: the control mesh, or a polygonization (optionally coloured),
/// from a view, at a size. The defaults are `limitsurf render`'s.
#[derive(Debug, Clone)]
pub struct Picture {
    /// The polygonization to draw; `None` draws the control mesh.
    pub method: Option<Method>,
    /// Its levels, rules and ring density.
    pub tessellation: TessellateOptions,
    /// `three-quarter`, `top`, `side` or `close-up` (on `focus`).
    pub view: String,
    /// The base vertex a close-up looks at; `None`: the first extraordinary vertex.
    pub focus: Option<usize>,
    /// `None`: smooth for a polygonization, flat for the control mesh.
    pub shading: Option<Shading>,
    pub edges: bool,
    /// A colour map (needs a method).
    pub colouring: Option<Colouring>,
    pub width: u32,
    pub height: u32,
    pub supersample: u32,
}

impl Default for Picture {
    fn default() -> Self {
        Picture {
            method: None,
            tessellation: TessellateOptions::default(),
            view: "three-quarter".into(),
            focus: None,
            shading: None,
            edges: false,
            colouring: None,
            width: 800,
            height: 600,
            supersample: 3,
        }
    }
}

/// The picture of `mesh` under `scheme` that `request` describes, with the number of
/// triangles drawn.
pub fn picture(mesh: &PolyMesh, scheme: &dyn Scheme, request: &Picture) -> Result<(Image, usize)> {
    if request.colouring.is_some() && request.method.is_none() {
        return Err(limitsurf::Error::invalid(
            "--color",
            "a colour map needs --method",
        ));
    }
    let topology = Topology::new(mesh)?;
    let rules = request.tessellation.refine_options();
    let needs_surface = request.method.is_some() || request.view == "close-up";
    let surface = needs_surface
        .then(|| Evaluator::new(mesh, scheme, &EvalOptions::default().with_rules(&rules)))
        .transpose()?;
    let view = match (request.view.as_str(), &surface) {
        ("three-quarter", _) => View::ThreeQuarter,
        ("top", _) => View::Top,
        ("side", _) => View::Side,
        ("close-up", Some(s)) => {
            let v = match request.focus {
                Some(v) if v >= topology.vertex_count() => {
                    return Err(limitsurf::Error::invalid(
                        "--focus",
                        format!(
                            "vertex {v} does not exist; the mesh has {}",
                            topology.vertex_count()
                        ),
                    ))
                }
                Some(v) => v,
                None => focus_vertex(&topology),
            };
            let levels = request.tessellation.levels;
            close_up(mesh, &topology, scheme, s, v, levels, 2.5)?
        }
        (v, _) => {
            return Err(limitsurf::Error::invalid(
                "--view",
                format!("unknown view {v:?}; one of {}", View::NAMES.join(", ")),
            ))
        }
    };
    let polygons = request
        .method
        .map(|m| tessellate(mesh, scheme, m, &request.tessellation))
        .transpose()?;
    let mut scene = match &polygons {
        None => control_mesh(mesh),
        Some(t) => polygonization(t),
    };
    let shading = request.shading.unwrap_or(if polygons.is_some() {
        Shading::Smooth
    } else {
        Shading::Flat
    });
    let mut options = RenderOptions::default()
        .with_size(request.width, request.height)
        .with_supersample(request.supersample)
        .with_shading(shading)
        .with_edges(request.edges)
        .with_view(view);
    if let (Some(c), Some(t), Some(s)) = (request.colouring, &polygons, &surface) {
        let (values, scale) = colour_values(c, t, s)?;
        scene.values = values;
        options = options.with_scale(scale);
    }
    let image =
        render(&scene, &options).map_err(|e| limitsurf::Error::invalid("render", e.to_string()))?;
    Ok((image, scene.triangles.len()))
}
