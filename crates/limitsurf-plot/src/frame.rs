//! Panels: a plotting rectangle with two axes, its layout inside an area of the image,
//! axes and grid drawing, clipped data drawing and legends.

use plotters::style::RGBColor;

use crate::axis::Axis;
use crate::canvas::{Canvas, HAlign, Marker, VAlign, BORDER, GREY_TEXT, GRID, GRID_MINOR, INK};
use crate::PlotError;

/// A pixel rectangle (x grows right, y grows down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    pub fn w(&self) -> f64 {
        self.x1 - self.x0
    }
    pub fn h(&self) -> f64 {
        self.y1 - self.y0
    }
}

/// How to build an axis once its pixel length is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum AxisKind {
    /// Linear over the range.
    Linear(f64, f64),
    /// Linear with integer ticks.
    Integer(f64, f64),
    /// Base-10 logarithmic over the range (both ends > 0).
    Log(f64, f64),
}

impl AxisKind {
    fn build(&self, len: f64, min_gap: f64) -> Axis {
        match *self {
            AxisKind::Linear(a, b) => Axis::linear(a, b, len, min_gap),
            AxisKind::Integer(a, b) => Axis::integer(a, b, len, min_gap),
            AxisKind::Log(a, b) => Axis::logarithmic(a, b, len, min_gap),
        }
    }
}

/// The texts of a panel.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct PanelText<'a> {
    /// Drawn centred above the plot (may be empty).
    pub title: &'a str,
    /// Small grey line under the title (may be empty).
    pub note: &'a str,
    /// Under the x axis.
    pub x_label: &'a str,
    /// Left of the y axis, reading upwards.
    pub y_label: &'a str,
}

/// A laid-out panel: the plotting frame and where its texts go.
#[derive(Debug, Clone)]
pub(crate) struct Panel<'a> {
    pub frame: Frame,
    pub text: PanelText<'a>,
    /// Vertical middle of the title line.
    pub title_y: f64,
    /// Vertical middle of the note line.
    pub note_y: f64,
    /// Top of the band reserved by `extra_top` in [`layout_panel`].
    pub extra_y: f64,
}

/// A plotting rectangle and its axes.
#[derive(Debug, Clone)]
pub(crate) struct Frame {
    pub r: Rect,
    pub xa: Axis,
    pub ya: Axis,
}

fn tick_len(c: &Canvas<'_>) -> f64 {
    c.px(5.0)
}

fn max_label_width(c: &Canvas<'_>, a: &Axis) -> Result<f64, PlotError> {
    let mut w: f64 = 0.0;
    for (_, s) in &a.major {
        w = w.max(c.text_width(s, c.tick_size())?);
    }
    Ok(w)
}

/// Space left of the frame needed by y tick labels and the y label.
fn left_need(c: &Canvas<'_>, ya: &Axis, y_label: &str) -> Result<f64, PlotError> {
    let mut need = tick_len(c) + c.px(4.0) + max_label_width(c, ya)?;
    if !y_label.is_empty() {
        need += c.px(8.0) + c.label_size();
    }
    Ok(need + c.px(6.0))
}

/// Space right of the frame needed by the last x tick label.
fn right_need(c: &Canvas<'_>, xa: &Axis, frame_w: f64) -> Result<f64, PlotError> {
    let mut need = c.px(14.0);
    if let Some((v, s)) = xa.major.last() {
        let x = xa.t(*v) * frame_w;
        let half = 0.5 * c.text_width(s, c.tick_size())?;
        need = need.max(half - (frame_w - x) + c.px(6.0));
    }
    Ok(need)
}

