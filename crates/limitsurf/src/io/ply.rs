//! Stanford PLY 1.0 in all three encodings.
//!
//! Read: the `vertex` element's `x y z` (and `nx ny nz` when all three are present), of
//! any scalar type, and the `face` element's `vertex_indices` (or `vertex_index`) list,
//! of any integer count and index types. Ignored: `comment` and `obj_info` lines, every
//! other property and every other element (skipped record by record in ASCII, by size in
//! binary). Written: `double` coordinates (and normals), any extra per-vertex
//! properties the caller gives ([`VertexProperty`], e.g. a tessellation's provenance
//! `face u v`), and a `uchar` (or `uint`, for faces of more than 255 corners) count
//! with `uint` indices.
//!
//! Hostile headers: before anything is reserved, the element counts are checked against
//! the bytes that follow the header, using each element's smallest possible record.

use super::{usable_normals, Num};
use crate::mesh::PolyMesh;
use crate::{Error, Result};
use std::io::{BufWriter, Write};

/// How a PLY body is encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlyEncoding {
    /// Whitespace-separated text.
    Ascii,
    /// Binary, least significant byte first.
    BinaryLittleEndian,
    /// Binary, most significant byte first.
    BinaryBigEndian,
}

/// Parse a PLY file. Errors name the header line, the element and record index
/// (`face 12: ...`), or the byte offset where binary data ran out.
pub fn read_ply(bytes: &[u8]) -> Result<PolyMesh> {
    let header = parse_header(bytes)?;
    check_sizes(&header, bytes.len().saturating_sub(header.body_start))?;
    let mut body = Body {
        data: bytes,
        pos: header.body_start,
        encoding: header.encoding,
    };
    let mut mesh = PolyMesh::default();
    for element in &header.elements {
        match element.name.as_str() {
            "vertex" => read_vertices(&mut body, element, &mut mesh)?,
            "face" => read_faces(&mut body, element, &mut mesh)?,
            _ => skip_element(&mut body, element)?,
        }
    }
    check_face_indices(&mesh)?;
    Ok(mesh)
}

/// An extra per-vertex property to write after the coordinates (and normals): its name
/// and one value per vertex. A property whose length is not the vertex count is not
/// written.
#[derive(Debug, Clone, Copy)]
pub struct VertexProperty<'a> {
    pub name: &'a str,
    pub values: PropertyValues<'a>,
}

/// The values of a [`VertexProperty`], written as PLY `uint` or `double`.
#[derive(Debug, Clone, Copy)]
pub enum PropertyValues<'a> {
    Uint(&'a [u32]),
    Double(&'a [f64]),
}

impl PropertyValues<'_> {
    fn len(&self) -> usize {
        match self {
            PropertyValues::Uint(v) => v.len(),
            PropertyValues::Double(v) => v.len(),
        }
    }
}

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
    let extra: Vec<&VertexProperty> = extra
        .iter()
        .filter(|p| p.values.len() == mesh.vertex_count())
        .collect();
    // `uchar` counts are what most tools expect; only faces over 255 corners need `uint`.
    let uchar = mesh.faces().all(|f| f.len() <= 255);
    write_header(&mut w, mesh, normals.is_some(), &extra, uchar, encoding)?;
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
    for face in mesh.faces() {
        // `faces()` slices are at most a u32 face size long.
        let len = u32::try_from(face.len()).unwrap_or(u32::MAX);
        if ascii {
            write!(w, "{len}")?;
            face.iter().try_for_each(|v| write!(w, " {v}"))?;
            w.write_all(b"\n")?;
            continue;
        }
        match u8::try_from(len) {
            Ok(len) if uchar => w.write_all(&[len])?,
            _ => w.write_all(&u32_bytes(len))?,
        }
        face.iter().try_for_each(|&v| w.write_all(&u32_bytes(v)))?;
    }
    w.flush()
}

