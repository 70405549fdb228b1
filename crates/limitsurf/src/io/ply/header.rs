//! The PLY header: formats, elements, properties, and the size checks made before any
//! record is read.

use super::PlyEncoding;
use crate::{Error, Result};

/// A PLY scalar type: its width in bytes and how its bits are read.
#[derive(Clone, Copy, PartialEq)]
pub(super) struct Scalar {
    pub(super) size: usize,
    pub(super) float: bool,
    pub(super) signed: bool,
}

pub(super) const fn float(size: usize) -> Scalar {
    Scalar {
        size,
        float: true,
        signed: true,
    }
}

pub(super) const fn int(size: usize, signed: bool) -> Scalar {
    Scalar {
        size,
        float: false,
        signed,
    }
}

/// Every PLY type name, old and sized style, with its layout.
pub(super) const TYPES: [(&str, &str, Scalar); 8] = [
    ("char", "int8", int(1, true)),
    ("uchar", "uint8", int(1, false)),
    ("short", "int16", int(2, true)),
    ("ushort", "uint16", int(2, false)),
    ("int", "int32", int(4, true)),
    ("uint", "uint32", int(4, false)),
    ("float", "float32", float(4)),
    ("double", "float64", float(8)),
];

pub(super) enum Kind {
    Scalar(Scalar),
    /// A list: its count type, then its item type.
    List(Scalar, Scalar),
}

pub(super) struct Property {
    pub(super) name: String,
    pub(super) kind: Kind,
    pub(super) line: usize,
}

pub(super) struct Element {
    pub(super) name: String,
    pub(super) count: u64,
    pub(super) props: Vec<Property>,
    pub(super) line: usize,
}

pub(super) struct Header {
    pub(super) encoding: PlyEncoding,
    pub(super) elements: Vec<Element>,
    pub(super) body_start: usize,
    /// `comment limitsurf …` lines: (line number, the words after `limitsurf`).
    pub(super) rules: Vec<(usize, Vec<String>)>,
}

pub(super) fn at_line(n: usize, msg: impl Into<String>) -> Error {
    Error::invalid(format!("line {n}"), msg)
}

/// Parse the header up to and including `end_header` and its line break.
pub(super) fn parse_header(bytes: &[u8]) -> Result<Header> {
    let (mut pos, mut encoding, mut elements) = (0, None, Vec::<Element>::new());
    let mut rules = Vec::new();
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
            Some("comment") if tokens.get(1) == Some(&"limitsurf") && tokens.len() > 2 => {
                rules.push((n, tokens[2..].iter().map(|t| t.to_string()).collect()));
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
        rules,
    })
}

pub(super) fn parse_format(n: usize, tokens: &[&str]) -> Result<PlyEncoding> {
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

pub(super) fn parse_element(n: usize, tokens: &[&str], seen: &[Element]) -> Result<Element> {
    let [_, name, count] = tokens else {
        return Err(at_line(n, "expected 'element <name> <count>'"));
    };
    let count: u64 = count
        .parse()
        .map_err(|_| at_line(n, format!("element count '{count}' is not a valid count")))?;
    if matches!(*name, "vertex" | "face" | "crease") && seen.iter().any(|e| e.name == *name) {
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

pub(super) fn parse_property(n: usize, tokens: &[&str]) -> Result<Property> {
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

pub(super) fn find<'a>(element: &'a Element, name: &str) -> Option<(usize, &'a Property)> {
    let mut props = element.props.iter().enumerate();
    props.find(|(_, p)| p.name == name)
}

/// The `vertex` element needs scalar x, y, z; the `face` element an integer index list.
pub(super) fn check_element(element: &Element) -> Result<()> {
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
    } else if element.name == "crease" {
        for name in ["vertex1", "vertex2", "sharpness"] {
            match find(element, name) {
                Some((_, p)) if matches!(p.kind, Kind::List(..)) => {
                    return Err(at_line(
                        p.line,
                        format!("crease '{name}' must not be a list"),
                    ));
                }
                None => {
                    let msg = format!("element 'crease' has no '{name}' property");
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

pub(super) fn face_list(element: &Element) -> Option<(usize, &Property)> {
    let list = |name| find(element, name).filter(|(_, p)| matches!(p.kind, Kind::List(..)));
    list("vertex_indices").or_else(|| list("vertex_index"))
}

/// Refuse counts that the remaining bytes cannot hold, so that no later reservation or
/// loop can be driven by a made-up count. A binary record takes at least its scalars and
/// list counts; an ASCII record at least one digit and one separator per property.
pub(super) fn check_sizes(header: &Header, remaining: usize) -> Result<()> {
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
