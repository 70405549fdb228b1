//! Per-vertex values in glTF's terms: f32, finite, normals of unit length, texture
//! coordinates with v pointing down.

use super::document::Attribute;
use crate::{Error, Result};

/// How errors name a vertex's coordinates.
pub(super) const VERTEX: (&str, &str) = ("vertex", "coordinate");

/// `values` (`width` per item) rounded to f32 as attribute `name`. A value that is not
/// finite, or too large for f32, is an error naming the item (`vertex 7`, or whatever
/// `item` is) and `what` the value is.
pub(super) fn rounded(
    name: &'static str,
    (item, what): (&str, &str),
    width: usize,
    values: impl IntoIterator<Item = f64>,
) -> Result<Attribute> {
    let mut out = Vec::new();
    for (i, x) in values.into_iter().enumerate() {
        let y = x as f32;
        if !y.is_finite() {
            let why = if x.is_finite() {
                "is too large for f32, glTF's only float type"
            } else {
                "is not finite"
            };
            return Err(Error::invalid(
                format!("{item} {}", i / width),
                format!("{what} {x} {why}"),
            ));
        }
        out.push(y);
    }
    Ok(Attribute {
        name,
        width,
        values: out,
    })
}

/// `TEXCOORD_0` from (u, v) pairs in OBJ's convention (v up): glTF's v axis points down,
/// so (u, 1 − v) is written, the flip done in f64 and then rounded.
/// `item` names what each pair belongs to in an error.
pub(super) fn texcoords(item: &str, uvs: impl IntoIterator<Item = [f64; 2]>) -> Result<Attribute> {
    let flipped = uvs.into_iter().flat_map(|[u, v]| [u, 1.0 - v]);
    rounded("TEXCOORD_0", (item, "texture coordinate"), 2, flipped)
}

/// `NORMAL` from one normal per vertex, each scaled to unit length and rounded to f32
/// (the validator checks the length of the f32 vector). A normal that is zero or not
/// finite is replaced by the area-weighted normal of the vertex's triangles (what a
/// viewer computes for a mesh without normals), or by +z for a vertex on no triangle
/// of nonzero area, so that one bad normal neither fails the file nor drops the rest.
pub(super) fn unit_normals(
    normals: &[f64],
    positions: &[f64],
    triangles: &[u32],
) -> Result<Attribute> {
    let mut out: Vec<Option<[f32; 3]>> = normals
        .chunks_exact(3)
        .map(|n| unit([n[0], n[1], n[2]]))
        .collect();
    if out.iter().any(Option::is_none) {
        let substitutes = triangle_normals(positions, triangles, out.len());
        for (n, s) in out.iter_mut().zip(substitutes) {
            *n = n.or(unit(s)).or(Some([0.0, 0.0, 1.0]));
        }
    }
    let values = out.into_iter().flat_map(|n| n.unwrap_or_default());
    Ok(Attribute {
        name: "NORMAL",
        width: 3,
        values: values.collect(),
    })
}

/// `n` scaled to unit length in f32, or `None` when it is zero or not finite.
fn unit(n: [f64; 3]) -> Option<[f32; 3]> {
    // Scaled by the largest component first, so that tiny normals do not underflow.
    // (`f64::max` skips a NaN, hence the check of every component.)
    let m = n[0].abs().max(n[1].abs()).max(n[2].abs());
    if !(n.iter().all(|x| x.is_finite()) && m > 0.0) {
        return None;
    }
    let s = n.map(|x| x / m);
    let length = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    Some(s.map(|x| (x / length) as f32))
}

/// The sum of the (area-weighted) normals of each vertex's triangles.
fn triangle_normals(positions: &[f64], triangles: &[u32], vertices: usize) -> Vec<[f64; 3]> {
    let mut sums = vec![[0.0; 3]; vertices];
    let at = |i: u32| {
        let i = i as usize * 3;
        positions
            .get(i..i + 3)
            .map_or([0.0; 3], |p| [p[0], p[1], p[2]])
    };
    for t in triangles.chunks_exact(3) {
        let n = cross(sub(at(t[1]), at(t[0])), sub(at(t[2]), at(t[0])));
        for &i in t {
            if let Some(s) = sums.get_mut(i as usize) {
                *s = [s[0] + n[0], s[1] + n[1], s[2] + n[2]];
            }
        }
    }
    sums
}

pub(super) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(super) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn length(v: &[f32]) -> f64 {
        v.iter()
            .map(|&x| f64::from(x) * f64::from(x))
            .sum::<f64>()
            .sqrt()
    }

    #[test]
    fn normals_are_unit_and_bad_ones_replaced() {
        let positions = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 5.0, 5.0, 5.0];
        let triangles = [0, 1, 2];
        let normals = [
            0.0,
            0.0,
            3.0, // scaled down
            1e-310,
            0.0,
            1e-310, // subnormal, still a direction
            0.0,
            0.0,
            0.0, // zero: the triangle's normal
            f64::NAN,
            0.0,
            1.0, // on no triangle: +z
        ];
        let a = unit_normals(&normals, &positions, &triangles).unwrap();
        for n in a.values.chunks_exact(3) {
            assert!((length(n) - 1.0).abs() < 1e-6, "{n:?}");
        }
        assert_eq!(&a.values[0..3], &[0.0, 0.0, 1.0]);
        assert!((a.values[3] - a.values[5]).abs() < 1e-7);
        assert_eq!(&a.values[6..9], &[0.0, 0.0, 1.0]);
        assert_eq!(&a.values[9..12], &[0.0, 0.0, 1.0]);
    }

    #[test]
    fn non_finite_or_huge_values_are_errors_naming_the_vertex() {
        let e = rounded("POSITION", VERTEX, 3, [0.0, 0.0, 0.0, 1.0, f64::NAN, 0.0]);
        let msg = e.err().map(|e| e.to_string()).unwrap_or_default();
        assert!(
            msg.contains("vertex 1") && msg.contains("not finite"),
            "{msg}"
        );
        let e = rounded("POSITION", VERTEX, 3, [1e300, 0.0, 0.0]);
        let msg = e.err().map(|e| e.to_string()).unwrap_or_default();
        assert!(
            msg.contains("vertex 0") && msg.contains("too large"),
            "{msg}"
        );
    }

    #[test]
    fn texture_v_is_flipped() {
        let a = texcoords("vertex", [[0.25, 0.0], [1.0, 0.75]]).unwrap();
        assert_eq!(a.values, vec![0.25, 1.0, 1.0, 0.25]);
    }
}
