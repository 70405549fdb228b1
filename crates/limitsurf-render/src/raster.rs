//! The z-buffer rasterizer: near-plane clipping, perspective-correct interpolation,
//! supersampling, deferred shading and the edge overlay, in horizontal bands rendered
//! in parallel.
//!
//! Determinism: every band draws its triangles and edges in scene order with strict
//! depth tests (the first of two equal depths wins), so a pixel's value does not depend
//! on how the bands are scheduled.

use crate::camera::Camera;
use crate::shade::{shade, Light};
use crate::triangle::{CamVertex, ScreenTriangle};
use crate::vec3::{cross, scale, sub, unit};
use rayon::prelude::*;

/// Output rows per band.
const BAND_ROWS: usize = 8;

/// A projected edge segment: screen x, y and depth at both ends.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ScreenEdge {
    pub a: [f64; 3],
    pub b: [f64; 3],
}

/// The sample grid and how to turn samples into pixels.
pub(crate) struct Target {
    pub width: usize,
    pub height: usize,
    pub samples: usize,
    pub background: [f32; 3],
    pub edge_colour: [f32; 3],
    /// Half the edge width, in samples.
    pub edge_half_width: f64,
    /// Depth tolerance of the edge test, in camera units.
    pub edge_depth_tolerance: f64,
}

/// Project camera-space points onto the sample grid.
pub(crate) struct Projector {
    focal: f64,
    cx: f64,
    cy: f64,
}

impl Projector {
    pub fn new(camera: &Camera, target: &Target) -> Self {
        let h = (target.height * target.samples) as f64;
        Projector {
            focal: 0.5 * h / (camera.fov_y_deg.to_radians() * 0.5).tan(),
            cx: 0.5 * (target.width * target.samples) as f64,
            cy: 0.5 * h,
        }
    }

    pub fn project(&self, p: [f64; 3]) -> [f64; 3] {
        [
            self.cx + self.focal * p[0] / p[2],
            self.cy - self.focal * p[1] / p[2],
            p[2],
        ]
    }
}

/// Clip a camera-space triangle to z ≥ `near`: 0, 1 or 2 triangles.
pub(crate) fn clip_near(v: [CamVertex; 3], near: f64) -> Vec<[CamVertex; 3]> {
    let inside = |c: &CamVertex| c.p[2] >= near;
    let count = v.iter().filter(|c| inside(c)).count();
    if count == 3 {
        return vec![v];
    }
    if count == 0 {
        return Vec::new();
    }
    let lerp = |a: &CamVertex, b: &CamVertex| {
        let t = (near - a.p[2]) / (b.p[2] - a.p[2]);
        let mix = |x: [f64; 3], y: [f64; 3]| std::array::from_fn(|k| x[k] + t * (y[k] - x[k]));
        CamVertex {
            p: mix(a.p, b.p),
            n: mix(a.n, b.n),
            value: a.value + t * (b.value - a.value),
        }
    };
    let mut poly = Vec::with_capacity(4);
    for i in 0..3 {
        let (a, b) = (&v[i], &v[(i + 1) % 3]);
        if inside(a) {
            poly.push(*a);
        }
        if inside(a) != inside(b) {
            poly.push(lerp(a, b));
        }
    }
    (1..poly.len() - 1)
        .map(|i| [poly[0], poly[i], poly[i + 1]])
        .collect()
}

/// The flat normal of a camera-space triangle.
pub(crate) fn flat_normal(p: [[f64; 3]; 3]) -> [f64; 3] {
    unit(cross(sub(p[1], p[0]), sub(p[2], p[0]))).unwrap_or([0.0, 0.0, -1.0])
}

/// What one sample saw: the nearest triangle and where on it.
#[derive(Clone, Copy)]
struct Hit {
    depth: f64,
    triangle: u32,
    b1: f32,
    b2: f32,
}

const NO_HIT: Hit = Hit {
    depth: f64::INFINITY,
    triangle: u32::MAX,
    b1: 0.0,
    b2: 0.0,
};

/// Render the bands and return RGB8 rows, top to bottom.
pub(crate) fn rasterize(
    target: &Target,
    triangles: &[ScreenTriangle],
    edges: &[ScreenEdge],
    light: &Light,
    smooth: bool,
) -> Vec<u8> {
    let band_samples = BAND_ROWS * target.samples;
    let rows = target.height * target.samples;
    let bands = rows.div_ceil(band_samples);
    let tri_bins = bin(
        bands,
        band_samples,
        triangles.iter().map(|t| y_range(&t.s, 0.0)),
    );
    let pad = target.edge_half_width + 1.0;
    let edge_bins = bin(
        bands,
        band_samples,
        edges.iter().map(|e| y_range(&[e.a, e.b, e.b], pad)),
    );
    (0..bands)
        .into_par_iter()
        .map(|b| {
            let y0 = b * band_samples;
            let y1 = (y0 + band_samples).min(rows);
            render_band(
                target,
                triangles,
                &tri_bins[b],
                edges,
                &edge_bins[b],
                light,
                smooth,
                y0,
                y1,
            )
        })
        .collect::<Vec<Vec<u8>>>()
        .concat()
}

