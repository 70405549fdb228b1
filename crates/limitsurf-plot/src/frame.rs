//! Panels: a plotting rectangle with two axes, its layout inside an area of the image,
//! axes and grid drawing, and clipped data drawing. Legends are in `legend.rs`.

use plotters::style::RGBColor;

use crate::axis::Axis;
use crate::canvas::{Canvas, HAlign, Marker, VAlign, GREY_TEXT, GRID, GRID_MINOR, INK};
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
