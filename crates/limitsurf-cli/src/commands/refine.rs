//! `limitsurf refine MESH --levels N [--scheme S] [--boundary B] [--crease-method M]
//! [--triangles T] [--fvar F] [--limit] -o OUT`. Texture coordinates (OBJ `vt`) are
//! refined with the positions, under the face-varying rule F.

use crate::cage_arg::RuleArgs;
use crate::scheme_arg::parse_scheme;
use anyhow::Result;
use clap::Args;
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::Topology;
use limitsurf::refine::{GluedPlan, RefineOptions, RefinementPlan, ValueMesh};
use std::path::PathBuf;

/// Arguments of `refine`.
#[derive(Debug, Args)]
pub struct RefineArgs {
    /// Mesh file (.obj, .ply, .off).
    pub mesh: PathBuf,
    /// Number of uniform refinement steps.
    #[arg(long, short = 'n')]
    pub levels: usize,
    /// Subdivision scheme: catmull-clark (cc).
    #[arg(long, default_value = "catmull-clark")]
    pub scheme: String,
    #[command(flatten)]
    pub rules: RuleArgs,
    /// Push the output vertices to their limit positions and write limit normals.
    #[arg(long)]
    pub limit: bool,
    /// Output mesh file (.obj, .ply, .off, .gltf, .glb).
    #[arg(long, short = 'o')]
    pub output: PathBuf,
}

/// Run `refine`.
pub fn run(args: &RefineArgs) -> Result<()> {
    let scheme = parse_scheme(&args.scheme)?;
    let given = args.rules.given()?;
    limitsurf::io::MeshFormat::from_path(&args.output)?;
    crate::outputs::input(&args.mesh);
    let mesh = limitsurf::io::read_mesh(&args.mesh)?;
    crate::budget::check_refine(&mesh, args.levels)?;
    // The command line's rules override the file's, which override the defaults.
    let options = RefineOptions::default()
        .with_file_rules(&mesh.tags.rules)
        .with_file_rules(&given);
    let name = args.mesh.display().to_string();
    let topology = match Topology::new(&mesh) {
        Ok(t) => t,
        // A non-manifold cage is refined through its manifold copy, as OpenSubdiv would.
        Err(e) => match GluedPlan::new(&mesh, scheme.as_ref(), args.levels, &options) {
            Ok(Some(_)) if mesh.uvs.is_some() => {
                return Err(limitsurf::Error::Unsupported(format!(
                    "{name}: texture coordinates on a non-manifold cage ({e}); \
                     remove its vt lines to refine it without them"
                ))
                .into())
            }
            Ok(Some(plan)) => {
                return refine_non_manifold(args, &plan, &mesh, scheme.as_ref(), &options)
            }
            Ok(None) => return Err(e.in_file(&name).into()),
            Err(copy) => return Err(copy.in_file(&name).into()),
        },
    };
    crate::scheme_arg::warn_about_shape(scheme.as_ref(), &topology);
    crate::progress::phase(format!(
        "refining {} faces {} level(s) under {}",
        mesh.face_count(),
        args.levels,
        scheme.name()
    ));
    let plan = RefinementPlan::new(&topology, scheme.as_ref(), args.levels, &options)?;
    let mut out = plan.refine(&mesh.positions)?;
    if args.limit {
        crate::progress::phase("pushing the refined vertices to the limit");
        let level = plan.levels();
        let frame = LimitPlan::for_level(&plan, level, scheme.as_ref(), &options)?
            .apply(&plan.refine_positions(&mesh.positions)?)?;
        out.positions = frame.positions;
        out.normals = Some(frame.normals);
    }
    if let Some(values) = ValueMesh::new(&mesh, &topology, &options)? {
        crate::progress::phase(format!(
            "refining the texture coordinates (face-varying rule {})",
            options.fvar.name()
        ));
        out.uvs = Some(values.refine(scheme.as_ref(), args.levels, args.limit)?);
    }
    crate::progress::phase(format!("writing {}", args.output.display()));
    crate::outputs::file(&args.output, |temp| {
        Ok(limitsurf::io::write_mesh(temp, &out)?)
    })?;
    crate::progress::finish();
    eprintln!(
        "limitsurf: wrote {} ({} vertices, {} faces; level {}, {}{})",
        args.output.display(),
        out.vertex_count(),
        out.face_count(),
        args.levels,
        scheme.name(),
        if args.limit { ", at the limit" } else { "" }
    );
    Ok(())
}

/// `refine` of a non-manifold cage, through its manifold copy.
fn refine_non_manifold(
    args: &RefineArgs,
    plan: &GluedPlan,
    mesh: &limitsurf::mesh::PolyMesh,
    scheme: &dyn limitsurf::scheme::Scheme,
    options: &RefineOptions,
) -> Result<()> {
    crate::progress::phase(format!(
        "refining {} faces (non-manifold) {} level(s)",
        mesh.face_count(),
        args.levels
    ));
    let out = if args.limit {
        plan.limit(&mesh.positions, scheme, options)?
    } else {
        plan.refine(&mesh.positions)?
    };
    crate::outputs::file(&args.output, |temp| {
        Ok(limitsurf::io::write_mesh(temp, &out)?)
    })?;
    eprintln!(
        "limitsurf: wrote {} ({} vertices, {} faces; level {}, {}{}; a non-manifold \
         cage, its non-manifold edges and vertices infinitely sharp)",
        args.output.display(),
        out.vertex_count(),
        out.face_count(),
        args.levels,
        scheme.name(),
        if args.limit { ", at the limit" } else { "" },
    );
    Ok(())
}
