//! A perspective camera, framed automatically on a scene.

use crate::vec3::{add, cross, dot, norm, scale, sub, unit};

/// Where the camera looks from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum View {
    /// From above and to the side (azimuth −35°, elevation 35°; z up).
    ThreeQuarter,
    /// Straight down the −z axis.
    Top,
    /// Along +y, level with the centre.
    Side,
    /// Close to `target` (e.g. an extraordinary vertex's limit point), looking at it
    /// along −`direction` tilted by 30° (pass the surface normal there), so that a
    /// sphere of `radius` around it fills the view.
    CloseUp {
        target: [f64; 3],
        direction: [f64; 3],
        radius: f64,
    },
}

impl View {
    /// The names `--view` accepts: three-quarter, top, side, close-up.
    pub const NAMES: [&'static str; 4] = ["three-quarter", "top", "side", "close-up"];
}

/// A pinhole camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub eye: [f64; 3],
    pub target: [f64; 3],
    pub up: [f64; 3],
    /// Vertical field of view in degrees.
    pub fov_y_deg: f64,
    /// Distance of the near clipping plane.
    pub near: f64,
}

/// Vertical field of view of framed cameras, degrees.
pub const FOV_Y_DEG: f64 = 30.0;

impl Camera {
    /// A camera that shows the sphere (`centre`, `radius`) whole from `view`, for an
    /// image of `aspect` = width / height.
    pub fn framing(centre: [f64; 3], radius: f64, view: View, aspect: f64) -> Camera {
        let (dir, up, target, r) = match view {
            View::ThreeQuarter => {
                let (az, el) = ((-35f64).to_radians(), 35f64.to_radians());
                let d = [el.cos() * az.sin(), -el.cos() * az.cos(), el.sin()];
                (d, [0.0, 0.0, 1.0], centre, radius)
            }
            View::Top => ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0], centre, radius),
            View::Side => ([0.0, -1.0, 0.0], [0.0, 0.0, 1.0], centre, radius),
            View::CloseUp {
                target,
                direction,
                radius,
            } => {
                let n = unit(direction).unwrap_or([0.0, 0.0, 1.0]);
                // Tilt the view 30° away from the normal, towards −y where possible,
                // so that the surface's relief shows.
                let side = unit(cross(n, [1.0, 0.0, 0.0]))
                    .or_else(|| unit(cross(n, [0.0, 1.0, 0.0])))
                    .unwrap_or([0.0, 1.0, 0.0]);
                let t = 30f64.to_radians();
                let d = add(scale(n, t.cos()), scale(side, -t.sin()));
                let up = unit(sub(n, scale(d, dot(n, d)))).unwrap_or([0.0, 0.0, 1.0]);
                (d, up, target, radius.max(1e-12))
            }
        };
        let half = (FOV_Y_DEG.to_radians() * 0.5).tan() * aspect.min(1.0);
        // Distance at which the sphere fits the narrower half-angle, with 8% margin.
        let distance = 1.08 * r / half.atan().sin();
        let eye = add(target, scale(dir, distance));
        Camera {
            eye,
            target,
            up,
            fov_y_deg: FOV_Y_DEG,
            near: (distance - 1.5 * r).max(distance * 1e-3),
        }
    }

    /// A camera from `view` that shows every point of `points` with a margin of 4% of
    /// the image: as [`Camera::framing`] on the points' bounding sphere, then moved in
    /// to the nearest distance at which all points still fit (and re-aimed at the centre
    /// of their projection), so that flat or elongated scenes fill the picture.
    /// Close-ups keep their sphere.
    pub fn fit(
        points: &[[f64; 3]],
        centre: [f64; 3],
        radius: f64,
        view: View,
        aspect: f64,
    ) -> Camera {
        let base = Camera::framing(centre, radius, view, aspect);
        if matches!(view, View::CloseUp { .. }) || points.is_empty() {
            return base;
        }
        let [right, up, forward] = base.frame();
        let ty = (base.fov_y_deg.to_radians() * 0.5).tan() * 0.92;
        let tx = ty * aspect;
        // In the target's plane: offsets (x, y) and depth z relative to the target.
        let rel: Vec<[f64; 3]> = points
            .iter()
            .map(|&p| {
                let d = sub(p, base.target);
                [dot(d, right), dot(d, up), dot(d, forward)]
            })
            .collect();
        // Re-aim at the middle of the points' extent across the view.
        let mid = |k: usize| {
            let lo = rel.iter().map(|r| r[k]).fold(f64::INFINITY, f64::min);
            let hi = rel.iter().map(|r| r[k]).fold(f64::NEG_INFINITY, f64::max);
            0.5 * (lo + hi)
        };
        let (mx, my) = (mid(0), mid(1));
        // The nearest distance d with |x − mx| ≤ tx (d + z) and |y − my| ≤ ty (d + z).
        let d = rel
            .iter()
            .map(|r| ((r[0] - mx).abs() / tx - r[2]).max((r[1] - my).abs() / ty - r[2]))
            .fold(f64::NEG_INFINITY, f64::max)
            .max(1e-6 * radius);
        let target = add(base.target, add(scale(right, mx), scale(up, my)));
        let eye = sub(target, scale(forward, d));
        Camera {
            eye,
            target,
            up: base.up,
            fov_y_deg: base.fov_y_deg,
            near: (d - 1.2 * radius).max(d * 1e-3),
        }
    }

    /// The camera's orthonormal frame: right, up, forward (towards the target).
    pub fn frame(&self) -> [[f64; 3]; 3] {
        let forward = unit(sub(self.target, self.eye)).unwrap_or([0.0, 0.0, -1.0]);
        let right = unit(cross(forward, self.up))
            .or_else(|| unit(cross(forward, [1.0, 0.0, 0.0])))
            .unwrap_or([1.0, 0.0, 0.0]);
        let up = cross(right, forward);
        [right, up, forward]
    }

    /// A point in camera coordinates: (right, up, depth along the view direction).
    pub fn to_camera(&self, frame: &[[f64; 3]; 3], p: [f64; 3]) -> [f64; 3] {
        let d = sub(p, self.eye);
        [dot(d, frame[0]), dot(d, frame[1]), dot(d, frame[2])]
    }

    /// Distance from the eye to the target.
    pub fn distance(&self) -> f64 {
        norm(sub(self.target, self.eye))
    }
}
