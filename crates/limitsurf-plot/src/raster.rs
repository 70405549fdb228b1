//! Anti-aliased coverage of strokes and shapes, computed per pixel from distances.
//!
//! A pixel with integer coordinates `(i, j)` has its centre at `(i, j)` (the convention of
//! the plotters bitmap backend for integer coordinates), so a 1-pixel line at an integer
//! coordinate covers exactly one pixel row or column. Coverage of a shape is
//! `clamp(0.5 - signed distance, 0, 1)`; shapes added to one [`Coverage`] are merged by
//! maximum, so overlapping segments of one polyline do not darken their joints.

/// Coverage values over a pixel box.
pub(crate) struct Coverage {
    x0: i32,
    y0: i32,
    w: i32,
    h: i32,
    c: Vec<f32>,
}

impl Coverage {
    /// A zero coverage over the pixels of `[x0, x1] × [y0, y1]` (real coordinates, widened
    /// to whole pixels) intersected with an image of `img_w` × `img_h` pixels.
    pub fn new(x0: f64, y0: f64, x1: f64, y1: f64, img_w: u32, img_h: u32) -> Coverage {
        let clamp_x = |v: f64| (v.clamp(-1.0, f64::from(img_w))) as i32;
        let clamp_y = |v: f64| (v.clamp(-1.0, f64::from(img_h))) as i32;
        let ix0 = clamp_x(x0.floor()).max(0);
        let iy0 = clamp_y(y0.floor()).max(0);
        let ix1 = clamp_x(x1.ceil()).min(img_w as i32 - 1);
        let iy1 = clamp_y(y1.ceil()).min(img_h as i32 - 1);
        let (w, h) = ((ix1 - ix0 + 1).max(0), (iy1 - iy0 + 1).max(0));
        Coverage {
            x0: ix0,
            y0: iy0,
            w,
            h,
            c: vec![0.0; w as usize * h as usize],
        }
    }

    /// Visit the pixels of the box `[x0, x1] × [y0, y1]` (clipped to this coverage) and
    /// merge `f(x, y)` into them.
    fn merge(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, f: impl Fn(f64, f64) -> f32) {
        if self.w == 0 || self.h == 0 {
            return;
        }
        let bx0 = ((x0.floor() as i64).max(i64::from(self.x0))) as i32;
        let by0 = ((y0.floor() as i64).max(i64::from(self.y0))) as i32;
        let bx1 = ((x1.ceil() as i64).min(i64::from(self.x0 + self.w - 1))) as i32;
        let by1 = ((y1.ceil() as i64).min(i64::from(self.y0 + self.h - 1))) as i32;
        for y in by0..=by1 {
            let row = ((y - self.y0) * self.w) as usize;
            for x in bx0..=bx1 {
                let v = f(f64::from(x), f64::from(y));
                if v > 0.0 {
                    let cell = &mut self.c[row + (x - self.x0) as usize];
                    if v > *cell {
                        *cell = v;
                    }
                }
            }
        }
    }

