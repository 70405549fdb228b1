//! limitsurf-plot: scientific plots for limitsurf, as PNG bytes.
//!
//! Four plots, each a function from plain data to a PNG image:
//!
//! * [`spectrum_png`]: the spectrum of a subdivision scheme's local subdivision matrix at an
//!   extraordinary vertex. Left panel: the eigenvalues in the complex plane (filled dots)
//!   with the unit circle and the circles |z| = λ and |z| = μ (dashed), equal aspect, the
//!   circles named in a legend row above the panel ("λ = 0.900", "μ = 0.810"). Right panel:
//!   the moduli sorted in descending order against their index (0-based), with horizontal
//!   dashed lines at λ and μ labelled at their right end.
//! * [`curvature_png`]: Gaussian curvature K (left panel) and mean curvature H (right panel)
//!   along rays from an extraordinary vertex, one line per series, with a legend; the y
//!   range is clipped when a few values are far out (documented at the function).
//! * [`fidelity_png`]: normal deviation of polygonization methods against triangle count;
//!   one colour per method, filled markers for the maximum deviation (joined by a solid
//!   line per method when a method has several points), hollow markers for the RMS deviation
//!   (joined by a thin dashed line).
//! * [`spoke_ratio_png`]: spoke/edge length ratio against subdivision level; measured series
//!   as markers and lines, predicted series as dashed lines of the same colour (same index).
//!
//! # What is exact
//!
//! Nothing is computed here: the data are drawn as given (no fitting, smoothing or
//! resampling). The only data-dependent decisions are axis ranges, tick positions, the
//! y-range clipping of [`curvature_png`] (see there), the legend position and, in
//! [`fidelity_png`], whether the x axis is logarithmic. Lines that leave the plotting
//! rectangle are clipped at its border; markers outside it are not drawn.
//!
//! # Layout
//!
//! * White background, figure title centred at the top (22 px at the default 900×600),
//!   panel titles 17 px, axis labels 16 px, tick labels and legends 14 px; all sizes and
//!   spacings scale with `min(width / 900, height / 600)` (clamped to 0.6–3).
//! * Axis labels: x below the axis; y left of the tick labels, reading upwards.
//! * Lines (2 px) and markers are anti-aliased; curves are drawn through the given points
//!   with straight segments.
//! * Colours come from a fixed 8-colour palette (blue, orange, green, red, purple, brown,
//!   pink, cyan), assigned by series index (or, in [`fidelity_png`], by order of first
//!   appearance of a method); past 8 series the colours repeat with a new marker shape
//!   (circle, square, triangle, diamond).
//! * Logarithmic axes label 1-2-5 (or every) multiples of powers of ten when there is room,
//!   whole decades otherwise, and fall back to evenly spaced ticks on a range narrower than
//!   a factor of a few.
//! * Legends are boxed, in the first corner of the plotting rectangle that covers no data
//!   (upper right, upper left, lower right, lower left), else wherever inside it covers no
//!   data (nearest a corner), else to the right of a narrowed plot, else (no room) where it
//!   covers the fewest data pixels. The spectrum's circles are named in a legend row above
//!   the complex-plane panel instead, and its λ, μ lines are labelled directly.
//! * The y-axis label is drawn rotated (reading upwards) left of the tick labels, as the
//!   text is rasterized here (see below), not by plotters.
//!
//! # Determinism and fonts
//!
//! Same input, same bytes: drawing is integer/float arithmetic in a fixed order and the PNG
//! is encoded with fixed settings ([`limitsurf_render::png_out::encode_rgb`]). Text is
//! rasterized with ab_glyph from the embedded DejaVu Sans ([`limitsurf_render::FONT`]),
//! with kerning and correct side bearings; no system font is needed and nothing is
//! registered with plotters. plotters provides the RGB bitmap backend (background,
//! rectangles, pixel blending); lines, markers and text are rasterized by this crate with
//! anti-aliasing and blended through it. Nothing depends on threads, time, or hash order.
//!
//! # Bad input
//!
//! No function panics on bad data. Empty data, non-finite values (NaN, ±∞), values that
//! cannot go on a logarithmic axis (≤ 0) and unsupported image sizes are reported as a
//! [`PlotError`] naming the series and point index; nothing is skipped silently.

#![warn(missing_docs)]

mod axis;
mod canvas;
mod curvature;
mod fidelity;
mod frame;
mod legend;
mod raster;
mod spectrum;
mod spoke;

