//! Reading and writing polygon meshes as Wavefront OBJ, PLY and OFF, and writing them
//! as glTF 2.0.
//!
//! # What is read
//!
//! * **OBJ** ([`read_obj`]): `v` positions and `f` faces of any size (indices in the
//!   `i`, `i/t`, `i//n` and `i/t/n` forms, 1-based or negative), plus `vn` normals when
//!   every face corner names one and each vertex ends up with a single normal, and `vt`
//!   texture coordinates per face corner (`f v/vt`; all corners or none).
//! * **PLY** ([`read_ply`]): `ascii`, `binary_little_endian` and `binary_big_endian`
//!   1.0; the `vertex` element's `x y z` (and `nx ny nz` when all three exist) of any
//!   scalar type, and the `face` element's `vertex_indices` (or `vertex_index`) list.
//! * **OFF** ([`read_off`]): `OFF`, `COFF`, `NOFF` and `CNOFF`; positions, faces, and
//!   the per-vertex normals of `NOFF`/`CNOFF`.
//! * **Points** ([`parse_points`]): `face u v` per line, the input of `limitsurf eval`.
//!
//! # What is ignored
//!
//! Groups, objects, smoothing groups, materials, lines and points in OBJ; every other
//! PLY element and property (texture coordinates are read: `io/ply`); colours in OFF;
//! comments everywhere. Nothing here checks the mesh itself (repeated vertices,
//! manifoldness, non-finite coordinates): that is [`crate::mesh::Topology::new`]'s job.
//! The readers only guarantee well-formed syntax and in-range face indices.
//!
//! # What is written
//!
//! Positions in Rust's shortest round-trip notation (so reading back is bit-exact), the
//! faces, and the per-vertex normals when [`PolyMesh::normals`] holds one per vertex
//! (a normals array of the wrong length is not written), and the texture coordinates
//! ([`PolyMesh::uvs`]: OBJ `vt` with `f v/vt`, PLY `texcoord` face lists; OFF, which
//! has no place for them, refuses such a mesh). [`write_mesh`] writes PLY as
//! `binary_little_endian` with `double` coordinates; [`write_ply`] offers all three
//! encodings, and [`write_ply_with`] adds extra per-vertex properties (a tessellation's
//! provenance `face u v`: `TriMesh::write`).
//!
//! **glTF 2.0** ([`encode_gltf`], and [`write_mesh`] for a `.glb` or `.gltf` path):
//! positions, normals and texture coordinates rounded to f32, polygons as triangle
//! fans, and for a tessellation ([`write_gltf_trimesh`]) its provenance as the custom
//! attributes `_FACE` and `_UV`; `.glb` is the binary container, `.gltf` JSON with the
//! buffer embedded, each one self-contained file. The [`gltf`] module's docs say exactly
//! what is rounded, how texture coordinates are flipped and split, and what is refused.
//! Reading glTF is [`Error::Unsupported`].
//!
//! # Robustness
//!
//! The readers never panic and never allocate more than a small multiple of the input
//! size, whatever the input claims: counts in a header are checked against the data that
//! follows before anything is reserved. Errors are [`Error::InvalidInput`] naming the
//! line, or the element and its index, or the byte offset at fault.

pub mod base64;
pub mod gltf;
mod obj;
mod obj_tags;
mod off;
mod ply;
mod points;

pub use gltf::{encode_gltf, encode_gltf_trimesh, write_gltf_trimesh, GltfForm};
pub use obj::{read_obj, write_obj};
pub use off::{read_off, write_off};
pub use ply::{read_ply, write_ply, write_ply_with, PlyEncoding, PropertyValues, VertexProperty};
pub use points::{parse_points, Points};

use crate::mesh::PolyMesh;
use crate::{Error, Result};
use std::fmt;
use std::io::Write;
use std::path::Path;

/// A mesh file format, chosen from a file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MeshFormat {
    /// Wavefront OBJ (`.obj`).
    Obj,
    /// Stanford PLY (`.ply`).
    Ply,
    /// Geomview OFF (`.off`).
    Off,
    /// glTF 2.0 as JSON with the buffer embedded (`.gltf`); written, not read.
    Gltf,
    /// glTF 2.0's binary container (`.glb`); written, not read.
    Glb,
}

