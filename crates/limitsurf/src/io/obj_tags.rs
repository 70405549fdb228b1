//! OpenSubdiv's tag lines in OBJ files, as its regression shapes write them:
//! `t NAME I/F/S ints… floats… strings…`.
//!
//! | tag | ints | floats | strings |
//! |---|---|---|---|
//! | `crease` | vertex pairs (a, b), (c, d), … (0-based) | one sharpness per pair, or one for all | |
//! | `corner` | vertices | one sharpness per vertex, or one for all | |
//! | `hole` | faces (0-based) | | |
//! | `interpolateboundary` | 0 none, 1 edge-and-corner, 2 edge-only | | |
//! | `creasemethod` | | | `normal` (uniform) or `chaikin` |
//! | `smoothtriangles` | | | `catmark` or `smooth` |
//!
//! Negative sharpness reads as 0 (smooth), as OpenSubdiv's harness reads it. The two
//! face-varying tags (`facevaryinginterpolateboundary`, `facevaryingpropagatecorners`)
//! are accepted and change nothing: they govern face-varying data, which limitsurf does
//! not read yet. Any other tag (hierarchical edits among them) is an error naming the
//! line.

use crate::mesh::{
    BoundaryInterpolation, Corner, Crease, CreaseMethod, SubdivisionTags, TriangleSubdivision,
};
use crate::{Error, Result};
use std::io::Write;

/// Read one `t` line (without the `t`) into `tags`. `n` is the line number for errors.
pub(super) fn read_tag<'a>(
    n: usize,
    mut tokens: impl Iterator<Item = &'a str>,
    tags: &mut SubdivisionTags,
) -> Result<()> {
    let err = |why: String| Error::invalid(format!("line {n}"), why);
    let name = tokens
        .next()
        .ok_or_else(|| err("a tag line needs a name".into()))?;
    let counts = tokens.next().ok_or_else(|| {
        err(format!(
            "tag {name} needs its argument counts (ints/floats/strings)"
        ))
    })?;
    let parsed: Vec<usize> = counts
        .split('/')
        .map(|c| c.parse::<usize>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| {
            err(format!(
                "tag {name}: argument counts '{counts}' are not i/f/s"
            ))
        })?;
    let [ni, nf, ns] = parsed[..] else {
        return Err(err(format!(
            "tag {name}: argument counts '{counts}' are not i/f/s"
        )));
    };
    let rest: Vec<&str> = tokens.collect();
    let announced = ni.checked_add(nf).and_then(|x| x.checked_add(ns));
    if announced != Some(rest.len()) {
        return Err(err(format!(
            "tag {name} announces {} arguments but has {}",
            announced.map_or_else(|| "too many".to_string(), |a| a.to_string()),
            rest.len()
        )));
    }
    let ints: Vec<i64> = rest[..ni]
        .iter()
        .map(|t| {
            t.parse::<i64>()
                .map_err(|_| err(format!("tag {name}: '{t}' is not an integer")))
        })
        .collect::<Result<_>>()?;
    let floats: Vec<f32> = rest[ni..ni + nf]
        .iter()
        .map(|t| match t.parse::<f32>() {
            Ok(x) if !x.is_nan() => Ok(x.max(0.0)),
            _ => Err(err(format!("tag {name}: '{t}' is not a number"))),
        })
        .collect::<Result<_>>()?;
    let strings = &rest[ni + nf..];
    let index = |i: i64| -> Result<u32> {
        u32::try_from(i).map_err(|_| err(format!("tag {name}: index {i} is out of range")))
    };
    let sharpness = |k: usize, count: usize| -> Result<f32> {
        match floats.len() {
            1 => Ok(floats[0]),
            m if m == count => Ok(floats[k]),
            m => Err(err(format!(
                "tag {name} has {m} sharpness values for {count} elements; give one or {count}"
            ))),
        }
    };
    let one_int = || -> Result<i64> {
        match ints[..] {
            [v] if nf == 0 && ns == 0 => Ok(v),
            _ => Err(err(format!("tag {name} takes one integer"))),
        }
    };
    let one_string = || -> Result<&str> {
        match strings {
            [s] if ni == 0 && nf == 0 => Ok(*s),
            _ => Err(err(format!("tag {name} takes one string"))),
        }
    };
    match name {
        "crease" => {
            if ni < 2 || ni % 2 != 0 || ns != 0 {
                return Err(err(
                    "tag crease takes vertex pairs and their sharpness".into()
                ));
            }
            let pairs = ni / 2;
            for k in 0..pairs {
                tags.creases.push(Crease {
                    vertices: [index(ints[2 * k])?, index(ints[2 * k + 1])?],
                    sharpness: sharpness(k, pairs)?,
                });
            }
        }
        "corner" => {
            if ni == 0 || ns != 0 {
                return Err(err("tag corner takes vertices and their sharpness".into()));
            }
            for (k, &v) in ints.iter().enumerate() {
                tags.corners.push(Corner {
                    vertex: index(v)?,
                    sharpness: sharpness(k, ni)?,
                });
            }
        }
        "hole" => {
            if nf != 0 || ns != 0 {
                return Err(err("tag hole takes face indices only".into()));
            }
            for &f in &ints {
                tags.holes.push(index(f)?);
            }
        }
        "interpolateboundary" => {
            tags.rules.boundary = Some(match one_int()? {
                0 => BoundaryInterpolation::None,
                1 => BoundaryInterpolation::EdgeAndCorner,
                2 => BoundaryInterpolation::EdgeOnly,
                v => return Err(err(format!("interpolateboundary {v}: expected 0, 1 or 2"))),
            });
        }
        "creasemethod" => {
            tags.rules.crease_method = Some(match one_string()? {
                "normal" => CreaseMethod::Uniform,
                "chaikin" => CreaseMethod::Chaikin,
                s => {
                    return Err(err(format!(
                        "creasemethod '{s}': expected normal or chaikin"
                    )))
                }
            });
        }
        "smoothtriangles" => {
            tags.rules.triangles = Some(match one_string()? {
                "catmark" => TriangleSubdivision::CatmullClark,
                "smooth" => TriangleSubdivision::Smooth,
                s => {
                    return Err(err(format!(
                        "smoothtriangles '{s}': expected catmark or smooth"
                    )))
                }
            });
        }
        "facevaryinginterpolateboundary" | "facevaryingpropagatecorners" => {}
        other => {
            return Err(Error::Unsupported(format!(
                "line {n}: tag '{other}' is not supported (limitsurf reads crease, corner, \
                 hole, interpolateboundary, creasemethod and smoothtriangles)"
            )))
        }
    }
    Ok(())
}

