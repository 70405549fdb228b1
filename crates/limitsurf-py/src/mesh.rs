//! `limitsurf.Mesh`, `limitsurf.read` and `limitsurf.shape`.

use crate::arrays::{points, to_points, to_rows, vector};
use crate::errors::{argument, to_py};
use crate::scheme::{cage_rules, scheme_of, with_fvar};
use limitsurf::mesh::{MeshInfo, PolyMesh, Topology};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// A polygon mesh: vertex positions and faces of any size (the control cage, or a
/// refined mesh).
#[pyclass(name = "Mesh", module = "limitsurf")]
#[derive(Clone)]
pub struct PyMesh {
    pub inner: PolyMesh,
}

#[pymethods]
impl PyMesh {
    /// Mesh(vertices, faces, face_sizes=None, uvs=None, uv_indices=None): vertices an
    /// (N, 3) float64 array; faces a list of index lists, an (M, k) integer array (every
    /// face of k corners), or a flat integer array with `face_sizes` giving each face's
    /// corner count. Indices are 0-based and checked against N. Texture coordinates:
    /// `uvs` a (K, 2) float64 array of values and `uv_indices` the value of each face
    /// corner (a flat int64 array in the order of `face_indices`); without
    /// `uv_indices`, one value per vertex (K = N).
    #[new]
    #[pyo3(signature = (vertices, faces, face_sizes=None, uvs=None, uv_indices=None))]
    fn new(
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
        face_sizes: Option<&Bound<'_, PyAny>>,
        uvs: Option<&Bound<'_, PyAny>>,
        uv_indices: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let positions = points("vertices", vertices)?;
        let (sizes, indices) = faces_of(faces, face_sizes)?;
        let n = positions.len() / 3;
        if let Some((i, &v)) = indices
            .iter()
            .enumerate()
            .find(|(_, &v)| v < 0 || v as usize >= n)
        {
            return Err(argument(
                "faces",
                format!(
                    "index {v} at position {i} is not a vertex (0 to {})",
                    n as i64 - 1
                ),
            ));
        }
        let mut mesh = PolyMesh {
            positions,
            face_sizes: sizes,
            face_vertices: indices.iter().map(|&v| v as u32).collect(),
            ..PolyMesh::default()
        };
        mesh.uvs = texture_of(uvs, uv_indices, &mesh)?;
        Ok(PyMesh { inner: mesh })
    }

