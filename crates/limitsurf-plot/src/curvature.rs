//! Curvature plot: Gaussian and mean curvature along rays from an extraordinary vertex.

use plotters::style::RGBColor;

use crate::axis::padded_linear;
use crate::canvas::{render, series_style, Canvas, Marker};
use crate::frame::{figure_title, AxisKind, PanelText, Rect};
use crate::legend::{layout_with_legend, LegendEntry, Sample};
use crate::{check_series, PlotError, PlotSize, Series};

/// Curvature along rays from an extraordinary vertex (e.g. from exact evaluation).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CurvaturePlot {
    /// Figure title; may be empty.
    pub title: String,
    /// Label of the x axis of both panels, e.g. "distance from EV".
    pub x_label: String,
    /// Gaussian curvature K against x, one series per ray.
    pub gaussian: Vec<Series>,
    /// Mean curvature H against x, one series per ray.
    pub mean: Vec<Series>,
}

const ZERO_LINE: RGBColor = RGBColor(110, 110, 110);

/// Draw the curvature plot as a PNG.
///
/// Two panels side by side, Gaussian curvature K (left) and mean curvature H (right), one
/// line per series coloured by its index in its list (same index, same colour in both
/// panels), a legend per panel placed where it covers no data (see the crate docs), and a
/// thin grey line at 0 when 0 is in range. If one list is empty only the other panel is
/// drawn, full width. Past 8 series the colours repeat with dashed lines.
///
/// The y axis is linear. The x axis is linear over the data range (extended to 0 when 0
/// is within 10% of the span), except for positive x crowded at the low end (more than
/// half of the samples in the first 5% of a range spanning a factor of at least 100, as
/// with samples spaced geometrically towards the EV), which get a logarithmic x axis so
/// that the approach to the EV is visible. The y range is the data range plus 6%
/// on each side, except when values stick out far (typically next to the extraordinary
/// vertex): with p1 and p99 the 1st and 99th percentiles of all y values of the panel, if
/// some value lies outside the band [p1 − (p99 − p1)/2, p99 + (p99 − p1)/2], the y range
/// becomes the extent of the values inside that band (plus 6%), lines are cut at the
/// frame, and the panel says so in a note under its title ("y clipped to the 1st–99th
/// percentile band ± 50%: N of M values off-scale", shortened if the panel is narrow).
///
/// Errors: both lists empty, a series without points, or a non-finite point (the series
/// label and point index are named).
pub fn curvature_png(p: &CurvaturePlot, size: PlotSize) -> Result<Vec<u8>, PlotError> {
    if p.gaussian.is_empty() && p.mean.is_empty() {
        return Err(PlotError::NoData(
            "no Gaussian or mean curvature series".to_string(),
        ));
    }
    for s in p.gaussian.iter().chain(&p.mean) {
        check_series(s)?;
    }
    render(size, |c| draw(c, p))
}

/// The y range of a panel and how many values fall outside it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct YRange {
    lo: f64,
    hi: f64,
    off_scale: usize,
    total: usize,
}

/// Percentile `q` in [0, 1] of sorted values, linear interpolation.
fn percentile(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let i = pos.floor() as usize;
    let j = (i + 1).min(sorted.len() - 1);
    let t = pos - i as f64;
    sorted[i] + (sorted[j] - sorted[i]) * t
}

fn y_range(series: &[Series]) -> YRange {
    let mut v: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .collect();
    v.sort_by(f64::total_cmp);
    let (min, max) = (v[0], v[v.len() - 1]);
    let (p1, p99) = (percentile(&v, 0.01), percentile(&v, 0.99));
    let core = p99 - p1;
    let (band_lo, band_hi) = (p1 - 0.5 * core, p99 + 0.5 * core);
    if min < band_lo || max > band_hi {
        // The extent of the values inside the band.
        let inside = || v.iter().copied().filter(|&y| y >= band_lo && y <= band_hi);
        let lo = inside().fold(f64::INFINITY, f64::min);
        let hi = inside().fold(f64::NEG_INFINITY, f64::max);
        let off_scale = v.iter().filter(|&&y| y < lo || y > hi).count();
        let (lo, hi) = padded_linear(lo, hi, 0.06);
        YRange {
            lo,
            hi,
            off_scale,
            total: v.len(),
        }
    } else {
        let (lo, hi) = padded_linear(min, max, 0.06);
        YRange {
            lo,
            hi,
            off_scale: 0,
            total: v.len(),
        }
    }
}

/// The x axis of a panel: logarithmic for positive x crowded at the low end (more than
/// half of the samples in the first 5% of a range spanning a factor ≥ 100, as with
/// geometrically spaced samples towards the EV), else linear over the data range,
/// extended to 0 when 0 is within 10% of the span.
fn x_axis(series: &[Series]) -> AxisKind {
    let mut xs: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .collect();
    xs.sort_by(f64::total_cmp);
    let (lo, hi) = (xs[0], xs[xs.len() - 1]);
    let median = xs[xs.len() / 2];
    if lo > 0.0 && hi >= 100.0 * lo && median - lo < 0.05 * (hi - lo) {
        return AxisKind::Log(lo, hi);
    }
    if hi <= lo {
        let (a, b) = padded_linear(lo, hi, 0.0);
        return AxisKind::Linear(a, b);
    }
    let span = hi - lo;
    let lo = if lo > 0.0 && lo < 0.1 * span { 0.0 } else { lo };
    let hi = if hi < 0.0 && -hi < 0.1 * span {
        0.0
    } else {
        hi
    };
    AxisKind::Linear(lo, hi)
}

