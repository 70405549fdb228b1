//! Spoke-ratio plot: spoke/edge length ratio against subdivision level, measured and
//! predicted.

use crate::axis::padded_log;
use crate::canvas::{render, series_style, Canvas};
use crate::frame::{figure_title, AxisKind, PanelText, Rect};
use crate::legend::{layout_with_legend, LegendEntry, Sample};
use crate::{check_positive, check_series, PlotError, PlotSize, Series};

/// Spoke/edge length ratio against subdivision level, measured against a prediction such
/// as (λ/0.5)^n.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SpokePlot {
    /// Figure title; may be empty.
    pub title: String,
    /// Measured ratios: x = level n, y = ratio (> 0).
    pub measured: Vec<Series>,
    /// Predicted ratios; `predicted[i]` is drawn in the colour of `measured[i]`.
    pub predicted: Vec<Series>,
}

/// Draw the spoke-ratio plot as a PNG.
///
/// x: level n, integer ticks, range padded by 0.4 on each side. y: ratio, logarithmic.
/// `measured[i]`: filled markers joined by a solid line; `predicted[i]`: a dashed line of
/// the same colour. Legend entries are interleaved (measured 0, predicted 0, measured 1, …)
/// and placed where the legend covers no data (see the crate docs).
///
/// Errors: no series at all, a series without points, a non-finite point, or a ratio ≤ 0
/// (series label and point index are named).
pub fn spoke_ratio_png(p: &SpokePlot, size: PlotSize) -> Result<Vec<u8>, PlotError> {
    if p.measured.is_empty() && p.predicted.is_empty() {
        return Err(PlotError::NoData(
            "no measured or predicted series".to_string(),
        ));
    }
    for s in p.measured.iter().chain(&p.predicted) {
        check_series(s)?;
        for (i, q) in s.points.iter().enumerate() {
            check_positive(&s.label, i, "ratio", q.1)?;
        }
    }
    render(size, |c| draw(c, p))
}

fn draw(c: &Canvas<'_>, p: &SpokePlot) -> Result<(), PlotError> {
    let top = figure_title(c, &p.title)?;
    let all = || {
        p.measured
            .iter()
            .chain(&p.predicted)
            .flat_map(|s| s.points.iter())
    };
    let xmin = all().map(|q| q.0).fold(f64::INFINITY, f64::min);
    let xmax = all().map(|q| q.0).fold(f64::NEG_INFINITY, f64::max);
    let ymin = all().map(|q| q.1).fold(f64::INFINITY, f64::min);
    let ymax = all().map(|q| q.1).fold(f64::NEG_INFINITY, f64::max);
    let xk = AxisKind::Integer(xmin - 0.4, xmax + 0.4);
    let (a, b) = padded_log(ymin, ymax, 0.06);
    let yk = AxisKind::Log(a, b);
    let area = Rect {
        x0: 0.0,
        y0: top,
        x1: c.w,
        y1: c.h,
    };
    let text = PanelText {
        title: "",
        note: "",
        x_label: "subdivision level n",
        y_label: "length ratio",
    };
    let n = p.measured.len().max(p.predicted.len());
    let mut entries = Vec::new();
    for i in 0..n {
        let (color, shape) = series_style(i);
        if let Some(s) = p.measured.get(i) {
            entries.push(LegendEntry {
                label: s.label.clone(),
                color,
                sample: Sample::Line,
                marker: Some((shape, true)),
            });
        }
        if let Some(s) = p.predicted.get(i) {
            entries.push(LegendEntry {
                label: s.label.clone(),
                color,
                sample: Sample::Dashed,
                marker: None,
            });
        }
    }
    let lay = layout_with_legend(c, area, text, xk, yk, 0.0, &entries, |f| {
        let mut o = Vec::new();
        for s in p.measured.iter().chain(&p.predicted) {
            f.trace(&s.points, 3.0, &mut o);
        }
        o
    })?;
    lay.panel.draw_axes(c)?;
    let f = &lay.panel.frame;
    let dash = Some((c.px(9.0), c.px(6.0)));
    for i in 0..n {
        let (color, shape) = series_style(i);
        if let Some(s) = p.predicted.get(i) {
            f.polyline(c, &s.points, color, c.px(2.0), dash)?;
        }
        if let Some(s) = p.measured.get(i) {
            f.polyline(c, &s.points, color, c.px(2.0), None)?;
            f.markers(c, &s.points, shape, true, c.px(4.5), color)?;
        }
    }
    lay.draw_legend(c)
}
