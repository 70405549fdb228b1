//! An RGB image, its composition into figures, and PNG output.

use crate::text;
use crate::RenderError;
use std::path::Path;

/// An 8-bit RGB image, rows top to bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
}

impl Image {
    /// An image filled with `colour`.
    pub fn filled(width: u32, height: u32, colour: [u8; 3]) -> Image {
        Image {
            width,
            height,
            rgb: colour.repeat(width as usize * height as usize),
        }
    }

    /// The pixel at (x, y).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// Set the pixel at (x, y), if it is inside.
    pub fn put(&mut self, x: i64, y: i64, colour: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            let i = 3 * (y as usize * self.width as usize + x as usize);
            self.rgb[i..i + 3].copy_from_slice(&colour);
        }
    }

    /// Blend `colour` into the pixel at (x, y) with opacity `alpha` ∈ [0, 1].
    pub fn blend(&mut self, x: i64, y: i64, colour: [u8; 3], alpha: f32) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            let i = 3 * (y as usize * self.width as usize + x as usize);
            for (k, &c) in colour.iter().enumerate() {
                let old = self.rgb[i + k] as f32;
                self.rgb[i + k] = (old + alpha * (c as f32 - old)).round() as u8;
            }
        }
    }

    /// Copy `other` into this image with its top left corner at (x, y), clipped.
    pub fn blit(&mut self, other: &Image, x: i64, y: i64) {
        for row in 0..other.height as i64 {
            for col in 0..other.width as i64 {
                self.put(x + col, y + row, other.pixel(col as u32, row as u32));
            }
        }
    }

    /// Fill the rectangle [x, x + w) × [y, y + h) with `colour`, clipped.
    pub fn fill_rect(&mut self, x: i64, y: i64, w: u32, h: u32, colour: [u8; 3]) {
        for row in y..y + h as i64 {
            for col in x..x + w as i64 {
                self.put(col, row, colour);
            }
        }
    }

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

    /// The image as PNG bytes (fixed encoder settings: same pixels, same bytes).
    pub fn to_png(&self) -> Result<Vec<u8>, RenderError> {
        crate::png_out::encode_rgb(self.width, self.height, &self.rgb)
            .map_err(|e| RenderError::Encode(e.to_string()))
    }

    /// Write the image as a PNG file.
    pub fn save(&self, path: &Path) -> Result<(), RenderError> {
        let bytes = self.to_png()?;
        std::fs::write(path, bytes).map_err(|e| RenderError::Io {
            path: path.display().to_string(),
            source: e,
        })
    }
}
