//! One sample of the limit surface: position, derivatives, normal, curvatures.

/// The limit surface at one point: position, derivatives with respect to the base
/// face's (u, v), and the unit normal.
///
/// Next to an extraordinary vertex whose subdominant eigenvalue λ exceeds ½
/// (Catmull-Clark's valences 5 and up, tuned valences with λ > ½) the derivatives with
/// respect to (u, v) grow without bound, like (2λ)ᵏ at depth k, and the second ones like
/// (4λ)ᵏ. Hundreds of levels deep they exceed f64 and are ±∞: at u = 10⁻³⁰⁰ beside
/// a cube corner under `bounded:lambda=0.888` the second derivatives are infinite and
/// `du` is 3·10²⁴⁸ (`tests/regressions.rs` of `limitsurf-fuzz`). That is the true value
/// out of range, not an error: `position` and `normal` are computed apart from those
/// scales and stay finite and exact at any depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitSample {
    /// Limit position.
    pub position: [f64; 3],
    /// ∂P/∂u.
    pub du: [f64; 3],
    /// ∂P/∂v.
    pub dv: [f64; 3],
    /// ∂²P/∂u².
    pub duu: [f64; 3],
    /// ∂²P/∂u∂v.
    pub duv: [f64; 3],
    /// ∂²P/∂v².
    pub dvv: [f64; 3],
    /// Unit normal, `du × dv` normalised (outward for counter-clockwise faces).
    pub normal: [f64; 3],
    /// Subdivision levels below the base mesh the point needed.
    pub depth: u32,
    /// True at an irregular vertex itself, where `du` and `dv` are the unit tangents of
    /// the face's two edges (the derivatives do not exist there unless λ = ½) and the
    /// second derivatives are zero.
    pub at_irregular_vertex: bool,
}

impl LimitSample {
    /// Gaussian curvature K and mean curvature H (positive where the surface bends
    /// towards its normal), from the first and second fundamental forms of the
    /// derivatives. NaN at an irregular vertex itself (no second derivatives there) and
    /// where the parameterization is singular.
    pub fn curvatures(&self) -> (f64, f64) {
        if self.at_irregular_vertex {
            return (f64::NAN, f64::NAN);
        }
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let (e, f, g) = (
            dot(self.du, self.du),
            dot(self.du, self.dv),
            dot(self.dv, self.dv),
        );
        let n = self.normal;
        let (l, m, nn) = (dot(self.duu, n), dot(self.duv, n), dot(self.dvv, n));
        let det = e * g - f * f;
        if det.is_nan() || det <= 1e-300 * (e * g).max(1e-300) {
            return (f64::NAN, f64::NAN);
        }
        let k = (l * nn - m * m) / det;
        let h = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
        (k, h)
    }
}
