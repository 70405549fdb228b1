//! Standard Catmull-Clark against OpenSubdiv 3.5 (`SCHEME_CATMARK`), on the whole asset
//! suite, levels 1–4, both boundary rules: refined positions, refined faces and limit
//! positions agree to 1e-12 relative; limit normals agree in direction except at
//! boundary vertices with more than two faces, where OpenSubdiv's cross tangent is not
//! an eigenvector of its own rules (the difference is printed).

mod common;

use common::oracle::{match_points, max_rel_diff, oracle_refine, require_oracle, same_faces};
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{BoundaryInterpolation, CatmullClark};

const TOL: f64 = 1e-12;
const LEVELS: usize = 4;

fn points(flat: &[f64]) -> Vec<[f64; 3]> {
    flat.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect()
}

fn faces_of(mesh: &PolyMesh) -> Vec<Vec<u32>> {
    mesh.faces().map(|f| f.to_vec()).collect()
}

fn angle(a: [f64; 3], b: [f64; 3]) -> f64 {
    let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt().atan2(dot)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Compare every level of one mesh under one boundary rule; returns the worst
/// differences (position, limit, normal angle, normal angle at boundary vertices with
/// more than two faces).
fn compare(name: &str, mesh: &PolyMesh, boundary: BoundaryInterpolation) -> [f64; 4] {
    let options = RefineOptions::default().with_boundary(boundary);
    let topology = Topology::new(mesh).unwrap();
    let plan = RefinementPlan::new(&topology, &CatmullClark, LEVELS, &options).unwrap();
    let ours = plan.refine_all(&mesh.positions).unwrap();
    let theirs = oracle_refine(
        &points(&mesh.positions),
        &faces_of(mesh),
        LEVELS as u32,
        boundary.name(),
    )
    .unwrap_or_else(|e| panic!("{name}: oracle failed: {e}"));
    let mut worst = [0.0f64; 4];
    for level in 1..=LEVELS {
        let what = format!("{name} ({}) level {level}", boundary.name());
        let osd = &theirs[level - 1];
        let our_pos = points(&ours[level]);
        let map =
            match_points(&our_pos, &osd.positions, TOL).unwrap_or_else(|e| panic!("{what}: {e}"));
        worst[0] = worst[0].max(max_rel_diff(&our_pos, &osd.positions, &map));
        let level_topology = plan.topology(level);
        let our_faces: Vec<Vec<u32>> = (0..level_topology.face_count())
            .map(|f| level_topology.face(f).to_vec())
            .collect();
        same_faces(&our_faces, &osd.faces, &map).unwrap_or_else(|e| panic!("{what}: {e}"));
        let frame = LimitPlan::new(level_topology, &CatmullClark, &options)
            .unwrap()
            .apply(&ours[level])
            .unwrap();
        let our_limit = points(&frame.positions);
        let reordered: Vec<[f64; 3]> = map.iter().map(|&j| osd.limit[j]).collect();
        let identity: Vec<usize> = (0..map.len()).collect();
        let d = max_rel_diff(&our_limit, &reordered, &identity);
        assert!(d <= TOL, "{what}: limit positions differ by {d:e}");
        worst[1] = worst[1].max(d);
        let normals = points(&frame.normals);
        for (v, &j) in map.iter().enumerate() {
            let a = angle(normals[v], cross(osd.tan1[j], osd.tan2[j]));
            let faces = level_topology.ring(v).face_count();
            if level_topology.is_boundary_vertex(v) && faces > 2 {
                // OpenSubdiv's cross tangent here is Biermann et al.'s, made for their
                // modified boundary rules; ours is the exact eigenvector of the rules
                // both apply. Report the difference, do not require agreement.
                worst[3] = worst[3].max(a);
                continue;
            }
            assert!(a < 1e-10, "{what}: vertex {v} normal differs by {a:e} rad");
            worst[2] = worst[2].max(a);
        }
    }
    assert!(
        worst[0] <= TOL,
        "{name}: refined positions differ by {:e}",
        worst[0]
    );
    worst
}

#[test]
fn asset_suite_matches_opensubdiv() {
    if require_oracle().is_none() {
        return;
    }
    for (name, mesh) in limitsurf::shapes::asset_suite() {
        let topology = Topology::new(&mesh).unwrap();
        let mut rules = vec![BoundaryInterpolation::EdgeOnly];
        if !topology.is_closed() {
            rules.push(BoundaryInterpolation::EdgeAndCorner);
        }
        for boundary in rules {
            let worst = compare(&name, &mesh, boundary);
            eprintln!(
                "{name:>17} {:>15}: positions {:.1e}  limit {:.1e}  normals {:.1e} rad  \
                 (boundary with >2 faces: {:.1e} rad)",
                boundary.name(),
                worst[0],
                worst[1],
                worst[2],
                worst[3]
            );
        }
    }
}