fn write_header(
    w: &mut impl Write,
    mesh: &PolyMesh,
    normals: bool,
    extra: &[&VertexProperty],
    uchar: bool,
    encoding: PlyEncoding,
) -> std::io::Result<()> {
    let format = match encoding {
        PlyEncoding::Ascii => "ascii",
        PlyEncoding::BinaryLittleEndian => "binary_little_endian",
        PlyEncoding::BinaryBigEndian => "binary_big_endian",
    };
    writeln!(w, "ply\nformat {format} 1.0\ncomment limitsurf")?;
    writeln!(w, "element vertex {}", mesh.vertex_count())?;
    let names: &[&str] = if normals {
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
    let count_type = if uchar { "uchar" } else { "uint" };
    writeln!(w, "element face {}", mesh.face_count())?;
    writeln!(
        w,
        "property list {count_type} uint vertex_indices\nend_header"
    )
}

// ---------------------------------------------------------------------------------------
// Header

/// A PLY scalar type: its width in bytes and how its bits are read.
#[derive(Clone, Copy, PartialEq)]
struct Scalar {
    size: usize,
    float: bool,
    signed: bool,
}

const fn float(size: usize) -> Scalar {
    Scalar {
        size,
        float: true,
        signed: true,
    }
}

const fn int(size: usize, signed: bool) -> Scalar {
    Scalar {
        size,
        float: false,
        signed,
    }
}

/// Every PLY type name, old and sized style, with its layout.
const TYPES: [(&str, &str, Scalar); 8] = [
    ("char", "int8", int(1, true)),
    ("uchar", "uint8", int(1, false)),
    ("short", "int16", int(2, true)),
    ("ushort", "uint16", int(2, false)),
    ("int", "int32", int(4, true)),
    ("uint", "uint32", int(4, false)),
    ("float", "float32", float(4)),
    ("double", "float64", float(8)),
];

enum Kind {
    Scalar(Scalar),
    /// A list: its count type, then its item type.
    List(Scalar, Scalar),
}

struct Property {
    name: String,
    kind: Kind,
    line: usize,
}

struct Element {
    name: String,
    count: u64,
    props: Vec<Property>,
    line: usize,
}

struct Header {
    encoding: PlyEncoding,
    elements: Vec<Element>,
    body_start: usize,
}

fn at_line(n: usize, msg: impl Into<String>) -> Error {
    Error::invalid(format!("line {n}"), msg)
}

/// Parse the header up to and including `end_header` and its line break.
fn parse_header(bytes: &[u8]) -> Result<Header> {
    let (mut pos, mut encoding, mut elements) = (0, None, Vec::<Element>::new());
    for n in 1.. {
        let rest = bytes.get(pos..).unwrap_or(&[]);
        let Some(len) = rest.iter().position(|&b| b == b'\n') else {
            return Err(at_line(n, "the header ends without an 'end_header' line"));
        };
        pos += len + 1;
        let raw = rest.get(..len).unwrap_or(&[]);
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        let line = std::str::from_utf8(raw).map_err(|_| at_line(n, "the header is not text"))?;
        let tokens: Vec<&str> = line.split_ascii_whitespace().collect();
        if n == 1 && tokens != ["ply"] {
            return Err(at_line(1, "not a PLY file: the first line must be 'ply'"));
        }
        match tokens.first().copied() {
            _ if n == 1 => {}
            Some("end_header") => break,
            Some("format") => encoding = Some(parse_format(n, &tokens)?),
            Some("element") => elements.push(parse_element(n, &tokens, &elements)?),
            Some("property") => {
                let element = elements.last_mut();
                let element = element.ok_or_else(|| at_line(n, "a property before any element"))?;
                element.props.push(parse_property(n, &tokens)?);
            }
            Some("comment" | "obj_info") | None => {}
            Some(other) => return Err(at_line(n, format!("unknown header keyword '{other}'"))),
        }
    }
    let encoding = encoding.ok_or_else(|| at_line(2, "the header has no 'format' line"))?;
    elements.iter().try_for_each(check_element)?;
    let body_start = pos;
    Ok(Header {
        encoding,
        elements,
        body_start,
    })
}

fn parse_format(n: usize, tokens: &[&str]) -> Result<PlyEncoding> {
    let encoding = match tokens.get(1).copied().unwrap_or("") {
        "ascii" => PlyEncoding::Ascii,
        "binary_little_endian" => PlyEncoding::BinaryLittleEndian,
        "binary_big_endian" => PlyEncoding::BinaryBigEndian,
        other => {
            let expected = "expected ascii, binary_little_endian or binary_big_endian";
            let msg = format!("unknown PLY format '{other}'; {expected}");
            return Err(at_line(n, msg));
        }
    };
    match tokens.get(2..) {
        Some(["1.0" | "1"]) => Ok(encoding),
        _ => Err(at_line(n, "unsupported PLY version; expected 1.0")),
    }
}

fn parse_element(n: usize, tokens: &[&str], seen: &[Element]) -> Result<Element> {
    let [_, name, count] = tokens else {
        return Err(at_line(n, "expected 'element <name> <count>'"));
    };
    let count: u64 = count
        .parse()
        .map_err(|_| at_line(n, format!("element count '{count}' is not a valid count")))?;
    if matches!(*name, "vertex" | "face") && seen.iter().any(|e| e.name == *name) {
        return Err(at_line(n, format!("a second '{name}' element")));
    }
    let (name, props, line) = (name.to_string(), Vec::new(), n);
    Ok(Element {
        name,
        count,
        props,
        line,
    })
}

fn parse_property(n: usize, tokens: &[&str]) -> Result<Property> {
    let scalar = |t: &str| {
        let found = TYPES.iter().find(|(a, b, _)| t == *a || t == *b);
        found
            .map(|e| e.2)
            .ok_or_else(|| at_line(n, format!("unknown property type '{t}'")))
    };
    let (kind, name) = match tokens {
        [_, "list", count, item, name] => {
            let count = scalar(count)?;
            if count.float {
                return Err(at_line(n, "a list's count type must be an integer type"));
            }
            (Kind::List(count, scalar(item)?), name)
        }
        [_, ty, name] if *ty != "list" => (Kind::Scalar(scalar(ty)?), name),
        _ => return Err(at_line(n, "expected 'property <type> <name>' or a list")),
    };
    let (name, line) = (name.to_string(), n);
    Ok(Property { name, kind, line })
}

fn find<'a>(element: &'a Element, name: &str) -> Option<(usize, &'a Property)> {
    let mut props = element.props.iter().enumerate();
    props.find(|(_, p)| p.name == name)
}

