//! Legends: entries (line, dashed line or note, with an optional marker), their box,
//! and where it goes: the first corner of the plot that covers no data, else the
//! emptiest place inside, else to the right of a narrowed plot; also legend rows above
//! a panel.

use plotters::style::RGBColor;

use crate::canvas::{Canvas, HAlign, Marker, VAlign, BORDER, GREY_TEXT};
use crate::frame::{layout_panel, AxisKind, Frame, Panel, PanelText, Rect};
use crate::PlotError;

/// What a legend entry shows left of its text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Sample {
    /// Nothing (a note).
    None,
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
}

/// One legend line.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LegendEntry {
    pub label: String,
    pub color: RGBColor,
    pub sample: Sample,
    /// Marker shape and whether it is filled.
    pub marker: Option<(Marker, bool)>,
}

struct LegendMetrics {
    sample_w: f64,
    sample_gap: f64,
    row_h: f64,
    pad: f64,
    font: f64,
}

fn metrics(c: &Canvas<'_>) -> LegendMetrics {
    LegendMetrics {
        sample_w: c.px(30.0),
        sample_gap: c.px(7.0),
        row_h: (c.tick_size() * 1.55).round(),
        pad: c.px(8.0),
        font: c.tick_size(),
    }
}

fn entry_width(c: &Canvas<'_>, m: &LegendMetrics, e: &LegendEntry) -> Result<f64, PlotError> {
    let tw = c.text_width(&e.label, m.font)?;
    Ok(if e.sample == Sample::None && e.marker.is_none() {
        tw
    } else {
        m.sample_w + m.sample_gap + tw
    })
}

/// Draw one entry with its sample starting at `x`, vertically centred on `y`.
fn draw_entry(
    c: &Canvas<'_>,
    m: &LegendMetrics,
    e: &LegendEntry,
    x: f64,
    y: f64,
) -> Result<(), PlotError> {
    let width = c.px(2.0);
    let has_sample = e.sample != Sample::None || e.marker.is_some();
    let yl = y.round();
    match e.sample {
        Sample::None => {}
        Sample::Line => c.line(&[(x, yl), (x + m.sample_w, yl)], e.color, width)?,
        Sample::Dashed => c.dashed(
            &[(x, yl), (x + m.sample_w, yl)],
            e.color,
            width,
            c.px(7.0),
            c.px(4.0),
        )?,
    }
    if let Some((shape, filled)) = e.marker {
        c.marker(shape, filled, x + 0.5 * m.sample_w, yl, c.px(4.5), e.color)?;
    }
    let tx = if has_sample {
        x + m.sample_w + m.sample_gap
    } else {
        x
    };
    let color = if has_sample {
        crate::canvas::INK
    } else {
        GREY_TEXT
    };
    c.text(&e.label, tx, y, m.font, color, HAlign::Left, VAlign::Middle)
}

/// Size of a boxed, one-entry-per-row legend.
fn box_size(c: &Canvas<'_>, entries: &[LegendEntry]) -> Result<(f64, f64), PlotError> {
    let m = metrics(c);
    let mut w: f64 = 0.0;
    for e in entries {
        w = w.max(entry_width(c, &m, e)?);
    }
    Ok((
        (w + 2.0 * m.pad).ceil(),
        (entries.len() as f64 * m.row_h + 2.0 * m.pad - 0.3 * m.row_h).ceil(),
    ))
}

fn draw_box(c: &Canvas<'_>, entries: &[LegendEntry], x: f64, y: f64) -> Result<(), PlotError> {
    let m = metrics(c);
    let (w, h) = box_size(c, entries)?;
    c.fill_rect(x, y, x + w, y + h, RGBColor(255, 255, 255))?;
    c.stroke_rect(x, y, x + w, y + h, BORDER)?;
    for (i, e) in entries.iter().enumerate() {
        let yc = y + m.pad + (i as f64 + 0.35) * m.row_h;
        draw_entry(c, &m, e, x + m.pad, yc)?;
    }
    Ok(())
}

/// The entries that fit in a boxed legend at most `max_h` pixels tall; the rest are
/// summarised as "… and N more".
fn fit_entries(
    c: &Canvas<'_>,
    entries: &[LegendEntry],
    max_h: f64,
) -> Result<Vec<LegendEntry>, PlotError> {
    let mut shown: Vec<LegendEntry> = entries.to_vec();
    loop {
        let (_, h) = box_size(c, &shown)?;
        if h <= max_h || shown.len() <= 2 {
            return Ok(shown);
        }
        let keep = shown.len() - 2;
        shown.truncate(keep);
        let more = entries.len() - keep;
        shown.push(LegendEntry {
            label: format!("… and {more} more"),
            color: GREY_TEXT,
            sample: Sample::None,
            marker: None,
        });
    }
}

