//! numpy arrays in and out, with their shapes checked.

use crate::errors::argument;
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// An (N, 3) float64 array as xyz triples, or an error naming `name`.
pub fn points(name: &str, array: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    columns(name, array, 3)
}

/// An (N, 2) float64 array as pairs (texture coordinates), or an error naming `name`.
pub fn pairs(name: &str, array: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    columns(name, array, 2)
}

/// An (N, `width`) float64 array, row after row, or an error naming `name`.
fn columns(name: &str, array: &Bound<'_, PyAny>, width: usize) -> PyResult<Vec<f64>> {
    let array = array.cast::<PyArray2<f64>>().map_err(|_| {
        argument(
            name,
            format!("expected a 2-D float64 numpy array of shape (N, {width})"),
        )
    })?;
    let view = array.readonly();
    let shape = view.shape();
    if shape[1] != width {
        return Err(argument(
            name,
            format!(
                "expected shape (N, {width}), got ({}, {})",
                shape[0], shape[1]
            ),
        ));
    }
    Ok(view.as_array().iter().copied().collect())
}

/// A 1-D array of `dtype` values, or an error naming `name`.
pub fn vector<T: numpy::Element + Copy>(
    name: &str,
    array: &Bound<'_, PyAny>,
    dtype: &str,
) -> PyResult<Vec<T>> {
    let array = array
        .cast::<PyArray1<T>>()
        .map_err(|_| argument(name, format!("expected a 1-D {dtype} numpy array")))?;
    Ok(array.readonly().as_array().iter().copied().collect())
}

/// A flat xyz list as an (N, 3) float64 array.
pub fn to_points<'py>(py: Python<'py>, flat: Vec<f64>) -> Bound<'py, PyArray2<f64>> {
    let n = flat.len() / 3;
    let array = Array2::from_shape_vec((n, 3), flat).expect("xyz triples");
    PyArray2::from_owned_array(py, array)
}

/// Rows of equal width as an (N, W) array.
pub fn to_rows<'py, T: numpy::Element + Copy, const W: usize>(
    py: Python<'py>,
    rows: &[[T; W]],
) -> Bound<'py, PyArray2<T>> {
    let flat: Vec<T> = rows.iter().flatten().copied().collect();
    let array = Array2::from_shape_vec((rows.len(), W), flat).expect("rows of width W");
    PyArray2::from_owned_array(py, array)
}
