//! Composite figures: images side by side under captions, or stacked.

use crate::image::Image;
use crate::text;

impl Image {
    /// Panels side by side under a title, each with a caption above it: the figure
    /// layout of TR-689 (surface, edges, close-up) and of the composite figure.
    pub fn figure(title: Option<&str>, panels: &[(&str, &Image)], gap: u32) -> Image {
        let caption = 28u32;
        let head = if title.is_some() { 40u32 } else { 0 };
        let width =
            panels.iter().map(|(_, p)| p.width).sum::<u32>() + gap * (panels.len() as u32 + 1);
        let height = head + caption + panels.iter().map(|(_, p)| p.height).max().unwrap_or(0) + gap;
        let mut out = Image::filled(width, height, [255; 3]);
        if let Some(t) = title {
            text::draw(&mut out, t, gap as i64, 8, 26.0, [0, 0, 0]);
        }
        let mut x = gap as i64;
        for (label, panel) in panels {
            text::draw(&mut out, label, x, head as i64 + 2, 20.0, [30, 30, 30]);
            out.blit(panel, x, (head + caption) as i64);
            x += (panel.width + gap) as i64;
        }
        out
    }

    /// Images stacked top to bottom, left-aligned, on white.
    pub fn stack(rows: &[Image], gap: u32) -> Image {
        let width = rows.iter().map(|r| r.width).max().unwrap_or(0);
        let height =
            rows.iter().map(|r| r.height).sum::<u32>() + gap * rows.len().saturating_sub(1) as u32;
        let mut out = Image::filled(width, height, [255; 3]);
        let mut y = 0i64;
        for r in rows {
            out.blit(r, 0, y);
            y += (r.height + gap) as i64;
        }
        out
    }
}
