//! `exact`: the level-n faces around each EV polygonized uniformly in the
//! characteristic-map domain (TR-689 Figure 1e's mesh; `research/literature.md` §5.3).
//!
//! In the map's plane (where rings scale by exactly λ per level and the spokes are
//! straight rays of length 1 after normalisation) each sector — the level-n cell at the
//! EV in one face — gets rings at radii ρ = h, 2h, … below 1, with h the largest step
//! no longer than γ = (1 − λ)/λ (the ratio of ring width to spoke) that divides the
//! spoke into equal steps: ring ρ is the cell's outer boundary scaled by ρ towards the
//! EV, divided into pieces no longer than h. Consecutive rings are zipped by arc length
//! along them, so that the triangles do not shear where the rings are divided
//! differently. The outer boundary itself is divided
//! dyadically (so that the regular cells beside it join by transition templates), the
//! points on each spoke are placed once and shared by the two sectors beside it, and
//! every point is mapped back to its face's (u, v) by Newton's method on the exact map
//! and evaluated exactly.

use super::builder::{Cell, Patch};
use super::domain::{Domains, Fixed, PointKey, FULL};
use crate::eval::{Evaluator, FacePoint};
use crate::{Error, Result};
use rayon::prelude::*;
use std::collections::HashMap;

/// Most pieces an outer edge of a sector is divided into (as a power of two).
const MAX_OUTER_BITS: u32 = 8;
/// Newton iterations per point.
const NEWTON_STEPS: usize = 60;

/// One sector: a level-n cell at EV corner `corner` of its domain.
struct Sector {
    cell: Cell,
    corner: usize,
}

/// How a sector is polygonized.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Style {
    /// Rings in the characteristic-map domain, every point on the surface.
    Exact,
    /// Only the spokes are sampled (at the same radii); the strip between two spokes
    /// and one triangle to the cell's far corner fill the sector. The spoke points are
    /// then moved onto the spokes' quadratic Bézier curves.
    Spokes,
    /// The points of [`Style::Exact`], those inside the cell moved onto TR-689's
    /// quadratic Bézier triangles: two per sector, the EV with the spoke end a and the
    /// cell's far corner, and the EV with that corner and spoke end b, so that together
    /// they cover the cell. The cell's outer boundary stays exact (it is shared with
    /// the regular cells beyond).
    Triangles,
}

/// A point that a Bézier method places itself: in domain `domain` at `point`, at
/// barycentric coordinates `beta` of a quadratic Bézier triangle whose corners are the
/// limit points at `corners` (the EV, then two consecutive outer corners of the cell).
/// On a spoke (one coordinate zero) the triangle is that spoke's Bézier curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct BezierPoint {
    pub domain: u32,
    pub point: (Fixed, Fixed),
    pub corners: [(Fixed, Fixed); 3],
    pub beta: [f64; 3],
    /// How far the point stays on the exact surface instead (0: on the Bézier
    /// triangle); see [`exact_weight`].
    pub exact: f64,
}

/// Where the Bézier triangles hand over to the exact outer boundary of the cell, as a
/// fraction of the spoke.
const BLEND_FROM: f64 = 0.75;