/// Sample rows [lo, hi] a shape covers.
fn y_range(s: &[[f64; 3]; 3], pad: f64) -> (f64, f64) {
    let lo = s.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min) - pad;
    let hi = s.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max) + pad;
    (lo, hi)
}

/// Indices of the shapes overlapping each band, in scene order.
fn bin(bands: usize, band: usize, ranges: impl Iterator<Item = (f64, f64)>) -> Vec<Vec<u32>> {
    let mut bins = vec![Vec::new(); bands];
    for (i, (lo, hi)) in ranges.enumerate() {
        if !(lo.is_finite() && hi.is_finite()) {
            continue;
        }
        let first = (lo.floor().max(0.0) as usize) / band;
        let last = ((hi.ceil().max(0.0) as usize) / band).min(bands.saturating_sub(1));
        for bin in bins.iter_mut().take(last + 1).skip(first) {
            bin.push(i as u32);
        }
    }
    bins
}

#[allow(clippy::too_many_arguments)]
fn render_band(
    target: &Target,
    triangles: &[ScreenTriangle],
    tri_ids: &[u32],
    edges: &[ScreenEdge],
    edge_ids: &[u32],
    light: &Light,
    smooth: bool,
    y0: usize,
    y1: usize,
) -> Vec<u8> {
    let w = target.width * target.samples;
    let h = y1 - y0;
    let mut hits = vec![NO_HIT; w * h];
    for &t in tri_ids {
        draw_triangle(&mut hits, w, y0, y1, &triangles[t as usize], t);
    }
    let mut colours: Vec<[f32; 3]> = hits
        .iter()
        .map(|hit| match hit.triangle {
            u32::MAX => target.background,
            t => {
                let tri = &triangles[t as usize];
                shade(tri, hit.b1, hit.b2, light, smooth)
            }
        })
        .collect();
    for &e in edge_ids {
        draw_edge(&mut colours, &hits, w, y0, y1, &edges[e as usize], target);
    }
    resolve(&colours, w, h, target.samples)
}

/// Z-buffer one triangle into the band's hits (sample centres at +0.5).
fn draw_triangle(hits: &mut [Hit], w: usize, y0: usize, y1: usize, t: &ScreenTriangle, id: u32) {
    let [a, b, c] = t.s;
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if area.abs() < 1e-12 || !area.is_finite() {
        return;
    }
    let xs = [a[0], b[0], c[0]];
    let ys = [a[1], b[1], c[1]];
    let x_lo = (xs
        .iter()
        .fold(f64::INFINITY, |m, &x| m.min(x))
        .floor()
        .max(0.0)) as usize;
    let x_hi = (xs.iter().fold(f64::NEG_INFINITY, |m, &x| m.max(x)).ceil()).min(w as f64) as usize;
    let y_lo = (ys
        .iter()
        .fold(f64::INFINITY, |m, &y| m.min(y))
        .floor()
        .max(y0 as f64)) as usize;
    let y_hi = (ys.iter().fold(f64::NEG_INFINITY, |m, &y| m.max(y)).ceil()).min(y1 as f64) as usize;
    let inv_z = [1.0 / a[2], 1.0 / b[2], 1.0 / c[2]];
    for y in y_lo..y_hi {
        let py = y as f64 + 0.5;
        // Only the row's span inside the three edges is visited (a pixel or so of slack;
        // the exact test below decides): long thin triangles, such as the fans around a
        // high-valence vertex, would otherwise scan their whole bounding box.
        let Some((from, to)) = row_span(a, b, c, area, py) else {
            continue;
        };
        let from = (from - 1.5).ceil().max(x_lo as f64) as usize;
        let to = ((to + 0.5).floor() as usize + 1).min(x_hi);
        for x in from..to {
            let px = x as f64 + 0.5;
            // Screen-space barycentrics (signed areas), the same sign as `area` inside.
            let w0 = ((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) / area;
            let w1 = ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) / area;
            let w2 = 1.0 - w0 - w1;
            if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                continue;
            }
            let iz = w0 * inv_z[0] + w1 * inv_z[1] + w2 * inv_z[2];
            let depth = 1.0 / iz;
            let slot = &mut hits[(y - y0) * w + x];
            if depth < slot.depth {
                // Perspective-correct barycentrics of corners 1 and 2.
                *slot = Hit {
                    depth,
                    triangle: id,
                    b1: (w1 * inv_z[1] * depth) as f32,
                    b2: (w2 * inv_z[2] * depth) as f32,
                };
            }
        }
    }
}

