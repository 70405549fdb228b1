//! `limitsurf.Scheme`: a subdivision scheme by the command line's name.

use crate::errors::{argument, to_py};
use limitsurf::mesh::FileRules;
use limitsurf::scheme::Scheme;
use pyo3::prelude::*;
use std::sync::Arc;

/// A subdivision scheme, named as on the command line: "catmull-clark" (or "cc"),
/// "bounded", "bounded:lambda=0.9", "bounded-2ring", "bounded-2ring:lambda=X" or
/// "file:PATH".
#[pyclass(name = "Scheme", module = "limitsurf", frozen)]
pub struct PyScheme {
    pub inner: Arc<dyn Scheme>,
}

#[pymethods]
impl PyScheme {
    #[new]
    fn new(py: Python<'_>, name: &str) -> PyResult<Self> {
        let name = name.to_string();
        let scheme = py
            .detach(move || limitsurf::catalog::scheme(&name))
            .map_err(to_py)?;
        Ok(PyScheme {
            inner: Arc::from(scheme),
        })
    }

    /// The scheme's name as the command line spells it.
    #[getter]
    fn name(&self) -> String {
        self.inner.name()
    }

    fn __repr__(&self) -> String {
        format!("limitsurf.Scheme({:?})", self.inner.name())
    }
}

/// The scheme a `scheme=` argument names: a `Scheme` or a name string; Catmull-Clark
/// when not given.
pub fn scheme_of(scheme: Option<&Bound<'_, PyAny>>) -> PyResult<Arc<dyn Scheme>> {
    let Some(scheme) = scheme else {
        return Ok(Arc::new(limitsurf::scheme::CatmullClark));
    };
    if let Ok(s) = scheme.cast::<PyScheme>() {
        return Ok(s.get().inner.clone());
    }
    let name: String = scheme
        .extract()
        .map_err(|_| argument("scheme", "expected a limitsurf.Scheme or a scheme name"))?;
    let py = scheme.py();
    py.detach(move || limitsurf::catalog::scheme(&name))
        .map(Arc::from)
        .map_err(to_py)
}

/// The rules of `boundary=`, `crease_method=` and `triangles=` (each None when not
/// given).
pub fn rules_of(
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
) -> PyResult<FileRules> {
    limitsurf::catalog::rules(boundary, crease_method, triangles).map_err(to_py)
}