/// The weight of the exact surface at radius `rho` (fraction of the spoke) in
/// `bezier-triangles`: 0 inside [`BLEND_FROM`], rising smoothly to 1 at the cell's outer
/// boundary. The boundary is exact (the regular faces beyond share it) and the Bézier
/// triangles are not, so without the blend the outermost ring would step between the
/// two (TR-689 leaves this join open); a thin outer band then folds.
fn exact_weight(rho: f64) -> f64 {
    let t = ((rho - BLEND_FROM) / (1.0 - BLEND_FROM)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The sectors' patches, the cells left to the regular grid, and (for
/// [`Style::Spokes`]) the spoke points to move onto the Bézier curves.
pub(super) type Sectors = (Vec<Cell>, Vec<Patch>, Vec<BezierPoint>);

/// The cells left to the regular grid and the sectors' patches.
pub(super) fn exact_patches(
    domains: &Domains,
    evaluator: &Evaluator,
    cells: Vec<Cell>,
    style: Style,
    density: u32,
) -> Result<Sectors> {
    let mut rest = Vec::with_capacity(cells.len());
    let mut sectors = Vec::new();
    for c in cells {
        match super::ev_corner(domains, &c) {
            Some(corner) => sectors.push(Sector { cell: c, corner }),
            None => rest.push(c),
        }
    }
    // Each sector places the points of its first spoke (every spoke around an interior
    // EV is the first spoke of exactly one sector), in parallel; then every sector reads
    // both of its spokes from there, so the two sectors beside a spoke share its points.
    let owned: Vec<Option<(PointKey, Vec<PointKey>)>> = sectors
        .par_iter()
        .map(|s| {
            let frame = Frame::of(domains, evaluator, s);
            let Some((_, _, radii)) = sector_radii(&frame, density)? else {
                return Ok(None);
            };
            let keys = spoke_points(&frame, (1.0, 0.0), &radii, |t| (t, 0.0))?;
            Ok(Some((frame.key(1.0, 0.0), keys)))
        })
        .collect::<Result<_>>()?;
    let mut spokes: HashMap<PointKey, Vec<PointKey>> = HashMap::new();
    for (k, v) in owned.into_iter().flatten() {
        spokes.entry(k).or_insert(v);
    }
    let built: Vec<Option<(Patch, Vec<BezierPoint>)>> = sectors
        .par_iter()
        .map(|s| sector_patch(domains, evaluator, s, &spokes, style, density))
        .collect::<Result<_>>()?;
    let mut patches = Vec::with_capacity(sectors.len());
    let mut moved = Vec::new();
    for (s, b) in sectors.iter().zip(built) {
        match b {
            Some((p, m)) => {
                patches.push(p);
                moved.extend(m);
            }
            // No characteristic map here: the cell stays a plain cell.
            None => rest.push(s.cell),
        }
    }
    Ok((rest, patches, moved))
}

/// A sector's frame: (x, y) ∈ [0, 1]² with the EV at the origin, x along the cell edge
/// towards the domain's next corner, y towards its previous one.
struct Frame<'a> {
    domains: &'a Domains,
    evaluator: &'a Evaluator,
    domain: u32,
    corner: usize,
    size: f64,
}

impl<'a> Frame<'a> {
    fn of(domains: &'a Domains, evaluator: &'a Evaluator, s: &Sector) -> Self {
        Frame {
            domains,
            evaluator,
            domain: s.cell.domain,
            corner: s.corner,
            size: (FULL >> s.cell.level) as f64,
        }
    }

    /// Distances of frame point (x, y) from the sector's corner along the domain's
    /// first and second axes, in domain units (held this way, rather than as domain
    /// coordinates, so that rings 100 levels deep stay exact at every corner).
    fn offsets(&self, x: f64, y: f64) -> (f64, f64) {
        let s = self.size;
        match self.corner {
            0 | 2 => (x * s, y * s),
            _ => (y * s, x * s),
        }
    }

    /// Whether the sector's corner lies at the far side of the domain's first and
    /// second axes.
    fn far(&self) -> (bool, bool) {
        [(false, false), (true, false), (true, true), (false, true)][self.corner]
    }

    /// Domain coordinates as the fixed-point integers of keys.
    fn fixed(&self, x: f64, y: f64) -> (Fixed, Fixed) {
        let (da, db) = self.offsets(x, y);
        let (fa, fb) = self.far();
        let snap = |d: f64, far: bool| {
            let d = d.round().clamp(0.0, FULL as f64) as Fixed;
            if far {
                FULL - d
            } else {
                d
            }
        };
        (snap(da, fa), snap(db, fb))
    }

    /// The characteristic map and its frame derivatives at (x, y).
    fn chi(&self, x: f64, y: f64) -> Result<Option<Chart>> {
        let d = &self.domains.list[self.domain as usize];
        let (da, db) = self.offsets(x, y);
        let scale = if d.sub.is_some() { 0.5 } else { 1.0 };
        let unit = |o: f64| (o / FULL as f64).clamp(0.0, 1.0);
        let point = FacePoint::near_corner(
            d.face as usize,
            d.sub.map(|s| s as usize),
            self.corner as u8,
            unit(da),
            unit(db),
        );
        let Some(s) = self.evaluator.characteristic_map_at(&point)? else {
            return Ok(None);
        };
        // d(u, v)/dx and d(u, v)/dy of the frame.
        let k = scale * self.size / FULL as f64;
        let (ex, ey) = match self.corner {
            0 => ((k, 0.0), (0.0, k)),
            1 => ((0.0, k), (-k, 0.0)),
            2 => ((-k, 0.0), (0.0, -k)),
            _ => ((0.0, -k), (k, 0.0)),
        };
        let dx = [
            s.du[0] * ex.0 + s.dv[0] * ex.1,
            s.du[1] * ex.0 + s.dv[1] * ex.1,
        ];
        let dy = [
            s.du[0] * ey.0 + s.dv[0] * ey.1,
            s.du[1] * ey.0 + s.dv[1] * ey.1,
        ];
        Ok(Some(([s.position[0], s.position[1]], [dx, dy])))
    }

    fn chi_at(&self, x: f64, y: f64) -> Result<[f64; 2]> {
        Ok(self.chi(x, y)?.map(|c| c.0).unwrap_or([0.0; 2]))
    }

    fn key(&self, x: f64, y: f64) -> PointKey {
        let (a, b) = self.fixed(x, y);
        self.domains.list[self.domain as usize].key(self.domain, a, b)
    }
}

/// A point of the characteristic map and its derivatives along the frame's x and y.
type Chart = ([f64; 2], [[f64; 2]; 2]);

fn norm(p: [f64; 2]) -> f64 {
    (p[0] * p[0] + p[1] * p[1]).sqrt()
}

/// The patch of one sector, or `None` when its EV has no characteristic map.
fn sector_patch(
    domains: &Domains,
    evaluator: &Evaluator,
    s: &Sector,
    spokes: &HashMap<PointKey, Vec<PointKey>>,
    style: Style,
    density: u32,
) -> Result<Option<(Patch, Vec<BezierPoint>)>> {
    let frame = Frame::of(domains, evaluator, s);
    let mut moved = Vec::new();
    let Some((lambda, step, radii)) = sector_radii(&frame, density)? else {
        return Ok(None);
    };
    // The radial step (γ = (1 − λ)/λ, or a little less so that the steps are equal):
    // transverse pieces are no longer than it.
    let end_a = frame.chi_at(1.0, 0.0)?;
    let end_b = frame.chi_at(0.0, 1.0)?;
    let spoke_len = 0.5 * (norm(end_a) + norm(end_b));
    // Outer boundary: x = 1 (y up) then y = 1 (x down), 2^q pieces each.
    let corner_f = frame.chi_at(1.0, 1.0)?;
    let longest = norm(sub(end_a, corner_f)).max(norm(sub(corner_f, end_b))) / spoke_len;
    // The outer boundary keeps density 1's pieces: the regular cells beside it join it
    // by fans, which finer pieces would turn into slivers.
    let outer_step = step * density as f64;
    let q = ((longest / outer_step).log2().ceil().max(0.0) as u32).min(MAX_OUTER_BITS);
    let pieces = 1usize << q;
    let mut outer_xy: Vec<(f64, f64)> = (0..=pieces)
        .map(|i| (1.0, i as f64 / pieces as f64))
        .collect();
    outer_xy.extend((1..=pieces).map(|i| (1.0 - i as f64 / pieces as f64, 1.0)));
    let outer_chi: Vec<[f64; 2]> = outer_xy
        .iter()
        .map(|&(x, y)| frame.chi_at(x, y))
        .collect::<Result<_>>()?;
    // Spoke points, shared with the sector across each spoke.
    let shared = |end: (f64, f64), at: fn(f64) -> (f64, f64)| -> Result<Vec<PointKey>> {
        match spokes.get(&frame.key(end.0, end.1)) {
            Some(keys) if keys.len() == radii.len() => Ok(keys.clone()),
            _ => spoke_points(&frame, end, &radii, at),
        }
    };
    let spoke_a = shared((1.0, 0.0), |t| (t, 0.0))?;
    let spoke_b = shared((0.0, 1.0), |t| (0.0, t))?;
    let kappa = (1.0 / lambda).log2();
    // Rings of (a, b) points from spoke a to spoke b: the EV, then each radius, then the
    // outer boundary.
    let d = &domains.list[s.cell.domain as usize];
    let mut rings_ab: Vec<Ring> = vec![vec![(frame.fixed(0.0, 0.0), 0.0)]];
    // TR-689's two Bézier triangles of the sector: the EV with two consecutive vertices
    // of the cell's outer boundary, (EV, a, far corner) and (EV, far corner, b), so
    // that together they cover the whole cell.
    let (ev, at_a, at_f, at_b) = (
        frame.fixed(0.0, 0.0),
        frame.fixed(1.0, 0.0),
        frame.fixed(1.0, 1.0),
        frame.fixed(0.0, 1.0),
    );
    let halves = [
        ([ev, at_a, at_f], end_a, corner_f),
        ([ev, at_f, at_b], corner_f, end_b),
    ];
    let bezier_point = |point, half: usize, beta, rho: f64| BezierPoint {
        domain: s.cell.domain,
        point,
        corners: halves[half].0,
        beta,
        exact: if style == Style::Triangles {
            exact_weight(rho)
        } else {
            0.0
        },
    };
    // The half whose characteristic triangle (0, χ₁, χ₂) holds x (the one where x's
    // smallest barycentric coordinate is largest: points just outside both chords
    // extrapolate the nearer triangle), and x's coordinates there.
    let barycentric = |x: [f64; 2]| {
        let coords = |(_, p, q): &([(Fixed, Fixed); 3], [f64; 2], [f64; 2])| {
            let det = p[0] * q[1] - p[1] * q[0];
            let bp = (x[0] * q[1] - x[1] * q[0]) / det;
            let bq = (p[0] * x[1] - p[1] * x[0]) / det;
            [1.0 - bp - bq, bp, bq]
        };
        let (first, second) = (coords(&halves[0]), coords(&halves[1]));
        let least = |b: [f64; 3]| b.into_iter().fold(f64::INFINITY, f64::min);
        if least(first) >= least(second) {
            (0, first)
        } else {
            (1, second)
        }
    };
    let arc = arc_lengths(&outer_chi);
    let total = *arc.last().unwrap_or(&0.0);
    for (j, &rho) in radii.iter().enumerate() {
        if style == Style::Spokes {
            let (a, b) = (
                locate(d, s.cell.domain, spoke_a[j])?,
                locate(d, s.cell.domain, spoke_b[j])?,
            );
            moved.push(bezier_point(a, 0, [1.0 - rho, rho, 0.0], rho));
            moved.push(bezier_point(b, 1, [1.0 - rho, 0.0, rho], rho));
            rings_ab.push(vec![(a, 0.0), (b, 1.0)]);
            continue;
        }
        let segments = ((rho * total / (step * spoke_len)).ceil() as usize).max(1);
        let (a, b) = (
            locate(d, s.cell.domain, spoke_a[j])?,
            locate(d, s.cell.domain, spoke_b[j])?,
        );
        if style == Style::Triangles {
            moved.push(bezier_point(a, 0, [1.0 - rho, rho, 0.0], rho));
            moved.push(bezier_point(b, 1, [1.0 - rho, 0.0, rho], rho));
        }
        let mut ring = vec![(a, 0.0)];
        for i in 1..segments {
            let (target, guess) = along_outer(
                &outer_chi,
                &outer_xy,
                &arc,
                total * i as f64 / segments as f64,
            );
            let x = [rho * target[0], rho * target[1]];
            let shrink = rho.powf(1.0 / kappa);
            let (gx, gy) = (guess.0 * shrink, guess.1 * shrink);
            let (px, py) = invert(&frame, x, (gx, gy))?;
            ring.push((frame.fixed(px, py), i as f64 / segments as f64));
            if style == Style::Triangles {
                let (half, beta) = barycentric(x);
                moved.push(bezier_point(frame.fixed(px, py), half, beta, rho));
            }
        }
        ring.push((b, 1.0));
        rings_ab.push(ring);
    }
    match style {
        Style::Exact | Style::Triangles => rings_ab.push(
            outer_xy
                .iter()
                .zip(&arc)
                .map(|(&(x, y), &s)| (frame.fixed(x, y), s / total))
                .collect(),
        ),
        Style::Spokes => rings_ab.push(vec![
            (frame.fixed(1.0, 0.0), 0.0),
            (frame.fixed(1.0, 1.0), arc[pieces] / total),
            (frame.fixed(0.0, 1.0), 1.0),
        ]),
    }
    Ok(Some((zip_rings(s.cell.domain, &rings_ab), moved)))
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// Bits of the domain grid a ring must keep below the sector's cell, so that its points
/// stay distinct grid points (the bisection along a spoke needs a few).
const RING_MARGIN_BITS: f64 = 4.0;

/// Most bisection steps along a spoke: halvings down to the innermost ring (at most
/// [`super::domain::BITS`]) and then 53 more.
const SPOKE_BISECTIONS: usize = 200;

/// λ of a sector's EV (from the map's own self-similarity along the spoke), the radial
/// step h ≤ γ / `density` (γ = (1 − λ)/λ, equal steps below 1), and the ring radii h,
/// 2h, … below 1 that the domain grid can hold; `None` where the EV has no
/// characteristic map.
///
/// A ring at radius ρ lies log(1/ρ)/log(1/λ) levels below the sector's cell, since the
/// map scales by λ per level: with λ near 1, or many rings per step, the innermost ring
/// would fall below the domain grid's 2⁻¹²⁰ of a face. That is refused with the largest
/// ring density that fits (an unsupported request, not a broken polygonization).
fn sector_radii(frame: &Frame, density: u32) -> Result<Option<(f64, f64, Vec<f64>)>> {
    let Some((end, _)) = frame.chi(1.0, 0.0)? else {
        return Ok(None);
    };
    let lambda = norm(frame.chi_at(0.5, 0.0)?) / norm(end);
    if !(lambda > 0.0 && lambda < 1.0) {
        return Err(Error::Internal(format!(
            "exact: λ = {lambda} from the characteristic map"
        )));
    }
    // Equal steps no longer than γ: steps of exactly γ would leave a thin last band
    // (at λ = 0.7, 0.43, 0.86 and then 0.14 to the boundary).
    let gamma = (1.0 - lambda) / lambda;
    let rings = (density as f64 / gamma - 1e-9).ceil().max(1.0) as usize;
    let bits = frame.size.log2() - RING_MARGIN_BITS;
    let depth = (rings as f64).ln() / (1.0 / lambda).ln();
    if rings > 1 && depth > bits {
        // Rings the grid holds: depth ≤ bits, i.e. rings ≤ (1/λ)^bits.
        let fits = ((1.0 / lambda).powf(bits) * gamma).floor() as u64;
        let advice = if fits >= 1 {
            format!("a ring density of at most {fits}")
        } else {
            "a smaller λ, fewer levels, or another method".to_string()
        };
        return Err(Error::Unsupported(format!(
            "the characteristic-map rings at λ = {lambda:.4} and ring density {density} reach \
             {depth:.0} levels below a level-n face, beyond the {bits:.0} its parameter grid \
             holds: use {advice}"
        )));
    }
    Ok(Some((
        lambda,
        1.0 / rings as f64,
        (1..rings).map(|j| j as f64 / rings as f64).collect(),
    )))
}

/// The keys of the points at radii `radii` (fractions of the spoke) on the spoke from
/// the EV to frame point `end`.
fn spoke_points(
    frame: &Frame,
    end: (f64, f64),
    radii: &[f64],
    at: impl Fn(f64) -> (f64, f64),
) -> Result<Vec<PointKey>> {
    let full = norm(frame.chi_at(end.0, end.1)?);
    let mut keys = Vec::with_capacity(radii.len());
    for &rho in radii {
        // |χ| grows monotonically along the straight spoke: bisection on t.
        // Halving from the end until the point is inside, then to f64's relative
        // precision: a ring 100 levels deep sits within 2⁻¹⁰⁰ of the EV.
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..SPOKE_BISECTIONS {
            if hi - lo <= hi * f64::EPSILON {
                break;
            }
            let mid = if lo == 0.0 { 0.5 * hi } else { 0.5 * (lo + hi) };
            let (x, y) = at(mid);
            if norm(frame.chi_at(x, y)?) < rho * full {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (x, y) = at(0.5 * (lo + hi));
        keys.push(frame.key(x, y));
    }
    Ok(keys)
}

fn locate(d: &super::domain::Domain, index: u32, key: PointKey) -> Result<(Fixed, Fixed)> {
    d.locate(index, key)
        .ok_or_else(|| Error::Internal(format!("exact: spoke point {key:?} is not on its sector")))
}

/// Cumulative arc length along a polyline.
fn arc_lengths(points: &[[f64; 2]]) -> Vec<f64> {
    let mut out = vec![0.0];
    for w in points.windows(2) {
        out.push(out.last().copied().unwrap_or(0.0) + norm(sub(w[1], w[0])));
    }
    out
}

/// The point at arc length `s` along the outer polyline, and the frame point there.
fn along_outer(chi: &[[f64; 2]], xy: &[(f64, f64)], arc: &[f64], s: f64) -> ([f64; 2], (f64, f64)) {
    let k = arc.partition_point(|&a| a <= s).clamp(1, arc.len() - 1);
    let span = arc[k] - arc[k - 1];
    let w = if span > 0.0 {
        (s - arc[k - 1]) / span
    } else {
        0.0
    };
    let lerp = |a: f64, b: f64| a + w * (b - a);
    (
        [
            lerp(chi[k - 1][0], chi[k][0]),
            lerp(chi[k - 1][1], chi[k][1]),
        ],
        (lerp(xy[k - 1].0, xy[k].0), lerp(xy[k - 1].1, xy[k].1)),
    )
}

/// The frame point whose characteristic image is `target`, by Newton's method from
/// `guess`, kept inside the cell.
fn invert(frame: &Frame, target: [f64; 2], guess: (f64, f64)) -> Result<(f64, f64)> {
    let (mut x, mut y) = guess;
    let scale = norm(target).max(1e-300);
    for _ in 0..NEWTON_STEPS {
        let Some((p, [dx, dy])) = frame.chi(x, y)? else {
            break;
        };
        let r = sub(p, target);
        if norm(r) <= 1e-13 * scale {
            break;
        }
        let det = dx[0] * dy[1] - dy[0] * dx[1];
        if det.abs() < 1e-300 {
            break;
        }
        let sx = (r[0] * dy[1] - dy[0] * r[1]) / det;
        let sy = (dx[0] * r[1] - r[0] * dx[1]) / det;
        // Halve the step until it stays inside the cell.
        let mut h = 1.0;
        let inside =
            |h: f64| (0.0..=1.0).contains(&(x - h * sx)) && (0.0..=1.0).contains(&(y - h * sy));
        while h > 1e-6 && !inside(h) {
            h *= 0.5;
        }
        x -= h * sx;
        y -= h * sy;
    }
    // Strictly inside the cell, off both spokes: relative to the point's own size,
    // since a ring may lie 100 levels below the cell.
    let floor = 1e-12 * x.max(y).max(f64::MIN_POSITIVE);
    Ok((x.clamp(floor, 1.0 - 1e-12), y.clamp(floor, 1.0 - 1e-12)))
}

/// A ring of points from spoke a to spoke b, each with its fraction of the way along
/// (arc length in the characteristic map).
type Ring = Vec<((Fixed, Fixed), f64)>;

/// Triangles between consecutive rings, counter-clockwise. The strip between two rings
/// advances on the ring whose next edge is centred earlier (by fraction of the way),
/// which keeps the triangles from shearing where the rings are divided differently.
fn zip_rings(domain: u32, rings: &[Ring]) -> Patch {
    let mut patch = Patch {
        domain,
        ..Default::default()
    };
    let mut start = Vec::with_capacity(rings.len());
    for r in rings {
        start.push(patch.points.len() as u32);
        patch.points.extend(r.iter().map(|&(p, _)| p));
    }
    for j in 1..rings.len() {
        let (inner, outer) = (&rings[j - 1], &rings[j]);
        let (p0, q0) = (start[j - 1], start[j]);
        let (a, b) = (inner.len() - 1, outer.len() - 1);
        let (mut i, mut k) = (0usize, 0usize);
        while i < a || k < b {
            let centre = |r: &Ring, at: usize| 0.5 * (r[at].1 + r[at + 1].1);
            let next_inner = if i < a {
                centre(inner, i)
            } else {
                f64::INFINITY
            };
            let next_outer = if k < b {
                centre(outer, k)
            } else {
                f64::INFINITY
            };
            if k < b && (i == a || next_outer <= next_inner) {
                patch
                    .triangles
                    .push([p0 + i as u32, q0 + k as u32, q0 + k as u32 + 1]);
                k += 1;
            } else {
                patch
                    .triangles
                    .push([p0 + i as u32, q0 + k as u32, p0 + i as u32 + 1]);
                i += 1;
            }
        }
    }
    patch
}

/// Spoke curves (TR-689 method d; `research/literature.md` §6.1): the quadratic Bézier
/// curve from the EV's limit point `p0` to a spoke end's limit point `p2`, tangent to
/// both limit tangent planes (normals `n0`, `n2`): its middle control point is the point
/// of the planes' intersection line closest to the chord, or the chord's midpoint when
/// the planes are parallel, and also when that point is no Hermite control point: when
/// it projects outside the chord (the curve would need an inflection) or lies farther
/// from it than half the chord's length (end tangents beyond 45°). There the quadratic
/// would overshoot and fold the triangles beside it; a straight spoke cannot.
pub(super) fn spoke_control(p0: [f64; 3], n0: [f64; 3], p2: [f64; 3], n2: [f64; 3]) -> [f64; 3] {
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let lin =
        |a: [f64; 3], s: f64, b: [f64; 3]| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
    let mid = lin(p0, 0.5, lin(p2, -1.0, p0));
    let d = cross(n0, n2);
    let dd = dot(d, d);
    let chord = lin(p2, -1.0, p0);
    if dd < 1e-24 * dot(chord, chord).max(1e-300) {
        return mid;
    }
    // A point on both planes: the one closest to the midpoint, x0 = M + Nᵀ(NNᵀ)⁻¹(b − NM).
    let (g00, g01, g11) = (dot(n0, n0), dot(n0, n2), dot(n2, n2));
    let r = [dot(n0, p0) - dot(n0, mid), dot(n2, p2) - dot(n2, mid)];
    let det = g00 * g11 - g01 * g01;
    let (c0, c1) = (
        (g11 * r[0] - g01 * r[1]) / det,
        (g00 * r[1] - g01 * r[0]) / det,
    );
    let x0 = lin(lin(mid, c0, n0), c1, n2);
    // The line x0 + t d closest to the chord p0 + s (p2 − p0): a 2 × 2 solve for (t, s).
    let w = lin(x0, -1.0, p0);
    let (a, b, c) = (dd, dot(d, chord), dot(chord, chord));
    let (e, f) = (dot(d, w), dot(chord, w));
    let den = a * c - b * b;
    let t = if den.abs() > 1e-300 {
        (b * f - c * e) / den
    } else {
        0.0
    };
    let control = lin(x0, t, d);
    let offset = lin(control, -1.0, p0);
    let along = dot(offset, chord) / c;
    let across = lin(offset, -along, chord);
    if !(0.0..=1.0).contains(&along) || dot(across, across) > 0.25 * c {
        return mid;
    }
    control
}

/// The point at parameter `t` of the quadratic Bézier curve (p0, p1, p2).
#[cfg(test)]
fn bezier(p0: [f64; 3], p1: [f64; 3], p2: [f64; 3], t: f64) -> [f64; 3] {
    let s = 1.0 - t;
    std::array::from_fn(|k| s * s * p0[k] + 2.0 * s * t * p1[k] + t * t * p2[k])
}

/// The quadratic Bézier triangle with corners `p` (limit points, normals `n`) and edge
/// control points from [`spoke_control`], at barycentric coordinates `beta`
/// (`research/literature.md` §6.2): Σ 2/(i! j! k!) β₀ⁱ β₁ʲ β₂ᵏ b_ijk.
pub(super) fn bezier_triangle(p: [[f64; 3]; 3], n: [[f64; 3]; 3], beta: [f64; 3]) -> [f64; 3] {
    let c01 = spoke_control(p[0], n[0], p[1], n[1]);
    let c02 = spoke_control(p[0], n[0], p[2], n[2]);
    let c12 = spoke_control(p[1], n[1], p[2], n[2]);
    let [a, b, c] = beta;
    std::array::from_fn(|k| {
        a * a * p[0][k]
            + b * b * p[1][k]
            + c * c * p[2][k]
            + 2.0 * a * b * c01[k]
            + 2.0 * a * c * c02[k]
            + 2.0 * b * c * c12[k]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On the unit sphere the control point of an arc of angle φ is (tan(φ/2), 0, 1)
    /// (literature §6.1), and the curve is tangent to both planes.
    #[test]
    fn spoke_control_points_on_the_sphere() {
        for phi in [0.2f64, 0.5, 1.0] {
            let p0 = [0.0, 0.0, 1.0];
            let p2 = [phi.sin(), 0.0, phi.cos()];
            let c = spoke_control(p0, p0, p2, p2);
            assert!(
                (c[0] - (phi / 2.0).tan()).abs() < 1e-12 && (c[2] - 1.0).abs() < 1e-12,
                "{c:?}"
            );
        }
        // Parallel planes: the chord's midpoint.
        let c = spoke_control([0.0; 3], [0.0, 0.0, 1.0], [2.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
        assert_eq!(c, [1.0, 0.0, 0.0]);
        // An inflection (the planes meet beyond the chord's end) and end tangents
        // steeper than 45°: the midpoint too.
        let tilt = |a: f64| [-a.sin(), 0.0, a.cos()];
        let c = spoke_control([0.0; 3], tilt(0.3), [2.0, 0.0, 0.0], tilt(0.1));
        assert_eq!(c, [1.0, 0.0, 0.0]);
        let c = spoke_control([0.0; 3], tilt(-1.0), [2.0, 0.0, 0.0], tilt(1.0));
        assert_eq!(c, [1.0, 0.0, 0.0]);
        let c = spoke_control([0.0; 3], tilt(-0.5), [2.0, 0.0, 0.0], tilt(0.5));
        assert!((c[2] + 0.5f64.tan()).abs() < 1e-12 && (c[0] - 1.0).abs() < 1e-12);
        assert_eq!(
            bezier([0.0; 3], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0], 0.5),
            [1.0, 0.5, 0.0]
        );
    }
}