/// Lay out a panel in `area`: title, note, an `extra_top` pixel band (for a legend row),
/// the frame, tick labels and axis labels. Axis ticks are chosen for the final frame size.
pub(crate) fn layout_panel<'a>(
    c: &Canvas<'_>,
    area: Rect,
    text: PanelText<'a>,
    xk: AxisKind,
    yk: AxisKind,
    extra_top: f64,
) -> Result<Panel<'a>, PlotError> {
    let mut y = area.y0 + c.px(4.0);
    let mut title_y = y;
    if !text.title.is_empty() {
        let hgt = c.panel_title_size() * 1.5;
        title_y = y + 0.5 * hgt;
        y += hgt;
    }
    let mut note_y = y;
    if !text.note.is_empty() {
        let hgt = c.tick_size() * 1.5;
        note_y = y + 0.5 * hgt;
        y += hgt;
    }
    let extra_y = y;
    y += extra_top;
    // Half a tick label above the frame so the top y label is not cut.
    let top = y + 0.6 * c.tick_size();
    let mut bottom = area.y1 - c.px(6.0) - tick_len(c) - c.px(5.0) - c.tick_size();
    if !text.x_label.is_empty() {
        bottom -= c.px(8.0) + c.label_size();
    }
    let (x_gap, y_gap) = tick_gaps(c);
    // First pass with a guessed left margin, second with the measured one.
    let mut left = area.x0 + c.px(70.0);
    let mut right = area.x1 - c.px(14.0);
    let mut xa = xk.build(right - left, x_gap);
    let mut ya = yk.build(bottom - top, y_gap);
    for _ in 0..2 {
        left = area.x0 + left_need(c, &ya, text.y_label)?;
        right = area.x1 - right_need(c, &xa, right - left)?;
        if right - left < 20.0 || bottom - top < 20.0 {
            return Err(PlotError::Draw(
                "image too small for the panel layout".to_string(),
            ));
        }
        xa = xk.build(right - left, x_gap);
        ya = yk.build(bottom - top, y_gap);
    }
    // Tick labels are now fixed; make sure they fit (shrinking keeps the ticks valid).
    left = left.max(area.x0 + left_need(c, &ya, text.y_label)?);
    right = right.min(area.x1 - right_need(c, &xa, right - left)?);
    let frame = Frame {
        r: Rect {
            x0: left.round(),
            y0: top.round(),
            x1: right.round(),
            y1: bottom.round(),
        },
        xa,
        ya,
    };
    Ok(Panel {
        frame,
        text,
        title_y,
        note_y,
        extra_y,
    })
}

/// Smallest pixel distance between labelled ticks on x and on y.
fn tick_gaps(c: &Canvas<'_>) -> (f64, f64) {
    (c.px(80.0), c.px(42.0))
}

impl Panel<'_> {
    /// Move the frame to `r` (e.g. to square it) and re-choose ticks for its size.
    pub fn reframe(&mut self, c: &Canvas<'_>, r: Rect, xk: AxisKind, yk: AxisKind) {
        let (x_gap, y_gap) = tick_gaps(c);
        self.frame = Frame {
            r,
            xa: xk.build(r.w(), x_gap),
            ya: yk.build(r.h(), y_gap),
        };
    }

    /// Draw grid, frame, ticks, tick labels, axis labels, title and note.
    pub fn draw_axes(&self, c: &Canvas<'_>) -> Result<(), PlotError> {
        let f = &self.frame;
        let r = f.r;
        // Grid.
        for &v in &f.xa.minor {
            let x = f.px_x(v).round();
            c.line(&[(x, r.y0), (x, r.y1)], GRID_MINOR, 1.0)?;
        }
        for &v in &f.ya.minor {
            let y = f.px_y(v).round();
            c.line(&[(r.x0, y), (r.x1, y)], GRID_MINOR, 1.0)?;
        }
        for (v, _) in &f.xa.major {
            let x = f.px_x(*v).round();
            c.line(&[(x, r.y0), (x, r.y1)], GRID, 1.0)?;
        }
        for (v, _) in &f.ya.major {
            let y = f.px_y(*v).round();
            c.line(&[(r.x0, y), (r.x1, y)], GRID, 1.0)?;
        }
        c.stroke_rect(r.x0, r.y0, r.x1, r.y1, INK)?;
        // Ticks and tick labels.
        let tl = tick_len(c);
        let ts = c.tick_size();
        for (v, s) in &f.xa.major {
            let x = f.px_x(*v).round();
            c.line(&[(x, r.y1), (x, r.y1 + tl)], INK, 1.0)?;
            c.text(
                s,
                x,
                r.y1 + tl + c.px(5.0),
                ts,
                INK,
                HAlign::Center,
                VAlign::Top,
            )?;
        }
        for (v, s) in &f.ya.major {
            let y = f.px_y(*v).round();
            c.line(&[(r.x0 - tl, y), (r.x0, y)], INK, 1.0)?;
            c.text(
                s,
                r.x0 - tl - c.px(4.0),
                y,
                ts,
                INK,
                HAlign::Right,
                VAlign::Middle,
            )?;
        }
        // Axis labels.
        let ls = c.label_size();
        if !self.text.x_label.is_empty() {
            let y = r.y1 + tl + c.px(5.0) + ts + c.px(8.0);
            c.text(
                self.text.x_label,
                0.5 * (r.x0 + r.x1),
                y,
                ls,
                INK,
                HAlign::Center,
                VAlign::Top,
            )?;
        }
        if !self.text.y_label.is_empty() {
            let x = r.x0 - tl - c.px(4.0) - max_label_width(c, &f.ya)? - c.px(8.0) - 0.5 * ls;
            c.text_vertical(self.text.y_label, x, 0.5 * (r.y0 + r.y1), ls, INK)?;
        }
        // Title and note, centred over the frame.
        let cx = 0.5 * (r.x0 + r.x1);
        if !self.text.title.is_empty() {
            c.text(
                self.text.title,
                cx,
                self.title_y,
                c.panel_title_size(),
                INK,
                HAlign::Center,
                VAlign::Middle,
            )?;
        }
        if !self.text.note.is_empty() {
            c.text(
                self.text.note,
                cx,
                self.note_y,
                ts,
                GREY_TEXT,
                HAlign::Center,
                VAlign::Middle,
            )?;
        }
        Ok(())
    }
}