impl MeshFormat {
    /// The format named by `path`'s extension (case-insensitive).
    ///
    /// An unknown or missing extension is [`Error::Unsupported`], naming the supported
    /// extensions.
    pub fn from_path(path: &Path) -> Result<MeshFormat> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("obj") => Ok(MeshFormat::Obj),
            Some("ply") => Ok(MeshFormat::Ply),
            Some("off") => Ok(MeshFormat::Off),
            Some("gltf") => Ok(MeshFormat::Gltf),
            Some("glb") => Ok(MeshFormat::Glb),
            _ => Err(Error::Unsupported(format!(
                "cannot tell the mesh format of '{}': supported extensions are .obj, .ply \
                 and .off, and for writing also .gltf and .glb",
                path.display()
            ))),
        }
    }

    /// The glTF form this format writes, or `None` for OBJ, PLY and OFF.
    pub fn gltf_form(self) -> Option<GltfForm> {
        match self {
            MeshFormat::Gltf => Some(GltfForm::Embedded),
            MeshFormat::Glb => Some(GltfForm::Binary),
            MeshFormat::Obj | MeshFormat::Ply | MeshFormat::Off => None,
        }
    }
}

/// Read a mesh file, choosing the format by extension.
///
/// Operating-system failures are [`Error::Io`]; syntax errors are
/// [`Error::InvalidInput`] with the path prefixed to the location (`cube.obj:line 12`).
pub fn read_mesh(path: &Path) -> Result<PolyMesh> {
    let format = MeshFormat::from_path(path)?;
    if format.gltf_form().is_some() {
        return Err(gltf_not_read(&path.display().to_string()));
    }
    let bytes = std::fs::read(path).map_err(|source| Error::Io {
        path: path.display().to_string(),
        source,
    })?;
    read_mesh_bytes(&bytes, format).map_err(|e| e.in_file(&path.display().to_string()))
}

/// Parse a mesh held in memory.
///
/// OBJ and OFF are text: bytes that are not UTF-8 are replaced (they can only matter
/// inside comments, since they are never part of a valid number). A UTF-8 byte-order
/// mark at the start, which some editors write, is skipped in every format.
pub fn read_mesh_bytes(bytes: &[u8], format: MeshFormat) -> Result<PolyMesh> {
    const BOM: &[u8] = b"\xEF\xBB\xBF";
    let bytes = bytes.strip_prefix(BOM).unwrap_or(bytes);
    match format {
        MeshFormat::Obj => read_obj(&String::from_utf8_lossy(bytes)),
        MeshFormat::Ply => read_ply(bytes),
        MeshFormat::Off => read_off(&String::from_utf8_lossy(bytes)),
        MeshFormat::Gltf | MeshFormat::Glb => Err(gltf_not_read("the mesh")),
    }
}

fn gltf_not_read(what: &str) -> Error {
    Error::Unsupported(format!(
        "{what}: glTF is written, not read; read the cage from .obj, .ply or .off"
    ))
}

/// Write a mesh file, choosing the format by extension (PLY is written as
/// `binary_little_endian`; `.glb` and `.gltf` through [`encode_gltf`], whose refusals
/// come back as they are, before anything is written). Other failures are
/// [`Error::Io`] naming the path. Atomic: see [`write_atomically`].
pub fn write_mesh(path: &Path, mesh: &PolyMesh) -> Result<()> {
    let format = MeshFormat::from_path(path)?;
    if let Some(form) = format.gltf_form() {
        // Encoded first, so that a refused mesh is an error naming what is wrong.
        let bytes = encode_gltf(mesh, form)?;
        return write_atomically(path, |w| w.write_all(&bytes));
    }
    write_atomically(path, |w| write_mesh_to(w, mesh, format))
}

/// Write `path` through `write`, atomically: into a temporary file beside it, renamed
/// over `path` only once everything is written and flushed, so that a failure (a full
/// disk, a bad value found midway) leaves whatever `path` held before. (Atomic against
/// failures of the program; there is no `fsync`, so not a guarantee against power
/// loss.) A `path` that exists and is not a regular file (a device, a pipe) is written
/// in place. Failures are [`Error::Io`] naming `path`.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut std::io::BufWriter<std::fs::File>) -> std::io::Result<()>,
) -> Result<()> {
    let io_error = |source| Error::Io {
        path: path.display().to_string(),
        source,
    };
    let write_to = |target: &Path| {
        std::fs::File::create(target).and_then(|file| {
            let mut w = std::io::BufWriter::new(file);
            write(&mut w)?;
            w.flush()
        })
    };
    if is_special(path) {
        // A device or a pipe (`/dev/stdout`): written in place, never renamed over.
        return write_to(path).map_err(io_error);
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temp = path.with_file_name(format!(".{name}.partial-{}", std::process::id()));
    let result = write_to(&temp);
    match result.and_then(|()| std::fs::rename(&temp, path)) {
        Ok(()) => Ok(()),
        Err(e) => {
            let _ = std::fs::remove_file(&temp);
            Err(io_error(e))
        }
    }
}

/// True when `path` exists and is not a regular file.
pub fn is_special(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.file_type().is_file())
}

