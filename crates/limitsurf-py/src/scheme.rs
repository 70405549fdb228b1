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

/// The rules a call refines `cage` with: `boundary=`, `crease_method=` and
/// `triangles=` where given, else the cage's file tags, else the defaults.
pub fn cage_rules(
    cage: &limitsurf::mesh::PolyMesh,
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
) -> PyResult<limitsurf::refine::RefineOptions> {
    Ok(limitsurf::refine::RefineOptions::default()
        .with_file_rules(&cage.tags.rules)
        .with_file_rules(&rules_of(boundary, crease_method, triangles)?))
}

/// `rules` with the face-varying rule `fvar=` (texture coordinates), when given.
pub fn with_fvar(
    rules: limitsurf::refine::RefineOptions,
    fvar: Option<&str>,
) -> PyResult<limitsurf::refine::RefineOptions> {
    let given = limitsurf::catalog::rules(None, None, None, fvar).map_err(to_py)?;
    Ok(rules.with_file_rules(&given))
}

/// The rules of `boundary=`, `crease_method=` and `triangles=` (each None when not
/// given).
pub fn rules_of(
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
) -> PyResult<FileRules> {
    limitsurf::catalog::rules(boundary, crease_method, triangles, None).map_err(to_py)
}

/// tune(valences, family="bounded", two_ring=False, lambda_=None, evaluations=None):
/// `limitsurf scheme tune --json` as a dict. `valences`: a list of ints or the CLI's
/// "3-16" / "3,5,8" (valence 4 skipped). `family`: "bounded" (the 1-ring family's λ)
/// or "bounded-2ring" (20–40 s per valence); `two_ring` with `lambda_`: the 2-ring rules
/// tuned at that fixed λ, `evaluations` objective evaluations per valence.
#[pyfunction]
#[pyo3(signature = (valences, family="bounded", two_ring=false, lambda_=None, evaluations=None))]
pub fn tune<'py>(
    py: Python<'py>,
    valences: &Bound<'py, PyAny>,
    family: &str,
    two_ring: bool,
    lambda_: Option<f64>,
    evaluations: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let text = match valences.extract::<String>() {
        Ok(t) => t,
        Err(_) => {
            let list: Vec<i64> = valences.extract().map_err(|_| {
                argument(
                    "valences",
                    "expected a list of valences or a range like \"3-16\"",
                )
            })?;
            let parts: Vec<String> = list.iter().map(i64::to_string).collect();
            parts.join(",")
        }
    };
    let valences = limitsurf::metrics::parse_valences(&text).map_err(to_py)?;
    let report = match (two_ring, lambda_, family) {
        (true, None, _) => return Err(argument("lambda_", "two_ring needs lambda_")),
        (true, Some(lambda), _) => {
            let budget = evaluations.unwrap_or(limitsurf::analysis::MAX_EVALUATIONS);
            py.detach(|| {
                let rows = valences
                    .iter()
                    .map(|&n| limitsurf::analysis::tune_ring_reporting(n, lambda, budget, &|| ()))
                    .collect::<limitsurf::Result<Vec<_>>>()?;
                Ok(limitsurf::metrics::ring_rules_json(&rows))
            })
        }
        (false, _, "bounded") => py.detach(|| {
            let rows = valences
                .iter()
                .map(|&n| limitsurf::analysis::tune(n))
                .collect::<limitsurf::Result<Vec<_>>>()?;
            Ok(limitsurf::metrics::bounded_json(&rows))
        }),
        (false, _, "bounded-2ring") => py.detach(|| {
            let rows = valences
                .iter()
                .map(|&n| limitsurf::design::tune_two_ring(n))
                .collect::<limitsurf::Result<Vec<_>>>()?;
            Ok(limitsurf::metrics::two_ring_family_json(&rows))
        }),
        (false, _, other) => {
            return Err(argument(
                "family",
                format!("unknown family '{other}'; expected bounded or bounded-2ring"),
            ))
        }
    }
    .map_err(to_py)?;
    py.import("json")?
        .call_method1("loads", (report.to_string(),))
}
