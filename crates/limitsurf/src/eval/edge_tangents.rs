//! Unit tangents of an irregular vertex's edges at the vertex (the `du`, `dv` of a
//! sample exactly at it): from the λ eigenspace where the vertex has a characteristic
//! map, else by iterating the 2-ring step until the directions settle.
//!
//! Exactness: the eigenspace route is exact to rounding; the iteration converges like
//! (μ/λ)ᵏ and stops after [`EDGE_TANGENT_LEVELS`] steps, so it is used only where no
//! characteristic map exists.

use super::iteration::{combine, step};
use super::template::Template;

/// Most levels the iteration runs.
const EDGE_TANGENT_LEVELS: usize = 4000;

/// Unit tangents at the vertex of its edges, indexed by the 1-ring vertex at each
/// edge's far end (entries past the 1-ring are unused): the directions of the 1-ring's
/// offsets from the limit point, which converge to the subdominant eigen-components
/// like (μ/λ)^k as the iteration goes down (at most [`EDGE_TANGENT_LEVELS`] levels:
/// slow only where μ ≈ λ, as for Catmull-Clark at high valence), projected onto the
/// exact tangent plane.
pub(super) fn edge_tangents(tpl: &Template, offsets: &[[f64; 3]], n: [f64; 3]) -> Vec<[f64; 3]> {
    let ring = tpl.n1;
    let mut d = offsets.to_vec();
    let mut dirs: Vec<[f64; 3]> = d[..ring].iter().map(|&p| in_plane(p, n)).collect();
    let mut settled = 0;
    for _ in 0..EDGE_TANGENT_LEVELS {
        step(tpl, &mut d);
        let mut change = 0.0f64;
        for (dir, &p) in dirs.iter_mut().zip(&d[..ring]).skip(1) {
            let next = in_plane(p, n);
            change = (0..3).fold(change, |c, k| c.max((next[k] - dir[k]).abs()));
            *dir = next;
        }
        settled = if change < 1e-16 { settled + 1 } else { 0 };
        if settled == 3 {
            break;
        }
    }
    dirs
}

/// [`edge_tangents`] straight from the λ eigenspace, for high valences where the
/// iteration converges like (μ/λ)^k with μ/λ near 1 (0.9999 for Catmull-Clark at
/// valence 360): the 1-ring's offsets approach λ^k Σ_a r_a (l_a · P), with l_a the
/// tangent stencils and r_a the right eigenvectors dual to them, found in the
/// characteristic net `chi` (x, y, 0 per 2-ring point). `None` when the tangent
/// stencils do not pair with that plane.
pub(super) fn eigen_edge_tangents(
    tpl: &Template,
    offsets: &[[f64; 3]],
    normal: [f64; 3],
    chi: &[[f64; 3]],
) -> Option<Vec<[f64; 3]>> {
    // G[a][b] = l_a · χ_b.
    let g: [[f64; 2]; 2] = std::array::from_fn(|a| {
        std::array::from_fn(|b| {
            tpl.limit[a + 1]
                .iter()
                .map(|&(j, w)| w * chi[j as usize][b])
                .sum()
        })
    });
    let det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    let scale = g.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    if det.is_nan() || det.abs() <= 1e-12 * scale * scale {
        return None;
    }
    let inv = [
        [g[1][1] / det, -g[0][1] / det],
        [-g[1][0] / det, g[0][0] / det],
    ];
    let t = [
        combine(&tpl.limit[1], offsets),
        combine(&tpl.limit[2], offsets),
    ];
    Some(
        chi[..tpl.n1]
            .iter()
            .map(|c| {
                // r_a at this vertex: Σ_b χ_b G⁻¹[b][a].
                let r: [f64; 2] = std::array::from_fn(|a| c[0] * inv[0][a] + c[1] * inv[1][a]);
                let p = std::array::from_fn(|k| r[0] * t[0][k] + r[1] * t[1][k]);
                in_plane(p, normal)
            })
            .collect(),
    )
}

/// `p` projected onto the plane with unit normal `n`, normalised (zero stays zero).
fn in_plane(p: [f64; 3], n: [f64; 3]) -> [f64; 3] {
    // Exact power-of-two scaling first, so that huge or tiny offsets normalise too.
    let p = crate::limit::power_scaled(&p);
    let dot = p[0] * n[0] + p[1] * n[1] + p[2] * n[2];
    let p = [p[0] - dot * n[0], p[1] - dot * n[1], p[2] - dot * n[2]];
    let len = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    if len > 0.0 {
        [p[0] / len, p[1] / len, p[2] / len]
    } else {
        [0.0; 3]
    }
}
