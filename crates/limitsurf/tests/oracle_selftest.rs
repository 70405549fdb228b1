//! Checks the OpenSubdiv oracle and its harness against facts that do not
//! depend on limitsurf, so a failure elsewhere can be trusted to be ours.
//! (The evaluation tests take their input meshes from `limitsurf::shapes`
//! and `limitsurf::io::write_mesh`, but compare OpenSubdiv only with itself.)

mod common;

use std::path::Path;

use common::oracle::{
    match_points, max_rel_diff, oracle_bench, oracle_eval, oracle_eval_bench, oracle_param,
    oracle_refine, require_oracle, same_faces, scratch_file, OracleLevel, TempFile,
};
use limitsurf::mesh::PolyMesh;
use limitsurf::shapes;

/// Unit cube [0,1]^3 with outward-facing counter-clockwise quads.
fn cube() -> (Vec<[f64; 3]>, Vec<Vec<u32>>) {
    let positions = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
        [0.0, 1.0, 1.0],
    ];
    let faces = vec![
        vec![0, 3, 2, 1],
        vec![4, 5, 6, 7],
        vec![0, 1, 5, 4],
        vec![1, 2, 6, 5],
        vec![2, 3, 7, 6],
        vec![3, 0, 4, 7],
    ];
    (positions, faces)
}

fn refine_cube(levels: u32) -> Option<Vec<OracleLevel>> {
    require_oracle()?;
    let (p, f) = cube();
    Some(oracle_refine(&p, &f, levels, "edge-only").expect("oracle_refine"))
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[test]
fn cube_counts_per_level() {
    let Some(levels) = refine_cube(2) else { return };
    let counts: Vec<(usize, usize)> = levels
        .iter()
        .map(|l| (l.positions.len(), l.faces.len()))
        .collect();
    assert_eq!(counts, vec![(26, 24), (98, 96)]);
    for l in &levels {
        assert_eq!(l.limit.len(), l.positions.len());
        assert_eq!(l.tan1.len(), l.positions.len());
        assert_eq!(l.tan2.len(), l.positions.len());
        assert!(l.faces.iter().all(|f| f.len() == 4));
    }
}

/// The cube's symmetry group maps level-1 vertices onto three orbits
/// (8 from corners, 12 from edges, 6 from faces); within an orbit the limit
/// points must be equidistant from the centre.  The orbits are not at the
/// same distance as each other: the Catmull-Clark limit of a cube is not a
/// sphere.
#[test]
fn cube_level1_limit_is_symmetric() {
    let Some(levels) = refine_cube(1) else { return };
    let centre = [0.5; 3];
    let mut radii: Vec<f64> = levels[0]
        .limit
        .iter()
        .map(|&p| dot(sub(p, centre), sub(p, centre)).sqrt())
        .collect();
    radii.sort_by(f64::total_cmp);
    let mut orbits: Vec<(f64, usize)> = Vec::new();
    for r in radii {
        match orbits.last_mut() {
            Some((r0, n)) if (r - *r0).abs() < 1e-12 => *n += 1,
            _ => orbits.push((r, 1)),
        }
    }
    let mut sizes: Vec<usize> = orbits.iter().map(|o| o.1).collect();
    sizes.sort_unstable();
    assert_eq!(sizes, vec![6, 8, 12], "orbits (radius, size): {orbits:?}");
}

/// Documents OpenSubdiv's tangent convention for consumers of the oracle:
/// on an outward counter-clockwise mesh, `tan1 x tan2` points outward.
#[test]
fn cube_limit_tangents_span_outward_normal() {
    let Some(levels) = refine_cube(2) else { return };
    let l = &levels[1];
    for i in 0..l.limit.len() {
        let n = cross(l.tan1[i], l.tan2[i]);
        let out = sub(l.limit[i], [0.5; 3]);
        assert!(
            dot(n, out) > 0.0,
            "vertex {i}: normal {n:?} not outward at {:?}",
            l.limit[i]
        );
    }
}

#[test]
fn refine_rejects_bad_boundary_option() {
    if require_oracle().is_none() {
        return;
    }
    let (p, f) = cube();
    let err = oracle_refine(&p, &f, 1, "bogus").unwrap_err();
    assert!(err.contains("--boundary"), "{err}");
}

/// Deterministic pseudo-random permutation so failures reproduce.
fn shuffled_indices(n: usize, seed: u64) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..n).collect();
    let mut s = seed;
    for i in (1..n).rev() {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        idx.swap(i, (s >> 33) as usize % (i + 1));
    }
    idx
}

