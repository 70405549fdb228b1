//! The interactive viewer: one self-contained HTML page (`limitsurf view`, and
//! `viewer.html` from `limitsurf demo`) that shows a cage's limit surface polygonized
//! by each method, to orbit, zoom and pan by mouse, with a method switcher, the polygon
//! edges, the deviation colouring with its scale, the control cage, and a button that
//! frames the extraordinary vertices (EVs) one after the other.
//!
//! **Self-contained.** The page opens from disk with no network: its CSS and script are
//! inlined and the meshes are embedded as base64 of little-endian `Float32` and `Uint32`
//! arrays inside a `<script type="application/json">`. Browsers block module scripts and
//! `fetch` on `file://` URLs, so nothing may be loaded.
//!
//! **Our own WebGL2, no three.js.** Issue 16 suggested inlining a three.js bundle. The
//! page needs a small part of it: lit triangles with per-vertex colour, lines for the
//! edges and the cage, and an orbit camera. `viewer.js` does exactly that in one file of
//! our own (about 570 lines, 23 KB). Three more reasons:
//! * The house rule: no third-party code in the repository, and the binary embeds the
//!   page (three.js's minified bundle is 567 KB).
//! * The lighting and colour map are the CPU renderer's (`shade.rs`, `colormap.rs`):
//!   the same two lights in camera space, the same sRGB stops, the same gamma. So a
//!   deviation picture in the browser has the colours of `limitsurf render --color
//!   deviation`, and the browser tests compare the two.
//! * Nothing to update when a dependency moves.
//!
//! **What is exact, what approximate.** The deviations are computed here, in f64, with
//! [`crate::pictures::colour_values`], the CPU renderer's measure and scale: each
//! triangle's normal deviation from the exact limit normal at its centroid, on a scale
//! from 0° to the method's largest deviation. Positions and normals go to the browser as
//! 32-bit floats in a unit frame (the surface's bounding box moved to the origin and
//! scaled by a power of two, as the CPU renderer's `normalise.rs` does), so cages at any
//! scale draw alike; that rounds positions to about 1e-7 of the surface's size, far
//! below a pixel.
//!
//! **Size.** The embedded data is refused above [`PAGE_BUDGET`] (64 MiB), which keeps
//! the page openable in any browser; [`estimated_bytes`] lets a caller refuse before
//! polygonizing.

mod data;

use crate::normalise::Normalise;
use crate::pictures::{close_up_in, colour_values, control_mesh, limit_frame, Colouring};
use crate::{Values, View};
use limitsurf::eval::Evaluator;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::metrics::Fidelity;
use limitsurf::scheme::Scheme;
use limitsurf::tessellate::{Method, TriMesh};
use limitsurf::{Error, Result};
use serde_json::{json, Value};

/// The largest embedded data a page may carry, bytes.
pub const PAGE_BUDGET: usize = 64 << 20;
/// Embedded bytes per triangle of a polygonization: its share of vertices (about one
/// half, 24 bytes each), its indices (12), its deviation (4) and its share of polygon
/// edges (about one, 8), as base64 (4/3). Measured: 48.0 on `torus-12x8` at level 4,
/// 48.7 on the Figure-1 shape at level 3, 49.9 on `grid-4x3` at level 3.
pub const BYTES_PER_TRIANGLE: f64 = 50.0;
/// EVs the page can frame; beyond this many the button cycles through the first ones.
pub const MAX_EVS: usize = 4096;
/// Zoom of the EV view, in sizes of the EV's faces at the polygonization's level (the
/// demo's "close-up at the EV" is the same).
const EV_ZOOM: f64 = 2.0;

const TEMPLATE: &str = include_str!("page.html");
const SCRIPT: &str = include_str!("viewer.js");
const STYLE: &str = include_str!("viewer.css");

/// One polygonization on the page, with its fidelity (`limitsurf::metrics::measure`).
#[derive(Debug, Clone, Copy)]
pub struct Shown<'a> {
    pub mesh: &'a TriMesh,
    pub fidelity: &'a Fidelity,
}

/// What a page shows.
pub struct PageInput<'a> {
    /// The page's heading, e.g. the mesh file, the scheme and the level.
    pub title: &'a str,
    /// The control cage and its topology.
    pub cage: &'a PolyMesh,
    pub topology: &'a Topology,
    /// The scheme and exact limit surface the polygonizations were made from.
    pub scheme: &'a dyn Scheme,
    pub surface: &'a Evaluator,
    /// The polygonizations' level n.
    pub levels: u32,
    /// The polygonizations, in the order of the method switcher.
    pub shown: Vec<Shown<'a>>,
    /// Methods that refused this cage, with their reason (listed, not selectable).
    pub refused: Vec<(Method, String)>,
}

/// The embedded bytes of a page of `methods` polygonizations of about `triangles`
/// triangles each, from [`BYTES_PER_TRIANGLE`]: an estimate, for refusing early; the
/// page [`page`] builds is measured and refused above [`PAGE_BUDGET`] too.
pub fn estimated_bytes(methods: usize, triangles: f64) -> f64 {
    methods as f64 * triangles * BYTES_PER_TRIANGLE
}

