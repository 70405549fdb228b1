//! Standard Catmull-Clark, with OpenSubdiv's boundary rules.
//!
//! Refinement masks (exact rationals, applied in f64):
//! * face point: the centroid of the face (any size, so triangles and n-gons follow
//!   `TRI_SUB_CATMARK`);
//! * edge point: ¼ of each end and of each adjacent face point; a boundary edge's
//!   midpoint;
//! * vertex point: (n − 2)/n of the vertex, 1/n² of each edge neighbour and of each
//!   adjacent face point (smooth); ¾ v + ⅛ of each boundary neighbour (crease); the vertex
//!   itself (corner).
//!
//! Limit masks (closed forms, left eigenvectors of the local subdivision matrix):
//! * smooth, valence n: position (n² v + 4 Σ eᵢ + Σ fᵢ) / (n(n + 5)); tangents
//!   Σ 4 cos(iθ) eᵢ + (cos iθ + cos (i+1)θ)/(4λ − 1) fᵢ and the same with sines,
//!   θ = 2π/n, λ the subdominant eigenvalue;
//! * crease with k faces: position (e₀ + 4v + e_k)/6; tangent along the boundary
//!   e₀ − e_k; tangent across it the left eigenvector of the largest interior eigenvalue
//!   σ(π/k) (sine weights inside, the boundary part solved from the 2 × 2 curve block),
//!   and for k = 1 the limit of the defective ¼-eigenspace, e₀ + e₁ − 2v;
//! * corner: the vertex itself; tangents along its two boundary edges.
//!
//! Boundary vertices with k ≥ 4 faces: under these (OpenSubdiv's, unmodified) boundary
//! rules the second interior frequency has an eigenvalue σ(2π/k) ≥ ½, equal to the
//! boundary curve's ½ at k = 4 and above it for k ≥ 5. The limit surface then has no
//! single tangent plane at such a vertex (it is not C¹ there; Biermann et al.'s modified
//! rules exist to fix this). The masks above give the plane spanned by the boundary
//! tangent and the dominant interior mode — the limit of the tangent plane along the
//! boundary curve. OpenSubdiv uses Biermann's cross tangent, which is not an eigenvector
//! of the rules it applies; at k = 3, where the tangent plane is unique, it is off by
//! 5·10⁻³ rad and ours is exact (`tests/osd_refine.rs` prints the difference).
//!
//! Valence-2 interior vertices (two faces sharing two edges) have no rotational
//! frequency to build a cross tangent from: their tangents are e₀ − e₁ and f₀ − f₁,
//! a plausible frame rather than an exact one.

use super::{EdgeMask, LimitMask, LimitMasks, Scheme, VertexConfig, VertexMask, VertexRule};
use crate::{Error, Result};
use std::f64::consts::PI;

/// Standard Catmull-Clark (OpenSubdiv `SCHEME_CATMARK`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CatmullClark;

/// Subdominant eigenvalue λ of Catmull-Clark at an interior vertex of valence `n`
/// (θ = 2π/n): 0.5 at n = 4, 0.6111 at n = 8.
pub fn interior_subdominant(n: usize) -> f64 {
    subdominant_eigenvalue(2.0 * PI / n as f64)
}

/// The largest eigenvalue of the interior (non-boundary-curve) modes at a boundary
/// vertex with `k` faces (θ = π/k): 0.5 at k = 2; the eigenvalue of the cross tangent.
pub fn boundary_subdominant(k: usize) -> f64 {
    subdominant_eigenvalue(PI / k as f64)
}

/// Both eigenvalues (larger, smaller) of the Catmull-Clark frequency block with angle
/// `theta`: [5 + cos θ ± √((1 + cos θ)(9 + cos θ))]/16.
pub(crate) fn frequency_pair(theta: f64) -> (f64, f64) {
    let c = theta.cos();
    let r = ((1.0 + c) * (9.0 + c)).max(0.0).sqrt();
    ((5.0 + c + r) / 16.0, (5.0 + c - r) / 16.0)
}

/// The larger eigenvalue of a Catmull-Clark frequency block with angle `theta`:
/// (5 + cos θ + cos(θ/2) √(2 (9 + cos θ))) / 16.
fn subdominant_eigenvalue(theta: f64) -> f64 {
    let c = theta.cos();
    (5.0 + c + (theta / 2.0).cos() * (2.0 * (9.0 + c)).sqrt()) / 16.0
}

impl Scheme for CatmullClark {
    fn name(&self) -> String {
        "catmull-clark".to_string()
    }

    fn face_mask(&self, size: usize) -> Vec<f64> {
        vec![1.0 / size as f64; size]
    }

    fn edge_mask(&self, boundary: bool) -> EdgeMask {
        if boundary {
            EdgeMask {
                ends: [0.5, 0.5],
                faces: [0.0, 0.0],
            }
        } else {
            EdgeMask {
                ends: [0.25, 0.25],
                faces: [0.25, 0.25],
            }
        }
    }

    fn vertex_mask(&self, config: &VertexConfig) -> Result<VertexMask> {
        let (ne, nf) = (config.edges, config.faces);
        let mut mask = VertexMask {
            vertex: 1.0,
            edges: vec![0.0; ne],
            faces: vec![0.0; nf],
        };
        match config.rule {
            VertexRule::Corner => {}
            VertexRule::Crease => {
                check_crease(config)?;
                mask.vertex = 0.75;
                mask.edges[0] = 0.125;
                mask.edges[ne - 1] = 0.125;
            }
            VertexRule::Smooth => {
                check_smooth(config)?;
                let n = ne as f64;
                mask.vertex = (n - 2.0) / n;
                mask.edges.fill(1.0 / (n * n));
                mask.faces.fill(1.0 / (n * n));
            }
        }
        Ok(mask)
    }

