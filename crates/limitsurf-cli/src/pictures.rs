//! From limitsurf's meshes and surfaces to limitsurf-render's scenes: the control mesh,
//! a polygonization with its polygon edges, colour values (normal deviation, Gaussian
//! curvature) and the close-up view of an extraordinary vertex.

use anyhow::Result;
use limitsurf::eval::Evaluator;
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::RefineOptions;
use limitsurf::scheme::Scheme;
use limitsurf::tessellate::TriMesh;
use limitsurf_render::{ColorScale, Scene, Values, View};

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
            )
            .into()),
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
    let frame =
        LimitPlan::new(topology, scheme, &RefineOptions::default())?.apply(&mesh.positions)?;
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
