//! Shading: two-sided Lambert with a key and a fill light, and a Blinn-Phong highlight
//! from the key light, in camera space (viewer at the origin, looking along +z).
//! Highlights are kept because they are what makes a faceted fan visible.

use crate::colormap;
use crate::triangle::ScreenTriangle;
use crate::vec3::{add, dot, scale, unit};

/// The lights and the surface colour.
#[derive(Debug, Clone)]
pub(crate) struct Light {
    /// Towards the key light (up and to the left of the camera).
    pub key: [f64; 3],
    /// Towards the fill light (lower right).
    pub fill: [f64; 3],
    /// Surface colour without a colour map, linear RGB.
    pub base: [f32; 3],
    /// Colour-map range, when the scene has values.
    pub scale: Option<colormap::ColorScale>,
    /// Values per triangle rather than per vertex.
    pub per_triangle: bool,
}

impl Light {
    pub fn new(base: [f32; 3], scale: Option<colormap::ColorScale>, per_triangle: bool) -> Light {
        Light {
            key: unit([-0.8, 0.7, -0.7]).unwrap_or([0.0, 0.0, -1.0]),
            fill: unit([0.6, -0.3, -1.0]).unwrap_or([0.0, 0.0, -1.0]),
            base,
            scale,
            per_triangle,
        }
    }
}

/// The linear colour of triangle `t` at perspective-correct barycentrics (1 − b1 − b2,
/// b1, b2).
pub(crate) fn shade(t: &ScreenTriangle, b1: f32, b2: f32, light: &Light, smooth: bool) -> [f32; 3] {
    let (b1, b2) = (b1 as f64, b2 as f64);
    let b0 = 1.0 - b1 - b2;
    let [v0, v1, v2] = &t.v;
    let at = |x: [f64; 3], y: [f64; 3], z: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|k| b0 * x[k] + b1 * y[k] + b2 * z[k])
    };
    let p = at(v0.p, v1.p, v2.p);
    let mut n = if smooth {
        unit(at(v0.n, v1.n, v2.n)).unwrap_or(t.flat)
    } else {
        t.flat
    };
    let view = unit(scale(p, -1.0)).unwrap_or([0.0, 0.0, -1.0]);
    // Two-sided: the side we see faces us.
    if dot(n, view) < 0.0 {
        n = scale(n, -1.0);
    }
    let mapped = light.scale.is_some();
    let base = match &light.scale {
        Some(s) => {
            let value = if light.per_triangle {
                t.face_value
            } else {
                b0 * v0.value + b1 * v1.value + b2 * v2.value
            };
            colormap::colour(s.fraction(value))
        }
        None => light.base,
    };
    // With a colour map the colours must read true: more ambient, no highlight.
    if mapped {
        let diffuse = 0.55 + 0.45 * dot(n, light.key).max(0.0);
        return base.map(|c| (c as f64 * diffuse) as f32);
    }
    let diffuse = 0.16 + 0.64 * dot(n, light.key).max(0.0) + 0.22 * dot(n, light.fill).max(0.0);
    let half = unit(add(light.key, view)).unwrap_or(view);
    let specular = 0.18 * dot(n, half).max(0.0).powi(24);
    base.map(|c| (c as f64 * diffuse + specular) as f32)
}