fn grid_points(n: usize) -> Vec<[f64; 3]> {
    (0..n * n * n)
        .map(|i| [(i % n) as f64, ((i / n) % n) as f64, (i / (n * n)) as f64])
        .map(|p| [p[0] * 0.1, p[1] * 0.1 - 3.0, p[2] * 0.1 + 7.0])
        .collect()
}

#[test]
fn match_points_recovers_permutation() {
    let theirs = grid_points(20);
    let perm = shuffled_indices(theirs.len(), 42);
    let ours: Vec<[f64; 3]> = perm.iter().map(|&j| theirs[j]).collect();
    let map = match_points(&ours, &theirs, 1e-9).expect("match");
    assert_eq!(map, perm);
    assert_eq!(max_rel_diff(&ours, &theirs, &map), 0.0);
}

#[test]
fn match_points_tolerates_noise_below_tolerance() {
    let theirs = grid_points(6);
    let ours: Vec<[f64; 3]> = theirs
        .iter()
        .map(|p| [p[0] + 1e-12, p[1], p[2] - 1e-12])
        .collect();
    let map = match_points(&ours, &theirs, 1e-10).expect("match");
    assert_eq!(map, (0..theirs.len()).collect::<Vec<_>>());
    assert!(max_rel_diff(&ours, &theirs, &map) < 1e-12);
}

#[test]
fn match_points_rejects_perturbed_point() {
    let theirs = grid_points(8);
    let mut ours = theirs.clone();
    ours[17][1] += 1e-6;
    let err = match_points(&ours, &theirs, 1e-9).unwrap_err();
    assert!(
        err.contains("ours[17]") && err.contains("nearest is theirs[17]"),
        "{err}"
    );
}

#[test]
fn match_points_rejects_count_mismatch_and_collisions() {
    let theirs = grid_points(3);
    assert!(match_points(&theirs[1..], &theirs, 1e-9).is_err());
    let mut ours = theirs.clone();
    ours[5] = ours[4];
    let err = match_points(&ours, &theirs, 1e-9).unwrap_err();
    assert!(err.contains("not a bijection"), "{err}");
}

/// The grid keeps matching linear; a quadratic fallback would take minutes
/// here, so this doubles as a performance guard for 100k-vertex meshes.
#[test]
fn match_points_handles_100k_points() {
    let theirs = grid_points(50);
    let perm = shuffled_indices(theirs.len(), 7);
    let ours: Vec<[f64; 3]> = perm.iter().map(|&j| theirs[j]).collect();
    let start = std::time::Instant::now();
    let map = match_points(&ours, &theirs, 1e-9).expect("match");
    assert_eq!(map, perm);
    assert!(start.elapsed().as_secs() < 20, "took {:?}", start.elapsed());
}

