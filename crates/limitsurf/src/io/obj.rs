//! Wavefront OBJ: `v`, `vt`, `vn`, `f` and OpenSubdiv's `t` tag lines (`io/obj_tags.rs`)
//! are read; every other keyword (`g`, `o`, `s`, `mtllib`, `usemtl`, `l`, `p`) is
//! ignored.
//!
//! Faces take indices as `i`, `i/t`, `i//n` or `i/t/n`; positive indices are 1-based and
//! may refer forward (they are checked against the final vertex count), negative ones
//! count back from the vertices defined so far. Lines ending in `\` continue on the next
//! line. Per-vertex normals are kept only when every face corner names a `vn` and each
//! vertex gets a single normal; otherwise [`PolyMesh::normals`] is `None`.
//!
//! Texture coordinates (`vt u [v [w]]`, `v` 0 when absent, `w` ignored) become
//! [`PolyMesh::uvs`], one value per face corner as the `f v/vt` indices name them. Either
//! every face corner names a `vt` or none does: a file that mixes the two is refused,
//! naming the first face that differs, since guessing would put a seam where there is
//! none.

use super::{usable_normals, Num};
use crate::mesh::PolyMesh;
use crate::{Error, Result};
use std::io::{BufWriter, Write};

/// Parse OBJ text into a mesh. Errors name the (first physical) line at fault.
pub fn read_obj(text: &str) -> Result<PolyMesh> {
    let mut reader = ObjReader::default();
    for_each_line(text, |n, line| reader.line(n, line))?;
    reader.finish()
}

/// Write `mesh` as OBJ: `v` lines, `vt` lines when the mesh has texture coordinates,
/// `vn` lines when it has one normal per vertex, then the faces as `f a`, `f a/t`,
/// `f a//a` or `f a/t/a`. Indices are 1-based.
pub fn write_obj(mesh: &PolyMesh, w: &mut impl Write) -> std::io::Result<()> {
    let mut w = BufWriter::new(w);
    writeln!(w, "# limitsurf")?;
    for p in mesh.positions.chunks_exact(3) {
        writeln!(w, "v {} {} {}", Num(p[0]), Num(p[1]), Num(p[2]))?;
    }
    let uvs = mesh.usable_uvs();
    for t in uvs.map_or(&[][..], |t| &t.values).chunks_exact(2) {
        writeln!(w, "vt {} {}", Num(t[0]), Num(t[1]))?;
    }
    let normals = usable_normals(mesh);
    for n in normals.unwrap_or(&[]).chunks_exact(3) {
        writeln!(w, "vn {} {} {}", Num(n[0]), Num(n[1]), Num(n[2]))?;
    }
    let mut corner = 0usize;
    for face in mesh.faces() {
        w.write_all(b"f")?;
        for &v in face {
            // u64 so that index u32::MAX still prints as a (wrong but harmless) number.
            let i = u64::from(v) + 1;
            let t = uvs.map(|t| u64::from(t.indices[corner]) + 1);
            corner += 1;
            match (t, normals.is_some()) {
                (None, false) => write!(w, " {i}")?,
                (None, true) => write!(w, " {i}//{i}")?,
                (Some(t), false) => write!(w, " {i}/{t}")?,
                (Some(t), true) => write!(w, " {i}/{t}/{i}")?,
            }
        }
        w.write_all(b"\n")?;
    }
    super::obj_tags::write_tags(&mesh.tags, &mut w)?;
    w.flush()
}

/// Call `f` with each logical line and the number of its first physical line: `\r\n`
/// ends are trimmed and lines ending in `\` are joined with the next one.
fn for_each_line(text: &str, mut f: impl FnMut(usize, &str) -> Result<()>) -> Result<()> {
    let mut joined = String::new();
    let mut joined_start: Option<usize> = None;
    for (i, raw) in text.split('\n').enumerate() {
        let n = i + 1;
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        if let Some(head) = line.strip_suffix('\\') {
            joined_start.get_or_insert(n);
            joined.push_str(head);
            joined.push(' ');
        } else if let Some(start) = joined_start.take() {
            joined.push_str(line);
            f(start, &joined)?;
            joined.clear();
        } else {
            f(n, line)?;
        }
    }
    match joined_start {
        Some(start) => f(start, &joined),
        None => Ok(()),
    }
}

/// A forward reference to re-check once the whole file is read.
struct Pending {
    line: usize,
    raw: i64,
    what: &'static str,
}

