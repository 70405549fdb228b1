//! Geomview OFF: `OFF`, `COFF`, `NOFF` and `CNOFF`.
//!
//! Read: the header keyword (optionally followed by the counts on the same line), the
//! counts `nv nf [ne]`, one vertex per line (`x y z`, then `nx ny nz` for the `N`
//! variants) and one face per line (`k i0 ... ik-1`, 0-based). Ignored: `#` comments
//! anywhere, blank lines, the edge count, vertex and face colours, and anything after the
//! last face. Written: `OFF`, or `NOFF` with per-vertex normals when the mesh has them.

use super::{usable_normals, Num};
use crate::mesh::PolyMesh;
use crate::{Error, Result};
use std::io::{BufWriter, Write};

/// Parse OFF text into a mesh. Errors name the line at fault.
pub fn read_off(text: &str) -> Result<PolyMesh> {
    // Non-blank lines with comments removed; their count bounds every later reservation.
    let lines: Vec<(usize, Vec<&str>)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            (
                i + 1,
                l.split('#')
                    .next()
                    .unwrap_or("")
                    .split_ascii_whitespace()
                    .collect(),
            )
        })
        .filter(|(_, t): &(usize, Vec<&str>)| !t.is_empty())
        .collect();
    let mut lines = lines.iter().map(|(n, t)| (*n, t.as_slice()));
    let (header_line, header) = lines
        .next()
        .ok_or_else(|| Error::invalid("line 1", "empty file; expected an 'OFF' header"))?;
    let with_normals = parse_keyword(header_line, header)?;
    let (counts_line, counts) = match header.get(1..) {
        Some(rest) if !rest.is_empty() => (header_line, rest),
        _ => lines.next().ok_or_else(|| {
            at_line(
                header_line,
                "the file ends before the vertex and face counts",
            )
        })?,
    };
    let (nv, nf) = parse_counts(counts_line, counts, lines.len())?;
    let mut mesh = PolyMesh {
        positions: Vec::with_capacity(nv * 3),
        face_sizes: Vec::with_capacity(nf),
        normals: with_normals.then(|| Vec::with_capacity(nv * 3)),
        ..PolyMesh::default()
    };
    for (n, tokens) in lines.by_ref().take(nv) {
        read_vertex(n, tokens, &mut mesh)?;
    }
    for (n, tokens) in lines.take(nf) {
        read_face(n, tokens, nv, &mut mesh)?;
    }
    Ok(mesh)
}

/// Write `mesh` as OFF (`NOFF` when it has one normal per vertex), with 0 edges.
pub fn write_off(mesh: &PolyMesh, w: &mut impl Write) -> std::io::Result<()> {
    let mut w = BufWriter::new(w);
    let normals = usable_normals(mesh);
    writeln!(w, "{}", if normals.is_some() { "NOFF" } else { "OFF" })?;
    writeln!(w, "{} {} 0", mesh.vertex_count(), mesh.face_count())?;
    for (v, p) in mesh.positions.chunks_exact(3).enumerate() {
        write!(w, "{} {} {}", Num(p[0]), Num(p[1]), Num(p[2]))?;
        if let Some(n) = normals.and_then(|n| n.get(3 * v..3 * v + 3)) {
            write!(w, " {} {} {}", Num(n[0]), Num(n[1]), Num(n[2]))?;
        }
        w.write_all(b"\n")?;
    }
    for face in mesh.faces() {
        write!(w, "{}", face.len())?;
        for v in face {
            write!(w, " {v}")?;
        }
        w.write_all(b"\n")?;
    }
    w.flush()
}

fn at_line(n: usize, msg: impl Into<String>) -> Error {
    Error::invalid(format!("line {n}"), msg)
}

/// The header keyword; returns whether vertex lines carry normals.
fn parse_keyword(n: usize, tokens: &[&str]) -> Result<bool> {
    match tokens.first().copied() {
        Some("OFF" | "COFF") => Ok(false),
        Some("NOFF" | "CNOFF") => Ok(true),
        other => Err(at_line(
            n,
            format!(
                "expected an OFF header (OFF, COFF, NOFF or CNOFF), found '{}'",
                other.unwrap_or("")
            ),
        )),
    }
}