#[test]
fn match_points_pairs_coincident_points() {
    let theirs = vec![[1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [0.0, 0.0, 0.0]];
    let ours = vec![[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0]];
    let mut map = match_points(&ours, &theirs, 1e-9).expect("match");
    assert_eq!(map[0], 2);
    map[1..].sort_unstable();
    assert_eq!(&map[1..], &[0, 1]);
}

#[test]
fn same_faces_accepts_rotations_and_renumbering() {
    let (_, faces) = cube();
    let map: Vec<usize> = vec![7, 6, 5, 4, 3, 2, 1, 0];
    let theirs: Vec<Vec<u32>> = faces
        .iter()
        .rev()
        .enumerate()
        .map(|(k, f)| {
            let mut g: Vec<u32> = f.iter().map(|&v| map[v as usize] as u32).collect();
            g.rotate_left(k % 4);
            g
        })
        .collect();
    same_faces(&faces, &theirs, &map).expect("rotated faces must match");
}

#[test]
fn same_faces_rejects_reversed_face() {
    let (_, faces) = cube();
    let identity: Vec<usize> = (0..8).collect();
    let mut theirs = faces.clone();
    theirs[3].reverse();
    let err = same_faces(&faces, &theirs, &identity).unwrap_err();
    assert!(err.contains("[1, 2, 6, 5]"), "{err}");
}

#[test]
fn same_faces_counts_duplicates() {
    let identity: Vec<usize> = (0..4).collect();
    let ours = vec![vec![0, 1, 2], vec![0, 1, 2]];
    let theirs = vec![vec![0, 1, 2], vec![1, 2, 3]];
    assert!(same_faces(&ours, &theirs, &identity).is_err());
}

#[test]
fn bench_reports_json() {
    if require_oracle().is_none() {
        return;
    }
    let (p, f) = cube();
    let json = oracle_bench(&p, &f, 4, 3, "edge-only").expect("bench");
    for key in [
        "topology_seconds",
        "stencil_table_seconds",
        "interpolate_seconds",
        "stencil_eval_seconds",
    ] {
        assert!(json.contains(key), "{key} missing from {json}");
    }
    assert!(
        json.contains("\"vertices_out\": 1538") && json.contains("\"faces_out\": 1536"),
        "{json}"
    );
    assert!(json.contains("\"reps\": 3"), "{json}");
}

// ------------------------------------------------------------ evaluation ---

/// `mesh` as an OBJ file in the oracle's scratch directory, written by our
/// own writer.
fn write_mesh_obj(mesh: &PolyMesh) -> TempFile {
    let file = scratch_file("mesh", "obj").expect("scratch file");
    limitsurf::io::write_mesh(&file.0, mesh).expect("write_mesh");
    file
}

fn positions(mesh: &PolyMesh) -> Vec<[f64; 3]> {
    (0..mesh.vertex_count()).map(|v| mesh.position(v)).collect()
}

fn faces(mesh: &PolyMesh) -> Vec<Vec<u32>> {
    mesh.faces().map(<[u32]>::to_vec).collect()
}

/// Largest component difference relative to `max(1, max |component| of b)`.
fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / scale)
        .fold(0.0, f64::max)
}

/// One point per corner of every child face of the first refinement, with
/// the level-1 vertex whose limit position OpenSubdiv must reproduce there.
/// OpenSubdiv numbers the children of face `f` consecutively from the sum of
/// the sizes of the faces before it; child `i` is the quad at corner `i`.
/// Its vertex order differs by face size (checked below):
/// - quads: rotated to keep the parent's orientation, so corner `k` of
///   child `i` is at `(c_i + c_k) / 2` with `c_k = GetVertexCoord(k)` the
///   unit-square corners, and corner `i` is the parent's vertex `i`;
/// - other sizes: `[child of vertex i, of edge (i, i+1), face point, of
///   edge (i-1, i)]`, which must be Bfr's sub-face `i`, the half-unit
///   square `c_i + [0, 0.5]^2` with u towards corner `i+1`.
///
/// Checking all four corners of every child pins down the orientation of
/// every sub-face; the corners `c_i` themselves are the base vertices, i.e.
/// `(u,v)` in {0,1}^2 for quads.
fn corner_points(mesh: &PolyMesh, l1: &OracleLevel) -> Vec<((usize, f64, f64), usize)> {
    let mut out = Vec::new();
    let mut first_child = 0;
    for (f, face) in mesh.faces().enumerate() {
        let n = face.len();
        let (c, _) = oracle_param(n).expect("oracle_param");
        for i in 0..n {
            let child = &l1.faces[first_child + i];
            // Level-1 vertices start with the children of the base vertices,
            // in base order, so that corner's limit is the base vertex's.
            let at_vertex = if n == 4 { i } else { 0 };
            assert_eq!(
                child[at_vertex], face[i],
                "face {f}: child {i} is {child:?}"
            );
            let [u, v] = c[i];
            let corners = if n == 4 {
                c.iter()
                    .map(|&[cu, cv]| [(u + cu) / 2.0, (v + cv) / 2.0])
                    .collect()
            } else {
                vec![[u, v], [u + 0.5, v], [u + 0.5, v + 0.5], [u, v + 0.5]]
            };
            for (k, [cu, cv]) in corners.into_iter().enumerate() {
                out.push(((f, cu, cv), child[k] as usize));
            }
        }
        first_child += n;
    }
    out
}