/// Obstacle counts over a frame with prefix sums, so that the number of obstacle points in
/// any box is found in constant time.
struct ObstacleGrid {
    x0: i64,
    y0: i64,
    w: i64,
    h: i64,
    /// `(w + 1) × (h + 1)` prefix sums.
    sum: Vec<u32>,
}

impl ObstacleGrid {
    fn new(r: Rect, obstacles: &[(f64, f64)]) -> ObstacleGrid {
        let (x0, y0) = (r.x0.floor() as i64, r.y0.floor() as i64);
        let (w, h) = (
            (r.x1.ceil() as i64 - x0 + 1).max(1),
            (r.y1.ceil() as i64 - y0 + 1).max(1),
        );
        let stride = (w + 1) as usize;
        let mut sum = vec![0u32; stride * (h + 1) as usize];
        for p in obstacles {
            let (x, y) = (p.0.round() as i64 - x0, p.1.round() as i64 - y0);
            if (0..w).contains(&x) && (0..h).contains(&y) {
                let i = (y as usize + 1) * stride + x as usize + 1;
                sum[i] = sum[i].saturating_add(1);
            }
        }
        for y in 1..=h as usize {
            for x in 1..=w as usize {
                let i = y * stride + x;
                sum[i] = sum[i]
                    .saturating_add(sum[i - 1])
                    .saturating_add(sum[i - stride])
                    .saturating_sub(sum[i - stride - 1]);
            }
        }
        ObstacleGrid { x0, y0, w, h, sum }
    }

    /// Obstacles with pixel position in `[x0, x1] × [y0, y1]`.
    fn count(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> u32 {
        let cx = |v: f64| (v.round() as i64 - self.x0).clamp(0, self.w);
        let cy = |v: f64| (v.round() as i64 - self.y0).clamp(0, self.h);
        let (a, b) = (cx(x0), (cx(x1) + 1).min(self.w));
        let (c, d) = (cy(y0), (cy(y1) + 1).min(self.h));
        if b <= a || d <= c {
            return 0;
        }
        let stride = (self.w + 1) as usize;
        let at = |x: i64, y: i64| self.sum[y as usize * stride + x as usize];
        at(b, d)
            .wrapping_sub(at(a, d))
            .wrapping_sub(at(b, c))
            .wrapping_add(at(a, c))
    }
}

/// The best position (top-left corner) for a `w`×`h` legend inside `r` and the number of
/// obstacle points it covers: the first free corner (upper right, upper left, lower right,
/// lower left); else the position on a 4-pixel grid covering the fewest obstacles, nearest
/// to a corner.
fn best_inside(
    c: &Canvas<'_>,
    r: Rect,
    w: f64,
    h: f64,
    obstacles: &[(f64, f64)],
) -> ((f64, f64), u32) {
    let inset = c.px(8.0);
    let margin = c.px(4.0);
    let grid = ObstacleGrid::new(r, obstacles);
    let score = |x: f64, y: f64| grid.count(x - margin, y - margin, x + w + margin, y + h + margin);
    let (xmin, xmax) = (r.x0 + inset, r.x1 - inset - w);
    let (ymin, ymax) = (r.y0 + inset, r.y1 - inset - h);
    for (x, y) in [(xmax, ymin), (xmin, ymin), (xmax, ymax), (xmin, ymax)] {
        if score(x, y) == 0 {
            return ((x.round(), y.round()), 0);
        }
    }
    let mut best = (
        (xmax.round(), ymin.round()),
        score(xmax, ymin),
        f64::INFINITY,
    );
    if xmax < xmin || ymax < ymin {
        return (best.0, best.1);
    }
    let step = 4.0;
    let nx = ((xmax - xmin) / step).floor() as i64;
    let ny = ((ymax - ymin) / step).floor() as i64;
    for j in 0..=ny {
        for i in 0..=nx {
            let x = if i == nx {
                xmax
            } else {
                xmin + step * i as f64
            };
            let y = if j == ny {
                ymax
            } else {
                ymin + step * j as f64
            };
            let sc = score(x, y);
            let corner = (x - xmin).min(xmax - x) + (y - ymin).min(ymax - y);
            if sc < best.1 || (sc == best.1 && corner < best.2) {
                best = ((x.round(), y.round()), sc, corner);
            }
        }
    }
    (best.0, best.1)
}

/// A panel and where its boxed legend goes.
pub(crate) struct LegendLayout<'a> {
    pub panel: Panel<'a>,
    /// The entries shown (possibly summarised).
    pub entries: Vec<LegendEntry>,
    /// Top-left corner of the legend box.
    pub pos: (f64, f64),
}

impl LegendLayout<'_> {
    /// Draw the legend box.
    pub fn draw_legend(&self, c: &Canvas<'_>) -> Result<(), PlotError> {
        if self.entries.is_empty() {
            return Ok(());
        }
        draw_box(c, &self.entries, self.pos.0, self.pos.1)
    }
}