/// The interval of pixel-centre x (before the half-pixel offset) where all three
/// barycentrics of row `py` are non-negative, or `None` when the row misses the triangle.
/// Each barycentric is linear in x along a row: w = α + βx.
fn row_span(a: [f64; 3], b: [f64; 3], c: [f64; 3], area: f64, py: f64) -> Option<(f64, f64)> {
    let w0 = (b[0] * (c[1] - py) - (b[1] - py) * c[0], b[1] - c[1]);
    let w1 = (c[0] * (a[1] - py) - (c[1] - py) * a[0], c[1] - a[1]);
    let w2 = (area - w0.0 - w1.0, -(w0.1 + w1.1));
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for (alpha, beta) in [w0, w1, w2] {
        // Signs relative to `area`: inside is α + βx having the sign of `area`.
        let (alpha, beta) = (alpha / area, beta / area);
        if beta > 0.0 {
            lo = lo.max(-alpha / beta);
        } else if beta < 0.0 {
            hi = hi.min(-alpha / beta);
        } else if alpha < 0.0 {
            return None;
        }
    }
    (lo <= hi + 1.0).then_some((lo, hi))
}

/// Stamp an edge along its length where it is not hidden by the surface.
fn draw_edge(
    colours: &mut [[f32; 3]],
    hits: &[Hit],
    w: usize,
    y0: usize,
    y1: usize,
    e: &ScreenEdge,
    target: &Target,
) {
    let (dx, dy) = (e.b[0] - e.a[0], e.b[1] - e.a[1]);
    let length = (dx * dx + dy * dy).sqrt();
    let steps = (2.0 * length).ceil().max(1.0) as usize;
    let r = target.edge_half_width;
    let (ia, ib) = (1.0 / e.a[2], 1.0 / e.b[2]);
    for s in 0..=steps {
        let t = s as f64 / steps as f64;
        let (x, y) = (e.a[0] + t * dx, e.a[1] + t * dy);
        let depth = 1.0 / (ia + t * (ib - ia));
        let (xl, xh) = (
            (x - r).round().max(0.0) as usize,
            ((x + r).round().max(0.0) as usize).min(w),
        );
        let (yl, yh) = (
            ((y - r).round().max(y0 as f64)) as usize,
            ((y + r).round().max(0.0) as usize).min(y1),
        );
        for py in yl..yh {
            for px in xl..xh {
                let i = (py - y0) * w + px;
                if depth <= hits[i].depth + target.edge_depth_tolerance {
                    colours[i] = target.edge_colour;
                }
            }
        }
    }
}

/// Box-filter the samples into pixels and encode as sRGB bytes.
fn resolve(colours: &[[f32; 3]], w: usize, h: usize, s: usize) -> Vec<u8> {
    let out_w = w / s;
    let out_h = h / s;
    let mut out = Vec::with_capacity(out_w * out_h * 3);
    let norm = 1.0 / (s * s) as f32;
    for oy in 0..out_h {
        for ox in 0..out_w {
            let mut sum = [0.0f32; 3];
            for sy in 0..s {
                for sx in 0..s {
                    let c = colours[(oy * s + sy) * w + ox * s + sx];
                    for k in 0..3 {
                        sum[k] += c[k];
                    }
                }
            }
            for v in sum {
                out.push(to_srgb(v * norm));
            }
        }
    }
    out
}

/// Linear [0, 1] to an 8-bit sRGB value (gamma 1/2.2).
fn to_srgb(x: f32) -> u8 {
    (x.clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0).round() as u8
}

/// Linear value of an 8-bit sRGB colour.
pub(crate) fn from_srgb(c: [u8; 3]) -> [f32; 3] {
    c.map(|x| (x as f32 / 255.0).powf(2.2))
}

/// Camera-space normal of a world normal.
pub(crate) fn normal_to_camera(frame: &[[f64; 3]; 3], n: [f64; 3]) -> [f64; 3] {
    let d = |a: [f64; 3]| a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
    let c = [d(frame[0]), d(frame[1]), d(frame[2])];
    unit(c).unwrap_or(scale(c, 0.0))
}
