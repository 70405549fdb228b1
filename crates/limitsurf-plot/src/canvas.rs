//! The drawing surface: an RGB buffer wrapped in a plotters bitmap backend, text, lines,
//! dashes, markers, and PNG encoding.
//!
//! Everything is placed in pixel coordinates computed here. Lines and markers are
//! anti-aliased by [`crate::raster`] and blended into the plotters bitmap backend pixel by
//! pixel (plotters' own strokes are not anti-aliased and thin out on steep polylines). Text is rasterized with ab_glyph from the embedded font directly (plotters'
//! ab_glyph text path drops glyph side bearings, which spaces letters unevenly), so glyph
//! placement, kerning and rotation are exact and need no font registration.

use std::sync::OnceLock;

use ab_glyph::{point, Font, FontRef, GlyphId, PxScale, ScaleFont};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::raster::Coverage;
use crate::{PlotError, PlotSize};

/// The drawing area over the whole image, in pixels.
pub(crate) type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// Fixed series palette (Tableau-like, distinguishable on white). Index `i` uses
/// `PALETTE[i % 8]`; see [`series_style`].
pub(crate) const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),  // blue
    RGBColor(255, 127, 14),  // orange
    RGBColor(44, 160, 44),   // green
    RGBColor(214, 39, 40),   // red
    RGBColor(148, 103, 189), // purple
    RGBColor(140, 86, 75),   // brown
    RGBColor(227, 119, 194), // pink
    RGBColor(23, 190, 207),  // cyan
];

/// Near-black used for text and axes.
pub(crate) const INK: RGBColor = RGBColor(20, 20, 20);
/// Grey for secondary text (notes).
pub(crate) const GREY_TEXT: RGBColor = RGBColor(85, 85, 85);
/// Grid lines.
pub(crate) const GRID: RGBColor = RGBColor(222, 222, 222);
/// Minor grid lines (log axes).
pub(crate) const GRID_MINOR: RGBColor = RGBColor(238, 238, 238);
/// Legend border.
pub(crate) const BORDER: RGBColor = RGBColor(170, 170, 170);

/// Marker shapes; series `i` uses shape `(i / 8) % 4`, so colours repeat only with a new shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
}

/// Colour and marker for series index `i`.
pub(crate) fn series_style(i: usize) -> (RGBColor, Marker) {
    let shapes = [
        Marker::Circle,
        Marker::Square,
        Marker::Triangle,
        Marker::Diamond,
    ];
    (
        PALETTE[i % PALETTE.len()],
        shapes[(i / PALETTE.len()) % shapes.len()],
    )
}

/// Horizontal text alignment relative to the given x.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum HAlign {
    Left,
    Center,
    Right,
}

/// Vertical text alignment relative to the given y.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum VAlign {
    /// Top of capital letters at y.
    Top,
    /// Middle of capital letters at y.
    Middle,
    /// Bottom of descenders at y.
    Bottom,
}

/// The embedded font with the metrics the layout needs.
struct TextFont {
    font: FontRef<'static>,
    /// ab_glyph `PxScale` per pixel of em size.
    scale_per_em: f32,
    /// Height of capitals, in ems.
    cap: f64,
    /// Depth of descenders, in ems.
    desc: f64,
}

/// Load the embedded font once per process.
fn text_font() -> Result<&'static TextFont, PlotError> {
    static FONT: OnceLock<Option<TextFont>> = OnceLock::new();
    FONT.get_or_init(|| {
        let font = FontRef::try_from_slice(limitsurf_render::FONT).ok()?;
        let upem = font.units_per_em()?;
        let cap = font
            .outline(font.glyph_id('H'))
            // ab_glyph stores unscaled bounds y-flipped: `min.y` is the top.
            .map(|o| f64::from(o.bounds.min.y) / f64::from(upem))
            .unwrap_or(0.73);
        Some(TextFont {
            scale_per_em: font.height_unscaled() / upem,
            cap,
            desc: f64::from(-font.descent_unscaled() / upem),
            font,
        })
    })
    .as_ref()
    .ok_or(PlotError::Font)
}

impl TextFont {
    fn scale(&self, size: f64) -> PxScale {
        PxScale::from(size as f32 * self.scale_per_em)
    }

