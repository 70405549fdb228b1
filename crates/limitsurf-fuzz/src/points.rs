//! The eval point parser target.

use limitsurf::io::parse_points;
use std::fmt::Write;

/// Text for `limitsurf eval --points`: parse, and on success check the line numbers,
/// that every parameter is finite, and that the points written back parse the same.
pub fn points(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let Ok((points, lines)) = parse_points(&text, "fuzz") else {
        return;
    };
    assert_eq!(points.len(), lines.len(), "one line number per point");
    let line_count = text.lines().count();
    let mut previous = 0;
    for &line in &lines {
        assert!(
            line > previous && line <= line_count,
            "line {line} after {previous} of {line_count}"
        );
        previous = line;
    }
    assert!(
        points.iter().all(|p| p.1.is_finite() && p.2.is_finite()),
        "non-finite parameter accepted"
    );
    let mut again = String::new();
    for (face, u, v) in &points {
        let _ = writeln!(again, "{face} {u:?} {v:?}");
    }
    let (back, _) = parse_points(&again, "again")
        .unwrap_or_else(|e| panic!("points written back do not parse: {e}"));
    let same = |a: &(usize, f64, f64), b: &(usize, f64, f64)| {
        a.0 == b.0 && a.1.to_bits() == b.1.to_bits() && a.2.to_bits() == b.2.to_bits()
    };
    assert!(
        back.len() == points.len() && back.iter().zip(&points).all(|(a, b)| same(a, b)),
        "points changed on the way back: {points:?} became {back:?}"
    );
}
