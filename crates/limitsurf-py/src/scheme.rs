//! `limitsurf.Scheme`: a subdivision scheme by the command line's name.

use crate::errors::{argument, to_py};
use limitsurf::mesh::FileRules;
use limitsurf::metrics::scheme_report;
use limitsurf::scheme::Reach;
use limitsurf::scheme::Scheme;
use numpy::{Complex64, PyArray1};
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

    /// analyze(valence, reach=None): what `limitsurf scheme analyze --json` reports at
    /// this valence, as a dict: "eigenvalues" (a complex128 array, by modulus), "lambda",
    /// "mu", the limit and tangent stencils ("center", and "edge", "face", "outer"
    /// weights as float64 arrays), the characteristic map's figures, the curvature of its
    /// cup and saddles, and the curvature of real quadratic data ring by ring. `reach`:
    /// "one-ring", "two-ring", or None for the 1-ring unless the rules read the 2-ring.
    #[pyo3(signature = (valence, reach=None))]
    fn analyze<'py>(
        &self,
        py: Python<'py>,
        valence: usize,
        reach: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let reach = match reach {
            None => None,
            Some("one-ring") => Some(Reach::OneRing),
            Some("two-ring") => Some(Reach::TwoRing),
            Some(r) => {
                return Err(argument(
                    "reach",
                    format!("unknown reach '{r}'; expected one-ring or two-ring"),
                ))
            }
        };
        let scheme = self.inner.clone();
        let report = py
            .detach(move || scheme_report(scheme.as_ref(), valence, reach))
            .map_err(to_py)?;
        let dict = py
            .import("json")?
            .call_method1("loads", (report.to_json().to_string(),))?;
        let values: Vec<Complex64> = report
            .analysis
            .spectrum
            .values
            .iter()
            .map(|z| Complex64::new(z.re, z.im))
            .collect();
        dict.set_item("eigenvalues", PyArray1::from_vec(py, values))?;
        let asarray = py.import("numpy")?.getattr("asarray")?;
        let mut stencils = vec![dict.get_item("limit_stencil")?];
        for t in dict.get_item("tangent_stencils")?.try_iter()? {
            stencils.push(t?);
        }
        for stencil in stencils {
            for key in ["edge", "face", "outer"] {
                if stencil.contains(key)? {
                    let list = stencil.get_item(key)?;
                    stencil.set_item(key, asarray.call1((list, "float64"))?)?;
                }
            }
        }
        Ok(dict)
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