    /// Advance width of `text` at em size `size`, with kerning.
    fn width(&self, text: &str, size: f64) -> f64 {
        let sf = self.font.as_scaled(self.scale(size));
        let mut caret = 0.0f32;
        let mut last: Option<GlyphId> = None;
        for ch in text.chars() {
            let id = sf.glyph_id(ch);
            if let Some(prev) = last {
                caret += sf.kern(prev, id);
            }
            caret += sf.h_advance(id);
            last = Some(id);
        }
        f64::from(caret)
    }

    /// Rasterize `text` with its pen starting at `origin` on the baseline; `put` receives
    /// pixel positions relative to that origin's integer part and coverage.
    fn raster(&self, text: &str, size: f64, mut put: impl FnMut(i32, i32, f32)) {
        let scale = self.scale(size);
        let sf = self.font.as_scaled(scale);
        let mut caret = 0.0f32;
        let mut last: Option<GlyphId> = None;
        for ch in text.chars() {
            let id = sf.glyph_id(ch);
            if let Some(prev) = last {
                caret += sf.kern(prev, id);
            }
            let glyph = id.with_scale_and_position(scale, point(caret, 0.0));
            caret += sf.h_advance(id);
            last = Some(id);
            if let Some(outlined) = self.font.outline_glyph(glyph) {
                let b = outlined.px_bounds();
                let (bx, by) = (b.min.x as i32, b.min.y as i32);
                outlined.draw(|x, y, cov| put(bx + x as i32, by + y as i32, cov));
            }
        }
    }
}

