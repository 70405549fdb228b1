//! An RGB image, its composition into figures, and PNG output.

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