/// The `vertex` element needs scalar x, y, z; the `face` element an integer index list.
fn check_element(element: &Element) -> Result<()> {
    if element.name == "vertex" {
        for axis in ["x", "y", "z", "nx", "ny", "nz"] {
            match find(element, axis) {
                Some((_, p)) if matches!(p.kind, Kind::List(..)) => {
                    return Err(at_line(
                        p.line,
                        format!("vertex '{axis}' must not be a list"),
                    ));
                }
                None if axis.len() == 1 => {
                    let msg = format!("element 'vertex' has no '{axis}' property");
                    return Err(at_line(element.line, msg));
                }
                _ => {}
            }
        }
    } else if element.name == "face" {
        let msg = "element 'face' has no 'vertex_indices' list property";
        let (_, p) = face_list(element).ok_or_else(|| at_line(element.line, msg))?;
        if let Kind::List(_, Scalar { float: true, .. }) = p.kind {
            return Err(at_line(
                p.line,
                "face vertex indices must have an integer type",
            ));
        }
    }
    Ok(())
}

fn face_list(element: &Element) -> Option<(usize, &Property)> {
    let list = |name| find(element, name).filter(|(_, p)| matches!(p.kind, Kind::List(..)));
    list("vertex_indices").or_else(|| list("vertex_index"))
}

