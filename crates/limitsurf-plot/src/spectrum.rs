//! Spectrum plot: eigenvalues in the complex plane and their sorted moduli.

use plotters::style::RGBColor;

use crate::canvas::{render, Canvas, HAlign, Marker, VAlign};
use crate::frame::{figure_title, layout_panel, AxisKind, PanelText, Rect};
use crate::legend::{draw_row_legend, row_legend_height, LegendEntry, Sample};
use crate::{PlotError, PlotSize};

/// Spectrum of a subdivision scheme's local subdivision matrix at an extraordinary vertex.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SpectrumPlot {
    /// Figure title (e.g. "Loop, valence 8"); may be empty.
    pub title: String,
    /// Eigenvalues as `(re, im)`, any order, repeated by multiplicity.
    pub eigenvalues: Vec<(f64, f64)>,
    /// Subdominant eigenvalue modulus λ (finite, ≥ 0), drawn as a circle and a line.
    pub lambda: f64,
    /// Subsubdominant eigenvalue modulus μ (finite, ≥ 0), drawn as a circle and a line.
    pub mu: f64,
}

const DOTS: RGBColor = RGBColor(25, 45, 110);
const UNIT: RGBColor = RGBColor(120, 120, 120);
const LAMBDA: RGBColor = RGBColor(214, 39, 40);
const MU: RGBColor = RGBColor(44, 160, 44);

/// Draw the spectrum as a PNG.
///
/// Left: eigenvalues in the complex plane (equal aspect, square frame) with the unit circle
/// (grey), |z| = λ (red, dashed) and |z| = μ (green, dashed), named in a legend row above.
/// Right: moduli sorted descending against their 0-based index, with dashed lines at λ
/// and μ labelled "λ = …" / "μ = …" (three decimals) at their right end.
///
/// Errors: no eigenvalues, a non-finite eigenvalue (series "eigenvalues", with its index),
/// λ or μ non-finite or negative, or an unsupported size.
pub fn spectrum_png(p: &SpectrumPlot, size: PlotSize) -> Result<Vec<u8>, PlotError> {
    if p.eigenvalues.is_empty() {
        return Err(PlotError::NoData("no eigenvalues".to_string()));
    }
    for (index, &(x, y)) in p.eigenvalues.iter().enumerate() {
        if !(x.is_finite() && y.is_finite()) {
            return Err(PlotError::NonFinite {
                series: "eigenvalues".to_string(),
                index,
                x,
                y,
            });
        }
    }
    for (name, value) in [("lambda", p.lambda), ("mu", p.mu)] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(PlotError::InvalidParameter {
                name,
                value,
                reason: "must be a finite modulus >= 0",
            });
        }
    }
    render(size, |c| draw(c, p))
}

