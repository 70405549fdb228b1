//! Face-varying data: texture coordinates, one (u, v) per face corner, as OBJ's
//! `f v/vt` lists them and OpenSubdiv's face-varying channels hold them.
//!
//! A value may be shared by the corners of several faces (the faces are continuous in
//! UV across the edges where they share values at both ends) or not (a *seam*: the
//! faces on either side of an edge name different values at one of its ends). How
//! values along seams, at UV corners and at the cage's boundary are interpolated is
//! [`FvarInterpolation`]; `crate::refine::face_varying` refines them.

/// Texture coordinates of a mesh: `values` holds u, v per value, `indices` names the
/// value of each face corner, parallel to [`crate::mesh::PolyMesh::face_vertices`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FaceVarying {
    /// u, v of each value, `2 * value_count()` numbers.
    pub values: Vec<f64>,
    /// The value of each face corner (0-based), one per entry of `face_vertices`.
    pub indices: Vec<u32>,
}

impl FaceVarying {
    /// Number of distinct values.
    pub fn value_count(&self) -> usize {
        self.values.len() / 2
    }

    /// Value `i`.
    pub fn value(&self, i: usize) -> [f64; 2] {
        [self.values[2 * i], self.values[2 * i + 1]]
    }

    /// The value of face corner `corner` (an index into `face_vertices`).
    pub fn at_corner(&self, corner: usize) -> [f64; 2] {
        self.value(self.indices[corner] as usize)
    }
}

/// How face-varying values are interpolated where they are not continuous (OpenSubdiv's
/// `Sdc::Options::FVarLinearInterpolation`, same meanings and the same default).
///
/// Everywhere the values are continuous and away from the cage's boundary they follow
/// the vertex rules (the scheme, with the cage's creases and corners). The options
/// differ in which values along seams and boundaries are made sharp:
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum FvarInterpolation {
    /// Smooth everywhere: seams and boundaries follow the crease rule, UV corners
    /// included (`FVAR_LINEAR_NONE`).
    None,
    /// As `None`, but a value used by a single face at its vertex (a UV corner) stays
    /// put (`FVAR_LINEAR_CORNERS_ONLY`).
    CornersOnly,
    /// As `CornersOnly`, and a vertex where three or more UV regions meet, or where two
    /// meet and an infinitely sharp edge or a second seam lies inside one of them,
    /// has all its values sharp (`FVAR_LINEAR_CORNERS_PLUS1`).
    CornersPlus1,
    /// As `CornersPlus1`, and also sharpens both values where one of two is a UV corner,
    /// and values where a seam ends inside the UV region (`FVAR_LINEAR_CORNERS_PLUS2`).
    CornersPlus2,
    /// Linear along seams and boundaries: every value on them stays put and the edges
    /// between them are straight (`FVAR_LINEAR_BOUNDARIES`, OpenSubdiv's default).
    #[default]
    Boundaries,
    /// Bilinear everywhere (`FVAR_LINEAR_ALL`).
    All,
}

impl FvarInterpolation {
    /// Every option, in OpenSubdiv's order.
    pub const ALL: [FvarInterpolation; 6] = [
        Self::None,
        Self::CornersOnly,
        Self::CornersPlus1,
        Self::CornersPlus2,
        Self::Boundaries,
        Self::All,
    ];

    /// Parse the CLI spelling: `none`, `corners-only`, `corners-plus1`,
    /// `corners-plus2`, `boundaries` or `all`.
    pub fn parse(text: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|o| o.name() == text)
    }

    /// The CLI spelling.
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::CornersOnly => "corners-only",
            Self::CornersPlus1 => "corners-plus1",
            Self::CornersPlus2 => "corners-plus2",
            Self::Boundaries => "boundaries",
            Self::All => "all",
        }
    }

    /// OpenSubdiv's enumerator value (`FVAR_LINEAR_NONE` = 0 … `FVAR_LINEAR_ALL` = 5),
    /// the number OpenSubdiv's regression shapes write in `t facevaryinginterpolation`.
    pub fn code(self) -> u8 {
        Self::ALL.iter().position(|&o| o == self).unwrap_or(0) as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for o in FvarInterpolation::ALL {
            assert_eq!(FvarInterpolation::parse(o.name()), Some(o));
        }
        assert_eq!(FvarInterpolation::parse("linear"), None);
        assert_eq!(FvarInterpolation::default().code(), 4);
    }
}