impl Frame {
    /// Pixel x of data x.
    pub fn px_x(&self, x: f64) -> f64 {
        self.r.x0 + self.xa.t(x) * self.r.w()
    }

    /// Pixel y of data y.
    pub fn px_y(&self, y: f64) -> f64 {
        self.r.y1 - self.ya.t(y) * self.r.h()
    }

    /// Pixel position of a data point.
    pub fn px(&self, p: (f64, f64)) -> (f64, f64) {
        (self.px_x(p.0), self.px_y(p.1))
    }

    /// Whether a pixel position lies in the frame (half a pixel of tolerance).
    pub fn contains(&self, p: (f64, f64)) -> bool {
        p.0 >= self.r.x0 - 0.5
            && p.0 <= self.r.x1 + 0.5
            && p.1 >= self.r.y0 - 0.5
            && p.1 <= self.r.y1 + 0.5
    }

    /// The polyline through data points, clipped to the frame, as pixel pieces.
    /// A point that maps to a non-finite pixel position breaks the line.
    pub fn clip(&self, data: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut cur: Vec<(f64, f64)> = Vec::new();
        for w in data.windows(2) {
            let (a, b) = (self.px(w[0]), self.px(w[1]));
            if !(a.0.is_finite() && a.1.is_finite() && b.0.is_finite() && b.1.is_finite()) {
                if cur.len() >= 2 {
                    out.push(std::mem::take(&mut cur));
                }
                cur.clear();
                continue;
            }
            match clip_segment(a, b, self.r) {
                Some(Clipped {
                    p,
                    q,
                    start_inside,
                    end_inside,
                }) => {
                    if !start_inside || cur.is_empty() {
                        if cur.len() >= 2 {
                            out.push(std::mem::take(&mut cur));
                        }
                        cur = vec![p];
                    }
                    cur.push(q);
                    if !end_inside {
                        out.push(std::mem::take(&mut cur));
                    }
                }
                None => {
                    if cur.len() >= 2 {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                }
            }
        }
        if cur.len() >= 2 {
            out.push(cur);
        }
        out
    }

    /// Draw the clipped polyline; `dash` = Some((dash, gap)) in pixels for a dashed line.
    pub fn polyline(
        &self,
        c: &Canvas<'_>,
        data: &[(f64, f64)],
        color: RGBColor,
        width: f64,
        dash: Option<(f64, f64)>,
    ) -> Result<(), PlotError> {
        for piece in self.clip(data) {
            match dash {
                Some((d, g)) => c.dashed(&piece, color, width, d, g)?,
                None => c.line(&piece, color, width)?,
            }
        }
        Ok(())
    }

    /// Draw markers at the data points that fall inside the frame.
    pub fn markers(
        &self,
        c: &Canvas<'_>,
        data: &[(f64, f64)],
        shape: Marker,
        filled: bool,
        r: f64,
        color: RGBColor,
    ) -> Result<(), PlotError> {
        for &p in data {
            let q = self.px(p);
            if q.0.is_finite() && q.1.is_finite() && self.contains(q) {
                c.marker(shape, filled, q.0, q.1, r, color)?;
            }
        }
        Ok(())
    }

    /// Pixel points along the clipped polyline, at most `step` pixels apart (obstacles for
    /// legend placement).
    pub fn trace(&self, data: &[(f64, f64)], step: f64, out: &mut Vec<(f64, f64)>) {
        for piece in self.clip(data) {
            for w in piece.windows(2) {
                let (a, b) = (w[0], w[1]);
                let d = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
                let n = ((d / step).ceil() as usize).clamp(1, 100_000);
                for i in 0..=n {
                    let t = i as f64 / n as f64;
                    out.push((a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t));
                }
            }
        }
        for &p in data {
            let q = self.px(p);
            if q.0.is_finite() && q.1.is_finite() && self.contains(q) {
                out.push(q);
            }
        }
    }
}

/// The visible part of a clipped segment.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Clipped {
    p: (f64, f64),
    q: (f64, f64),
    /// `p` is the original start.
    start_inside: bool,
    /// `q` is the original end.
    end_inside: bool,
}