    fn limit_masks(&self, config: &VertexConfig) -> Result<LimitMasks> {
        if !config.all_quads && config.rule != VertexRule::Corner {
            return Err(Error::Internal(
                "Catmull-Clark limit masks need quads around the vertex".into(),
            ));
        }
        match config.rule {
            VertexRule::Smooth => {
                check_smooth(config)?;
                Ok(smooth_limit(config.edges))
            }
            VertexRule::Crease => {
                check_crease(config)?;
                Ok(crease_limit(config.faces))
            }
            VertexRule::Corner => Ok(corner_limit(config.edges, config.faces)),
        }
    }
}

fn check_smooth(config: &VertexConfig) -> Result<()> {
    if config.edges < 2 || config.faces != config.edges {
        return Err(Error::Internal(format!(
            "smooth rule needs an interior vertex, got {config:?}"
        )));
    }
    Ok(())
}

fn check_crease(config: &VertexConfig) -> Result<()> {
    if config.faces == 0 || config.edges != config.faces + 1 {
        return Err(Error::Internal(format!(
            "crease rule needs a boundary vertex, got {config:?}"
        )));
    }
    Ok(())
}

fn smooth_limit(n: usize) -> LimitMasks {
    let nf = n as f64;
    let denom = nf * (nf + 5.0);
    let position = LimitMask {
        vertex: nf * nf / denom,
        edges: vec![4.0 / denom; n],
        faces: vec![1.0 / denom; n],
    };
    if n == 2 {
        let mut t1 = LimitMask::zeros(2, 2);
        let mut t2 = LimitMask::zeros(2, 2);
        (t1.edges[0], t1.edges[1]) = (1.0, -1.0);
        (t2.faces[0], t2.faces[1]) = (1.0, -1.0);
        return LimitMasks {
            position,
            tangents: [t1, t2],
        };
    }
    let theta = 2.0 * PI / nf;
    let face_scale = 1.0 / (4.0 * subdominant_eigenvalue(theta) - 1.0);
    let tangent = |phase: f64| {
        let w = |i: usize| (i as f64 * theta - phase).cos();
        LimitMask {
            vertex: 0.0,
            edges: (0..n).map(|i| 4.0 * w(i)).collect(),
            faces: (0..n).map(|i| face_scale * (w(i) + w(i + 1))).collect(),
        }
    };
    LimitMasks {
        position,
        tangents: [tangent(0.0), tangent(PI / 2.0)],
    }
}

fn crease_limit(k: usize) -> LimitMasks {
    let mut position = LimitMask::zeros(k + 1, k);
    position.vertex = 4.0 / 6.0;
    position.edges[0] = 1.0 / 6.0;
    position.edges[k] = 1.0 / 6.0;
    let mut along = LimitMask::zeros(k + 1, k);
    along.edges[0] = 0.5;
    along.edges[k] = -0.5;
    LimitMasks {
        position,
        tangents: [along, crease_cross_tangent(k)],
    }
}

/// The tangent across a boundary with `k` faces, pointing into the surface.
fn crease_cross_tangent(k: usize) -> LimitMask {
    let mut t = LimitMask::zeros(k + 1, k);
    if k == 1 {
        t.vertex = -2.0;
        t.edges[0] = 1.0;
        t.edges[1] = 1.0;
        return t;
    }
    let theta = PI / k as f64;
    let sigma = subdominant_eigenvalue(theta);
    let s = |i: usize| (i as f64 * theta).sin();
    for i in 1..k {
        t.edges[i] = 4.0 * s(i);
    }
    for i in 0..k {
        t.faces[i] = (s(i) + s(i + 1)) / (4.0 * sigma - 1.0);
    }
    // What the interior points of the next level take from v and e₀ (Catmull-Clark rules
    // composed with the face points), weighted by the interior part of the eigenvector.
    let d_v = t.edges[1..k].iter().sum::<f64>() * 0.375 + t.faces.iter().sum::<f64>() * 0.25;
    let d_0 = t.edges[1] / 16.0 + t.faces[0] / 4.0;
    // Solve ℓ_c (σ I − C) = d for the curve part (v and the two symmetric ends).
    let (a11, a12, a21, a22) = (sigma - 0.75, -1.0, -0.125, sigma - 0.5);
    let det = a11 * a22 - a12 * a21;
    t.vertex = (d_v * a22 - a12 * d_0) / det;
    let w_b = (a11 * d_0 - a21 * d_v) / det;
    t.edges[0] = w_b;
    t.edges[k] = w_b;
    t
}

fn corner_limit(edges: usize, faces: usize) -> LimitMasks {
    let mut position = LimitMask::zeros(edges, faces);
    position.vertex = 1.0;
    let mut t1 = LimitMask::zeros(edges, faces);
    let mut t2 = LimitMask::zeros(edges, faces);
    if edges >= 2 {
        t1.vertex = -1.0;
        t1.edges[0] = 1.0;
        t2.vertex = -1.0;
        t2.edges[edges - 1] = 1.0;
    }
    LimitMasks {
        position,
        tangents: [t1, t2],
    }
}