    /// Texture coordinate values, a (K, 2) float64 array, or None.
    #[getter]
    fn uvs<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        let t = self.inner.uvs.as_ref()?;
        let rows: Vec<[f64; 2]> = t.values.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
        Some(to_rows(py, &rows))
    }

    /// The texture coordinate value of each face corner, a flat int64 array in the
    /// order of `face_indices`, or None.
    #[getter]
    fn uv_indices<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<i64>>> {
        let t = self.inner.uvs.as_ref()?;
        Some(PyArray1::from_vec(
            py,
            t.indices.iter().map(|&i| i64::from(i)).collect(),
        ))
    }

    /// Vertex positions, an (N, 3) float64 array (a copy).
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_points(py, self.inner.positions.clone())
    }

    /// Corner count of each face, a 1-D int64 array.
    #[getter]
    fn face_sizes<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        let v: Vec<i64> = self.inner.face_sizes.iter().map(|&s| s as i64).collect();
        PyArray1::from_vec(py, v)
    }

    /// Every face's vertex indices in order, one flat int64 array (split it with
    /// `face_sizes`).
    #[getter]
    fn face_indices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        let v: Vec<i64> = self.inner.face_vertices.iter().map(|&s| s as i64).collect();
        PyArray1::from_vec(py, v)
    }

    /// The faces as a list of index lists.
    #[getter]
    fn faces<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.inner.faces().map(|f| f.to_vec()))
    }

    /// Unit vertex normals where the mesh has them (a limit refinement, or a file with
    /// normals), else None.
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        self.inner.normals.clone().map(|n| to_points(py, n))
    }

    #[getter]
    fn vertex_count(&self) -> usize {
        self.inner.vertex_count()
    }

    #[getter]
    fn face_count(&self) -> usize {
        self.inner.face_count()
    }

    /// The counts `limitsurf info --json` prints, as a dict.
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mesh = self.inner.clone();
        let json = py
            .detach(move || -> limitsurf::Result<String> {
                let topology = Topology::new(&mesh)?;
                Ok(serde_json::to_string(&MeshInfo::of(&topology)).expect("plain data"))
            })
            .map_err(to_py)?;
        py.import("json")?.call_method1("loads", (json,))
    }

    /// Write the mesh (.obj, .ply, .off, .gltf or .glb by the extension), atomically: a
    /// failure leaves an existing file as it was.
    fn write(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let mesh = self.inner.clone();
        py.detach(move || limitsurf::io::write_mesh(&path, &mesh))
            .map_err(to_py)
    }

    /// refine(levels, scheme=None, boundary=None, crease_method=None,
    /// triangles=None, limit=False, fvar=None): the mesh refined `levels` times. With
    /// `limit`, the vertices are pushed to the limit surface and carry its normals.
    /// Texture coordinates are refined with it under the face-varying rule `fvar`
    /// (`none`, `corners-only`, `corners-plus1`, `corners-plus2`, `boundaries` (the
    /// default, OpenSubdiv's) or `all`). Rules not given are the file's (its `t` tags),
    /// else the defaults.
    #[pyo3(signature = (levels, scheme=None, boundary=None, crease_method=None, triangles=None, limit=false, fvar=None))]
    #[allow(clippy::too_many_arguments)]
    fn refine(
        &self,
        py: Python<'_>,
        levels: usize,
        scheme: Option<&Bound<'_, PyAny>>,
        boundary: Option<&str>,
        crease_method: Option<&str>,
        triangles: Option<&str>,
        limit: bool,
        fvar: Option<&str>,
    ) -> PyResult<PyMesh> {
        let scheme = scheme_of(scheme)?;
        let options = with_fvar(
            cage_rules(&self.inner, boundary, crease_method, triangles)?,
            fvar,
        )?;
        let mesh = self.inner.clone();
        let out = py
            .detach(move || {
                limitsurf::limit::refine_cage(&mesh, scheme.as_ref(), levels, &options, limit)
            })
            .map_err(to_py)?;
        Ok(PyMesh { inner: out })
    }

    fn __repr__(&self) -> String {
        format!(
            "limitsurf.Mesh({} vertices, {} faces)",
            self.inner.vertex_count(),
            self.inner.face_count()
        )
    }
}

/// The texture coordinates of `Mesh(..., uvs, uv_indices)`, checked against the faces.
fn texture_of(
    uvs: Option<&Bound<'_, PyAny>>,
    uv_indices: Option<&Bound<'_, PyAny>>,
    mesh: &PolyMesh,
) -> PyResult<Option<limitsurf::mesh::FaceVarying>> {
    let Some(uvs) = uvs else {
        if uv_indices.is_some() {
            return Err(argument("uv_indices", "given without uvs"));
        }
        return Ok(None);
    };
    let values = crate::arrays::pairs("uvs", uvs)?;
    let count = values.len() / 2;
    let indices: Vec<i64> = match uv_indices {
        Some(i) => vector("uv_indices", i, "int64")?,
        None if count == mesh.vertex_count() => {
            mesh.face_vertices.iter().map(|&v| i64::from(v)).collect()
        }
        None => {
            return Err(argument(
                "uvs",
                format!(
                    "{count} values for {} vertices: give one per vertex, or uv_indices",
                    mesh.vertex_count()
                ),
            ))
        }
    };
    if indices.len() != mesh.face_vertices.len() {
        return Err(argument(
            "uv_indices",
            format!(
                "{} indices for {} face corners (one per corner, in the order of face_indices)",
                indices.len(),
                mesh.face_vertices.len()
            ),
        ));
    }
    if let Some((i, &v)) = indices
        .iter()
        .enumerate()
        .find(|(_, &v)| v < 0 || v as usize >= count)
    {
        return Err(argument(
            "uv_indices",
            format!(
                "index {v} at position {i} is not a value (0 to {})",
                count as i64 - 1
            ),
        ));
    }
    Ok(Some(limitsurf::mesh::FaceVarying {
        values,
        indices: indices.iter().map(|&v| v as u32).collect(),
    }))
}