/// The vertex and face counts, refused when the `remaining` lines cannot hold them.
fn parse_counts(n: usize, tokens: &[&str], remaining: usize) -> Result<(usize, usize)> {
    let count = |i: usize, what: &str| -> Result<usize> {
        let token = tokens
            .get(i)
            .copied()
            .ok_or_else(|| at_line(n, "expected the vertex, face and edge counts 'nv nf ne'"))?;
        token.parse().map_err(|_| {
            at_line(
                n,
                format!("{what} count '{token}' is not a non-negative integer"),
            )
        })
    };
    let nv = count(0, "vertex")?;
    let nf = count(1, "face")?;
    if u32::try_from(nv).is_err() {
        return Err(at_line(
            n,
            format!("{nv} vertices are more than 32-bit indices can address"),
        ));
    }
    if nv.saturating_add(nf) > remaining {
        return Err(at_line(
            n,
            format!("the header announces {nv} vertices and {nf} faces, but only {remaining} lines follow"),
        ));
    }
    Ok((nv, nf))
}

fn read_vertex(n: usize, tokens: &[&str], mesh: &mut PolyMesh) -> Result<()> {
    let wanted = if mesh.normals.is_some() { 6 } else { 3 };
    if tokens.len() < wanted {
        return Err(at_line(
            n,
            format!(
                "a vertex line needs {wanted} numbers, this one has {}",
                tokens.len()
            ),
        ));
    }
    for (k, token) in tokens.iter().take(wanted).enumerate() {
        let what = if k < 3 {
            "vertex coordinate"
        } else {
            "normal component"
        };
        // `f64::from_str` accepts nan and inf; the topology layer reports those.
        let x: f64 = token
            .parse()
            .map_err(|_| at_line(n, format!("{what} '{token}' is not a number")))?;
        match (k < 3, mesh.normals.as_mut()) {
            (true, _) => mesh.positions.push(x),
            (false, Some(normals)) => normals.push(x),
            (false, None) => {}
        }
    }
    Ok(())
}

fn read_face(n: usize, tokens: &[&str], nv: usize, mesh: &mut PolyMesh) -> Result<()> {
    let first = tokens.first().copied().unwrap_or("");
    let k: usize = first.parse().map_err(|_| {
        at_line(
            n,
            format!("face size '{first}' is not a non-negative integer"),
        )
    })?;
    if k < 3 {
        return Err(at_line(
            n,
            format!("face has {k} vertices; a face needs at least 3"),
        ));
    }
    let indices = tokens.get(1..=k).ok_or_else(|| {
        at_line(
            n,
            format!("face announces {k} vertices but lists {}", tokens.len() - 1),
        )
    })?;
    for token in indices {
        let v: u32 = token.parse().map_err(|_| {
            at_line(
                n,
                format!("face index '{token}' is not a non-negative integer"),
            )
        })?;
        if v as usize >= nv {
            return Err(at_line(
                n,
                format!("face index {v} out of range (the file has {nv} vertices)"),
            ));
        }
        mesh.face_vertices.push(v);
    }
    // k <= tokens.len(), and a line cannot hold 2^32 tokens in practice; saturate anyway.
    mesh.face_sizes.push(u32::try_from(k).unwrap_or(u32::MAX));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        read_off(text)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default()
    }

    #[test]
    fn reads_variants() {
        let m = read_off("# c\nOFF 3 1 0\n0 0 0\n1 0 0 # x\n\n0 1 0\n3 0 1 2 255 0 0\n").ok();
        assert_eq!(
            m.map(|m| (m.positions.len(), m.face_vertices, m.normals)),
            Some((9, vec![0, 1, 2], None))
        );
        let m =
            read_off("CNOFF\n3 1 3\n0 0 0 0 0 1 1 1 1 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n").ok();
        assert_eq!(m.and_then(|m| m.normals), Some([0.0, 0.0, 1.0].repeat(3)));
    }

    #[test]
    fn errors_name_the_line() {
        assert_eq!(
            err("OFX\n"),
            "line 1: expected an OFF header (OFF, COFF, NOFF or CNOFF), found 'OFX'"
        );
        assert_eq!(err(""), "line 1: empty file; expected an 'OFF' header");
        assert!(err("OFF\n").contains("line 1: the file ends before"));
        assert!(err("OFF\n3 x 0\n").contains("line 2: face count 'x'"));
        assert!(err("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n")
            .starts_with("line 4: a vertex line needs 3"));
        assert!(err("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n")
            .contains("line 6: face announces 4 vertices but lists 3"));
        assert!(err("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
            .contains("line 6: face index 3 out of range"));
        assert!(err("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n").contains("face index '-1'"));
        assert!(err("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").contains("face has 2 vertices"));
        assert!(err("OFF 99999999999999999 1 0\n").contains("line 1:"));
        assert!(err("OFF 1000 1 0\n0 0 0\n").contains("only 1 lines follow"));
    }
}
