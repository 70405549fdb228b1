//! A perceptually ordered colour map (dark blue → teal → green → yellow, in the spirit
//! of viridis; our own control points) and its colour bar.

use crate::image::Image;
use crate::text;

/// Control colours at equal steps of the map, sRGB in [0, 1].
const STOPS: [[f32; 3]; 7] = [
    [0.27, 0.00, 0.33],
    [0.26, 0.24, 0.52],
    [0.19, 0.41, 0.56],
    [0.13, 0.57, 0.55],
    [0.21, 0.72, 0.47],
    [0.56, 0.84, 0.27],
    [0.99, 0.91, 0.15],
];

/// The sRGB colour at `t` ∈ [0, 1] (clamped; NaN maps to grey).
pub fn srgb(t: f64) -> [f32; 3] {
    if !t.is_finite() {
        return [0.6, 0.6, 0.6];
    }
    let x = t.clamp(0.0, 1.0) as f32 * (STOPS.len() - 1) as f32;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let w = x - i as f32;
    std::array::from_fn(|k| STOPS[i][k] + w * (STOPS[i + 1][k] - STOPS[i][k]))
}

/// The colour at `t` in linear RGB, for shading (the renderer encodes its output as
/// sRGB, so a lit colour of 1 comes out as [`srgb`]'s).
pub fn colour(t: f64) -> [f32; 3] {
    srgb(t).map(|c| c.powf(2.2))
}

/// The range a colour map spans and what it shows.
#[derive(Debug, Clone, PartialEq)]
pub struct ColorScale {
    /// Label of the colour bar, e.g. "normal deviation (°)".
    pub label: String,
    pub min: f64,
    pub max: f64,
}

impl ColorScale {
    /// `value` as a fraction of the range.
    pub fn fraction(&self, value: f64) -> f64 {
        let span = self.max - self.min;
        if span > 0.0 {
            (value - self.min) / span
        } else {
            0.5
        }
    }

    /// A scale over `values` from their minimum to their `upper` quantile (e.g. 0.99),
    /// so that a few outliers do not wash out the rest; non-finite values are ignored.
    pub fn of(label: &str, values: &[f64], upper: f64) -> ColorScale {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        v.sort_by(f64::total_cmp);
        let (min, max) = match v.len() {
            0 => (0.0, 1.0),
            n => (
                v[0],
                v[((n - 1) as f64 * upper.clamp(0.0, 1.0)).round() as usize],
            ),
        };
        ColorScale {
            label: label.to_string(),
            min,
            max: if max > min { max } else { min + 1.0 },
        }
    }
}

/// A vertical colour bar with five tick labels and the scale's label, `height` px high.
pub fn color_bar(scale: &ColorScale, height: u32) -> Image {
    let (bar_w, pad, size) = (22u32, 8u32, 15.0f32);
    let ticks: Vec<String> = (0..5)
        .map(|i| format_tick(scale.min + (scale.max - scale.min) * i as f64 / 4.0))
        .collect();
    let label_w = ticks
        .iter()
        .map(|t| text::width(t, size))
        .fold(0.0, f32::max) as u32;
    let title_w = text::width(&scale.label, size) as u32;
    let width = (pad + bar_w + 6 + label_w + pad).max(title_w + 2 * pad);
    let mut img = Image::filled(width, height, [255; 3]);
    text::draw(&mut img, &scale.label, pad as i64, 2, size, [0, 0, 0]);
    let (top, bottom) = (28u32, height.saturating_sub(14));
    let span = bottom.saturating_sub(top).max(1);
    for y in top..bottom {
        let t = 1.0 - (y - top) as f64 / span as f64;
        let c = srgb(t).map(|x| (x * 255.0).round() as u8);
        img.fill_rect(pad as i64, y as i64, bar_w, 1, c);
    }
    for (i, tick) in ticks.iter().enumerate() {
        let y = bottom as f64 - span as f64 * i as f64 / 4.0;
        img.fill_rect((pad + bar_w) as i64, y as i64, 4, 1, [0, 0, 0]);
        text::draw(
            &mut img,
            tick,
            (pad + bar_w + 6) as i64,
            y as i64 - 9,
            size,
            [0, 0, 0],
        );
    }
    img
}

fn format_tick(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-2..1e4).contains(&a) {
        format!("{x:.2e}")
    } else if a >= 100.0 {
        format!("{x:.0}")
    } else {
        format!("{x:.2}")
    }
}