pub(crate) fn draw_err(e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Draw a picture of `size` with `f` on a white background and encode it as PNG.
pub(crate) fn render(
    size: PlotSize,
    f: impl FnOnce(&Canvas<'_>) -> Result<(), PlotError>,
) -> Result<Vec<u8>, PlotError> {
    size.validate()?;
    text_font()?;
    let (w, h) = (size.width, size.height);
    let mut buf = vec![255u8; w as usize * h as usize * 3];
    {
        let area = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        area.fill(&WHITE).map_err(draw_err)?;
        let canvas = Canvas {
            area,
            w: f64::from(w),
            h: f64::from(h),
            s: (f64::from(w) / 900.0)
                .min(f64::from(h) / 600.0)
                .clamp(0.6, 3.0),
        };
        f(&canvas)?;
        canvas.area.present().map_err(draw_err)?;
    }
    limitsurf_render::png_out::encode_rgb(w, h, &buf).map_err(|e| PlotError::Encode(e.to_string()))
}

/// A white image being drawn on, with its size and font scale.
pub(crate) struct Canvas<'a> {
    area: Area<'a>,
    /// Width in pixels.
    pub w: f64,
    /// Height in pixels.
    pub h: f64,
    /// Scale of fonts and spacing relative to 900×600.
    pub s: f64,
}

/// Round a pixel coordinate.
fn ip(p: (f64, f64)) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

impl Canvas<'_> {
    /// `base` pixels at 900×600, scaled with the image.
    pub fn px(&self, base: f64) -> f64 {
        (base * self.s).round().max(1.0)
    }

    /// Font size for the figure title.
    pub fn title_size(&self) -> f64 {
        (22.0 * self.s).round().max(11.0)
    }

    /// Font size for panel titles.
    pub fn panel_title_size(&self) -> f64 {
        (17.0 * self.s).round().max(10.0)
    }

    /// Font size for axis labels.
    pub fn label_size(&self) -> f64 {
        (16.0 * self.s).round().max(10.0)
    }

    /// Font size for tick labels, legends and notes.
    pub fn tick_size(&self) -> f64 {
        (14.0 * self.s).round().max(9.0)
    }

    /// Width of `text` in pixels at em size `size`.
    pub fn text_width(&self, text: &str, size: f64) -> Result<f64, PlotError> {
        Ok(text_font()?.width(text, size))
    }

    fn blend(&self, x: i32, y: i32, color: RGBColor, cov: f32) -> Result<(), PlotError> {
        if cov <= 0.0 {
            return Ok(());
        }
        self.area
            .draw_pixel((x, y), &color.mix(f64::from(cov.min(1.0))))
            .map_err(draw_err)
    }

    /// Draw horizontal text at em size `size`.
    #[allow(clippy::too_many_arguments)]
    pub fn text(
        &self,
        text: &str,
        x: f64,
        y: f64,
        size: f64,
        color: RGBColor,
        h: HAlign,
        v: VAlign,
    ) -> Result<(), PlotError> {
        if text.is_empty() {
            return Ok(());
        }
        let tf = text_font()?;
        let w = tf.width(text, size);
        let left = match h {
            HAlign::Left => x,
            HAlign::Center => x - 0.5 * w,
            HAlign::Right => x - w,
        };
        let baseline = match v {
            VAlign::Top => y + tf.cap * size,
            VAlign::Middle => y + 0.5 * tf.cap * size,
            VAlign::Bottom => y - tf.desc * size,
        };
        let (ox, oy) = (left.round() as i32, baseline.round() as i32);
        let mut result = Ok(());
        tf.raster(text, size, |px, py, cov| {
            if result.is_ok() {
                result = self.blend(ox + px, oy + py, color, cov);
            }
        });
        result
    }

    /// Draw text at em size `size` reading bottom to top, the middle of its capitals on the
    /// vertical line `x`, centred on `y`.
    pub fn text_vertical(
        &self,
        text: &str,
        x: f64,
        y: f64,
        size: f64,
        color: RGBColor,
    ) -> Result<(), PlotError> {
        if text.is_empty() {
            return Ok(());
        }
        let tf = text_font()?;
        let w = tf.width(text, size);
        // Unrotated (u right, v down) maps to screen (v right, u up).
        let ox = (x + 0.5 * tf.cap * size).round() as i32;
        let oy = (y + 0.5 * w).round() as i32;
        let mut result = Ok(());
        tf.raster(text, size, |u, v, cov| {
            if result.is_ok() {
                result = self.blend(ox + v, oy - u, color, cov);
            }
        });
        result
    }

    /// Blend `color` into every covered pixel.
    fn paint(&self, cov: &Coverage, color: RGBColor) -> Result<(), PlotError> {
        for (x, y, v) in cov.pixels() {
            self.blend(x, y, color, v)?;
        }
        Ok(())
    }

    fn coverage(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> Coverage {
        Coverage::new(x0, y0, x1, y1, self.w as u32, self.h as u32)
    }

    /// Anti-aliased polyline through pixel points, `width` pixels wide, round joins.
    pub fn line(&self, pts: &[(f64, f64)], color: RGBColor, width: f64) -> Result<(), PlotError> {
        if pts.len() < 2 {
            return Ok(());
        }
        let hw = 0.5 * width.max(1.0);
        let (mut x0, mut y0, mut x1, mut y1) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for p in pts {
            x0 = x0.min(p.0);
            y0 = y0.min(p.1);
            x1 = x1.max(p.0);
            y1 = y1.max(p.1);
        }
        let mut cov = self.coverage(x0 - hw - 1.0, y0 - hw - 1.0, x1 + hw + 1.0, y1 + hw + 1.0);
        for w in pts.windows(2) {
            cov.capsule(w[0], w[1], hw);
        }
        self.paint(&cov, color)
    }

    /// Dashed polyline through pixel points (dash and gap lengths in pixels).
    pub fn dashed(
        &self,
        pts: &[(f64, f64)],
        color: RGBColor,
        width: f64,
        dash: f64,
        gap: f64,
    ) -> Result<(), PlotError> {
        for piece in dash_pieces(pts, dash, gap) {
            self.line(&piece, color, width)?;
        }
        Ok(())
    }

    /// Filled axis-aligned rectangle.
    pub fn fill_rect(
        &self,
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
        color: RGBColor,
    ) -> Result<(), PlotError> {
        let cx = |v: f64| v.clamp(0.0, self.w - 1.0);
        let cy = |v: f64| v.clamp(0.0, self.h - 1.0);
        let (a, b) = (ip((cx(x0), cy(y0))), ip((cx(x1), cy(y1))));
        self.area
            .draw(&Rectangle::new([a, b], color.filled()))
            .map_err(draw_err)
    }

    /// Rectangle outline.
    pub fn stroke_rect(
        &self,
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
        color: RGBColor,
    ) -> Result<(), PlotError> {
        self.line(
            &[(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)],
            color,
            1.0,
        )
    }

    /// A marker of radius `r` centred at pixel `(x, y)`; hollow markers have a white inside.
    pub fn marker(
        &self,
        shape: Marker,
        filled: bool,
        x: f64,
        y: f64,
        r: f64,
        color: RGBColor,
    ) -> Result<(), PlotError> {
        let hw = (1.2 * self.s).max(0.8);
        let m = 1.5 * r + 2.0;
        let mut fill = self.coverage(x - m, y - m, x + m, y + m);
        let mut ring = self.coverage(x - m, y - m, x + m, y + m);
        let poly: Vec<(f64, f64)> = match shape {
            Marker::Circle => Vec::new(),
            Marker::Square => {
                let a = r * 0.88;
                vec![
                    (x - a, y - a),
                    (x + a, y - a),
                    (x + a, y + a),
                    (x - a, y + a),
                ]
            }
            Marker::Triangle => {
                let a = r * 1.25;
                vec![
                    (x, y - a),
                    (x + 0.866 * a, y + 0.5 * a),
                    (x - 0.866 * a, y + 0.5 * a),
                ]
            }
            Marker::Diamond => {
                let a = r * 1.2;
                vec![(x, y - a), (x + a, y), (x, y + a), (x - a, y)]
            }
        };
        if poly.is_empty() {
            fill.disc((x, y), r);
            if !filled {
                ring.ring((x, y), r - hw, hw);
            }
        } else {
            fill.convex(&poly);
            if !filled {
                ring.convex_outline(&poly, hw);
            }
        }
        if filled {
            self.paint(&fill, color)
        } else {
            self.paint(&fill, WHITE)?;
            self.paint(&ring, color)
        }
    }
}

/// Split a polyline into dashes: pieces of length `dash` separated by gaps of `gap`
/// (the pattern continues across vertices).
pub(crate) fn dash_pieces(pts: &[(f64, f64)], dash: f64, gap: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    if pts.len() < 2 || dash <= 0.0 {
        return out;
    }
    let gap = gap.max(0.0);
    let mut on = true;
    let mut left = dash; // length left in the current dash or gap
    let mut cur: Vec<(f64, f64)> = vec![pts[0]];
    for w in pts.windows(2) {
        let (mut a, b) = (w[0], w[1]);
        let mut d = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        while d > 0.0 {
            if d <= left {
                left -= d;
                a = b;
                d = 0.0;
                if on {
                    cur.push(a);
                }
            } else {
                let t = left / d;
                let m = (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
                d -= left;
                a = m;
                if on {
                    if cur.last() != Some(&m) {
                        cur.push(m);
                    }
                    out.push(std::mem::take(&mut cur));
                    on = false;
                    left = gap;
                } else {
                    cur = vec![m];
                    on = true;
                    left = dash;
                }
            }
        }
    }
    if on && cur.len() >= 2 {
        out.push(cur);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn font_covers_the_symbols_used_in_labels() {
        let tf = text_font().unwrap();
        for ch in "λμ½ⁿ°–…±₀₁²·×√|≈ΔκΚ".chars() {
            assert_ne!(tf.font.glyph_id(ch).0, 0, "no glyph for {ch:?}");
        }
        assert!(tf.cap > 0.6 && tf.cap < 0.8, "{}", tf.cap);
        assert!(tf.desc > 0.1 && tf.desc < 0.4, "{}", tf.desc);
    }

    #[test]
    fn dashes_cover_the_pattern() {
        let pieces = dash_pieces(&[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)], 4.0, 2.0);
        // 20 px of path: dashes [0,4], [6,10], [12,16], [18,20].
        assert_eq!(pieces.len(), 4);
        assert_eq!(pieces[0], vec![(0.0, 0.0), (4.0, 0.0)]);
        assert_eq!(pieces[1], vec![(6.0, 0.0), (10.0, 0.0)]);
        assert_eq!(pieces[2], vec![(10.0, 2.0), (10.0, 6.0)]);
        assert_eq!(pieces[3], vec![(10.0, 8.0), (10.0, 10.0)]);
    }
}