/// Evaluates `method` at every child-face corner of `mesh` and compares with
/// the level-1 limit positions of `osd_oracle refine`.
fn check_corners(name: &str, mesh: &PolyMesh, boundary: &str, method: &str, level: Option<u32>) {
    let levels = oracle_refine(&positions(mesh), &faces(mesh), 1, boundary).expect("refine");
    let l1 = &levels[0];
    let obj = write_mesh_obj(mesh);
    let cases = corner_points(mesh, l1);
    let points: Vec<(usize, f64, f64)> = cases.iter().map(|c| c.0).collect();
    let rows = oracle_eval(&obj.0, &points, boundary, method, level).expect("oracle_eval");
    let worst = cases
        .iter()
        .zip(&rows)
        .map(|((p, vtx), row)| (rel_diff(&row[..3], &l1.limit[*vtx]), p, vtx))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .expect("points");
    assert!(
        worst.0 <= 1e-12,
        "{name} ({boundary}, {method}): at {:?} differs from limit of level-1 vertex {} by {:e}",
        worst.1,
        worst.2,
        worst.0
    );
}

fn corner_meshes() -> Vec<(&'static str, PolyMesh)> {
    vec![
        ("cube", shapes::cube()),
        ("torus-6x4", shapes::torus(6, 4)),
        ("grid-3x2", shapes::grid(3, 2)),
        ("prism-5", shapes::prism(5)),
        ("pyramid-6", shapes::pyramid(6)),
        ("octahedron", shapes::octahedron()),
    ]
}

#[test]
fn bfr_corners_match_refine_limits() {
    if require_oracle().is_none() {
        return;
    }
    for (name, mesh) in corner_meshes() {
        for boundary in ["edge-only", "edge-and-corner"] {
            check_corners(name, &mesh, boundary, "bfr", None);
        }
    }
}

/// The same corners through the patch table: confirms that the Ptex
/// coordinates of OpenSubdiv's sub-face patches are Bfr's normalized
/// sub-face coordinates without any rotation.
#[test]
fn patch_corners_match_refine_limits() {
    if require_oracle().is_none() {
        return;
    }
    for (name, mesh) in corner_meshes() {
        check_corners(name, &mesh, "edge-only", "patch", None);
    }
    check_corners(
        "grid-3x2",
        &shapes::grid(3, 2),
        "edge-and-corner",
        "patch",
        None,
    );
}

/// Face centres of every face (sub-face 0's far corner for n-gons).
fn centre_points(mesh: &PolyMesh) -> Vec<(usize, f64, f64)> {
    mesh.faces()
        .enumerate()
        .map(|(f, face)| {
            let (_, [u, v]) = oracle_param(face.len()).expect("oracle_param");
            (f, u, v)
        })
        .collect()
}

fn assert_rows_close(what: &str, a: &[[f64; 9]], b: &[[f64; 9]], tol: f64) {
    assert_eq!(a.len(), b.len(), "{what}: row counts");
    for (i, (ra, rb)) in a.iter().zip(b).enumerate() {
        for (part, range) in [("P", 0..3), ("dP/du", 3..6), ("dP/dv", 6..9)] {
            let d = rel_diff(&ra[range.clone()], &rb[range.clone()]);
            assert!(
                d <= tol,
                "{what}: row {i} {part} differs by {d:e}: {:?} vs {:?}",
                &ra[range.clone()],
                &rb[range]
            );
        }
    }
}

/// A torus is all regular: both methods evaluate the same bicubic B-spline
/// patches, so they agree to rounding, derivatives included.
#[test]
fn patch_matches_bfr_at_torus_face_centres() {
    if require_oracle().is_none() {
        return;
    }
    let mesh = shapes::torus(12, 8);
    let obj = write_mesh_obj(&mesh);
    let points = centre_points(&mesh);
    let bfr = oracle_eval(&obj.0, &points, "edge-only", "bfr", None).expect("bfr");
    let patch = oracle_eval(&obj.0, &points, "edge-only", "patch", Some(10)).expect("patch");
    assert_rows_close("torus centres, patch vs bfr", &patch, &bfr, 1e-12);
}

