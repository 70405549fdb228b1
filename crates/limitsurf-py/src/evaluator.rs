//! `limitsurf.Evaluator`: exact limit evaluation at (face, u, v), vectorised.

use crate::arrays::{to_points, vector};
use crate::errors::{argument, to_py};
use crate::mesh::PyMesh;
use crate::scheme::{cage_rules, scheme_of};
use limitsurf::eval::{Derivatives, EvalOptions, Evaluator, LimitSample};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Evaluator(mesh, scheme=None, boundary=None, crease_method=None,
/// triangles=None): the exact limit surface of `mesh` under `scheme`, built once
/// (isolation and templates) and evaluated at any number of points.
#[pyclass(name = "Evaluator", module = "limitsurf", frozen)]
pub struct PyEvaluator {
    first: Evaluator,
    second: std::sync::OnceLock<Evaluator>,
    mesh: limitsurf::mesh::PolyMesh,
    scheme: std::sync::Arc<dyn limitsurf::scheme::Scheme>,
    options: EvalOptions,
}

#[pymethods]
impl PyEvaluator {
    #[new]
    #[pyo3(signature = (mesh, scheme=None, boundary=None, crease_method=None, triangles=None))]
    fn new(
        py: Python<'_>,
        mesh: &PyMesh,
        scheme: Option<&Bound<'_, PyAny>>,
        boundary: Option<&str>,
        crease_method: Option<&str>,
        triangles: Option<&str>,
    ) -> PyResult<Self> {
        let scheme = scheme_of(scheme)?;
        let rules = cage_rules(&mesh.inner, boundary, crease_method, triangles)?;
        let options = EvalOptions::default().with_rules(&rules);
        let (cage, s, o) = (mesh.inner.clone(), scheme.clone(), options.clone());
        let first = py
            .detach(move || {
                Evaluator::new(&cage, s.as_ref(), &o.with_derivatives(Derivatives::First))
            })
            .map_err(to_py)?;
        Ok(PyEvaluator {
            first,
            second: std::sync::OnceLock::new(),
            mesh: mesh.inner.clone(),
            scheme,
            options,
        })
    }

    /// evaluate(face, u, v, derivatives=1): the limit surface at each (face[i], u[i],
    /// v[i]) (1-D arrays of equal length, int64 and float64; scalars are taken as arrays
    /// of one). Returns a dict of arrays: "position", "du", "dv", "normal" (N, 3), "depth"
    /// (N,) levels below the cage, "at_irregular_vertex" (N,) bool, and with
    /// derivatives=2 also "duu", "duv", "dvv" (N, 3) and "gaussian_curvature",
    /// "mean_curvature" (N,; NaN at an irregular vertex itself). Any bad point raises,
    /// naming it.
    #[pyo3(signature = (face, u, v, derivatives=1))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        face: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        derivatives: u8,
    ) -> PyResult<Bound<'py, PyDict>> {
        let second = match derivatives {
            1 => false,
            2 => true,
            d => return Err(argument("derivatives", format!("{d}: expected 1 or 2"))),
        };
        let faces: Vec<i64> = ints_or_scalar("face", face)?;
        let us: Vec<f64> = floats_or_scalar("u", u)?;
        let vs: Vec<f64> = floats_or_scalar("v", v)?;
        if us.len() != faces.len() || vs.len() != faces.len() {
            return Err(argument(
                "u, v",
                format!(
                    "face, u and v must have the same length, got {}, {} and {}",
                    faces.len(),
                    us.len(),
                    vs.len()
                ),
            ));
        }
        if let Some((i, &f)) = faces.iter().enumerate().find(|(_, &f)| f < 0) {
            return Err(argument("face", format!("point {i}: face {f} is negative")));
        }
        let pts: Vec<(usize, f64, f64)> = (0..faces.len())
            .map(|i| (faces[i] as usize, us[i], vs[i]))
            .collect();
        let evaluator = if second { self.full(py)? } else { &self.first };
        let samples = py.detach(|| evaluator.evaluate_many(&pts));
        let mut ok = Vec::with_capacity(samples.len());
        for (i, s) in samples.into_iter().enumerate() {
            ok.push(s.map_err(|e| {
                let (f, u, v) = pts[i];
                argument("point", format!("{i} (face {f}, u {u}, v {v}): {e}"))
            })?);
        }
        samples_dict(py, &ok, second)
    }

    /// Number of faces of the cage.
    #[getter]
    fn face_count(&self) -> usize {
        self.first.face_count()
    }

    /// Irregular vertices the isolation found.
    #[getter]
    fn irregular_vertex_count(&self) -> usize {
        self.first.irregular_vertex_count()
    }
}

impl PyEvaluator {
    /// The evaluator with second derivatives, built on first use.
    fn full(&self, py: Python<'_>) -> PyResult<&Evaluator> {
        if let Some(e) = self.second.get() {
            return Ok(e);
        }
        let (mesh, scheme, options) = (&self.mesh, &self.scheme, &self.options);
        let built = py
            .detach(|| Evaluator::new(mesh, scheme.as_ref(), options))
            .map_err(to_py)?;
        Ok(self.second.get_or_init(|| built))
    }
}

fn ints_or_scalar(name: &str, x: &Bound<'_, PyAny>) -> PyResult<Vec<i64>> {
    if let Ok(i) = x.extract::<i64>() {
        return Ok(vec![i]);
    }
    vector(name, x, "int64")
}

fn floats_or_scalar(name: &str, x: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if let Ok(f) = x.extract::<f64>() {
        return Ok(vec![f]);
    }
    vector(name, x, "float64")
}

fn samples_dict<'py>(
    py: Python<'py>,
    samples: &[LimitSample],
    second: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let column =
        |f: fn(&LimitSample) -> [f64; 3]| -> Vec<f64> { samples.iter().flat_map(f).collect() };
    d.set_item("position", to_points(py, column(|s| s.position)))?;
    d.set_item("du", to_points(py, column(|s| s.du)))?;
    d.set_item("dv", to_points(py, column(|s| s.dv)))?;
    d.set_item("normal", to_points(py, column(|s| s.normal)))?;
    if second {
        d.set_item("duu", to_points(py, column(|s| s.duu)))?;
        d.set_item("duv", to_points(py, column(|s| s.duv)))?;
        d.set_item("dvv", to_points(py, column(|s| s.dvv)))?;
        let (k, h): (Vec<f64>, Vec<f64>) = samples.iter().map(LimitSample::curvatures).unzip();
        d.set_item("gaussian_curvature", PyArray1::from_vec(py, k))?;
        d.set_item("mean_curvature", PyArray1::from_vec(py, h))?;
    }
    let depth: Vec<i64> = samples.iter().map(|s| i64::from(s.depth)).collect();
    d.set_item("depth", PyArray1::from_vec(py, depth))?;
    let at: Vec<bool> = samples.iter().map(|s| s.at_irregular_vertex).collect();
    d.set_item("at_irregular_vertex", PyArray1::from_vec(py, at))?;
    Ok(d)
}