    /// A segment from `a` to `b` stroked `2 * hw` wide with round ends.
    pub fn capsule(&mut self, a: (f64, f64), b: (f64, f64), hw: f64) {
        let m = hw + 1.0;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = dx * dx + dy * dy;
        self.merge(
            a.0.min(b.0) - m,
            a.1.min(b.1) - m,
            a.0.max(b.0) + m,
            a.1.max(b.1) + m,
            |x, y| {
                let t = if len2 > 0.0 {
                    (((x - a.0) * dx + (y - a.1) * dy) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let (px, py) = (a.0 + t * dx - x, a.1 + t * dy - y);
                cov(hw - (px * px + py * py).sqrt())
            },
        );
    }

    /// A filled disc.
    pub fn disc(&mut self, c: (f64, f64), r: f64) {
        self.merge(
            c.0 - r - 1.0,
            c.1 - r - 1.0,
            c.0 + r + 1.0,
            c.1 + r + 1.0,
            |x, y| cov(r - (x - c.0).hypot(y - c.1)),
        );
    }

    /// A ring: the circle of radius `r` stroked `2 * hw` wide.
    pub fn ring(&mut self, c: (f64, f64), r: f64, hw: f64) {
        let m = r + hw + 1.0;
        self.merge(c.0 - m, c.1 - m, c.0 + m, c.1 + m, |x, y| {
            cov(hw - ((x - c.0).hypot(y - c.1) - r).abs())
        });
    }

    /// A filled convex polygon.
    pub fn convex(&mut self, poly: &[(f64, f64)]) {
        let edges = edge_normals(poly);
        let (x0, y0, x1, y1) = bbox(poly);
        self.merge(x0 - 1.0, y0 - 1.0, x1 + 1.0, y1 + 1.0, |x, y| {
            cov(-signed_distance(&edges, x, y))
        });
    }

    /// The outline of a convex polygon stroked `2 * hw` wide, inside its edges.
    pub fn convex_outline(&mut self, poly: &[(f64, f64)], hw: f64) {
        let edges = edge_normals(poly);
        let (x0, y0, x1, y1) = bbox(poly);
        self.merge(x0 - 1.0, y0 - 1.0, x1 + 1.0, y1 + 1.0, |x, y| {
            let sd = signed_distance(&edges, x, y);
            cov(hw - (sd + hw).abs())
        });
    }

    /// The covered pixels: `(x, y, coverage)` with coverage in (0, 1], row by row.
    pub fn pixels(&self) -> impl Iterator<Item = (i32, i32, f32)> + '_ {
        self.c
            .iter()
            .enumerate()
            .filter(|(_, &v)| v > 0.0)
            .map(|(i, &v)| {
                let i = i as i32;
                (self.x0 + i % self.w, self.y0 + i / self.w, v)
            })
    }
}

/// Coverage of a pixel whose centre is `inside` pixels inside a shape's edge.
fn cov(inside: f64) -> f32 {
    (inside + 0.5).clamp(0.0, 1.0) as f32
}

fn bbox(poly: &[(f64, f64)]) -> (f64, f64, f64, f64) {
    poly.iter().fold(
        (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ),
        |(a, b, c, d), p| (a.min(p.0), b.min(p.1), c.max(p.0), d.max(p.1)),
    )
}

/// A polygon edge: a point on it and its outward unit normal.
struct Edge {
    a: (f64, f64),
    n: (f64, f64),
}

/// The edges of a convex polygon with outward normals.
fn edge_normals(poly: &[(f64, f64)]) -> Vec<Edge> {
    let n = poly.len();
    if n < 3 {
        return Vec::new();
    }
    let cx = poly.iter().map(|p| p.0).sum::<f64>() / n as f64;
    let cy = poly.iter().map(|p| p.1).sum::<f64>() / n as f64;
    (0..n)
        .filter_map(|i| {
            let a = poly[i];
            let b = poly[(i + 1) % n];
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let len = dx.hypot(dy);
            if len == 0.0 {
                return None;
            }
            let mut nrm = (dy / len, -dx / len);
            if (cx - a.0) * nrm.0 + (cy - a.1) * nrm.1 > 0.0 {
                nrm = (-nrm.0, -nrm.1);
            }
            Some(Edge { a, n: nrm })
        })
        .collect()
}

/// Signed distance (negative inside) to a convex polygon, exact away from its corners.
fn signed_distance(edges: &[Edge], x: f64, y: f64) -> f64 {
    edges
        .iter()
        .map(|e| (x - e.a.0) * e.n.0 + (y - e.a.1) * e.n.1)
        .fold(f64::NEG_INFINITY, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_pixel_line_is_crisp() {
        let mut c = Coverage::new(0.0, 0.0, 20.0, 20.0, 30, 30);
        c.capsule((2.0, 5.0), (12.0, 5.0), 0.5);
        let px: Vec<_> = c.pixels().collect();
        assert!(px.iter().all(|&(_, y, v)| y == 5 && v == 1.0 || v < 0.51));
        assert!(px.iter().filter(|&&(_, y, _)| y == 5).count() >= 11);
    }

    #[test]
    fn disc_and_square() {
        let mut c = Coverage::new(0.0, 0.0, 20.0, 20.0, 30, 30);
        c.disc((10.0, 10.0), 3.0);
        let full = c.pixels().filter(|p| p.2 == 1.0).count();
        assert!((20..=32).contains(&full), "{full}");
        let mut s = Coverage::new(0.0, 0.0, 20.0, 20.0, 30, 30);
        s.convex(&[(4.5, 4.5), (8.5, 4.5), (8.5, 8.5), (4.5, 8.5)]);
        assert_eq!(s.pixels().filter(|p| p.2 == 1.0).count(), 16);
    }

    #[test]
    fn off_image_is_empty() {
        let mut c = Coverage::new(-50.0, -50.0, -10.0, -10.0, 30, 30);
        c.disc((-20.0, -20.0), 3.0);
        assert_eq!(c.pixels().count(), 0);
    }
}
