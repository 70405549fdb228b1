//! Subdivision tags of a cage, as OpenSubdiv reads them: semi-sharp and infinitely sharp
//! creases on edges, corners on vertices, holes on faces, and the rules a file names.
//!
//! Sharpness is an `f32`, as in OpenSubdiv: a file's 1.4 is 1.39999998, and the
//! refinement decrements and averages sharpness in `f32` arithmetic exactly as
//! OpenSubdiv does, so refined points agree with it to rounding. Sharpness ≤ 0 is
//! smooth; ≥ [`INFINITELY_SHARP`] (10) is infinitely sharp.

/// Sharpness at or above which a crease or corner never decays.
pub const INFINITELY_SHARP: f32 = 10.0;

/// A sharp edge, named by its two end vertices (either order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crease {
    /// The edge's end vertices.
    pub vertices: [u32; 2],
    /// Its sharpness (≤ 0 smooth, ≥ 10 infinitely sharp).
    pub sharpness: f32,
}

/// A sharp vertex.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// The vertex.
    pub vertex: u32,
    /// Its sharpness (≤ 0 smooth, ≥ 10 infinitely sharp).
    pub sharpness: f32,
}

/// How boundary vertices are interpolated (OpenSubdiv's `VtxBoundaryInterpolation`).
/// Under every rule boundary edges are infinitely sharp.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BoundaryInterpolation {
    /// Boundary faces have no limit surface: every face at a boundary vertex becomes a
    /// hole unless all the boundary edges at that vertex are tagged infinitely sharp.
    /// OpenSubdiv's `Sdc::Options` default (`VTX_BOUNDARY_NONE`).
    None,
    /// Every boundary vertex follows the crease rule, including vertices with a single
    /// face. limitsurf's default, and what OpenSubdiv's regression shapes use where a
    /// file names no rule.
    #[default]
    EdgeOnly,
    /// As `EdgeOnly`, and boundary vertices with a single face are corners: they stay
    /// where they are.
    EdgeAndCorner,
}

impl BoundaryInterpolation {
    /// Parse the CLI spelling: `none`, `edge-only` or `edge-and-corner`.
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "none" => Some(Self::None),
            "edge-only" => Some(Self::EdgeOnly),
            "edge-and-corner" => Some(Self::EdgeAndCorner),
            _ => None,
        }
    }

    /// The CLI spelling.
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::EdgeOnly => "edge-only",
            Self::EdgeAndCorner => "edge-and-corner",
        }
    }

    /// The value of OpenSubdiv's `interpolateboundary` tag: 0, 1 or 2.
    pub fn tag_code(self) -> u8 {
        match self {
            Self::None => 0,
            Self::EdgeAndCorner => 1,
            Self::EdgeOnly => 2,
        }
    }
}

/// How semi-sharp creases decay from level to level (OpenSubdiv's `CreasingMethod`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CreaseMethod {
    /// Sharpness drops by 1 per level (`CREASE_UNIFORM`, the default).
    #[default]
    Uniform,
    /// Chaikin's rule: a child edge keeps ¾ of its sharpness and ¼ of the average of the
    /// other semi-sharp edges at its end, less 1 (`CREASE_CHAIKIN`).
    Chaikin,
}

impl CreaseMethod {
    /// Parse the CLI spelling: `uniform` or `chaikin`.
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "uniform" => Some(Self::Uniform),
            "chaikin" => Some(Self::Chaikin),
            _ => None,
        }
    }

    /// The CLI spelling.
    pub fn name(self) -> &'static str {
        match self {
            Self::Uniform => "uniform",
            Self::Chaikin => "chaikin",
        }
    }

    /// The value of OpenSubdiv's `creasemethod` tag: `normal` or `chaikin`.
    pub fn tag_name(self) -> &'static str {
        match self {
            Self::Uniform => "normal",
            Self::Chaikin => "chaikin",
        }
    }
}

/// The edge rule next to triangles (OpenSubdiv's `TriangleSubdivision`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TriangleSubdivision {
    /// Catmull-Clark's edge rule everywhere (`TRI_SUB_CATMARK`, the default).
    #[default]
    CatmullClark,
    /// A smooth edge next to one or two triangles weights each triangle's face point
    /// 0.47 instead of 0.25 (`TRI_SUB_SMOOTH`), which rounds triangles out better.
    Smooth,
}

impl TriangleSubdivision {
    /// Parse the CLI spelling: `catmull-clark` or `smooth`.
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "catmull-clark" | "catmark" => Some(Self::CatmullClark),
            "smooth" => Some(Self::Smooth),
            _ => None,
        }
    }

    /// The CLI spelling.
    pub fn name(self) -> &'static str {
        match self {
            Self::CatmullClark => "catmull-clark",
            Self::Smooth => "smooth",
        }
    }

    /// The value of OpenSubdiv's `smoothtriangles` tag: `catmark` or `smooth`.
    pub fn tag_name(self) -> &'static str {
        match self {
            Self::CatmullClark => "catmark",
            Self::Smooth => "smooth",
        }
    }
}

/// The rules a file names (OBJ `t interpolateboundary`, `t creasemethod`,
/// `t smoothtriangles`); `None` where it names none, so that the command line or the
/// caller's options decide.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FileRules {
    /// The boundary rule.
    pub boundary: Option<BoundaryInterpolation>,
    /// The crease method.
    pub crease_method: Option<CreaseMethod>,
    /// The triangle rule.
    pub triangles: Option<TriangleSubdivision>,
    /// The face-varying rule (given on the command line; no file format names it).
    pub fvar: Option<super::FvarInterpolation>,
}

/// Everything a cage says beyond its faces: sharp edges and vertices, holes, rules.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SubdivisionTags {
    /// Sharp edges. An edge named twice takes the last sharpness, as in OpenSubdiv.
    pub creases: Vec<Crease>,
    /// Sharp vertices. A vertex named twice takes the last sharpness.
    pub corners: Vec<Corner>,
    /// Faces that produce no surface (their vertices still shape the neighbours).
    pub holes: Vec<u32>,
    /// The rules the file names.
    pub rules: FileRules,
}

impl SubdivisionTags {
    /// True when no crease, corner or hole is tagged (rules aside).
    pub fn is_empty(&self) -> bool {
        self.creases.is_empty() && self.corners.is_empty() && self.holes.is_empty()
    }
}
