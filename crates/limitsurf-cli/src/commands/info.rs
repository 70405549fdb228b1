//! `limitsurf info MESH [--json]`.

use anyhow::Result;
use clap::Args;
use limitsurf::mesh::{MeshInfo, NonManifoldReport, Topology};
use std::path::PathBuf;

/// Arguments of `info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// Mesh file (.obj, .ply, .off).
    pub mesh: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Run `info`.
pub fn run(args: &InfoArgs) -> Result<()> {
    let mesh = limitsurf::io::read_mesh(&args.mesh)?;
    let name = args.mesh.display().to_string();
    let topology = match Topology::new(&mesh) {
        Ok(t) => t,
        Err(e) => {
            // A mesh refinement cannot use yet is still described, element by element;
            // anything else (bad indices, NaN, an empty mesh) is an error.
            let report = NonManifoldReport::of(&mesh);
            if report.is_clean() {
                return Err(e.in_file(&name).into());
            }
            return describe_non_manifold(&name, &report, &e.to_string(), args.json);
        }
    };
    let info = MeshInfo::of(&topology);
    if args.json {
        crate::say!("{}", serde_json::to_string(&info)?)?;
    } else {
        crate::outputs::print(&text(&name, &info))?;
    }
    Ok(())
}

/// `info` of a mesh that refinement refuses: its counts and why.
fn describe_non_manifold(
    name: &str,
    r: &NonManifoldReport,
    reason: &str,
    json: bool,
) -> Result<()> {
    if json {
        let mut v = serde_json::to_value(r)?;
        v["manifold"] = serde_json::json!(false);
        v["refusal"] = serde_json::json!(reason);
        crate::say!("{}", serde_json::to_string(&v)?)?;
    } else {
        crate::outputs::print(&format!(
            "{name}\n  vertices {}  faces {}  edges {}\n  not manifold: {} edges with more \
             than two faces, {} non-manifold vertices, {} degenerate faces, {} duplicate \
             faces, {} edges of inconsistent orientation\n  the manifold topology refuses it: {reason}; refine cuts it apart as OpenSubdiv does\n",
            r.vertices,
            r.faces,
            r.edges,
            r.non_manifold_edges,
            r.non_manifold_vertices,
            r.degenerate_faces,
            r.duplicate_faces,
            r.inconsistent_edges,
        ))?;
    }
    Ok(())
}

fn text(name: &str, i: &MeshInfo) -> String {
    let hist = |m: &std::collections::BTreeMap<String, usize>| {
        let mut entries: Vec<(usize, usize)> = m
            .iter()
            .filter_map(|(k, v)| k.parse().ok().map(|k| (k, *v)))
            .collect();
        entries.sort_unstable();
        entries
            .iter()
            .map(|(k, v)| format!("{k}: {v}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let genus = i.genus.map(|g| format!(", genus {g}")).unwrap_or_default();
    let tags = if i.sharp_edges + i.sharp_vertices + i.holes > 0 {
        format!(
            "  tags         {} sharp edges ({} infinitely sharp), {} sharp vertices, {} holes\n",
            i.sharp_edges, i.infinitely_sharp_edges, i.sharp_vertices, i.holes
        )
    } else {
        String::new()
    };
    let body = format!(
        "{name}\n  vertices {}  faces {}  edges {}\n  face sizes   {}\n  valences     {}\n  \
         boundary     {} edges, {} vertices ({} with other than 2 faces)\n  \
         extraordinary {} (interior vertices of valence other than 4)\n  \
         {}, manifold, {} component(s), Euler characteristic {}{genus}\n",
        i.vertices,
        i.faces,
        i.edges,
        hist(&i.face_sizes),
        hist(&i.valences),
        i.boundary_edges,
        i.boundary_vertices,
        i.irregular_boundary_vertices,
        i.extraordinary_vertices,
        if i.closed { "closed" } else { "open" },
        i.components,
        i.euler_characteristic,
    );
    body + &tags
}
