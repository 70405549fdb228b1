//! `limitsurf.tessellate`: the six polygonizations, as arrays.

use crate::arrays::{to_points, to_rows};
use crate::errors::{argument, to_py};
use crate::mesh::PyMesh;
use crate::scheme::{cage_rules, scheme_of, with_fvar};
use limitsurf::refine::RefineOptions;
use limitsurf::tessellate::{Method, TessellateOptions};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// tessellate(mesh, method, levels=3, scheme=None, ring_density=1,
/// boundary=None, crease_method=None, triangles=None, fvar=None): the triangle mesh of
/// a polygonization, as a dict of arrays: "vertices" (N, 3), "normals" (N, 3) unit
/// limit normals, "triangles" (M, 3) int64, counter-clockwise, and each vertex's
/// provenance "face" (N,) int64, "u", "v" (N,) float64 (the (face, u, v)
/// `Evaluator.evaluate` takes); for a cage with texture coordinates also "uvs" (N, 2),
/// the limit of its values at each vertex under the face-varying rule `fvar`
/// (vertices on a seam are copied, one per side).
#[pyfunction]
#[pyo3(signature = (mesh, method, levels=3, scheme=None, ring_density=1, boundary=None, crease_method=None, triangles=None, fvar=None))]
#[allow(clippy::too_many_arguments)]
pub fn tessellate<'py>(
    py: Python<'py>,
    mesh: &PyMesh,
    method: &str,
    levels: u32,
    scheme: Option<&Bound<'py, PyAny>>,
    ring_density: u32,
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
    fvar: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let method = method_of(method)?;
    let scheme = scheme_of(scheme)?;
    let rules = with_fvar(
        cage_rules(&mesh.inner, boundary, crease_method, triangles)?,
        fvar,
    )?;
    let options = TessellateOptions::default()
        .with_levels(levels)
        .with_ring_density(ring_density)
        .with_rules(&rules);
    let cage = &mesh.inner;
    let out = py
        .detach(|| limitsurf::tessellate::tessellate(cage, scheme.as_ref(), method, &options))
        .map_err(to_py)?;
    let d = PyDict::new(py);
    d.set_item("vertices", to_points(py, out.positions))?;
    d.set_item("normals", to_points(py, out.normals))?;
    let tris: Vec<[i64; 3]> = out.triangles.iter().map(|t| t.map(i64::from)).collect();
    d.set_item("triangles", to_rows(py, &tris))?;
    let face: Vec<i64> = out.provenance.iter().map(|p| i64::from(p.face)).collect();
    d.set_item("face", PyArray1::from_vec(py, face))?;
    let u: Vec<f64> = out.provenance.iter().map(|p| p.u).collect();
    let v: Vec<f64> = out.provenance.iter().map(|p| p.v).collect();
    d.set_item("u", PyArray1::from_vec(py, u))?;
    d.set_item("v", PyArray1::from_vec(py, v))?;
    if let Some(uvs) = out.uvs {
        let rows: Vec<[f64; 2]> = uvs.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
        d.set_item("uvs", to_rows(py, &rows))?;
    }
    Ok(d)
}

/// methods(): the six polygonization methods' names.
#[pyfunction]
pub fn methods() -> Vec<&'static str> {
    Method::ALL.iter().map(|m| m.name()).collect()
}

/// compare(mesh, levels=3, scheme=None, ring_density=1, boundary=None,
/// crease_method=None, triangles=None, methods=None): every polygonization method (or
/// those named in `methods`) measured against the exact limit surface, as
/// `limitsurf compare --json` reports them: a dict with "scheme", "levels", "methods"
/// (one dict of fidelity figures per method) and "refused" (methods that refused this
/// cage, with the reason).
#[pyfunction]
#[pyo3(signature = (mesh, levels=3, scheme=None, ring_density=1, boundary=None, crease_method=None, triangles=None, methods=None))]
#[allow(clippy::too_many_arguments)]
pub fn compare<'py>(
    py: Python<'py>,
    mesh: &PyMesh,
    levels: u32,
    scheme: Option<&Bound<'py, PyAny>>,
    ring_density: u32,
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
    methods: Option<Vec<String>>,
) -> PyResult<Bound<'py, PyAny>> {
    let chosen: Vec<Method> = match methods {
        None => Method::ALL.to_vec(),
        Some(names) => names
            .iter()
            .map(|n| method_of(n))
            .collect::<PyResult<_>>()?,
    };
    let scheme = scheme_of(scheme)?;
    let rules = cage_rules(&mesh.inner, boundary, crease_method, triangles)?;
    let options = TessellateOptions::default()
        .with_levels(levels)
        .with_ring_density(ring_density)
        .with_rules(&rules);
    let cage = &mesh.inner;
    let report = py
        .detach(|| compare_all(cage, scheme.as_ref(), &chosen, &options, &rules))
        .map_err(to_py)?;
    py.import("json")?
        .call_method1("loads", (report.to_string(),))
}

/// The measurements of `compare`, as `compare --json` writes them (without the file).
fn compare_all(
    cage: &limitsurf::mesh::PolyMesh,
    scheme: &dyn limitsurf::scheme::Scheme,
    methods: &[Method],
    options: &TessellateOptions,
    rules: &RefineOptions,
) -> limitsurf::Result<serde_json::Value> {
    use limitsurf::eval::{EvalOptions, Evaluator};
    let topology = limitsurf::mesh::Topology::new(cage)?;
    let surface = Evaluator::new(cage, scheme, &EvalOptions::default().with_rules(rules))?;
    let (mut rows, mut refused) = (Vec::new(), Vec::new());
    for &method in methods {
        let clock = std::time::Instant::now();
        match limitsurf::tessellate::tessellate(cage, scheme, method, options) {
            Ok(t) => {
                let seconds = clock.elapsed().as_secs_f64();
                let open = !topology.is_closed();
                rows.push(limitsurf::metrics::measure(
                    &t,
                    &surface,
                    method.name(),
                    seconds,
                    open,
                )?);
            }
            Err(e) if e.is_user_error() => refused.push(serde_json::json!({
                "method": method.name(),
                "error": e.to_string(),
            })),
            Err(e) => return Err(e),
        }
    }
    Ok(serde_json::json!({
        "scheme": scheme.name(),
        "levels": options.levels,
        "methods": rows,
        "refused": refused,
    }))
}

pub(crate) fn method_of(name: &str) -> PyResult<Method> {
    Method::parse(name).ok_or_else(|| {
        let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        argument(
            "method",
            format!(
                "unknown method '{name}'; expected one of {}",
                names.join(", ")
            ),
        )
    })
}