/// Refuse counts that the remaining bytes cannot hold, so that no later reservation or
/// loop can be driven by a made-up count. A binary record takes at least its scalars and
/// list counts; an ASCII record at least one digit and one separator per property.
fn check_sizes(header: &Header, remaining: usize) -> Result<()> {
    // The last ASCII value needs no separator after it.
    let mut left = remaining as u128 + u128::from(header.encoding == PlyEncoding::Ascii);
    for element in &header.elements {
        let sizes = element
            .props
            .iter()
            .map(|p| match (header.encoding, &p.kind) {
                (PlyEncoding::Ascii, _) => 2,
                (_, Kind::Scalar(s) | Kind::List(s, _)) => s.size as u128,
            });
        let record: u128 = sizes.sum();
        let needed = record.saturating_mul(u128::from(element.count));
        if needed > left {
            let (name, count, left) = (&element.name, element.count, left.min(remaining as u128));
            return Err(at_line(
                element.line,
                format!(
                    "element '{name}' has count {count}, but its records take at least \
                     {record} bytes each and only {left} bytes of the file remain for them"
                ),
            ));
        }
        left -= needed;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Body

/// An error message without its location, which the caller adds.
type Msg<T> = std::result::Result<T, String>;

/// A cursor over the body; values of every type are returned as `f64`, which holds all
/// PLY integer types exactly.
struct Body<'a> {
    data: &'a [u8],
    pos: usize,
    encoding: PlyEncoding,
}

impl<'a> Body<'a> {
    fn value(&mut self, ty: Scalar) -> Msg<f64> {
        if self.encoding == PlyEncoding::Ascii {
            return self.ascii_value(ty);
        }
        let bytes = self.take(ty.size)?;
        // Gather the bytes most significant first into the low bits of a u64.
        let big = self.encoding == PlyEncoding::BinaryBigEndian;
        let fold = |acc: u64, &b: &u8| (acc << 8) | u64::from(b);
        let raw = match big {
            true => bytes.iter().fold(0, fold),
            false => bytes.iter().rev().fold(0, fold),
        };
        let shift = 64 - 8 * ty.size as u32;
        Ok(match (ty.float, ty.size) {
            (true, 4) => f64::from(f32::from_bits(raw as u32)),
            (true, _) => f64::from_bits(raw),
            // Sign-extend by moving the top bit of the value to bit 63 and back.
            (false, _) if ty.signed => (((raw << shift) as i64) >> shift) as f64,
            (false, _) => raw as f64,
        })
    }

    fn take(&mut self, len: usize) -> Msg<&'a [u8]> {
        let data: &'a [u8] = self.data;
        let end = self.pos.checked_add(len);
        let Some(bytes) = end.and_then(|end| data.get(self.pos..end)) else {
            let (pos, size) = (self.pos, data.len());
            return Err(format!(
                "the data is truncated: a value at byte offset {pos} runs past the end of the \
                 file ({size} bytes)"
            ));
        };
        self.pos += len;
        Ok(bytes)
    }

    fn ascii_value(&mut self, ty: Scalar) -> Msg<f64> {
        let rest = self.data.get(self.pos..).unwrap_or(&[]);
        let start = rest.iter().position(|b| !b.is_ascii_whitespace());
        let Some(start) = start else {
            return Err("the data ends too early: more values expected".to_string());
        };
        let tail = rest.get(start..).unwrap_or(&[]);
        let len = tail
            .iter()
            .position(u8::is_ascii_whitespace)
            .unwrap_or(tail.len());
        self.pos += start + len;
        let token = String::from_utf8_lossy(tail.get(..len).unwrap_or(&[]));
        if ty.float {
            return token
                .parse()
                .map_err(|_| format!("'{token}' is not a number"));
        }
        // i64 holds every PLY integer type; its conversion to f64 is exact for them.
        let v: i64 = token
            .parse()
            .map_err(|_| format!("'{token}' is not an integer"))?;
        Ok(v as f64)
    }

    /// Skip `n` values of type `ty`: by size in binary, one token at a time in ASCII.
    fn skip(&mut self, ty: Scalar, n: u64) -> Msg<()> {
        if self.encoding == PlyEncoding::Ascii {
            // Each token takes at least one byte, so a huge `n` fails at the end of data.
            let any = Scalar { float: true, ..ty };
            return (0..n).try_for_each(|_| self.ascii_value(any).map(drop));
        }
        let len = usize::try_from(n).ok().and_then(|n| n.checked_mul(ty.size));
        self.take(len.unwrap_or(usize::MAX)).map(drop)
    }

    /// A list length: a non-negative integer.
    fn list_len(&mut self, ty: Scalar) -> Msg<u64> {
        let v = self.value(ty)?;
        if v < 0.0 {
            return Err(format!("list length {v} is negative"));
        }
        Ok(v as u64)
    }

    fn skip_property(&mut self, kind: &Kind) -> Msg<()> {
        match *kind {
            Kind::Scalar(ty) => self.skip(ty, 1),
            Kind::List(count, item) => {
                let n = self.list_len(count)?;
                self.skip(item, n)
            }
        }
    }
}

fn record_error(element: &Element, index: u64) -> impl Fn(String) -> Error + '_ {
    move |msg| Error::invalid(format!("{} {index}", element.name), msg)
}