/// Series past the palette size are drawn dashed (every other round of colours).
fn dashed(i: usize) -> bool {
    (i / crate::canvas::PALETTE.len()) % 2 == 1
}

fn draw(c: &Canvas<'_>, p: &CurvaturePlot) -> Result<(), PlotError> {
    let top = figure_title(c, &p.title)?;
    let mut panels: Vec<(&[Series], &str, &str)> = Vec::new();
    if !p.gaussian.is_empty() {
        panels.push((&p.gaussian, "Gaussian curvature K", "K"));
    }
    if !p.mean.is_empty() {
        panels.push((&p.mean, "mean curvature H", "H"));
    }
    let n = panels.len() as f64;
    let area_of = |k: usize| Rect {
        x0: (c.w * k as f64 / n).round(),
        y0: top,
        x1: (c.w * (k as f64 + 1.0) / n).round(),
        y1: c.h,
    };
    let mut notes = Vec::new();
    for (k, (series, _, _)) in panels.iter().enumerate() {
        let yr = y_range(series);
        let note = if yr.off_scale > 0 {
            let (n, m) = (yr.off_scale, yr.total);
            let candidates = [
                format!(
                    "y clipped to the 1st–99th percentile band ± 50%: {n} of {m} values off-scale"
                ),
                format!("y clipped to 1st–99th percentile band: {n} of {m} off-scale"),
                format!("y clipped: {n} of {m} values off-scale"),
            ];
            let mut chosen = candidates[2].clone();
            for cand in &candidates {
                if c.text_width(cand, c.tick_size())? <= area_of(k).w() - c.px(30.0) {
                    chosen = cand.clone();
                    break;
                }
            }
            chosen
        } else {
            String::new()
        };
        notes.push((yr, note));
    }
    // A panel without a note still reserves the note line (a blank note) so that the
    // frames of both panels line up.
    if notes.iter().any(|(_, note)| !note.is_empty()) {
        for (_, note) in &mut notes {
            if note.is_empty() {
                *note = " ".to_string();
            }
        }
    }
    for (k, ((series, title, y_label), (yr, note))) in panels.iter().zip(&notes).enumerate() {
        let area = area_of(k);
        let xk = x_axis(series);
        let text = PanelText {
            title,
            note,
            x_label: &p.x_label,
            y_label,
        };
        let entries: Vec<LegendEntry> = series
            .iter()
            .enumerate()
            .map(|(i, s)| LegendEntry {
                label: s.label.clone(),
                color: series_style(i).0,
                sample: if dashed(i) {
                    Sample::Dashed
                } else {
                    Sample::Line
                },
                marker: None,
            })
            .collect();
        let lay = layout_with_legend(
            c,
            area,
            text,
            xk,
            AxisKind::Linear(yr.lo, yr.hi),
            0.0,
            &entries,
            |f| {
                let mut o = Vec::new();
                for s in series.iter() {
                    f.trace(&s.points, 3.0, &mut o);
                }
                o
            },
        )?;
        lay.panel.draw_axes(c)?;
        let f = &lay.panel.frame;
        if yr.lo < 0.0 && yr.hi > 0.0 {
            f.polyline(c, &[(f.xa.lo, 0.0), (f.xa.hi, 0.0)], ZERO_LINE, 1.0, None)?;
        }
        for (i, s) in series.iter().enumerate() {
            let (color, _) = series_style(i);
            let dash = dashed(i).then(|| (c.px(8.0), c.px(5.0)));
            f.polyline(c, &s.points, color, c.px(2.0), dash)?;
            if s.points.len() == 1 {
                f.markers(c, &s.points, Marker::Circle, true, c.px(4.0), color)?;
            }
        }
        lay.draw_legend(c)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn x_axis_choice() {
        let lin = Series::new("a", (0..=10).map(|i| (0.03 * i as f64, 1.0)).collect());
        assert_eq!(x_axis(&[lin]), AxisKind::Linear(0.0, 0.3));
        let near0 = Series::new("a", vec![(0.05, 1.0), (0.5, 2.0), (1.0, 1.0)]);
        assert_eq!(x_axis(&[near0]), AxisKind::Linear(0.0, 1.0));
        let away = Series::new("a", vec![(0.5, 1.0), (1.0, 1.0)]);
        assert_eq!(x_axis(&[away]), AxisKind::Linear(0.5, 1.0));
        let geo = Series::new(
            "a",
            (0..97)
                .map(|i| (0.5f64.powf(1.0 + 12.0 * (1.0 - i as f64 / 96.0)), 1.0))
                .collect(),
        );
        assert!(matches!(x_axis(&[geo]), AxisKind::Log(..)));
    }

    #[test]
    fn smooth_data_is_not_clipped() {
        let s = Series::new(
            "a",
            (0..100)
                .map(|i| (i as f64, (i as f64 * 0.1).sin()))
                .collect(),
        );
        let r = y_range(&[s]);
        assert_eq!(r.off_scale, 0);
        assert!(r.lo < -0.99 && r.hi > 0.99);
    }

    #[test]
    fn outliers_are_clipped() {
        let mut pts: Vec<(f64, f64)> = (0..200)
            .map(|i| (i as f64, 1.0 + 0.001 * i as f64))
            .collect();
        pts[50].1 = 1e6;
        let r = y_range(&[Series::new("a", pts)]);
        assert_eq!(r.off_scale, 1);
        assert!(r.hi < 2.0);
    }
}