/// Parser state: what has been read so far.
#[derive(Default)]
struct ObjReader {
    positions: Vec<f64>,
    vn: Vec<f64>,
    vt: Vec<f64>,
    face_sizes: Vec<u32>,
    face_vertices: Vec<u32>,
    /// The `vn` index named by each corner, parallel to `face_vertices`.
    corner_normals: Vec<Option<u32>>,
    /// The `vt` index named by each corner, parallel to `face_vertices`.
    corner_uvs: Vec<u32>,
    /// The first line of a face with texture coordinates, and of one without.
    faces_with_uvs: Option<usize>,
    faces_without_uvs: Option<usize>,
    pending: Vec<Pending>,
    tags: crate::mesh::SubdivisionTags,
}

impl ObjReader {
    fn line(&mut self, n: usize, line: &str) -> Result<()> {
        // Comments run to the end of the line, also after data.
        let data = line.split('#').next().unwrap_or("");
        let mut tokens = data.split_ascii_whitespace();
        match tokens.next() {
            Some("v") => {
                let p = parse_triple(n, tokens, "vertex coordinate", "a vertex")?;
                self.positions.extend_from_slice(&p);
            }
            Some("vt") => {
                let t = parse_texture(n, tokens)?;
                self.vt.extend_from_slice(&t);
            }
            Some("vn") => {
                let p = parse_triple(n, tokens, "normal component", "a normal")?;
                self.vn.extend_from_slice(&p);
            }
            Some("f") => self.face(n, tokens)?,
            Some("t") => super::obj_tags::read_tag(n, tokens, &mut self.tags)?,
            // vt, g, o, s, mtllib, usemtl, l, p, and anything unknown.
            _ => {}
        }
        Ok(())
    }

    fn face<'a>(&mut self, n: usize, tokens: impl Iterator<Item = &'a str>) -> Result<()> {
        let start = self.face_vertices.len();
        let vertex_count = self.positions.len() / 3;
        let normal_count = self.vn.len() / 3;
        let texture_count = self.vt.len() / 2;
        let mut with_uvs = 0usize;
        for token in tokens {
            let mut parts = token.split('/');
            let v_raw = parts.next().unwrap_or("");
            let t_raw = parts.next().filter(|s| !s.is_empty());
            let n_raw = parts.next().filter(|s| !s.is_empty());
            let v = self.resolve(n, v_raw, vertex_count, "face index", "vertices")?;
            self.face_vertices.push(v);
            if let Some(raw) = t_raw {
                let t = self.resolve(
                    n,
                    raw,
                    texture_count,
                    "texture index",
                    "texture coordinates",
                )?;
                self.corner_uvs.push(t);
                with_uvs += 1;
            }
            let normal = match n_raw {
                Some(raw) => Some(self.resolve(n, raw, normal_count, "normal index", "normals")?),
                None => None,
            };
            self.corner_normals.push(normal);
        }
        let size = self.face_vertices.len() - start;
        self.check_uvs(n, with_uvs, size)?;
        if size < 3 {
            return Err(Error::invalid(
                format!("line {n}"),
                format!("face has {size} vertices; a face needs at least 3"),
            ));
        }
        let size = u32::try_from(size)
            .map_err(|_| Error::invalid(format!("line {n}"), "face has too many vertices"))?;
        self.face_sizes.push(size);
        Ok(())
    }

    /// Refuse a face whose corners name texture coordinates if an earlier face's did
    /// not, or the other way round (or a face that names them at some corners only).
    fn check_uvs(&mut self, n: usize, with_uvs: usize, size: usize) -> Result<()> {
        let err = |msg: String| Err(Error::invalid(format!("line {n}"), msg));
        if with_uvs != 0 && with_uvs != size {
            return err(format!(
                "{with_uvs} of this face's {size} corners name a texture coordinate (vt); \
                 either all corners name one or none does"
            ));
        }
        let slot = if with_uvs == 0 {
            &mut self.faces_without_uvs
        } else {
            &mut self.faces_with_uvs
        };
        slot.get_or_insert(n);
        match (self.faces_with_uvs, self.faces_without_uvs) {
            (Some(a), Some(b)) => err(format!(
                "this face {} texture coordinates (vt) but the face on line {} {}; \
                 either every face names them or none does",
                if with_uvs == 0 { "names no" } else { "names" },
                a.min(b),
                if with_uvs == 0 { "does" } else { "does not" },
            )),
            _ => Ok(()),
        }
    }

    /// Turn an OBJ index (1-based, or negative = relative to the `count` defined so far)
    /// into a 0-based one; forward references are queued for [`ObjReader::finish`].
    fn resolve(
        &mut self,
        n: usize,
        raw: &str,
        count: usize,
        what: &'static str,
        of: &str,
    ) -> Result<u32> {
        let err = |msg: String| Error::invalid(format!("line {n}"), msg);
        let value: i64 = raw
            .parse()
            .map_err(|_| err(format!("{what} '{raw}' is not an integer")))?;
        let count_i = i64::try_from(count).unwrap_or(i64::MAX);
        let zero_based = match value {
            0 => return Err(err(format!("{what} 0 is invalid (OBJ indices start at 1)"))),
            v if v < 0 => count_i.checked_add(v).filter(|&i| i >= 0).ok_or_else(|| {
                err(format!(
                    "{what} {v} out of range (the file has {count} {of} so far)"
                ))
            })?,
            v => v - 1,
        };
        let index = u32::try_from(zero_based)
            .map_err(|_| err(format!("{what} {value} is too large for a 32-bit index")))?;
        if zero_based >= count_i {
            self.pending.push(Pending {
                line: n,
                raw: value,
                what,
            });
        }
        Ok(index)
    }

    fn finish(self) -> Result<PolyMesh> {
        let vertex_count = self.positions.len() / 3;
        let normal_count = self.vn.len() / 3;
        let texture_count = self.vt.len() / 2;
        for p in &self.pending {
            let (count, of) = match p.what {
                "face index" => (vertex_count, "vertices"),
                "texture index" => (texture_count, "texture coordinates"),
                _ => (normal_count, "normals"),
            };
            // `raw` is positive here, so `raw - 1` is the 0-based index.
            if usize::try_from(p.raw - 1).map_or(true, |i| i >= count) {
                return Err(Error::invalid(
                    format!("line {}", p.line),
                    format!(
                        "{} {} out of range (the file has {count} {of})",
                        p.what, p.raw
                    ),
                ));
            }
        }
        let normals = self.vertex_normals();
        let uvs = self.faces_with_uvs.map(|_| crate::mesh::FaceVarying {
            values: self.vt,
            indices: self.corner_uvs,
        });
        Ok(PolyMesh {
            positions: self.positions,
            face_sizes: self.face_sizes,
            face_vertices: self.face_vertices,
            normals,
            tags: self.tags,
            uvs,
        })
    }

    /// One normal per vertex, if the corners assign exactly one to each vertex (two
    /// different `vn` indices with bit-identical values count as one normal).
    fn vertex_normals(&self) -> Option<Vec<f64>> {
        let vertex_count = self.positions.len() / 3;
        if vertex_count == 0 {
            return None;
        }
        let mut assigned: Vec<Option<[f64; 3]>> = vec![None; vertex_count];
        for (&v, &corner) in self.face_vertices.iter().zip(&self.corner_normals) {
            let k = usize::try_from(corner?).ok()?;
            let normal = [
                *self.vn.get(3 * k)?,
                *self.vn.get(3 * k + 1)?,
                *self.vn.get(3 * k + 2)?,
            ];
            let slot = assigned.get_mut(usize::try_from(v).ok()?)?;
            match slot {
                None => *slot = Some(normal),
                Some(prev) if same_bits(prev, &normal) => {}
                Some(_) => return None,
            }
        }
        let mut out = Vec::with_capacity(vertex_count * 3);
        for normal in assigned {
            out.extend_from_slice(&normal?);
        }
        Some(out)
    }
}