fn skip_element(body: &mut Body, element: &Element) -> Result<()> {
    if element.props.is_empty() {
        return Ok(()); // Records without properties take no bytes: nothing to loop over.
    }
    for i in 0..element.count {
        for p in &element.props {
            body.skip_property(&p.kind)
                .map_err(record_error(element, i))?;
        }
    }
    Ok(())
}

/// What each vertex property feeds: a coordinate slot 0..3, a normal slot 3..6, or none.
fn vertex_slots(element: &Element) -> (Vec<Option<usize>>, bool) {
    let names = ["x", "y", "z", "nx", "ny", "nz"];
    let has_normals = names[3..].iter().all(|n| find(element, n).is_some());
    let slot = |i| {
        names
            .iter()
            .position(|&n| find(element, n).is_some_and(|(j, _)| j == i))
    };
    let slots = (0..element.props.len()).map(|i| slot(i).filter(|&s| s < 3 || has_normals));
    (slots.collect(), has_normals)
}

fn read_vertices(body: &mut Body, element: &Element, mesh: &mut PolyMesh) -> Result<()> {
    if u32::try_from(element.count).is_err() {
        return Err(at_line(
            element.line,
            "more vertices than 32-bit indices can address",
        ));
    }
    // `check_sizes` bounded the count by the file size, so these reservations are too.
    let count = usize::try_from(element.count).unwrap_or(0);
    let (slots, has_normals) = vertex_slots(element);
    mesh.positions = Vec::with_capacity(count.saturating_mul(3));
    let mut normals = Vec::with_capacity(if has_normals {
        count.saturating_mul(3)
    } else {
        0
    });
    for i in 0..element.count {
        let mut record = [0.0f64; 6];
        for (p, slot) in element.props.iter().zip(&slots) {
            let err = record_error(element, i);
            match (slot.and_then(|s| record.get_mut(s)), &p.kind) {
                (Some(value), Kind::Scalar(ty)) => *value = body.value(*ty).map_err(err)?,
                _ => body.skip_property(&p.kind).map_err(err)?,
            }
        }
        mesh.positions.extend_from_slice(&record[..3]);
        if has_normals {
            normals.extend_from_slice(&record[3..]);
        }
    }
    mesh.normals = has_normals.then_some(normals);
    Ok(())
}

fn read_faces(body: &mut Body, element: &Element, mesh: &mut PolyMesh) -> Result<()> {
    let list = face_list(element).map(|(j, _)| j);
    mesh.face_sizes = Vec::with_capacity(usize::try_from(element.count).unwrap_or(0));
    for i in 0..element.count {
        let err = record_error(element, i);
        for (j, p) in element.props.iter().enumerate() {
            match &p.kind {
                Kind::List(count, item) if Some(j) == list => {
                    read_face(body, *count, *item, mesh).map_err(&err)?;
                }
                kind => body.skip_property(kind).map_err(&err)?,
            }
        }
    }
    Ok(())
}

fn read_face(body: &mut Body, count: Scalar, item: Scalar, mesh: &mut PolyMesh) -> Msg<()> {
    let n = body.list_len(count)?;
    if n < 3 {
        return Err(format!("face has {n} vertices; a face needs at least 3"));
    }
    // No reservation from `n`: every index read consumes input, so growth is bounded.
    for _ in 0..n {
        let v = body.value(item)?;
        if v < 0.0 {
            return Err(format!("vertex index {v} is negative"));
        }
        if v > f64::from(u32::MAX) {
            return Err(format!("vertex index {v} does not fit in 32 bits"));
        }
        mesh.face_vertices.push(v as u32);
    }
    // A list count type is at most 32 bits wide, so `n` fits in u32.
    mesh.face_sizes.push(u32::try_from(n).unwrap_or(u32::MAX));
    Ok(())
}

/// Faces may precede vertices in a PLY file, so indices are checked once both are read.
fn check_face_indices(mesh: &PolyMesh) -> Result<()> {
    let vertex_count = mesh.vertex_count();
    for (f, face) in mesh.faces().enumerate() {
        if let Some(&v) = face.iter().find(|&&v| v as usize >= vertex_count) {
            return Err(Error::invalid(
                format!("face {f}"),
                format!("vertex index {v} out of range (the file has {vertex_count} vertices)"),
            ));
        }
    }
    Ok(())
}