/// Write `tags` as `t` lines (one per crease, corner and hole, then the rules).
pub(super) fn write_tags(tags: &SubdivisionTags, w: &mut impl Write) -> std::io::Result<()> {
    for c in &tags.creases {
        let [a, b] = c.vertices;
        writeln!(w, "t crease 2/1/0 {a} {b} {}", c.sharpness)?;
    }
    for c in &tags.corners {
        writeln!(w, "t corner 1/1/0 {} {}", c.vertex, c.sharpness)?;
    }
    for f in &tags.holes {
        writeln!(w, "t hole 1/0/0 {f}")?;
    }
    let r = &tags.rules;
    if let Some(b) = r.boundary {
        writeln!(w, "t interpolateboundary 1/0/0 {}", b.tag_code())?;
    }
    if let Some(m) = r.crease_method {
        writeln!(w, "t creasemethod 0/0/1 {}", m.tag_name())?;
    }
    if let Some(t) = r.triangles {
        writeln!(w, "t smoothtriangles 0/0/1 {}", t.tag_name())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(line: &str) -> Result<SubdivisionTags> {
        let mut tags = SubdivisionTags::default();
        read_tag(7, line.split_ascii_whitespace(), &mut tags)?;
        Ok(tags)
    }

    #[test]
    fn reads_every_tag_and_writes_it_back() {
        let t = read("crease 4/2/0 0 1 1 2 2.5 10").unwrap();
        assert_eq!(t.creases[1].vertices, [1, 2]);
        assert_eq!(t.creases[1].sharpness, 10.0);
        assert_eq!(
            read("crease 4/1/0 0 1 1 2 1.4").unwrap().creases[1].sharpness,
            1.4f32
        );
        assert_eq!(
            read("corner 2/1/0 3 4 -2").unwrap().corners[1].sharpness,
            0.0
        );
        assert_eq!(read("hole 2/0/0 5 6").unwrap().holes, vec![5, 6]);
        assert_eq!(
            read("interpolateboundary 1/0/0 0").unwrap().rules.boundary,
            Some(BoundaryInterpolation::None)
        );
        assert_eq!(
            read("creasemethod 0/0/1 chaikin")
                .unwrap()
                .rules
                .crease_method,
            Some(CreaseMethod::Chaikin)
        );
        assert_eq!(
            read("smoothtriangles 0/0/1 smooth")
                .unwrap()
                .rules
                .triangles,
            Some(TriangleSubdivision::Smooth)
        );
        let mut all = read("crease 2/1/0 0 1 2.5").unwrap();
        all.corners.push(Corner {
            vertex: 3,
            sharpness: 1.4,
        });
        all.holes.push(2);
        all.rules.boundary = Some(BoundaryInterpolation::EdgeAndCorner);
        all.rules.crease_method = Some(CreaseMethod::Chaikin);
        all.rules.triangles = Some(TriangleSubdivision::Smooth);
        let mut text = Vec::new();
        write_tags(&all, &mut text).unwrap();
        let mut again = SubdivisionTags::default();
        for line in String::from_utf8(text).unwrap().lines() {
            let mut tokens = line.split_ascii_whitespace();
            assert_eq!(tokens.next(), Some("t"));
            read_tag(1, tokens, &mut again).unwrap();
        }
        assert_eq!(again, all);
    }

    #[test]
    fn bad_tags_name_the_line() {
        for (line, expect) in [
            ("vertexedit 1/0/0 3", "not supported"),
            ("crease 3/1/0 0 1 2 1.0", "vertex pairs"),
            ("crease 2/1/0 0 1", "announces 3"),
            ("crease 4/3/0 0 1 1 2 1 2 3", "3 sharpness values"),
            ("crease 2/1/0 0 -1 1.0", "out of range"),
            ("corner 1/1/0 0 nan", "not a number"),
            ("interpolateboundary 1/0/0 7", "expected 0, 1 or 2"),
            ("creasemethod 0/0/1 fancy", "normal or chaikin"),
            ("hole x/0/0", "not i/f/s"),
            ("hole 18446744073709551615/1/0 3", "announces too many"),
        ] {
            let e = read(line).unwrap_err().to_string();
            assert!(e.contains(expect), "{line}: {e}");
            assert!(e.contains("line 7"), "{line}: {e}");
        }
    }
}
