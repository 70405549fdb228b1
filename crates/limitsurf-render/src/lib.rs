//! limitsurf-render: pictures of meshes, headless and deterministic.
//!
//! [`render`] draws a [`Scene`] (triangles, optional normals, the polygon edges to
//! overlay, optional values for a colour map) through a perspective [`Camera`] framed
//! automatically from a [`View`]. It is a CPU z-buffer rasterizer:
//! * near-plane clipping, perspective-correct interpolation;
//! * `flat` shading (each triangle its own normal: shows facets, as a renderer of the
//!   polyhedron would) or `smooth` shading (interpolated per-vertex normals);
//! * the edge overlay, hidden where the surface is in front of it;
//! * a colour map over per-vertex or per-triangle values, with a colour bar;
//! * `supersample`² samples per pixel, box-filtered.
//!
//! Same input, same bytes: plain f64 arithmetic in a fixed order per pixel; bands of
//! rows are rendered in parallel but each writes only its own rows; PNG encoding uses
//! fixed settings. [`Image`] composes pictures into labelled figures; text uses the
//! embedded DejaVu Sans ([`FONT`]).

pub mod camera;
pub mod colormap;
mod figure;
pub mod font;
pub mod image;
mod normalise;
pub mod pictures;
pub mod png_out;
mod raster;
pub mod scene;
mod shade;
pub mod text;
mod triangle;
mod vec3;
pub mod viewer;

pub use camera::{Camera, View};
pub use colormap::ColorScale;
pub use font::FONT;
pub use image::Image;
pub use scene::{Scene, Values};

use raster::{Projector, ScreenEdge, Target};
use triangle::{CamVertex, ScreenTriangle};

/// What went wrong, and whose move it is: [`RenderError::Scene`] and
/// [`RenderError::Options`] are the caller's input; the others are the system's.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("invalid scene: {0}")]
    Scene(String),
    #[error("invalid render options: {0}")]
    Options(String),
    #[error("PNG encoding failed: {0}")]
    Encode(String),
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}

/// How surfaces are shaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Shading {
    /// One normal per triangle.
    Flat,
    /// Per-vertex normals, interpolated.
    #[default]
    Smooth,
}

/// Options of [`render`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct RenderOptions {
    /// Output size in pixels. Default: 800 × 600.
    pub width: u32,
    pub height: u32,
    /// Samples per pixel along each axis (1 to 8). Default: 3.
    pub supersample: u32,
    /// Default: [`Shading::Smooth`].
    pub shading: Shading,
    /// Draw the scene's edges. Default: false.
    pub edges: bool,
    /// Edge width in output pixels. Default: 1.0.
    pub edge_width: f64,
    /// Default: [`View::ThreeQuarter`].
    pub view: View,
    /// Colour-map range and label; `None` picks one from the values (minimum to 99th
    /// percentile, labelled "value"). Ignored without values. Default: `None`.
    pub scale: Option<ColorScale>,
    /// Surface colour without a colour map (sRGB). Default: a light blue-grey.
    pub base_colour: [u8; 3],
    /// Default: white.
    pub background: [u8; 3],
    /// Default: near-black.
    pub edge_colour: [u8; 3],
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 800,
            height: 600,
            supersample: 3,
            shading: Shading::Smooth,
            edges: false,
            edge_width: 1.0,
            view: View::ThreeQuarter,
            scale: None,
            base_colour: [176, 190, 214],
            background: [255, 255, 255],
            edge_colour: [20, 20, 30],
        }
    }
}

impl RenderOptions {
    /// These options at `width` × `height` pixels.
    pub fn with_size(mut self, width: u32, height: u32) -> Self {
        (self.width, self.height) = (width, height);
        self
    }
    /// These options with `shading`.
    pub fn with_shading(mut self, shading: Shading) -> Self {
        self.shading = shading;
        self
    }
    /// These options with the edge overlay on or off.
    pub fn with_edges(mut self, edges: bool) -> Self {
        self.edges = edges;
        self
    }
    /// These options seen from `view`.
    pub fn with_view(mut self, view: View) -> Self {
        self.view = view;
        self
    }
    /// These options with colour-map range `scale`.
    pub fn with_scale(mut self, scale: ColorScale) -> Self {
        self.scale = Some(scale);
        self
    }
    /// These options with `n` × `n` samples per pixel.
    pub fn with_supersample(mut self, n: u32) -> Self {
        self.supersample = n;
        self
    }

    fn validate(&self) -> Result<(), RenderError> {
        let bad = |m: String| Err(RenderError::Options(m));
        if !(16..=8192).contains(&self.width) || !(16..=8192).contains(&self.height) {
            return bad(format!(
                "size {}×{}: each side must be 16 to 8192 pixels",
                self.width, self.height
            ));
        }
        if !(1..=8).contains(&self.supersample) {
            return bad(format!("supersample {}: give 1 to 8", self.supersample));
        }
        if !(self.edge_width > 0.0 && self.edge_width <= 16.0) {
            return bad(format!(
                "edge width {}: give a width in (0, 16] pixels",
                self.edge_width
            ));
        }
        if let View::CloseUp {
            target,
            direction,
            radius,
        } = self.view
        {
            let finite = target.iter().chain(&direction).all(|x| x.is_finite());
            if !(finite && radius > 0.0 && radius.is_finite()) {
                return bad(format!("close-up at {target:?} along {direction:?}, radius {radius}: needs finite values and a positive radius"));
            }
        }
        if let Some(s) = &self.scale {
            if !(s.min.is_finite() && s.max.is_finite() && s.max > s.min) {
                return bad(format!(
                    "colour scale [{}, {}]: needs finite min < max",
                    s.min, s.max
                ));
            }
        }
        Ok(())
    }
}

