//! `limitsurf.render`: `limitsurf render`'s pictures as numpy images.

use crate::errors::{argument, to_py};
use crate::mesh::PyMesh;
use crate::scheme::{cage_rules, scheme_of};
use limitsurf::tessellate::TessellateOptions;
use limitsurf_render::pictures::{picture, Colouring, Picture};
use limitsurf_render::Shading;
use numpy::ndarray::Array3;
use numpy::PyArray3;
use pyo3::prelude::*;
use std::path::PathBuf;

/// render(mesh, method=None, levels=3, scheme=None, view="three-quarter", focus=None,
/// shading=None, edges=False, color=None, width=800, height=600, supersample=3,
/// ring_density=1, boundary=None, crease_method=None, triangles=None, output=None):
/// the picture `limitsurf render` draws, as an (height, width, 3) uint8 RGB array.
/// Without `method`, the control mesh; with it, that polygonization, optionally
/// coloured by `color` ("deviation": each triangle's normal deviation from the exact
/// limit normal; "curvature": the exact Gaussian curvature). `view`: "three-quarter",
/// "top", "side" or "close-up" (on vertex `focus`, default the first EV). `shading`:
/// "flat" or "smooth" (default smooth for a polygonization). With `output`, also
/// writes the PNG there, atomically.
#[pyfunction]
#[pyo3(signature = (mesh, method=None, levels=3, scheme=None, view="three-quarter", focus=None, shading=None, edges=false, color=None, width=800, height=600, supersample=3, ring_density=1, boundary=None, crease_method=None, triangles=None, output=None))]
#[allow(clippy::too_many_arguments)]
pub fn render<'py>(
    py: Python<'py>,
    mesh: &PyMesh,
    method: Option<&str>,
    levels: u32,
    scheme: Option<&Bound<'py, PyAny>>,
    view: &str,
    focus: Option<usize>,
    shading: Option<&str>,
    edges: bool,
    color: Option<&str>,
    width: u32,
    height: u32,
    supersample: u32,
    ring_density: u32,
    boundary: Option<&str>,
    crease_method: Option<&str>,
    triangles: Option<&str>,
    output: Option<PathBuf>,
) -> PyResult<Bound<'py, PyArray3<u8>>> {
    let method = method.map(crate::tessellate::method_of).transpose()?;
    let shading = match shading {
        None => None,
        Some("flat") => Some(Shading::Flat),
        Some("smooth") => Some(Shading::Smooth),
        Some(s) => {
            return Err(argument(
                "shading",
                format!("unknown shading '{s}'; flat or smooth"),
            ))
        }
    };
    let colouring = color.map(Colouring::parse).transpose().map_err(to_py)?;
    let scheme = scheme_of(scheme)?;
    let rules = cage_rules(&mesh.inner, boundary, crease_method, triangles)?;
    let request = Picture {
        method,
        tessellation: TessellateOptions::default()
            .with_levels(levels)
            .with_rules(&rules)
            .with_ring_density(ring_density),
        view: view.to_string(),
        focus,
        shading,
        edges,
        colouring,
        width,
        height,
        supersample,
    };
    let cage = &mesh.inner;
    let image = py
        .detach(|| -> limitsurf::Result<limitsurf_render::Image> {
            let (image, _) = picture(cage, scheme.as_ref(), &request)?;
            if let Some(path) = &output {
                let png = image
                    .to_png()
                    .map_err(|e| limitsurf::Error::invalid("output", e.to_string()))?;
                limitsurf::io::write_atomically(path, |w| std::io::Write::write_all(w, &png))?;
            }
            Ok(image)
        })
        .map_err(to_py)?;
    let (h, w) = (image.height as usize, image.width as usize);
    let array = Array3::from_shape_vec((h, w, 3), image.rgb).expect("RGB rows");
    Ok(PyArray3::from_owned_array(py, array))
}
