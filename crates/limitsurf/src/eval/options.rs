//! Options of an [`super::Evaluator`].

use crate::mesh::{CreaseMethod, FileRules, TriangleSubdivision};
use crate::refine::RefineOptions;
use crate::scheme::BoundaryInterpolation;

/// Options of an [`super::Evaluator`]: the refinement rules it evaluates the limit of,
/// and a bound on its isolating refinement.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct EvalOptions {
    /// Boundary rule. Default: [`BoundaryInterpolation::EdgeOnly`].
    pub boundary: BoundaryInterpolation,
    /// How semi-sharp creases decay. Default: [`CreaseMethod::Uniform`].
    pub crease_method: CreaseMethod,
    /// Rule for triangles. Default: [`TriangleSubdivision::CatmullClark`].
    pub triangles: TriangleSubdivision,
    /// Most faces the isolating refinement may make at its last level (uniform) or in
    /// one level's cut (feature-adaptive). Default: [`EvalOptions::DEFAULT_MAX_FACES`].
    pub max_faces: u64,
    /// How irregular vertices are isolated. Default: [`Isolation::Adaptive`].
    pub isolation: Isolation,
    /// Which derivatives each sample carries. Default: [`Derivatives::Second`].
    pub derivatives: Derivatives,
}

/// The derivatives an [`super::Evaluator`] computes at each point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Derivatives {
    /// Position, `du`, `dv` and the normal; `duu`, `duv` and `dvv` are NaN (so that
    /// [`super::LimitSample::curvatures`] is NaN, not the flat answer zeros would give).
    /// What a renderer or a tessellator needs, about a fifth faster on regular faces.
    First,
    /// Position, first and second derivatives and the normal.
    #[default]
    Second,
}

/// How an [`super::Evaluator`] isolates irregular vertices. Both give the same surface
/// (to rounding); they differ in memory and build time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Isolation {
    /// Refine only around the features still being separated, level by level (memory
    /// grows with the number of features). Cages with sharpness, holes, the boundary
    /// rule `none` or smooth triangles (and one-face corners under the edge-and-corner
    /// rule, which it makes sharp) are isolated uniformly all the same.
    #[default]
    Adaptive,
    /// Refine the whole cage until every irregular vertex is isolated (memory grows
    /// with the cage times 4^levels).
    Uniform,
}

impl Default for EvalOptions {
    fn default() -> Self {
        let refine = RefineOptions::default();
        EvalOptions {
            boundary: refine.boundary,
            crease_method: refine.crease_method,
            triangles: refine.triangles,
            max_faces: Self::DEFAULT_MAX_FACES,
            isolation: Isolation::default(),
            derivatives: Derivatives::default(),
        }
    }
}

impl EvalOptions {
    /// The default bound on the isolating refinement: 2²² faces, a quarter of
    /// refinement's own, because the evaluator keeps every level's topology and
    /// stencils while it isolates (and a cage with semi-sharp creases is refined
    /// uniformly until their sharpness has run out).
    pub const DEFAULT_MAX_FACES: u64 = 1 << 22;

    /// These options with boundary rule `boundary`.
    pub fn with_boundary(mut self, boundary: BoundaryInterpolation) -> Self {
        self.boundary = boundary;
        self
    }

    /// These options with crease method `method`.
    pub fn with_crease_method(mut self, method: CreaseMethod) -> Self {
        self.crease_method = method;
        self
    }

    /// These options with triangle rule `triangles`.
    pub fn with_triangles(mut self, triangles: TriangleSubdivision) -> Self {
        self.triangles = triangles;
        self
    }

    /// These options with the rules a file names (those it does not name unchanged).
    pub fn with_file_rules(self, rules: &FileRules) -> Self {
        let refine = self.refine_options().with_file_rules(rules);
        self.with_rules(&refine)
    }

    /// These options with the boundary, crease and triangle rules of `refine`.
    pub fn with_rules(mut self, refine: &RefineOptions) -> Self {
        self.boundary = refine.boundary;
        self.crease_method = refine.crease_method;
        self.triangles = refine.triangles;
        self
    }

    /// These options with at most `max_faces` faces in the isolating refinement.
    pub fn with_max_faces(mut self, max_faces: u64) -> Self {
        self.max_faces = max_faces;
        self
    }

    /// These options with isolation `isolation`.
    pub fn with_isolation(mut self, isolation: Isolation) -> Self {
        self.isolation = isolation;
        self
    }

    /// These options with derivatives `derivatives`.
    pub fn with_derivatives(mut self, derivatives: Derivatives) -> Self {
        self.derivatives = derivatives;
        self
    }

    /// The refinement the evaluator isolates with.
    pub(crate) fn refine_options(&self) -> RefineOptions {
        RefineOptions::default()
            .with_boundary(self.boundary)
            .with_crease_method(self.crease_method)
            .with_triangles(self.triangles)
            .with_max_faces(self.max_faces)
    }
}