/// (sizes, flat indices) of the `faces` argument in any of its three forms.
fn faces_of(
    faces: &Bound<'_, PyAny>,
    face_sizes: Option<&Bound<'_, PyAny>>,
) -> PyResult<(Vec<u32>, Vec<i64>)> {
    if let Some(sizes) = face_sizes {
        let sizes: Vec<i64> = vector("face_sizes", sizes, "int64")?;
        let indices: Vec<i64> = vector("faces", faces, "int64 (flat, with face_sizes)")?;
        if let Some(&s) = sizes.iter().find(|&&s| s < 3) {
            return Err(argument(
                "face_sizes",
                format!("a face of {s} corners (at least 3)"),
            ));
        }
        let total: i64 = sizes.iter().sum();
        if total != indices.len() as i64 {
            return Err(argument(
                "face_sizes",
                format!(
                    "sizes add up to {total}, but faces has {} indices",
                    indices.len()
                ),
            ));
        }
        return Ok((sizes.iter().map(|&s| s as u32).collect(), indices));
    }
    if let Ok(array) = faces.cast::<numpy::PyArray2<i64>>() {
        use numpy::{PyArrayMethods, PyUntypedArrayMethods};
        let view = array.readonly();
        let k = view.shape()[1];
        if k < 3 {
            return Err(argument(
                "faces",
                format!("faces of {k} corners (at least 3)"),
            ));
        }
        let sizes = vec![k as u32; view.shape()[0]];
        return Ok((sizes, view.as_array().iter().copied().collect()));
    }
    let lists: Vec<Vec<i64>> = faces.extract().map_err(|_| {
        argument(
            "faces",
            "expected a list of index lists, an (M, k) int64 array, or a flat int64 array \
             with face_sizes",
        )
    })?;
    if let Some((f, l)) = lists.iter().enumerate().find(|(_, l)| l.len() < 3) {
        return Err(argument(
            "faces",
            format!("face {f} has {} corners (at least 3)", l.len()),
        ));
    }
    let sizes = lists.iter().map(|l| l.len() as u32).collect();
    Ok((sizes, lists.into_iter().flatten().collect()))
}

/// read(path): a mesh from an .obj, .ply or .off file (with its subdivision tags).
#[pyfunction]
pub fn read(py: Python<'_>, path: PathBuf) -> PyResult<PyMesh> {
    let inner = py
        .detach(move || {
            let name = path.display().to_string();
            limitsurf::io::read_mesh(&path).map_err(|e| e.in_file(&name))
        })
        .map_err(to_py)?;
    Ok(PyMesh { inner })
}

/// shape(name): one of the built-in shapes (`limitsurf shape --list`, or `pole-NxM`,
/// `fan-NxM`, `creased-torus-NxM`). With no name, a dict of every fixed shape's
/// vertex and face counts.
#[pyfunction]
#[pyo3(signature = (name=None))]
pub fn shape<'py>(py: Python<'py>, name: Option<&str>) -> PyResult<Bound<'py, PyAny>> {
    match name {
        Some(name) => {
            let inner = limitsurf::shapes::shape(name).map_err(to_py)?;
            Ok(Bound::new(py, PyMesh { inner })?.into_any())
        }
        None => {
            let d = PyDict::new(py);
            for (n, m) in limitsurf::shapes::named_shapes() {
                d.set_item(n, (m.vertex_count(), m.face_count()))?;
            }
            Ok(d.into_any())
        }
    }
}