/// Lay out a panel (see [`layout_panel`]) with a boxed legend: in the first corner of the
/// frame (upper right, upper left, lower right, lower left) that covers none of the
/// `obstacles` pixel points computed for the frame, else anywhere inside where it covers
/// none; if there is no such place, right of the frame (the frame is narrowed), unless
/// that would take more than 35% of the width, in which case inside where it covers the
/// fewest obstacles.
#[allow(clippy::too_many_arguments)]
pub(crate) fn layout_with_legend<'a>(
    c: &Canvas<'_>,
    area: Rect,
    text: PanelText<'a>,
    xk: AxisKind,
    yk: AxisKind,
    extra_top: f64,
    entries: &[LegendEntry],
    obstacles: impl Fn(&Frame) -> Vec<(f64, f64)>,
) -> Result<LegendLayout<'a>, PlotError> {
    let panel = layout_panel(c, area, text, xk, yk, extra_top)?;
    if entries.is_empty() {
        return Ok(LegendLayout {
            pos: (panel.frame.r.x1, panel.frame.r.y0),
            panel,
            entries: Vec::new(),
        });
    }
    let inset = c.px(8.0);
    let shown = fit_entries(c, entries, panel.frame.r.h() - 2.0 * inset)?;
    let (w, h) = box_size(c, &shown)?;
    let (pos, score) = best_inside(c, panel.frame.r, w, h, &obstacles(&panel.frame));
    if score == 0 {
        return Ok(LegendLayout {
            panel,
            entries: shown,
            pos,
        });
    }
    let outside = w + c.px(20.0);
    if outside <= 0.35 * area.w() {
        let narrowed = Rect {
            x1: area.x1 - outside,
            ..area
        };
        let panel = layout_panel(c, narrowed, text, xk, yk, extra_top)?;
        let shown = fit_entries(c, entries, panel.frame.r.h())?;
        let pos = ((panel.frame.r.x1 + c.px(14.0)).round(), panel.frame.r.y0);
        return Ok(LegendLayout {
            panel,
            entries: shown,
            pos,
        });
    }
    Ok(LegendLayout {
        panel,
        entries: shown,
        pos,
    })
}

/// Height of a legend laid out as wrapped rows within `max_w` pixels.
pub(crate) fn row_legend_height(
    c: &Canvas<'_>,
    entries: &[LegendEntry],
    max_w: f64,
) -> Result<f64, PlotError> {
    Ok(row_layout(c, entries, max_w)?.len() as f64 * metrics(c).row_h)
}

/// Entry indices and widths per row.
fn row_layout(
    c: &Canvas<'_>,
    entries: &[LegendEntry],
    max_w: f64,
) -> Result<Vec<Vec<(usize, f64)>>, PlotError> {
    let m = metrics(c);
    let spacing = c.px(18.0);
    let mut rows: Vec<Vec<(usize, f64)>> = Vec::new();
    let mut used = 0.0;
    for (i, e) in entries.iter().enumerate() {
        let w = entry_width(c, &m, e)?;
        if rows.is_empty() || (used > 0.0 && used + spacing + w > max_w) {
            rows.push(Vec::new());
            used = 0.0;
        }
        used += if used > 0.0 { spacing + w } else { w };
        if let Some(row) = rows.last_mut() {
            row.push((i, w));
        }
    }
    Ok(rows)
}

/// Draw a legend as wrapped rows, each centred on `cx`, starting at `top`.
pub(crate) fn draw_row_legend(
    c: &Canvas<'_>,
    entries: &[LegendEntry],
    cx: f64,
    top: f64,
    max_w: f64,
) -> Result<(), PlotError> {
    let m = metrics(c);
    let spacing = c.px(18.0);
    for (ri, row) in row_layout(c, entries, max_w)?.iter().enumerate() {
        let total: f64 =
            row.iter().map(|(_, w)| w).sum::<f64>() + spacing * (row.len() as f64 - 1.0);
        let mut x = (cx - 0.5 * total).round();
        let y = top + (ri as f64 + 0.5) * m.row_h;
        for &(i, w) in row {
            draw_entry(c, &m, &entries[i], x, y)?;
            x += w + spacing;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn obstacle_counts() {
        let r = Rect {
            x0: 10.0,
            y0: 10.0,
            x1: 50.0,
            y1: 40.0,
        };
        let pts = [(12.0, 12.0), (20.0, 30.0), (49.0, 39.0), (100.0, 100.0)];
        let g = ObstacleGrid::new(r, &pts);
        assert_eq!(g.count(0.0, 0.0, 100.0, 100.0), 3);
        assert_eq!(g.count(11.0, 11.0, 13.0, 13.0), 1);
        assert_eq!(g.count(21.0, 0.0, 48.0, 100.0), 0);
        assert_eq!(g.count(20.0, 30.0, 20.0, 30.0), 1);
        assert_eq!(g.count(50.0, 40.0, 80.0, 80.0), 0);
    }
}
