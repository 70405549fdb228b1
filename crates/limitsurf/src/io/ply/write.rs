//! Writing PLY: coordinates, normals, extra vertex properties, faces, and the tags.

use super::{PlyEncoding, PropertyValues, VertexProperty};
use crate::io::{usable_normals, Num};
use crate::mesh::PolyMesh;
use std::io::{BufWriter, Write};

/// Write `mesh` as PLY in the given encoding.
pub fn write_ply(
    mesh: &PolyMesh,
    w: &mut impl Write,
    encoding: PlyEncoding,
) -> std::io::Result<()> {
    write_ply_with(mesh, &[], w, encoding)
}

/// Write `mesh` as PLY with extra per-vertex properties.
pub fn write_ply_with(
    mesh: &PolyMesh,
    extra: &[VertexProperty],
    w: &mut impl Write,
    encoding: PlyEncoding,
) -> std::io::Result<()> {
    let mut w = BufWriter::new(w);
    let normals = usable_normals(mesh);
    let tags = &mesh.tags;
    // Corners as a per-vertex `sharpness`, holes as a per-face `hole`, creases as
    // their own element (module docs of `io/ply`).
    let sharpness: Option<Vec<f64>> = (!tags.corners.is_empty()).then(|| {
        let mut s = vec![0.0; mesh.vertex_count()];
        for c in &tags.corners {
            if let Some(x) = s.get_mut(c.vertex as usize) {
                *x = f64::from(c.sharpness);
            }
        }
        s
    });
    let holes: Option<Vec<bool>> = (!tags.holes.is_empty()).then(|| {
        let mut h = vec![false; mesh.face_count()];
        for &f in &tags.holes {
            if let Some(x) = h.get_mut(f as usize) {
                *x = true;
            }
        }
        h
    });
    let corner_property = sharpness.as_deref().map(|s| VertexProperty {
        name: "sharpness",
        values: PropertyValues::Double(s),
    });
    let extra: Vec<&VertexProperty> = extra
        .iter()
        .chain(corner_property.as_ref())
        .filter(|p| p.values.len() == mesh.vertex_count())
        .collect();
    // `uchar` counts are what most tools expect; only faces over 255 corners need `uint`.
    let uchar = mesh.faces().all(|f| f.len() <= 255);
    let uvs = mesh.usable_uvs();
    let layout = Layout {
        normals: normals.is_some(),
        uchar,
        holes: holes.is_some(),
        texcoord: uvs.is_some(),
    };
    write_header(&mut w, mesh, &layout, &extra, encoding)?;
    let ascii = encoding == PlyEncoding::Ascii;
    let big = encoding == PlyEncoding::BinaryBigEndian;
    let f64_bytes: fn(f64) -> [u8; 8] = if big {
        f64::to_be_bytes
    } else {
        f64::to_le_bytes
    };
    let u32_bytes: fn(u32) -> [u8; 4] = if big {
        u32::to_be_bytes
    } else {
        u32::to_le_bytes
    };
    for (v, p) in mesh.positions.chunks_exact(3).enumerate() {
        let n = normals.and_then(|n| n.get(3 * v..3 * v + 3)).unwrap_or(&[]);
        for (k, &x) in p.iter().chain(n).enumerate() {
            match ascii {
                true => write!(w, "{}{}", if k == 0 { "" } else { " " }, Num(x))?,
                false => w.write_all(&f64_bytes(x))?,
            }
        }
        for p in &extra {
            match (p.values, ascii) {
                (PropertyValues::Uint(x), true) => write!(w, " {}", x[v])?,
                (PropertyValues::Uint(x), false) => w.write_all(&u32_bytes(x[v]))?,
                (PropertyValues::Double(x), true) => write!(w, " {}", Num(x[v]))?,
                (PropertyValues::Double(x), false) => w.write_all(&f64_bytes(x[v]))?,
            }
        }
        if ascii {
            w.write_all(b"\n")?;
        }
    }
    let mut corner = 0usize;
    for (f, face) in mesh.faces().enumerate() {
        // `faces()` slices are at most a u32 face size long.
        let len = u32::try_from(face.len()).unwrap_or(u32::MAX);
        let hole = holes.as_ref().map(|h| u8::from(h[f]));
        let texcoord: Vec<f64> = uvs.map_or_else(Vec::new, |t| {
            (corner..corner + face.len())
                .flat_map(|c| t.at_corner(c))
                .collect()
        });
        corner += face.len();
        if ascii {
            write!(w, "{len}")?;
            face.iter().try_for_each(|v| write!(w, " {v}"))?;
            if uvs.is_some() {
                write!(w, " {}", texcoord.len())?;
                texcoord
                    .iter()
                    .try_for_each(|&x| write!(w, " {}", Num(x)))?;
            }
            if let Some(h) = hole {
                write!(w, " {h}")?;
            }
            w.write_all(b"\n")?;
            continue;
        }
        match u8::try_from(len) {
            Ok(len) if uchar => w.write_all(&[len])?,
            _ => w.write_all(&u32_bytes(len))?,
        }
        face.iter().try_for_each(|&v| w.write_all(&u32_bytes(v)))?;
        if uvs.is_some() {
            let n = u32::try_from(texcoord.len()).unwrap_or(u32::MAX);
            match u8::try_from(n) {
                Ok(n) if layout.texcoord_uchar(mesh) => w.write_all(&[n])?,
                _ => w.write_all(&u32_bytes(n))?,
            }
            texcoord
                .iter()
                .try_for_each(|&x| w.write_all(&f64_bytes(x)))?;
        }
        if let Some(h) = hole {
            w.write_all(&[h])?;
        }
    }
    for c in &tags.creases {
        let [a, b] = c.vertices;
        let s = f64::from(c.sharpness);
        if ascii {
            writeln!(w, "{a} {b} {}", Num(s))?;
        } else {
            w.write_all(&u32_bytes(a))?;
            w.write_all(&u32_bytes(b))?;
            w.write_all(&f64_bytes(s))?;
        }
    }
    w.flush()
}

