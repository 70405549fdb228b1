//! Reading the cage of the surface commands (`eval`, `tessellate`, `compare`, `render`)
//! with its rules: the file's tags and rules, overridden by `--boundary`,
//! `--crease-method` and `--triangles`.

use anyhow::Result;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::RefineOptions;
use std::path::Path;

/// The rules a command line may name; each unset one is the file's, else the default.
#[derive(Debug, clap::Args)]
pub struct RuleArgs {
    /// Boundary rule: none, edge-only or edge-and-corner. Default: the file's
    /// `t interpolateboundary` tag, else edge-only.
    #[arg(long)]
    pub boundary: Option<String>,
    /// How semi-sharp creases decay: uniform or chaikin. Default: the file's
    /// `t creasemethod` tag, else uniform.
    #[arg(long)]
    pub crease_method: Option<String>,
    /// Edge rule next to triangles: catmull-clark or smooth. Default: the file's
    /// `t smoothtriangles` tag, else catmull-clark.
    #[arg(long)]
    pub triangles: Option<String>,
    /// How texture coordinates (OBJ `vt`) are interpolated along seams and
    /// boundaries, OpenSubdiv's face-varying rules: none, corners-only,
    /// corners-plus1, corners-plus2, boundaries or all. Default: boundaries
    /// (OpenSubdiv's).
    #[arg(long)]
    pub fvar: Option<String>,
}

impl RuleArgs {
    /// The rules given (checked), unset ones `None`.
    pub fn given(&self) -> Result<limitsurf::mesh::FileRules> {
        crate::scheme_arg::parse_rules(
            self.boundary.as_deref(),
            self.crease_method.as_deref(),
            self.triangles.as_deref(),
            self.fvar.as_deref(),
        )
    }
}

/// A cage ready for the limit surface.
pub struct Cage {
    /// The mesh as read, or its manifold copy when it is non-manifold (the same faces in
    /// the same order, and the same surface: OpenSubdiv's treatment).
    pub mesh: PolyMesh,
    /// Its topology.
    pub topology: Topology,
    /// The rules: the file's, overridden by the command line's.
    pub rules: RefineOptions,
}

/// Read `path` with the rules named on the command line.
pub fn read_cage(path: &Path, rules: &RuleArgs) -> Result<Cage> {
    let given = rules.given()?;
    let name = path.display().to_string();
    crate::outputs::input(path);
    let mesh = limitsurf::io::read_mesh(path)?;
    let rules = RefineOptions::default()
        .with_file_rules(&mesh.tags.rules)
        .with_file_rules(&given);
    let (copy, topology) =
        limitsurf::mesh::manifold_topology(&mesh).map_err(|e| e.in_file(&name))?;
    let mesh = copy.unwrap_or(mesh);
    Ok(Cage {
        mesh,
        topology,
        rules,
    })
}
