//! `import limitsurf`: the library from Python, numpy arrays in and out.
//!
//! Each Python class wraps one library type (`Mesh` a [`limitsurf::mesh::PolyMesh`],
//! `Scheme` a named scheme, `Evaluator` a [`limitsurf::eval::Evaluator`]); the work runs
//! with the interpreter released, so other Python threads go on meanwhile. Errors are
//! the library's, with the messages the command line prints: bad input raises
//! `limitsurf.LimitsurfError` (a `ValueError`), a file that cannot be read or written
//! `OSError`. Array arguments are checked for shape and dtype, and a message names the
//! argument.

mod arrays;
mod errors;
mod evaluator;
mod mesh;
mod plan;
mod render;
mod scheme;
mod tessellate;

use pyo3::prelude::*;

#[pymodule]
fn _limitsurf(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add(
        "LimitsurfError",
        m.py().get_type::<errors::LimitsurfError>(),
    )?;
    m.add_class::<mesh::PyMesh>()?;
    m.add_class::<scheme::PyScheme>()?;
    m.add_class::<evaluator::PyEvaluator>()?;
    m.add_class::<plan::PyPlan>()?;
    m.add_function(wrap_pyfunction!(mesh::read, m)?)?;
    m.add_function(wrap_pyfunction!(mesh::shape, m)?)?;
    m.add_function(wrap_pyfunction!(tessellate::tessellate, m)?)?;
    m.add_function(wrap_pyfunction!(tessellate::methods, m)?)?;
    m.add_function(wrap_pyfunction!(tessellate::compare, m)?)?;
    m.add_function(wrap_pyfunction!(render::render, m)?)?;
    m.add_function(wrap_pyfunction!(scheme::tune, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