/// Deterministic points spread over every sub-face of every face.
fn scattered_points(mesh: &PolyMesh, per_subface: usize) -> Vec<(usize, f64, f64)> {
    let mut s: u64 = 12345;
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = Vec::new();
    for (f, face) in mesh.faces().enumerate() {
        let (c, _) = oracle_param(face.len()).expect("oracle_param");
        let size = if face.len() == 4 { 1.0 } else { 0.5 };
        let origins = if face.len() == 4 { vec![[0.0, 0.0]] } else { c };
        for [u0, v0] in origins {
            for _ in 0..per_subface {
                out.push((f, u0 + size * next(), v0 + size * next()));
            }
        }
    }
    out
}

/// Around extraordinary vertices and inside n-gons both methods build the
/// same patches (Gregory end caps at the same depth) when Bfr's
/// approximation level equals the isolation level, so with sub-face
/// orientation and derivative scaling right they agree closely everywhere.
#[test]
fn patch_matches_bfr_level10_on_irregular_meshes() {
    if require_oracle().is_none() {
        return;
    }
    for (name, mesh) in [
        ("prism-5", shapes::prism(5)),
        ("pyramid-7", shapes::pyramid(7)),
        ("cube", shapes::cube()),
        ("boundary-fan-3", shapes::boundary_fan(3, 2)),
    ] {
        let obj = write_mesh_obj(&mesh);
        let points = scattered_points(&mesh, 6);
        let bfr = oracle_eval(&obj.0, &points, "edge-only", "bfr", Some(10)).expect("bfr");
        let patch = oracle_eval(&obj.0, &points, "edge-only", "patch", Some(10)).expect("patch");
        assert_rows_close(
            &format!("{name}, patch vs bfr level 10"),
            &patch,
            &bfr,
            1e-10,
        );
    }
}

/// Bfr's derivatives are with respect to the (u, v) it is given, also on
/// the half-unit sub-faces of n-gons: central differences agree.
#[test]
fn eval_derivatives_match_finite_differences() {
    if require_oracle().is_none() {
        return;
    }
    let mesh = shapes::prism(5);
    let obj = write_mesh_obj(&mesh);
    let h = 1e-6;
    let base = [(0, 1.2, 1.3), (0, 0.3, 0.1), (1, 2.1, 0.4), (3, 0.4, 0.7)];
    let mut points = Vec::new();
    for &(f, u, v) in &base {
        points.extend([
            (f, u, v),
            (f, u + h, v),
            (f, u - h, v),
            (f, u, v + h),
            (f, u, v - h),
        ]);
    }
    for method in ["bfr", "patch"] {
        let rows = oracle_eval(&obj.0, &points, "edge-only", method, Some(10)).expect("eval");
        for (k, r) in rows.chunks_exact(5).enumerate() {
            let fd = |a: &[f64; 9], b: &[f64; 9]| -> Vec<f64> {
                (0..3).map(|j| (a[j] - b[j]) / (2.0 * h)).collect()
            };
            let (du, dv) = (fd(&r[1], &r[2]), fd(&r[3], &r[4]));
            assert!(
                rel_diff(&r[0][3..6], &du) < 1e-7,
                "{method} {:?}: du {:?} vs fd {du:?}",
                base[k],
                &r[0][3..6]
            );
            assert!(
                rel_diff(&r[0][6..9], &dv) < 1e-7,
                "{method} {:?}: dv {:?} vs fd {dv:?}",
                base[k],
                &r[0][6..9]
            );
        }
    }
}

fn assert_err_contains(r: Result<Vec<[f64; 9]>, String>, needle: &str) {
    match r {
        Ok(rows) => panic!(
            "expected an error containing {needle:?}, got {} rows",
            rows.len()
        ),
        Err(e) => assert!(e.contains(needle) && e.contains("exit status: 2"), "{e}"),
    }
}

