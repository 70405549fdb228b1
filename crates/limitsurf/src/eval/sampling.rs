//! Samples from the pieces the evaluator lands on: a B-spline patch of offsets after
//! the iteration near an irregular vertex, or the vertex itself.
//!
//! Exactness: the patch values are the limit surface's on the exit quad; offsets are
//! scaled back by exact powers of two, and the normal comes from the unscaled
//! derivatives, so it stays finite at any depth.

use super::bspline;
use super::edge_tangents::{edge_tangents, eigen_edge_tangents};
use super::isolation::Instance;
use super::iteration::combine;
use super::param::Jacobian;
use super::template::Row;
use super::LimitSample;
use crate::limit::{pow2, unit_cross};

/// A point whose exit quad is known, waiting for the net `steps − 2` levels down.
#[derive(Debug, Clone, Copy)]
pub(super) struct Pending {
    pub instance: u32,
    pub exit: u32,
    pub steps: u32,
    pub s: f64,
    pub t: f64,
    pub jac: Jacobian,
    pub depth: u32,
}

/// A waiting point on its own: its exit net from the instance's iterated levels.
pub(super) fn finish_pending(inst: &Instance, p: &Pending, second: bool) -> LimitSample {
    let steps = p.steps.saturating_sub(2) as usize;
    let (wide, exponent) = inst.depths.widened(&inst.template, &inst.offsets, steps);
    let net = deep_net(inst, p.exit, &wide);
    finish_deep(inst, p, &net, exponent, second)
}

/// A point whose exit quad lies one level below the isolated level: its net straight
/// from the level's points.
pub(super) fn finish_shallow(inst: &Instance, p: &Pending, second: bool) -> LimitSample {
    let exit = &inst.template.exits[p.exit as usize];
    let net = gather(&exit.from3, &inst.points);
    let values = bspline::evaluate(&net, p.s, p.t, second);
    sample_from([0.0; 3], &values, p.jac, 0, p.depth, second)
}

/// The net offsets of a deeper point's exit quad from the widened offsets one level up.
pub(super) fn deep_net(inst: &Instance, exit: u32, d3: &[[f64; 3]]) -> [[f64; 3]; 16] {
    gather(&inst.template.exits[exit as usize].from3, d3)
}

/// A deeper point from its net of offsets, plus the limit point.
pub(super) fn finish_deep(
    inst: &Instance,
    p: &Pending,
    net: &[[f64; 3]; 16],
    exponent: i32,
    second: bool,
) -> LimitSample {
    let values = bspline::evaluate(net, p.s, p.t, second);
    sample_from(inst.limit, &values, p.jac, exponent, p.depth, second)
}

fn gather(rows: &[Row; 16], points: &[[f64; 3]]) -> [[f64; 3]; 16] {
    std::array::from_fn(|k| combine(&rows[k], points))
}

/// Sample from patch values of offsets scaled by 2^exponent, added to `origin`; without
/// `second`, its second derivatives are NaN ([`super::Derivatives::First`]).
#[inline]
pub(super) fn sample_from(
    origin: [f64; 3],
    values: &[[f64; 3]; 6],
    jac: Jacobian,
    exponent: i32,
    depth: u32,
    second: bool,
) -> LimitSample {
    let down = pow2(-exponent);
    let position = std::array::from_fn(|k| origin[k] + values[0][k] * down);
    // Derivative scale 2^(levels − exponent), computed in one power so that it
    // overflows only when the derivative itself exceeds f64.
    let first = jac.exponent - exponent;
    let [du, dv] = jac.first(values[1], values[2], pow2(first));
    let second = if second {
        jac.second(
            [values[3], values[4], values[5]],
            pow2(2 * jac.exponent - exponent),
        )
    } else {
        [[f64::NAN; 3]; 3]
    };
    // The normal from unscaled derivatives: finite however deep the point.
    let [nu, nv] = jac.first(values[1], values[2], 1.0);
    LimitSample {
        position,
        du,
        dv,
        duu: second[0],
        duv: second[1],
        dvv: second[2],
        normal: unit_cross(&nu, &nv),
        depth,
        at_irregular_vertex: false,
    }
}

/// The sample at the irregular vertex itself.
pub(super) fn vertex_sample(
    inst: &Instance,
    phi: usize,
    jac: Jacobian,
    depth: u32,
    second: bool,
) -> LimitSample {
    let corners = inst.template.corners[phi];
    let per_face = inst.template.per_face_normals;
    let tangents = inst.tangents.get_or_init(|| {
        // With a tangent plane per side, no one plane to project the tangents onto.
        let normal = if per_face { [0.0; 3] } else { inst.normal };
        let (tpl, offsets) = (&inst.template, &inst.offsets);
        let chi = inst
            .characteristic()
            .ok()
            .flatten()
            .map(|c| c.offsets.as_slice());
        chi.and_then(|chi| eigen_edge_tangents(tpl, offsets, normal, chi))
            .unwrap_or_else(|| edge_tangents(tpl, offsets, normal))
    });
    let (ds, dt) = (tangents[corners[1] as usize], tangents[corners[3] as usize]);
    let [du, dv] = jac.first(ds, dt, 1.0);
    // A crease or corner: this face's side of it has the plane of its two edges.
    let own = unit_cross(&du, &dv);
    let normal = if per_face && own != [0.0; 3] {
        own
    } else {
        inst.normal
    };
    let flat = if second { [0.0; 3] } else { [f64::NAN; 3] };
    LimitSample {
        position: inst.limit,
        du,
        dv,
        duu: flat,
        duv: flat,
        dvv: flat,
        normal,
        depth,
        at_irregular_vertex: true,
    }
}
