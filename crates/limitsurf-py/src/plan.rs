//! `limitsurf.RefinementPlan`: refinement topology and stencils built once, re-applied
//! to new positions (animation) or to any per-vertex data.

use crate::errors::{argument, to_py};
use crate::mesh::PyMesh;
use crate::scheme::{cage_rules, scheme_of};
use limitsurf::mesh::Topology;
use limitsurf::refine::RefinementPlan;
use numpy::ndarray::Array2;
use numpy::{PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// RefinementPlan(mesh, levels, scheme=None, boundary=None, crease_method=None,
/// triangles=None): the refinement of `mesh`'s topology `levels` times, built once;
/// `apply(values)` then refines any per-vertex data of the cage, positions or primvars
/// of any width, without rebuilding it.
#[pyclass(name = "RefinementPlan", module = "limitsurf", frozen)]
pub struct PyPlan {
    plan: RefinementPlan,
    base_vertices: usize,
}

#[pymethods]
impl PyPlan {
    #[new]
    #[pyo3(signature = (mesh, levels, scheme=None, boundary=None, crease_method=None, triangles=None))]
    fn new(
        py: Python<'_>,
        mesh: &PyMesh,
        levels: usize,
        scheme: Option<&Bound<'_, PyAny>>,
        boundary: Option<&str>,
        crease_method: Option<&str>,
        triangles: Option<&str>,
    ) -> PyResult<Self> {
        let scheme = scheme_of(scheme)?;
        let options = cage_rules(&mesh.inner, boundary, crease_method, triangles)?;
        let cage = &mesh.inner;
        let plan = py
            .detach(|| {
                let topology = Topology::new(cage)?;
                RefinementPlan::new(&topology, scheme.as_ref(), levels, &options)
            })
            .map_err(to_py)?;
        Ok(PyPlan {
            plan,
            base_vertices: cage.vertex_count(),
        })
    }

    /// apply(values): `values` (one row per cage vertex, any number of float64 columns:
    /// positions, colours, weights) refined to the plan's last level, one row per vertex
    /// of that level. Each column is refined on its own, with the same arithmetic as the
    /// positions (the first three columns of a position array give `Mesh.refine`'s
    /// vertices bit for bit).
    fn apply<'py>(
        &self,
        py: Python<'py>,
        values: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let array = values
            .cast::<PyArray2<f64>>()
            .map_err(|_| argument("values", "expected a 2-D float64 numpy array (N, k)"))?;
        let view = array.readonly();
        let (n, k) = (view.shape()[0], view.shape()[1]);
        if n != self.base_vertices || k == 0 {
            return Err(argument(
                "values",
                format!(
                    "expected shape ({}, k) with k ≥ 1, one row per cage vertex, got ({n}, {k})",
                    self.base_vertices
                ),
            ));
        }
        let data = view.as_array().to_owned();
        let plan = &self.plan;
        let out = py.detach(|| refine_columns(plan, &data)).map_err(to_py)?;
        Ok(PyArray2::from_owned_array(py, out))
    }

    /// mesh(positions): the refined mesh of the last level from cage positions (N, 3),
    /// its faces with holes left out, as `Mesh.refine` gives it.
    fn mesh(&self, py: Python<'_>, positions: &Bound<'_, PyAny>) -> PyResult<PyMesh> {
        let base = crate::arrays::points("positions", positions)?;
        let plan = &self.plan;
        let inner = py.detach(|| plan.refine(&base)).map_err(to_py)?;
        Ok(PyMesh { inner })
    }

    /// Vertices of the last level.
    #[getter]
    fn vertex_count(&self) -> usize {
        self.plan.topology(self.plan.levels()).vertex_count()
    }

    /// Refinement steps.
    #[getter]
    fn levels(&self) -> usize {
        self.plan.levels()
    }
}

/// Every column of `data` refined by `plan`, three at a time (the plan's stencils work on
/// xyz triples; a last, partial triple is padded with zeros, which stay zeros).
fn refine_columns(plan: &RefinementPlan, data: &Array2<f64>) -> limitsurf::Result<Array2<f64>> {
    let (n, k) = data.dim();
    let m = plan.topology(plan.levels()).vertex_count();
    let mut out = Array2::<f64>::zeros((m, k));
    for first in (0..k).step_by(3) {
        let width = (k - first).min(3);
        let mut base = vec![0.0; 3 * n];
        for v in 0..n {
            for c in 0..width {
                base[3 * v + c] = data[[v, first + c]];
            }
        }
        let refined = plan.refine_positions(&base)?;
        for v in 0..m {
            for c in 0..width {
                out[[v, first + c]] = refined[3 * v + c];
            }
        }
    }
    Ok(out)
}
