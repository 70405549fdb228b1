//! Text in the embedded font (anti-aliased, horizontal).

use crate::image::Image;
use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use std::sync::OnceLock;

fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    // The embedded TrueType file is part of the binary; it parses or the build is broken.
    FONT.get_or_init(|| FontRef::try_from_slice(crate::FONT).expect("embedded font parses"))
}

/// Width in pixels of `text` at `size` px.
pub fn width(text: &str, size: f32) -> f32 {
    let f = font().as_scaled(PxScale::from(size));
    let mut w = 0.0;
    let mut last = None;
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(prev) = last {
            w += f.kern(prev, id);
        }
        w += f.h_advance(id);
        last = Some(id);
    }
    w
}

/// Draw `text` with its top left corner at (x, y), `size` px high, in `colour`.
pub fn draw(image: &mut Image, text: &str, x: i64, y: i64, size: f32, colour: [u8; 3]) {
    let f = font().as_scaled(PxScale::from(size));
    let baseline = y as f32 + f.ascent();
    let mut pen = x as f32;
    let mut last = None;
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(prev) = last {
            pen += f.kern(prev, id);
        }
        let glyph = id.with_scale_and_position(PxScale::from(size), point(pen, baseline));
        pen += f.h_advance(id);
        last = Some(id);
        if let Some(outline) = font().outline_glyph(glyph) {
            let b = outline.px_bounds();
            outline.draw(|gx, gy, coverage| {
                image.blend(
                    b.min.x as i64 + gx as i64,
                    b.min.y as i64 + gy as i64,
                    colour,
                    coverage.clamp(0.0, 1.0),
                );
            });
        }
    }
}