/// Liang–Barsky clipping of segment `a`–`b` to `r`.
fn clip_segment(a: (f64, f64), b: (f64, f64), r: Rect) -> Option<Clipped> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                if t > t1 {
                    return None;
                }
                t0 = t0.max(t);
            } else {
                if t < t0 {
                    return None;
                }
                t1 = t1.min(t);
            }
        }
    }
    let p = (a.0 + t0 * dx, a.1 + t0 * dy);
    let q = (a.0 + t1 * dx, a.1 + t1 * dy);
    Some(Clipped {
        p,
        q,
        start_inside: t0 == 0.0,
        end_inside: t1 == 1.0,
    })
}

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

/// Draw the figure title centred at the top (nothing if empty); returns the y below it.
pub(crate) fn figure_title(c: &Canvas<'_>, title: &str) -> Result<f64, PlotError> {
    if title.is_empty() {
        return Ok(c.px(6.0));
    }
    let size = c.title_size();
    let h = (size * 1.8).round();
    c.text(
        title,
        0.5 * c.w,
        c.px(6.0) + 0.5 * h,
        size,
        INK,
        HAlign::Center,
        VAlign::Middle,
    )?;
    Ok(c.px(6.0) + h)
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

    #[test]
    fn clipping() {
        let r = Rect {
            x0: 0.0,
            y0: 0.0,
            x1: 10.0,
            y1: 10.0,
        };
        assert_eq!(
            clip_segment((1.0, 1.0), (2.0, 2.0), r),
            Some(Clipped {
                p: (1.0, 1.0),
                q: (2.0, 2.0),
                start_inside: true,
                end_inside: true
            })
        );
        assert_eq!(
            clip_segment((5.0, 5.0), (15.0, 5.0), r),
            Some(Clipped {
                p: (5.0, 5.0),
                q: (10.0, 5.0),
                start_inside: true,
                end_inside: false
            })
        );
        assert_eq!(clip_segment((11.0, 5.0), (15.0, 5.0), r), None);
        assert_eq!(
            clip_segment((-5.0, 5.0), (15.0, 5.0), r),
            Some(Clipped {
                p: (0.0, 5.0),
                q: (10.0, 5.0),
                start_inside: false,
                end_inside: false
            })
        );
    }
}