fn draw(c: &Canvas<'_>, p: &SpectrumPlot) -> Result<(), PlotError> {
    let top = figure_title(c, &p.title)?;
    let moduli: Vec<f64> = p.eigenvalues.iter().map(|&(x, y)| x.hypot(y)).collect();
    let max_mod = moduli
        .iter()
        .copied()
        .fold(1.0f64, f64::max)
        .max(p.lambda)
        .max(p.mu);
    let lambda_label = format!("λ = {:.3}", p.lambda);
    let mu_label = format!("μ = {:.3}", p.mu);

    let mid = (0.5 * c.w).round();
    let mut left_area = Rect {
        x0: 0.0,
        y0: top,
        x1: mid,
        y1: c.h,
    };
    let mut right_area = Rect {
        x0: mid,
        y0: top,
        x1: c.w,
        y1: c.h,
    };

    let legend = vec![
        LegendEntry {
            label: "|z| = 1".to_string(),
            color: UNIT,
            sample: Sample::Line,
            marker: None,
        },
        LegendEntry {
            label: lambda_label.clone(),
            color: LAMBDA,
            sample: Sample::Dashed,
            marker: None,
        },
        LegendEntry {
            label: mu_label.clone(),
            color: MU,
            sample: Sample::Dashed,
            marker: None,
        },
    ];
    let legend_w = left_area.w() - c.px(90.0);
    let extra = row_legend_height(c, &legend, legend_w)? + c.px(4.0);

    let r = 1.1 * max_mod;
    let xk = AxisKind::Linear(-r, r);
    let left_text = PanelText {
        title: "eigenvalues in the complex plane",
        note: "",
        x_label: "Re z",
        y_label: "Im z",
    };
    let n = p.eigenvalues.len();
    let rk_x = AxisKind::Integer(-0.6, n as f64 - 0.4);
    let rk_y = AxisKind::Linear(0.0, 1.08 * max_mod);
    let right_text = PanelText {
        title: "moduli, sorted descending",
        note: "",
        x_label: "index",
        y_label: "|z|",
    };

    // Equal aspect: widen the left panel (up to 58% of the width) until its frame is
    // square; spare height that remains goes evenly above and below both panels so that
    // the frames stay aligned.
    let probe = layout_panel(c, left_area, left_text, xk, xk, extra)?;
    let want = left_area.w() + probe.frame.r.h() - probe.frame.r.w();
    let split = want.clamp(0.42 * c.w, 0.58 * c.w).round();
    left_area.x1 = split;
    right_area.x0 = split;
    let probe = layout_panel(c, left_area, left_text, xk, xk, extra)?;
    let slack = (probe.frame.r.h() - probe.frame.r.w()).max(0.0);
    if slack > 0.0 {
        let half = (0.5 * slack).floor();
        for a in [&mut left_area, &mut right_area] {
            a.y0 += half;
            a.y1 -= half;
        }
    }
    let mut left = layout_panel(c, left_area, left_text, xk, xk, extra)?;
    let fr = left.frame.r;
    let side = fr.w().min(fr.h());
    let sq = Rect {
        x0: (fr.x0 + 0.5 * (fr.w() - side)).round(),
        y0: fr.y0,
        x1: (fr.x0 + 0.5 * (fr.w() - side)).round() + side,
        y1: fr.y0 + side,
    };
    left.reframe(c, sq, xk, xk);
    let mut right = layout_panel(c, right_area, right_text, rk_x, rk_y, extra)?;
    if right.frame.r.y1 > sq.y1 {
        let mut rr = right.frame.r;
        rr.y1 = sq.y1;
        right.reframe(c, rr, rk_x, rk_y);
    }

    // Left panel.
    left.draw_axes(c)?;
    let f = &left.frame;
    let circle = |rad: f64| -> Vec<(f64, f64)> {
        (0..=720)
            .map(|k| {
                let t = k as f64 * std::f64::consts::PI / 360.0;
                (rad * t.cos(), rad * t.sin())
            })
            .collect()
    };
    let dash = Some((c.px(8.0), c.px(5.0)));
    f.polyline(c, &circle(1.0), UNIT, c.px(1.5), None)?;
    f.polyline(c, &circle(p.lambda), LAMBDA, c.px(2.0), dash)?;
    f.polyline(c, &circle(p.mu), MU, c.px(2.0), dash)?;
    f.markers(c, &p.eigenvalues, Marker::Circle, true, c.px(4.5), DOTS)?;
    draw_row_legend(
        c,
        &legend,
        0.5 * (f.r.x0 + f.r.x1),
        left.extra_y,
        legend_w.max(f.r.w()),
    )?;

    // Right panel.
    right.draw_axes(c)?;
    let f = &right.frame;
    let mut sorted = moduli.clone();
    sorted.sort_by(|a, b| b.total_cmp(a));
    let pts: Vec<(f64, f64)> = sorted
        .iter()
        .enumerate()
        .map(|(i, &m)| (i as f64, m))
        .collect();
    let (x_lo, x_hi) = (f.xa.lo, f.xa.hi);
    f.polyline(
        c,
        &[(x_lo, p.lambda), (x_hi, p.lambda)],
        LAMBDA,
        c.px(2.0),
        dash,
    )?;
    f.polyline(c, &[(x_lo, p.mu), (x_hi, p.mu)], MU, c.px(2.0), dash)?;
    f.markers(c, &pts, Marker::Circle, true, c.px(4.5), DOTS)?;
    let xr = f.r.x1 - c.px(8.0);
    let ts = c.tick_size();
    let gap = c.px(4.0);
    if (p.lambda - p.mu).abs() <= 1e-12 * p.lambda.max(1.0) {
        let y = f.px_y(p.lambda);
        let label = format!("λ = μ = {:.3}", p.lambda);
        c.text(
            &label,
            xr,
            y - gap,
            ts,
            LAMBDA,
            HAlign::Right,
            VAlign::Bottom,
        )?;
    } else {
        let (hi, lo) = if p.lambda > p.mu {
            ((p.lambda, &lambda_label, LAMBDA), (p.mu, &mu_label, MU))
        } else {
            ((p.mu, &mu_label, MU), (p.lambda, &lambda_label, LAMBDA))
        };
        c.text(
            hi.1,
            xr,
            f.px_y(hi.0) - gap,
            ts,
            hi.2,
            HAlign::Right,
            VAlign::Bottom,
        )?;
        c.text(
            lo.1,
            xr,
            f.px_y(lo.0) + gap,
            ts,
            lo.2,
            HAlign::Right,
            VAlign::Top,
        )?;
    }
    Ok(())
}