/// Render `scene` with `options`.
pub fn render(scene: &Scene, options: &RenderOptions) -> Result<Image, RenderError> {
    scene.validate()?;
    options.validate()?;
    let values = match &scene.values {
        Values::None => None,
        Values::PerVertex(v) | Values::PerTriangle(v) => Some(v.as_slice()),
    };
    let scale = values.map(|v| {
        options
            .scale
            .clone()
            .unwrap_or_else(|| ColorScale::of("value", v, 0.99))
    });
    // The colour bar, sized to its labels, at the right; left out of narrow images.
    let bar_image = scale
        .as_ref()
        .map(|s| colormap::color_bar(s, (options.height * 3 / 4).max(64)))
        .filter(|b| options.width >= 2 * b.width + 16);
    let bar = bar_image.as_ref().map_or(0, |b| b.width);
    let view_w = options.width - bar;
    // Everything below works in a frame of about unit size, whatever the scene's scale.
    let frame_of = normalise::Normalise::of(&scene.positions);
    let positions: Vec<[f64; 3]> = scene.positions.iter().map(|&p| frame_of.point(p)).collect();
    let (centre, radius) = scene::bounds_of(&positions);
    let aspect = view_w as f64 / options.height as f64;
    let view = frame_of.view(options.view);
    let camera = Camera::fit(&positions, centre, radius, view, aspect);
    let target = Target {
        width: view_w as usize,
        height: options.height as usize,
        samples: options.supersample as usize,
        background: raster::from_srgb(options.background),
        edge_colour: raster::from_srgb(options.edge_colour),
        edge_half_width: 0.5 * options.edge_width * options.supersample as f64,
        edge_depth_tolerance: 2e-3 * camera.distance(),
    };
    let frame = camera.frame();
    let projector = Projector::new(&camera, &target);
    let cam: Vec<[f64; 3]> = positions
        .iter()
        .map(|&p| camera.to_camera(&frame, p))
        .collect();
    let normals = vertex_normals(scene, &cam, &frame);
    let triangles = screen_triangles(scene, &cam, &normals, &camera, &projector);
    let edges = if options.edges {
        screen_edges(scene, &cam, camera.near, &projector)
    } else {
        Vec::new()
    };
    let per_triangle = matches!(scene.values, Values::PerTriangle(_));
    let light = shade::Light::new(
        raster::from_srgb(options.base_colour),
        scale.clone(),
        per_triangle,
    );
    let rgb = raster::rasterize(
        &target,
        &triangles,
        &edges,
        &light,
        options.shading == Shading::Smooth,
    );
    let view = Image {
        width: view_w,
        height: options.height,
        rgb,
    };
    match bar_image {
        Some(b) => {
            let mut out = Image::filled(options.width, options.height, options.background);
            out.blit(&view, 0, 0);
            out.blit(&b, view_w as i64, (options.height / 8) as i64);
            Ok(out)
        }
        None => Ok(view),
    }
}

/// Camera-space unit normals per vertex: the scene's, or area-weighted triangle normals.
fn vertex_normals(scene: &Scene, cam: &[[f64; 3]], frame: &[[f64; 3]; 3]) -> Vec<[f64; 3]> {
    if let Some(n) = &scene.normals {
        return n
            .iter()
            .map(|&n| raster::normal_to_camera(frame, n))
            .collect();
    }
    let mut sum = vec![[0.0f64; 3]; cam.len()];
    for t in &scene.triangles {
        let p = t.map(|i| cam[i as usize]);
        let n = vec3::cross(vec3::sub(p[1], p[0]), vec3::sub(p[2], p[0]));
        for &i in t {
            sum[i as usize] = vec3::add(sum[i as usize], n);
        }
    }
    sum.into_iter()
        .map(|n| vec3::unit(n).unwrap_or([0.0, 0.0, -1.0]))
        .collect()
}

fn screen_triangles(
    scene: &Scene,
    cam: &[[f64; 3]],
    normals: &[[f64; 3]],
    camera: &Camera,
    projector: &Projector,
) -> Vec<ScreenTriangle> {
    let mut out = Vec::with_capacity(scene.triangles.len());
    for (ti, t) in scene.triangles.iter().enumerate() {
        let value = |i: u32| match &scene.values {
            Values::PerVertex(v) => v[i as usize],
            _ => 0.0,
        };
        let face_value = match &scene.values {
            Values::PerTriangle(v) => v[ti],
            _ => 0.0,
        };
        let corners = t.map(|i| CamVertex {
            p: cam[i as usize],
            n: normals[i as usize],
            value: value(i),
        });
        let flat = raster::flat_normal(corners.map(|c| c.p));
        for v in raster::clip_near(corners, camera.near) {
            out.push(ScreenTriangle {
                s: v.map(|c| projector.project(c.p)),
                v,
                flat,
                face_value,
            });
        }
    }
    out
}

fn screen_edges(
    scene: &Scene,
    cam: &[[f64; 3]],
    near: f64,
    projector: &Projector,
) -> Vec<ScreenEdge> {
    scene
        .edges
        .iter()
        .filter_map(|e| {
            let (mut a, mut b) = (cam[e[0] as usize], cam[e[1] as usize]);
            if a[2] < near && b[2] < near {
                return None;
            }
            // Clip to the near plane.
            let cut = |p: [f64; 3], q: [f64; 3]| {
                let t = (near - p[2]) / (q[2] - p[2]);
                std::array::from_fn(|k| p[k] + t * (q[k] - p[k]))
            };
            if a[2] < near {
                a = cut(a, b);
            } else if b[2] < near {
                b = cut(b, a);
            }
            Some(ScreenEdge {
                a: projector.project(a),
                b: projector.project(b),
            })
        })
        .collect()
}