/// What the header declares beyond the coordinates.
struct Layout {
    normals: bool,
    uchar: bool,
    holes: bool,
    texcoord: bool,
}

impl Layout {
    /// `texcoord` lists hold two numbers per corner: a `uchar` count fits up to 127
    /// corners.
    fn texcoord_uchar(&self, mesh: &PolyMesh) -> bool {
        mesh.faces().all(|f| 2 * f.len() <= 255)
    }
}

fn write_header(
    w: &mut impl Write,
    mesh: &PolyMesh,
    layout: &Layout,
    extra: &[&VertexProperty],
    encoding: PlyEncoding,
) -> std::io::Result<()> {
    let format = match encoding {
        PlyEncoding::Ascii => "ascii",
        PlyEncoding::BinaryLittleEndian => "binary_little_endian",
        PlyEncoding::BinaryBigEndian => "binary_big_endian",
    };
    writeln!(w, "ply\nformat {format} 1.0\ncomment limitsurf")?;
    write_rules(w, &mesh.tags.rules)?;
    writeln!(w, "element vertex {}", mesh.vertex_count())?;
    let names: &[&str] = if layout.normals {
        &["x", "y", "z", "nx", "ny", "nz"]
    } else {
        &["x", "y", "z"]
    };
    for name in names {
        writeln!(w, "property double {name}")?;
    }
    for p in extra {
        let kind = match p.values {
            PropertyValues::Uint(_) => "uint",
            PropertyValues::Double(_) => "double",
        };
        writeln!(w, "property {kind} {}", p.name)?;
    }
    let count_type = if layout.uchar { "uchar" } else { "uint" };
    writeln!(w, "element face {}", mesh.face_count())?;
    writeln!(w, "property list {count_type} uint vertex_indices")?;
    if layout.texcoord {
        let count = if layout.texcoord_uchar(mesh) {
            "uchar"
        } else {
            "uint"
        };
        writeln!(w, "property list {count} double texcoord")?;
    }
    if layout.holes {
        writeln!(w, "property uchar hole")?;
    }
    if !mesh.tags.creases.is_empty() {
        writeln!(w, "element crease {}", mesh.tags.creases.len())?;
        writeln!(
            w,
            "property uint vertex1\nproperty uint vertex2\nproperty double sharpness"
        )?;
    }
    writeln!(w, "end_header")
}

/// The file's rules as `comment limitsurf …` lines.
fn write_rules(w: &mut impl Write, rules: &crate::mesh::FileRules) -> std::io::Result<()> {
    if let Some(b) = rules.boundary {
        writeln!(w, "comment limitsurf interpolateboundary {}", b.tag_code())?;
    }
    if let Some(m) = rules.crease_method {
        writeln!(w, "comment limitsurf creasemethod {}", m.tag_name())?;
    }
    if let Some(t) = rules.triangles {
        writeln!(w, "comment limitsurf smoothtriangles {}", t.tag_name())?;
    }
    Ok(())
}
