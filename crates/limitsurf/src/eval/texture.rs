//! The limit of a cage's texture coordinates at (face, u, v), with its derivatives.
//!
//! Exact, as positions are: the coordinates are the limit surface of the cage's value
//! mesh ([`crate::refine::ValueMesh`]), evaluated by an [`Evaluator`] of its own, under
//! the same scheme and rules. Under [`FvarInterpolation::All`] the values are bilinear,
//! as OpenSubdiv's linear face-varying patches are: over a quad's corners, and over each
//! quad sub-face of an n-gon (its vertex, the midpoints of its two edges there, and its
//! centroid), in the same (u, v) layout as positions.

use super::param::SubFaces;
use super::{Derivatives, EvalOptions, Evaluator};
use crate::mesh::{FvarInterpolation, PolyMesh, Topology};
use crate::refine::{RefineOptions, ValueMesh};
use crate::scheme::Scheme;
use crate::{Error, Result};

/// Texture coordinates and their derivatives at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextureSample {
    /// (s, t) at the point.
    pub uv: [f64; 2],
    /// d(s, t)/du.
    pub du: [f64; 2],
    /// d(s, t)/dv.
    pub dv: [f64; 2],
}

/// Evaluates a cage's texture coordinates at the limit.
pub struct TextureEvaluator {
    inner: Inner,
}

enum Inner {
    Smooth(Box<Evaluator>),
    /// The value mesh, whose corners hold the values, and its face offsets.
    Bilinear(Box<(PolyMesh, Vec<usize>)>),
}

impl TextureEvaluator {
    /// The evaluator of `mesh`'s texture coordinates under `scheme` and `rules` (with
    /// `rules.fvar`), or `None` when it has none.
    pub fn new(
        mesh: &PolyMesh,
        topology: &Topology,
        scheme: &dyn Scheme,
        rules: &RefineOptions,
    ) -> Result<Option<Self>> {
        let Some(values) = ValueMesh::new(mesh, topology, rules)? else {
            return Ok(None);
        };
        let inner = if rules.fvar == FvarInterpolation::All {
            let mut offsets = Vec::with_capacity(values.mesh.face_count() + 1);
            let mut at = 0usize;
            for &n in &values.mesh.face_sizes {
                offsets.push(at);
                at += n as usize;
            }
            offsets.push(at);
            Inner::Bilinear(Box::new((values.mesh, offsets)))
        } else {
            let options = EvalOptions::default()
                .with_rules(&values.options)
                .with_derivatives(Derivatives::First);
            Inner::Smooth(Box::new(Evaluator::new(&values.mesh, scheme, &options)?))
        };
        Ok(Some(TextureEvaluator { inner }))
    }

    /// The texture coordinates at (face, u, v); errors as [`Evaluator::evaluate`]'s.
    pub fn evaluate(&self, face: usize, u: f64, v: f64) -> Result<TextureSample> {
        match &self.inner {
            Inner::Smooth(e) => {
                let s = e.evaluate(face, u, v)?;
                Ok(TextureSample {
                    uv: [s.position[0], s.position[1]],
                    du: [s.du[0], s.du[1]],
                    dv: [s.dv[0], s.dv[1]],
                })
            }
            Inner::Bilinear(b) => bilinear(&b.0, &b.1, face, u, v),
        }
    }

    /// [`TextureEvaluator::evaluate`] at many points (in parallel for the smooth case).
    pub fn evaluate_many(&self, points: &[(usize, f64, f64)]) -> Vec<Result<TextureSample>> {
        match &self.inner {
            Inner::Smooth(e) => e
                .evaluate_many(points)
                .into_iter()
                .map(|s| {
                    s.map(|s| TextureSample {
                        uv: [s.position[0], s.position[1]],
                        du: [s.du[0], s.du[1]],
                        dv: [s.dv[0], s.dv[1]],
                    })
                })
                .collect(),
            Inner::Bilinear(b) => points
                .iter()
                .map(|&(f, u, v)| bilinear(&b.0, &b.1, f, u, v))
                .collect(),
        }
    }
}

/// Bilinear interpolation on face `face` of the value mesh (see the module doc).
fn bilinear(
    mesh: &PolyMesh,
    offsets: &[usize],
    face: usize,
    u: f64,
    v: f64,
) -> Result<TextureSample> {
    let n = mesh.face_count();
    if face >= n {
        return Err(Error::invalid(
            format!("face {face}"),
            format!("no such face: the mesh has {n} faces (0-based)"),
        ));
    }
    let corners: Vec<[f64; 2]> = mesh.face_vertices[offsets[face]..offsets[face + 1]]
        .iter()
        .map(|&i| {
            let p = mesh.position(i as usize);
            [p[0], p[1]]
        })
        .collect();
    let size = corners.len();
    let outside = || {
        Error::invalid(
            format!("face {face}"),
            format!("(u, v) = ({u}, {v}) is outside the {size}-sided face's domain"),
        )
    };
    let mid = |a: [f64; 2], b: [f64; 2]| [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
    let (quad, s, t, scale) = if size == 4 {
        if !((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)) {
            return Err(outside());
        }
        ([corners[0], corners[1], corners[2], corners[3]], u, v, 1.0)
    } else {
        let (k, s, t) = SubFaces::new(size).locate(u, v).ok_or_else(outside)?;
        let centre = corners
            .iter()
            .fold([0.0; 2], |c, p| [c[0] + p[0], c[1] + p[1]]);
        let centre = centre.map(|x| x / size as f64);
        let (prev, next) = (corners[(k + size - 1) % size], corners[(k + 1) % size]);
        let sub = [
            corners[k],
            mid(corners[k], next),
            centre,
            mid(prev, corners[k]),
        ];
        // Sub-face coordinates are twice the face's.
        (sub, s, t, 2.0)
    };
    let at = |k: usize| quad[k];
    let lerp = |w: [f64; 4]| -> [f64; 2] { [0, 1].map(|j| (0..4).map(|k| w[k] * at(k)[j]).sum()) };
    Ok(TextureSample {
        uv: lerp([(1.0 - s) * (1.0 - t), s * (1.0 - t), s * t, (1.0 - s) * t]),
        du: lerp([-(1.0 - t), 1.0 - t, t, -t]).map(|x| scale * x),
        dv: lerp([-(1.0 - s), -s, s, 1.0 - s]).map(|x| scale * x),
    })
}