/// The whole page, HTML.
pub fn page(input: &PageInput) -> Result<String> {
    if input.shown.is_empty() {
        return Err(Error::invalid("view", "no polygonization to show"));
    }
    let points: Vec<[f64; 3]> = input
        .shown
        .iter()
        .flat_map(|s| (0..s.mesh.vertex_count()).map(|i| s.mesh.position(i)))
        .collect();
    let frame = Normalise::of(&points);
    let unit_frame: Vec<[f64; 3]> = points.iter().map(|&p| frame.point(p)).collect();
    let radius = crate::scene::bounds_of(&unit_frame).1;
    let mut methods = Vec::new();
    for s in &input.shown {
        methods.push(method_data(s, input.surface, &frame)?);
    }
    let cage = control_mesh(input.cage);
    let cage_positions = data::f32s(cage.positions.iter().flat_map(|&p| frame.point(p)));
    let data = json!({
        "title": input.title,
        "scheme": input.scheme.name(),
        "levels": input.levels,
        "label": "normal deviation (°)",
        "stops": (0..7).map(|i| crate::colormap::srgb(f64::from(i) / 6.0)).collect::<Vec<_>>(),
        "base": crate::RenderOptions::default().base_colour,
        "fov": crate::camera::FOV_Y_DEG,
        "radius": radius,
        "cage": {
            "positions": cage_positions.ok_or_else(|| too_wide("the cage"))?,
            "edges": data::u32s(cage.edges.iter().flatten().copied()),
        },
        "evs": ev_frames(input, &frame)?,
        "methods": methods,
        "refused": input.refused.iter().map(|(m, why)| json!({ "name": m.name(), "reason": why })).collect::<Vec<_>>(),
    });
    let text = data::script_safe_json(&data);
    if text.len() > PAGE_BUDGET {
        return Err(Error::Unsupported(format!(
            "the viewer page would embed {:.1} MiB of meshes, over its budget of {} MiB; \
             lower --levels or show fewer --methods",
            text.len() as f64 / f64::from(1 << 20),
            PAGE_BUDGET >> 20
        )));
    }
    fill(
        TEMPLATE,
        &[
            ("TITLE", &data::html_escape(input.title)),
            ("STYLE", STYLE),
            ("DATA", &text),
            ("SCRIPT", SCRIPT),
        ],
    )
}

/// One method's arrays and numbers.
fn method_data(s: &Shown, surface: &Evaluator, frame: &Normalise) -> Result<Value> {
    let t = s.mesh;
    let (values, scale) = colour_values(Colouring::Deviation, t, surface)?;
    let Values::PerTriangle(deviations) = values else {
        return Err(Error::Internal("deviations are per triangle".into()));
    };
    let positions = (0..t.vertex_count()).flat_map(|i| frame.point(t.position(i)));
    let name = s.fidelity.method.as_str();
    // The colour map's grey for a deviation that could not be measured.
    let shown_deviation = deviations
        .iter()
        .map(|&d| if d.is_finite() { d } else { -1.0 });
    Ok(json!({
        "name": name,
        "triangle_count": t.triangles.len(),
        "vertex_count": t.vertex_count(),
        "max_deviation_deg": finite_or_null(s.fidelity.max_normal_deviation_deg),
        "max_distance": finite_or_null(s.fidelity.max_distance),
        "watertight": s.fidelity.watertight,
        "scale_max": scale.max,
        "positions": data::f32s(positions).ok_or_else(|| too_wide(name))?,
        "normals": data::f32s(t.normals.iter().copied()).ok_or_else(|| too_wide(name))?,
        "triangles": data::u32s(t.triangles.iter().flatten().copied()),
        "edges": data::u32s(t.polygon_edges().iter().flatten().copied()),
        "deviation": data::f32s(shown_deviation).ok_or_else(|| too_wide(name))?,
    }))
}

/// The views that frame each interior EV (valence other than 4, in vertex order, at
/// most [`MAX_EVS`]): its limit point, limit normal and the size of its faces.
fn ev_frames(input: &PageInput, frame: &Normalise) -> Result<Vec<Value>> {
    let topology = input.topology;
    let evs: Vec<usize> = (0..topology.vertex_count())
        .filter(|&v| !topology.is_boundary_vertex(v) && topology.valence(v) != 4)
        .take(MAX_EVS)
        .collect();
    if evs.is_empty() {
        return Ok(Vec::new());
    }
    let limit = limit_frame(input.cage, topology, input.scheme)?;
    let mut out = Vec::new();
    for v in evs {
        let view = close_up_in(&limit, topology, input.surface, v, input.levels, EV_ZOOM)?;
        if let View::CloseUp {
            target,
            direction,
            radius,
        } = frame.view(view)
        {
            let finite = target.iter().chain(&direction).all(|x| x.is_finite());
            if finite && radius.is_finite() && radius > 0.0 {
                out.push(json!({
                    "vertex": v,
                    "valence": topology.valence(v),
                    "target": target,
                    "direction": direction,
                    "radius": radius,
                }));
            }
        }
    }
    Ok(out)
}

fn finite_or_null(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn too_wide(what: &str) -> Error {
    Error::Unsupported(format!(
        "{what}: a coordinate or normal does not fit a 32-bit float in the page's frame \
         (the cage spans too many orders of magnitude, or has non-finite values)"
    ))
}

/// `template` with each `{{KEY}}` replaced by its value. Only the template is scanned,
/// so a value that contains `{{…}}` (a title, say) is copied as it is.
fn fill(template: &str, values: &[(&str, &str)]) -> Result<String> {
    let size: usize = template.len() + values.iter().map(|(_, v)| v.len()).sum::<usize>();
    let mut out = String::with_capacity(size);
    let mut rest = template;
    while let Some(start) = rest.find("{{") {
        out.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        let end = after
            .find("}}")
            .ok_or_else(|| Error::Internal("viewer template: unclosed {{".into()))?;
        let key = &after[..end];
        let value = values
            .iter()
            .find(|(k, _)| *k == key)
            .ok_or_else(|| Error::Internal(format!("viewer template: unknown {{{{{key}}}}}")))?;
        out.push_str(value.1);
        rest = &after[end + 2..];
    }
    out.push_str(rest);
    Ok(out)
}

#[cfg(test)]
mod tests;