/// Write a mesh to any writer in the given format (PLY as `binary_little_endian`).
///
/// Returns the writer's own error, since there is no path to name.
pub fn write_mesh_to(
    w: &mut impl Write,
    mesh: &PolyMesh,
    format: MeshFormat,
) -> std::io::Result<()> {
    let carries_tags = mesh.tags != crate::mesh::SubdivisionTags::default();
    if carries_tags && format == MeshFormat::Off {
        // Dropping creases or holes would change the surface the file describes.
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "OFF cannot carry creases, corners, holes or rule tags; write .obj or .ply",
        ));
    }
    if mesh.uvs.is_some() && format == MeshFormat::Off {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "OFF cannot carry texture coordinates; write .obj, .ply, .glb or .gltf \
             (or drop the cage's vt lines)",
        ));
    }
    match format {
        MeshFormat::Obj => write_obj(mesh, w),
        MeshFormat::Ply => write_ply(mesh, w, PlyEncoding::BinaryLittleEndian),
        MeshFormat::Off => write_off(mesh, w),
        MeshFormat::Gltf | MeshFormat::Glb => {
            let form = format.gltf_form().unwrap_or(GltfForm::Binary);
            let bytes = encode_gltf(mesh, form).map_err(|e| {
                std::io::Error::new(std::io::ErrorKind::InvalidInput, e.to_string())
            })?;
            w.write_all(&bytes)
        }
    }
}

/// The mesh's normals if there is exactly one per vertex; writers ignore any other
/// normals array rather than emit a file that contradicts itself.
pub(crate) fn usable_normals(mesh: &PolyMesh) -> Option<&[f64]> {
    mesh.normals
        .as_deref()
        .filter(|n| n.len() == mesh.vertex_count() * 3)
}

/// A number in the shortest text that reads back to the same `f64`, with integral
/// values printed without a trailing `.0` (`1` rather than `1.0`).
pub(crate) struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        // `Display` never uses an exponent, so keep it to integers short enough to print
        // exactly; everything else (fractions, huge values, NaN, inf) uses `Debug`, which
        // is the shortest round-trip form with an exponent where that is shorter.
        if x.fract() == 0.0 && x.abs() < 1e16 {
            write!(f, "{x}")
        } else {
            write!(f, "{x:?}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_from_extension() {
        assert_eq!(
            MeshFormat::from_path(Path::new("a/b.OBJ")).ok(),
            Some(MeshFormat::Obj)
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("x.Ply")).ok(),
            Some(MeshFormat::Ply)
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("x.off")).ok(),
            Some(MeshFormat::Off)
        );
        for bad in ["x.stl", "noext", "dir.obj/"] {
            let msg = MeshFormat::from_path(Path::new(bad))
                .err()
                .map(|e| e.to_string());
            if bad == "dir.obj/" {
                // `Path` drops a trailing slash, so this one is still an OBJ path.
                continue;
            }
            let msg = msg.unwrap_or_default();
            assert!(msg.contains(".obj, .ply and .off"), "{msg}");
        }
        for (name, format) in [("a.GLB", MeshFormat::Glb), ("a.gltf", MeshFormat::Gltf)] {
            assert_eq!(MeshFormat::from_path(Path::new(name)).ok(), Some(format));
            let read = read_mesh_bytes(b"glTF", format)
                .err()
                .map(|e| e.to_string());
            assert!(read
                .unwrap_or_default()
                .contains("glTF is written, not read"));
        }
    }

    #[test]
    fn numbers_round_trip() {
        for x in [
            0.1,
            1e-300,
            -2.5e17,
            1.0 / 3.0,
            1.0,
            -0.0,
            1e15,
            1e16,
            5e-324,
            f64::MAX,
        ] {
            let s = Num(x).to_string();
            let back: f64 = s.parse().unwrap_or(f64::NAN);
            assert_eq!(back.to_bits(), x.to_bits(), "{s}");
        }
        assert_eq!(Num(1.0).to_string(), "1");
        assert_eq!(
            Num(f64::INFINITY).to_string().parse::<f64>().ok(),
            Some(f64::INFINITY)
        );
        assert!(Num(f64::NAN)
            .to_string()
            .parse::<f64>()
            .is_ok_and(f64::is_nan));
    }
}
