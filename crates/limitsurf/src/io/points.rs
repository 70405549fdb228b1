//! Parameter points `face u v`, one per line: the input of `limitsurf eval`.
//!
//! `face` is a 0-based base face, `u` and `v` finite reals (their range is the
//! evaluator's to check, against the face's size). `#` starts a comment; blank lines are
//! skipped. Errors name the line (1-based) and the field at fault.

use crate::{Error, Result};

/// Parsed `(face, u, v)` points.
pub type Points = Vec<(usize, f64, f64)>;

/// The points of `text` and the 1-based line of each; `name` (a file name) goes into
/// error messages.
pub fn parse_points(text: &str, name: &str) -> Result<(Points, Vec<usize>)> {
    let mut points = Vec::new();
    let mut lines = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let body = raw.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let bad = |msg: String| Error::invalid(format!("{name}: line {}", i + 1), msg);
        let fields: Vec<&str> = body.split_whitespace().collect();
        if fields.len() != 3 {
            return Err(bad(format!(
                "expected `face u v`, found {} field(s): {body:?}",
                fields.len()
            )));
        }
        let face: usize = fields[0]
            .parse()
            .map_err(|_| bad(format!("face {:?} is not a 0-based index", fields[0])))?;
        let coord = |s: &str| -> Result<f64> {
            match s.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(bad(format!("{s:?} is not a finite number"))),
            }
        };
        points.push((face, coord(fields[1])?, coord(fields[2])?));
        lines.push(i + 1);
    }
    Ok((points, lines))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_blank_lines_and_errors_with_their_line() {
        let (p, l) = parse_points("# header\n\n3 0.25 0.5 # a point\n0 1 0\n", "p.txt").unwrap();
        assert_eq!(p, vec![(3, 0.25, 0.5), (0, 1.0, 0.0)]);
        assert_eq!(l, vec![3, 4]);
        for (text, what) in [
            ("0 0\n", "found 2 field(s)"),
            ("0 0 0 0\n", "found 4 field(s)"),
            ("x 0 0\n", "is not a 0-based index"),
            ("-1 0 0\n", "is not a 0-based index"),
            ("0 nan 0\n", "is not a finite number"),
            ("0 0 inf\n", "is not a finite number"),
        ] {
            let e = parse_points(text, "p.txt").unwrap_err().to_string();
            assert!(e.contains("p.txt: line 1") && e.contains(what), "{e}");
        }
    }
}
