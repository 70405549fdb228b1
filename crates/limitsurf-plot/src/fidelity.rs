//! Fidelity plot: normal deviation of polygonization methods against triangle count.

use plotters::style::RGBColor;

use crate::axis::{padded_linear, padded_log};
use crate::canvas::{render, series_style, Canvas, Marker};
use crate::frame::{figure_title, AxisKind, PanelText, Rect};
use crate::legend::{layout_with_legend, LegendEntry, Sample};
use crate::{check_positive, PlotError, PlotSize};

/// One measurement: a method's mesh with this many triangles deviates this much from the
/// exact normals.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FidelityPoint {
    /// Method name (legend text; points with the same name form one series).
    pub method: String,
    /// Triangle count (> 0).
    pub triangles: f64,
    /// Maximum normal deviation in degrees (> 0, log axis).
    pub max_deviation_deg: f64,
    /// RMS normal deviation in degrees (> 0, log axis).
    pub rms_deviation_deg: f64,
}

/// Fidelity of polygonization methods: one point per (method, triangle count).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FidelityPlot {
    /// Figure title; may be empty.
    pub title: String,
    /// The measurements, any order.
    pub points: Vec<FidelityPoint>,
}

/// A data point `(x, y)`.
type Pt = (f64, f64);

const KEY: RGBColor = RGBColor(70, 70, 70);

/// Draw the fidelity plot as a PNG.
///
/// x: triangle count, logarithmic if the largest count is more than 3 times the smallest,
/// else linear. y: normal deviation in degrees, logarithmic. Each method gets a colour (and
/// marker shape) by order of first appearance in `points`; its points are sorted by
/// triangle count; maximum deviations are filled markers joined by a solid line, RMS
/// deviations hollow markers joined by a thin dashed line (no lines for a single point).
/// The legend lists the methods and a key for filled (max) and hollow (rms) markers.
///
/// Errors: no points; a non-finite value or a value ≤ 0 (the method name and the point's
/// index in `points` are named).
pub fn fidelity_png(p: &FidelityPlot, size: PlotSize) -> Result<Vec<u8>, PlotError> {
    if p.points.is_empty() {
        return Err(PlotError::NoData("no fidelity points".to_string()));
    }
    for (index, q) in p.points.iter().enumerate() {
        for (quantity, value) in [
            ("triangles", q.triangles),
            ("max deviation", q.max_deviation_deg),
            ("rms deviation", q.rms_deviation_deg),
        ] {
            if !value.is_finite() {
                return Err(PlotError::NonFinite {
                    series: q.method.clone(),
                    index,
                    x: q.triangles,
                    y: value,
                });
            }
            check_positive(&q.method, index, quantity, value)?;
        }
    }
    render(size, |c| draw(c, p))
}

fn draw(c: &Canvas<'_>, p: &FidelityPlot) -> Result<(), PlotError> {
    let top = figure_title(c, &p.title)?;
    // Methods by first appearance, points sorted by triangle count (stable).
    let mut methods: Vec<(&str, Vec<&FidelityPoint>)> = Vec::new();
    for q in &p.points {
        match methods.iter_mut().find(|(m, _)| *m == q.method) {
            Some((_, v)) => v.push(q),
            None => methods.push((&q.method, vec![q])),
        }
    }
    for (_, v) in &mut methods {
        v.sort_by(|a, b| a.triangles.total_cmp(&b.triangles));
    }

    let fold = |f: fn(f64, f64) -> f64, init: f64, g: &dyn Fn(&FidelityPoint) -> f64| {
        p.points.iter().map(g).fold(init, f)
    };
    let tmin = fold(f64::min, f64::INFINITY, &|q| q.triangles);
    let tmax = fold(f64::max, f64::NEG_INFINITY, &|q| q.triangles);
    let dmin = fold(f64::min, f64::INFINITY, &|q| {
        q.max_deviation_deg.min(q.rms_deviation_deg)
    });
    let dmax = fold(f64::max, f64::NEG_INFINITY, &|q| {
        q.max_deviation_deg.max(q.rms_deviation_deg)
    });
    let xk = if tmax > 3.0 * tmin {
        let (a, b) = padded_log(tmin, tmax, 0.06);
        AxisKind::Log(a, b)
    } else {
        let (a, b) = padded_linear(tmin, tmax, 0.06);
        AxisKind::Linear(a, b)
    };
    let (a, b) = padded_log(dmin, dmax, 0.08);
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
        x_label: "triangles",
        y_label: "normal deviation (degrees)",
    };
    // Per method: (max deviation points, rms deviation points).
    let series: Vec<(Vec<Pt>, Vec<Pt>)> = methods
        .iter()
        .map(|(_, pts)| {
            (
                pts.iter()
                    .map(|q| (q.triangles, q.max_deviation_deg))
                    .collect(),
                pts.iter()
                    .map(|q| (q.triangles, q.rms_deviation_deg))
                    .collect(),
            )
        })
        .collect();
    let mut entries: Vec<LegendEntry> = methods
        .iter()
        .enumerate()
        .map(|(i, (name, pts))| {
            let (color, shape) = series_style(i);
            LegendEntry {
                label: name.to_string(),
                color,
                sample: if pts.len() >= 2 {
                    Sample::Line
                } else {
                    Sample::None
                },
                marker: Some((shape, true)),
            }
        })
        .collect();
    entries.push(LegendEntry {
        label: "max deviation".to_string(),
        color: KEY,
        sample: Sample::None,
        marker: Some((Marker::Circle, true)),
    });
    entries.push(LegendEntry {
        label: "rms deviation".to_string(),
        color: KEY,
        sample: Sample::None,
        marker: Some((Marker::Circle, false)),
    });
    let lay = layout_with_legend(c, area, text, xk, yk, 0.0, &entries, |f| {
        let mut o = Vec::new();
        for (maxes, rmses) in &series {
            f.trace(maxes, 3.0, &mut o);
            f.trace(rmses, 3.0, &mut o);
        }
        o
    })?;
    lay.panel.draw_axes(c)?;
    let f = &lay.panel.frame;
    let r = c.px(5.5);
    for (i, (maxes, rmses)) in series.iter().enumerate() {
        let (color, _) = series_style(i);
        if maxes.len() >= 2 {
            f.polyline(c, maxes, color, c.px(2.0), None)?;
            f.polyline(c, rmses, color, c.px(1.5), Some((c.px(6.0), c.px(4.0))))?;
        }
    }
    // Markers over all lines.
    for (i, (maxes, rmses)) in series.iter().enumerate() {
        let (color, shape) = series_style(i);
        f.markers(c, maxes, shape, true, r, color)?;
        f.markers(c, rmses, shape, false, r, color)?;
    }
    lay.draw_legend(c)
}
