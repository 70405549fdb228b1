//! The embedded font: DejaVu Sans (Bitstream Vera licence, `fonts/LICENSE-DejaVu.txt`),
//! so that no picture depends on the fonts a machine has.

/// DejaVu Sans, as TrueType bytes.
pub const FONT: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");