pub use curvature::{curvature_png, CurvaturePlot};
pub use fidelity::{fidelity_png, FidelityPlot, FidelityPoint};
pub use spectrum::{spectrum_png, SpectrumPlot};
pub use spoke::{spoke_ratio_png, SpokePlot};

/// A named polyline of `(x, y)` points, drawn in the given order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series from a label and points.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
        }
    }
}

/// Image size in pixels. The default is 900×600; fonts and spacing scale with
/// `min(width / 900, height / 600)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PlotSize {
    /// Width in pixels, [`PlotSize::MIN_WIDTH`]..=[`PlotSize::MAX_SIDE`].
    pub width: u32,
    /// Height in pixels, [`PlotSize::MIN_HEIGHT`]..=[`PlotSize::MAX_SIDE`].
    pub height: u32,
}

impl Default for PlotSize {
    /// 900×600.
    fn default() -> Self {
        PlotSize {
            width: 900,
            height: 600,
        }
    }
}

impl PlotSize {
    /// Smallest supported width.
    pub const MIN_WIDTH: u32 = 320;
    /// Smallest supported height.
    pub const MIN_HEIGHT: u32 = 240;
    /// Largest supported width or height.
    pub const MAX_SIDE: u32 = 4096;

    /// A size of `width` × `height` pixels.
    pub fn new(width: u32, height: u32) -> Self {
        PlotSize { width, height }
    }

    fn validate(self) -> Result<(), PlotError> {
        if (Self::MIN_WIDTH..=Self::MAX_SIDE).contains(&self.width)
            && (Self::MIN_HEIGHT..=Self::MAX_SIDE).contains(&self.height)
        {
            Ok(())
        } else {
            Err(PlotError::InvalidSize {
                width: self.width,
                height: self.height,
            })
        }
    }
}

/// Why a plot could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// There is nothing to draw; the text says what is missing.
    #[error("nothing to plot: {0}")]
    NoData(String),
    /// A series has no points.
    #[error("series '{series}' has no points")]
    EmptySeries {
        /// Label of the series.
        series: String,
    },
    /// A point has a NaN or infinite coordinate.
    #[error("series '{series}', point {index}: non-finite value ({x}, {y})")]
    NonFinite {
        /// Label of the series (or name of the field).
        series: String,
        /// Index of the point in its series.
        index: usize,
        /// The point's x (or real part, or first value).
        x: f64,
        /// The point's y (or imaginary part, or second value).
        y: f64,
    },
    /// A value that goes on a logarithmic axis is zero or negative.
    #[error("series '{series}', point {index}: {quantity} = {value} is not positive, so it cannot be drawn on a logarithmic axis")]
    NonPositive {
        /// Label of the series.
        series: String,
        /// Index of the point in its series.
        index: usize,
        /// Which quantity (e.g. "ratio", "max deviation").
        quantity: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A scalar parameter is out of range.
    #[error("invalid {name} = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// The image size is outside the supported range.
    #[error(
        "image size {width}x{height} is not supported (width {min_w}..={max}, height {min_h}..={max})",
        min_w = PlotSize::MIN_WIDTH,
        min_h = PlotSize::MIN_HEIGHT,
        max = PlotSize::MAX_SIDE
    )]
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The embedded font could not be registered with plotters.
    #[error("the embedded font could not be registered with plotters")]
    Font,
    /// Drawing failed (plotters error, or a layout that does not fit).
    #[error("drawing failed: {0}")]
    Draw(String),
    /// PNG encoding failed.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

/// Check that a series has points and that all of them are finite.
fn check_series(s: &Series) -> Result<(), PlotError> {
    if s.points.is_empty() {
        return Err(PlotError::EmptySeries {
            series: s.label.clone(),
        });
    }
    for (index, &(x, y)) in s.points.iter().enumerate() {
        if !(x.is_finite() && y.is_finite()) {
            return Err(PlotError::NonFinite {
                series: s.label.clone(),
                index,
                x,
                y,
            });
        }
    }
    Ok(())
}

/// Check that a value for a log axis is positive.
fn check_positive(
    series: &str,
    index: usize,
    quantity: &'static str,
    value: f64,
) -> Result<(), PlotError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(PlotError::NonPositive {
            series: series.to_string(),
            index,
            quantity,
            value,
        })
    }
}