fn same_bits(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Three numbers from a `v` or `vn` line; later values (`w`, colours) are ignored.
fn parse_triple<'a>(
    n: usize,
    mut tokens: impl Iterator<Item = &'a str>,
    what: &str,
    a_thing: &str,
) -> Result<[f64; 3]> {
    let mut out = [0.0; 3];
    for (k, slot) in out.iter_mut().enumerate() {
        let token = tokens.next().ok_or_else(|| {
            Error::invalid(
                format!("line {n}"),
                format!("{a_thing} needs 3 coordinates, this line has {k}"),
            )
        })?;
        // `f64::from_str` also accepts `nan` and `inf`; those are reported by the
        // topology layer, which knows the vertex number.
        *slot = token.parse().map_err(|_| {
            Error::invalid(
                format!("line {n}"),
                format!("{what} '{token}' is not a number"),
            )
        })?;
    }
    Ok(out)
}

/// The `u [v [w]]` of a `vt` line: `v` is 0 when absent, `w` is ignored.
fn parse_texture<'a>(n: usize, mut tokens: impl Iterator<Item = &'a str>) -> Result<[f64; 2]> {
    let mut out = [0.0; 2];
    for (k, slot) in out.iter_mut().enumerate() {
        match tokens.next() {
            Some(token) => {
                *slot = token.parse().map_err(|_| {
                    Error::invalid(
                        format!("line {n}"),
                        format!("texture coordinate '{token}' is not a number"),
                    )
                })?
            }
            None if k == 0 => {
                return Err(Error::invalid(
                    format!("line {n}"),
                    "a texture coordinate needs at least 1 number, this line has 0",
                ))
            }
            None => {}
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        read_obj(text)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default()
    }

    #[test]
    fn reads_all_index_forms() {
        let text = "v 0 0 0\nv 1 0 0 1\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n\
                    f 1 2 3//1 4//1\nf -4 -3 -2\n";
        let mesh = read_obj(text).ok();
        let mesh = mesh.as_ref();
        assert_eq!(mesh.map(|m| m.face_sizes.clone()), Some(vec![4, 3]));
        assert_eq!(
            mesh.map(|m| m.face_vertices.clone()),
            Some(vec![0, 1, 2, 3, 0, 1, 2])
        );
        assert_eq!(mesh.and_then(|m| m.normals.clone()), None);
    }

    #[test]
    fn continuation_comments_and_crlf() {
        let text = "# hi\r\nv 0 0 0 # c\r\nv 1 0 \\\r\n 0\r\nv 0 1 0\r\ns off\r\nf 1 2 \\\n3\r\n";
        let mesh = read_obj(text).ok();
        assert_eq!(
            mesh.map(|m| (m.positions.len(), m.face_vertices)),
            Some((9, vec![0, 1, 2]))
        );
        assert!(err("v 0 0 0\nv 1 \\\n0 x\n").starts_with("line 2:"));
    }

    #[test]
    fn normals_only_when_consistent() {
        let base = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 -1\n";
        let ok = read_obj(&format!("{base}f 1//1 2//1 3//1\n")).ok();
        assert_eq!(ok.and_then(|m| m.normals), Some([0.0, 0.0, 1.0].repeat(3)));
        let conflict = read_obj(&format!("{base}f 1//1 2//1 3//1\nf 1//2 3//1 2//1\n")).ok();
        assert_eq!(conflict.map(|m| m.normals.is_none()), Some(true));
        let partial = read_obj(&format!("{base}f 1//1 2 3//1\n")).ok();
        assert_eq!(partial.map(|m| m.normals.is_none()), Some(true));
    }

    #[test]
    fn forward_and_error_cases() {
        assert!(read_obj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").is_ok());
        assert_eq!(
            err("f 1 2 4\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"),
            "line 1: face index 4 out of range (the file has 3 vertices)"
        );
        assert_eq!(
            err("v 0 0 0\nf -1 -2 1"),
            "line 2: face index -2 out of range (the file has 1 vertices so far)"
        );
        assert!(err("v 0 0 0\nf 1 1 x").contains("face index 'x' is not an integer"));
        assert!(err("v 0 0\n").contains("line 1: a vertex needs 3 coordinates, this line has 2"));
        assert!(err("v 0 0 0\nvn 0 0 0\nf 1//2 1 1").contains("normal index 2 out of range"));
        assert!(err("f 99999999999 1 1").contains("too large"));
        assert!(err("f -9223372036854775808 1 1").contains("out of range"));
    }

    #[test]
    fn texture_coordinates_per_corner() {
        let base = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0 7\nvt 1 1\nvt 0.5\n";
        let mesh = read_obj(&format!("{base}f 1/1 2/2/1 3/3 4/-1\nvn 0 0 1\n")).ok();
        let uvs = mesh.and_then(|m| m.uvs);
        assert_eq!(
            uvs.as_ref().map(|t| (t.values.clone(), t.indices.clone())),
            Some((
                vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.5, 0.0],
                vec![0, 1, 2, 3]
            ))
        );
        assert!(err(&format!("{base}f 1/1 2 3/3\n")).contains("2 of this face's 3 corners"));
        let mixed = err(&format!("{base}f 1 2 3\nf 1/1 3/3 4/4\n"));
        assert_eq!(
            mixed,
            "line 10: this face names texture coordinates (vt) but the face on line 9 does \
             not; either every face names them or none does"
        );
        assert!(err(&format!("{base}f 1/5 2/1 3/1\n")).contains("texture index 5 out of range"));
        assert!(err("vt x\n").contains("texture coordinate 'x' is not a number"));
        assert!(err("vt\n").contains("at least 1 number"));
    }

    #[test]
    fn texture_coordinates_round_trip() {
        let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0.1 0.2\nvt 1 0\nvt 1 1\n\
                    f 1/1 2/2 3/3\nf 1/1 3/3 4/2\n";
        let mesh = read_obj(text).unwrap_or_default();
        let mut out = Vec::new();
        assert!(write_obj(&mesh, &mut out).is_ok());
        let back = read_obj(&String::from_utf8_lossy(&out)).unwrap_or_default();
        assert!(back.uvs.is_some());
        assert_eq!(back.uvs, mesh.uvs);
        assert!(String::from_utf8_lossy(&out).contains("f 1/1 3/3 4/2"));
    }

    #[test]
    fn non_finite_coordinates_parse() {
        let mesh = read_obj("v nan inf -inf\n").ok();
        let p = mesh.map(|m| m.positions).unwrap_or_default();
        assert!(
            p.len() == 3 && p[0].is_nan() && p[1] == f64::INFINITY && p[2] == f64::NEG_INFINITY
        );
    }
}