#[test]
fn eval_rejects_bad_points() {
    if require_oracle().is_none() {
        return;
    }
    let mesh = shapes::prism(5);
    let obj = write_mesh_obj(&mesh);
    let nf = mesh.face_count();
    let eval = |p: (usize, f64, f64)| oracle_eval(&obj.0, &[p], "edge-only", "bfr", None);
    assert_err_contains(eval((nf, 0.5, 0.5)), "out of range");
    assert_err_contains(eval((2, 1.5, 0.5)), "outside the quad's domain");
    assert_err_contains(eval((2, 0.5, -0.1)), "outside the quad's domain");
    // Face 0 is a pentagon: u in (0.5, 1) lies between sub-faces 0 and 1,
    // and tile (2, 1) is past the last sub-face.
    assert_err_contains(eval((0, 0.7, 0.2)), "sub-face domain");
    assert_err_contains(eval((0, 2.2, 1.2)), "sub-face domain");
    assert_err_contains(eval((0, -0.1, 0.2)), "negative");
    let missing = Path::new("/nonexistent/mesh.obj");
    let e = oracle_eval(missing, &[(0, 0.0, 0.0)], "edge-only", "bfr", None).unwrap_err();
    assert!(e.contains("cannot open"), "{e}");
    let e = oracle_eval(&obj.0, &[(0, 0.0, 0.0)], "edge-only", "nurbs", None).unwrap_err();
    assert!(e.contains("--method"), "{e}");
    let rows = oracle_eval(&obj.0, &[], "edge-only", "patch", None).expect("no points");
    assert!(rows.is_empty());
}

#[test]
fn eval_bench_reports_json() {
    if require_oracle().is_none() {
        return;
    }
    let mesh = shapes::prism(5);
    let obj = write_mesh_obj(&mesh);
    let points = scattered_points(&mesh, 20);
    let n = points.len();
    for method in ["bfr", "patch"] {
        let json = oracle_eval_bench(&obj.0, &points, "edge-only", method, None, 3).expect("bench");
        let v: serde_json::Value = serde_json::from_str(&json).expect("valid JSON");
        for key in ["setup_s", "eval_s", "points_per_s"] {
            assert!(v[key].as_f64().is_some_and(|x| x >= 0.0), "{key} in {json}");
        }
        assert_eq!(v["points"].as_u64(), Some(n as u64), "{json}");
        assert_eq!(v["reps"].as_u64(), Some(3), "{json}");
        assert_eq!(v["eval_cached_s"].is_number(), method == "bfr", "{json}");
    }
    let json = oracle_eval_bench(&obj.0, &points, "edge-only", "bfr", None, 1).expect("bench");
    let v: serde_json::Value = serde_json::from_str(&json).expect("valid JSON");
    // OpenSubdiv 3.5's Bfr::SurfaceFactory::Options defaults.
    assert_eq!(v["approx_level_smooth"].as_u64(), Some(2), "{json}");
    assert_eq!(v["approx_level_sharp"].as_u64(), Some(6), "{json}");
}

/// Bfr's layout of an n-gon, printed for `--nocapture` readers: corner `i`
/// of an `n != 4` face is at `(i % D, i / D)` with `D = ceil(sqrt(n))`, and
/// the centre is reported as `(0.5, 0.5)`, sub-face 0's far corner.
#[test]
fn param_layout() {
    if require_oracle().is_none() {
        return;
    }
    let (quad, qc) = oracle_param(4).expect("param 4");
    assert_eq!(quad, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    assert_eq!(qc, [0.5, 0.5]);
    for n in [3, 5, 6] {
        let (verts, centre) = oracle_param(n).expect("param");
        assert_eq!(verts.len(), n);
        assert_eq!(verts[0], [0.0, 0.0]);
        let d = (n as f64).sqrt().ceil();
        for (i, &[u, v]) in verts.iter().enumerate() {
            assert!(
                u == u.floor() && v == v.floor(),
                "n={n} vertex {i}: ({u}, {v})"
            );
            assert!(
                (0.0..d).contains(&u) && (0.0..d).contains(&v),
                "n={n} vertex {i}"
            );
        }
        for i in 0..n {
            for j in 0..i {
                assert_ne!(verts[i], verts[j], "n={n}: vertices {j} and {i} coincide");
            }
        }
        assert_eq!(centre, [0.5, 0.5], "n={n}");
    }
    assert!(oracle_param(2).is_err());
    for n in 3..=12 {
        let (verts, centre) = oracle_param(n).expect("param");
        let list: Vec<String> = verts
            .iter()
            .enumerate()
            .map(|(i, [u, v])| format!("{i}:({u},{v})"))
            .collect();
        println!(
            "param {n:2}: {} centre ({},{})",
            list.join(" "),
            centre[0],
            centre[1]
        );
    }
}
