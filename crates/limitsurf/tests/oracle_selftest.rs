//! Checks the OpenSubdiv oracle and its harness against facts that do not
//! depend on limitsurf, so a failure elsewhere can be trusted to be ours.
//! (The evaluation tests take their input meshes from `limitsurf::shapes`
//! and `limitsurf::io::write_mesh`, but compare OpenSubdiv only with itself.)

mod common;

use std::path::Path;

use common::oracle::{
    match_points, max_rel_diff, oracle_bench, oracle_eval, oracle_eval_bench, oracle_eval_file,
    oracle_eval_tagged, oracle_param, oracle_refine, oracle_refine_tagged, require_oracle,
    same_faces, scratch_file, write_tagged_obj, OracleLevel, OracleOptions, OracleTags, TempFile,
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

// ------------------------------------------------------------------ tags ---
//
// Sharpness tags, holes and scheme options, checked against the subdivision
// rules computed by hand here (creases, corners, holes) or against OpenSubdiv
// itself under another option (boundary none, Chaikin, smooth triangles).

type Cage = (Vec<[f64; 3]>, Vec<Vec<u32>>);

const NO_OPTIONS: OracleOptions = OracleOptions {
    boundary: None,
    crease_method: None,
    triangles: None,
};

fn refine_tagged(
    cage: &Cage,
    tags: &OracleTags,
    levels: u32,
    o: &OracleOptions,
) -> Vec<OracleLevel> {
    oracle_refine_tagged(&cage.0, &cage.1, tags, levels, o).expect("oracle_refine_tagged")
}

fn creases(list: &[(u32, u32, f32)]) -> OracleTags {
    OracleTags {
        creases: list.to_vec(),
        ..OracleTags::default()
    }
}

/// `n` x `n` open grid of unit quads in the xy-plane with a bumpy z, so
/// that no rule is hidden by symmetry or flatness.
fn grid(n: u32) -> Cage {
    let w = n + 1;
    let positions = (0..w * w)
        .map(|k| {
            let (i, j) = (k % w, k / w);
            [i as f64, j as f64, 0.1 * ((i * 7 + j * 3) % 5) as f64]
        })
        .collect();
    let faces = (0..n * n)
        .map(|k| {
            let a = (k / n) * w + k % n;
            vec![a, a + 1, a + w + 1, a + w]
        })
        .collect();
    (positions, faces)
}

/// Square pyramid: one quad base and four triangles.
fn pyramid() -> Cage {
    let positions = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.4, 0.6, 1.0],
    ];
    let faces = vec![
        vec![0, 3, 2, 1],
        vec![0, 1, 4],
        vec![1, 2, 4],
        vec![2, 3, 4],
        vec![3, 0, 4],
    ];
    (positions, faces)
}

fn max_abs_diff(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    assert_eq!(a.len(), b.len(), "point counts");
    a.iter()
        .zip(b)
        .flat_map(|(p, q)| (0..3).map(move |k| (p[k] - q[k]).abs()))
        .fold(0.0, f64::max)
}

fn max_level_diff(a: &[OracleLevel], b: &[OracleLevel]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| max_abs_diff(&x.positions, &y.positions))
        .fold(0.0, f64::max)
}

fn lerp(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

/// The refined vertex on base (or previous-level) edge `(a, b)`: the only
/// vertex joined by edges of `l`'s faces to both children `a` and `b`
/// (vertex children keep their parent's index).
fn edge_child(l: &OracleLevel, a: u32, b: u32) -> usize {
    let neighbours = |v: u32| -> Vec<u32> {
        let mut out = Vec::new();
        for f in &l.faces {
            for k in 0..f.len() {
                let (p, q) = (f[k], f[(k + 1) % f.len()]);
                if p == v {
                    out.push(q);
                } else if q == v {
                    out.push(p);
                }
            }
        }
        out
    };
    let (na, nb) = (neighbours(a), neighbours(b));
    let mut common: Vec<u32> = na.into_iter().filter(|x| nb.contains(x)).collect();
    common.sort_unstable();
    common.dedup();
    assert_eq!(
        common.len(),
        1,
        "edge ({a}, {b}): common neighbours {common:?}"
    );
    common[0] as usize
}

#[test]
fn corner_sharpness_10_never_moves_and_3_moves_after_three_levels() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    let tags = OracleTags {
        corners: vec![(0, 10.0), (6, 3.0)],
        ..OracleTags::default()
    };
    let levels = refine_tagged(&cage, &tags, 5, &NO_OPTIONS);
    // Vertex children keep their parent's index at every level.
    for (k, l) in levels.iter().enumerate() {
        let level = k + 1;
        assert_eq!(l.positions[0], cage.0[0], "sharpness 10 at level {level}");
        if level <= 3 {
            assert_eq!(l.positions[6], cage.0[6], "sharpness 3 at level {level}");
        } else {
            let moved = dot(
                sub(l.positions[6], cage.0[6]),
                sub(l.positions[6], cage.0[6]),
            )
            .sqrt();
            assert!(
                moved > 1e-3,
                "sharpness 3 at level {level} moved only {moved:e}"
            );
        }
        // A smooth corner of the same cube moves at once.
        assert_ne!(l.positions[3], cage.0[3], "smooth vertex at level {level}");
    }
}

/// Uniform cubic B-spline subdivision of a closed polygon: vertex points
/// (1, 6, 1)/8 of their neighbours, edge points at midpoints, interleaved.
fn bspline_refine(poly: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let n = poly.len();
    let mut out = Vec::with_capacity(2 * n);
    for i in 0..n {
        let (prev, p, next) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
        out.push([0, 1, 2].map(|k| (prev[k] + 6.0 * p[k] + next[k]) / 8.0));
        out.push(lerp(p, next, 0.5));
    }
    out
}

/// Point at `t` in [0, 1] of the uniform cubic B-spline segment between
/// `p1` and `p2`.
fn bspline_point(p0: [f64; 3], p1: [f64; 3], p2: [f64; 3], p3: [f64; 3], t: f64) -> [f64; 3] {
    let s = 1.0 - t;
    let w = [
        s * s * s / 6.0,
        (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0,
        (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0,
        t * t * t / 6.0,
    ];
    [0, 1, 2].map(|k| w[0] * p0[k] + w[1] * p1[k] + w[2] * p2[k] + w[3] * p3[k])
}

#[test]
fn sharp_crease_loop_follows_cubic_bspline_rules() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    // The loop around face 0 = [0, 3, 2, 1], in that order.
    let order = [0u32, 3, 2, 1];
    let tags = creases(&[(0, 3, 10.0), (3, 2, 10.0), (2, 1, 10.0), (1, 0, 10.0)]);
    let levels = refine_tagged(&cage, &tags, 3, &NO_OPTIONS);
    let mut poly: Vec<[f64; 3]> = order.iter().map(|&v| cage.0[v as usize]).collect();
    let mut ids: Vec<u32> = order.to_vec();
    for (k, l) in levels.iter().enumerate() {
        let expect = bspline_refine(&poly);
        let n = ids.len();
        let mut next_ids = Vec::with_capacity(2 * n);
        for i in 0..n {
            let (a, b) = (ids[i], ids[(i + 1) % n]);
            let e = edge_child(l, a, b);
            let what = format!("level {}", k + 1);
            let dv = max_abs_diff(&[l.positions[a as usize]], &[expect[2 * i]]);
            assert!(dv <= 1e-15, "{what}: loop vertex {a} off by {dv:e}");
            let de = max_abs_diff(&[l.positions[e]], &[expect[2 * i + 1]]);
            assert!(
                de <= 1e-15,
                "{what}: loop edge ({a}, {b}) point off by {de:e}"
            );
            next_ids.push(a);
            next_ids.push(e as u32);
        }
        poly = expect;
        ids = next_ids;
    }
    // The limit of the loop is the closed B-spline of the cage loop, which
    // the patch table (with useInfSharpPatch) reproduces along face 0's
    // first edge, from vertex 0 (u = 0) to vertex 3 (u = 1).
    let c: Vec<[f64; 3]> = [1usize, 0, 3, 2].iter().map(|&v| cage.0[v]).collect();
    let ts = [0.0, 0.125, 0.3, 0.5, 0.77, 1.0];
    let points: Vec<(usize, f64, f64)> = ts.iter().map(|&t| (0, t, 0.0)).collect();
    let rows = oracle_eval_tagged(&cage.0, &cage.1, &tags, &points, "patch", None, &NO_OPTIONS)
        .expect("eval");
    for (&t, row) in ts.iter().zip(&rows) {
        let row = row.expect("face 0 has a surface");
        let want = bspline_point(c[0], c[1], c[2], c[3], t);
        let d = max_abs_diff(&[[row[0], row[1], row[2]]], &[want]);
        assert!(
            d <= 1e-12,
            "limit curve at t = {t}: {row:?} vs {want:?} ({d:e})"
        );
    }
}

#[test]
fn semi_sharp_edge_lies_between_smooth_and_sharp() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    let run = |s: f32| refine_tagged(&cage, &creases(&[(0, 1, s)]), 1, &NO_OPTIONS);
    let (smooth, half, sharp) = (run(0.0), run(0.5), run(10.0));
    let e = edge_child(&half[0], 0, 1);
    assert_eq!(e, edge_child(&smooth[0], 0, 1));
    let (ps, ph, pi) = (
        smooth[0].positions[e],
        half[0].positions[e],
        sharp[0].positions[e],
    );
    assert_eq!(
        pi,
        lerp(cage.0[0], cage.0[1], 0.5),
        "sharp edge point is the midpoint"
    );
    let d = sub(pi, ps);
    let t = dot(sub(ph, ps), d) / dot(d, d);
    let off_line = max_abs_diff(&[ph], &[lerp(ps, pi, t)]);
    assert!(
        t > 0.0 && t < 1.0 && off_line < 1e-15,
        "sharpness 0.5 at t = {t} between smooth {ps:?} and sharp {pi:?}, {off_line:e} off the line"
    );
    println!("sharpness 0.5 edge point at t = {t} from smooth to sharp");
    // Elsewhere the edge changes level-1 points, but not all of them.
    assert!(max_abs_diff(&half[0].positions, &smooth[0].positions) > 1e-3);
}

#[test]
fn chaikin_differs_from_uniform_only_where_sharpness_varies() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    let uniform = OracleOptions {
        crease_method: Some("uniform"),
        ..NO_OPTIONS
    };
    let chaikin = OracleOptions {
        crease_method: Some("chaikin"),
        ..NO_OPTIONS
    };
    let loop_with =
        |s: [f32; 4]| creases(&[(0, 3, s[0]), (3, 2, s[1]), (2, 1, s[2]), (1, 0, s[3])]);
    let varying = loop_with([1.0, 2.0, 3.0, 2.0]);
    let d = max_level_diff(
        &refine_tagged(&cage, &varying, 3, &uniform),
        &refine_tagged(&cage, &varying, 3, &chaikin),
    );
    assert!(
        d > 1e-3,
        "varying sharpness: Chaikin and uniform differ by only {d:e}"
    );
    println!("varying sharpness: Chaikin vs uniform differ by {d:e} within 3 levels");
    let constant = loop_with([2.0; 4]);
    let d = max_level_diff(
        &refine_tagged(&cage, &constant, 3, &uniform),
        &refine_tagged(&cage, &constant, 3, &chaikin),
    );
    assert_eq!(d, 0.0, "constant integral sharpness");
}

#[test]
fn smooth_triangles_only_change_triangles() {
    if require_oracle().is_none() {
        return;
    }
    let opts = |t: &'static str| OracleOptions {
        triangles: Some(t),
        ..NO_OPTIONS
    };
    let none = OracleTags::default();
    let tri = pyramid();
    let d = max_level_diff(
        &refine_tagged(&tri, &none, 2, &opts("catmark")),
        &refine_tagged(&tri, &none, 2, &opts("smooth")),
    );
    assert!(d > 1e-3, "pyramid: smooth triangles differ by only {d:e}");
    println!("pyramid: smooth vs catmark triangles differ by {d:e}");
    let quads = cube();
    let d = max_level_diff(
        &refine_tagged(&quads, &none, 2, &opts("catmark")),
        &refine_tagged(&quads, &none, 2, &opts("smooth")),
    );
    assert_eq!(d, 0.0, "all-quad cube");
}

#[test]
fn hole_faces_are_flagged_but_keep_their_influence() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    let holed = OracleTags {
        holes: vec![1],
        ..OracleTags::default()
    };
    let plain = refine_tagged(&cage, &OracleTags::default(), 2, &NO_OPTIONS);
    let with_hole = refine_tagged(&cage, &holed, 2, &NO_OPTIONS);
    // Children of base face f are numbered from the sizes of the faces
    // before it, so face 1's four children are level-1 faces 4..8.
    let flagged: Vec<usize> = (0..with_hole[0].faces.len())
        .filter(|&f| with_hole[0].hole[f])
        .collect();
    assert_eq!(flagged, vec![4, 5, 6, 7]);
    assert_eq!(with_hole[1].hole.iter().filter(|&&h| h).count(), 16);
    assert!(plain.iter().all(|l| l.hole.iter().all(|&h| !h)));
    for (a, b) in plain.iter().zip(&with_hole) {
        assert_eq!(a.faces, b.faces, "holes are still refined and numbered");
        assert_eq!(a.positions, b.positions, "holes do not move vertices");
        assert_eq!(a.limit, b.limit, "holes do not move limit points");
    }
    // No surface on the hole; the neighbouring faces are unchanged.
    let points = [(1, 0.5, 0.5), (2, 0.5, 0.9), (0, 0.2, 0.7)];
    for method in ["bfr", "patch"] {
        let holed_rows = oracle_eval_tagged(
            &cage.0,
            &cage.1,
            &holed,
            &points,
            method,
            Some(10),
            &NO_OPTIONS,
        )
        .expect("eval holed");
        let plain_rows = oracle_eval_tagged(
            &cage.0,
            &cage.1,
            &OracleTags::default(),
            &points,
            method,
            Some(10),
            &NO_OPTIONS,
        )
        .expect("eval plain");
        assert!(holed_rows[0].is_none(), "{method}: point on the hole face");
        for i in 1..points.len() {
            let (a, b) = (
                holed_rows[i].expect("surface"),
                plain_rows[i].expect("surface"),
            );
            assert!(rel_diff(&a, &b) <= 1e-14, "{method}: point {:?}", points[i]);
        }
    }
    // The plain API refuses rows without a surface rather than invent them.
    let obj = write_tagged_obj(&cage.0, &cage.1, &holed).expect("obj");
    let err = oracle_eval(&obj.0, &points, "edge-only", "patch", None).unwrap_err();
    assert!(err.contains("no limit surface"), "{err}");
}

#[test]
fn boundary_none_keeps_positions_but_drops_boundary_surfaces() {
    if require_oracle().is_none() {
        return;
    }
    let cage = grid(3);
    let plain = OracleTags::default();
    let none = OracleOptions {
        boundary: Some("none"),
        ..NO_OPTIONS
    };
    let edge_only = OracleOptions {
        boundary: Some("edge-only"),
        ..NO_OPTIONS
    };
    let a = refine_tagged(&cage, &plain, 2, &none);
    let b = refine_tagged(&cage, &plain, 2, &edge_only);
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert_eq!(x.positions, y.positions, "level {}", k + 1);
    }
    // Only the centre face of the 3x3 grid has no boundary vertex.
    let holes: Vec<usize> = (0..9).filter(|&f| a[0].hole[4 * f]).collect();
    assert_eq!(holes, vec![0, 1, 2, 3, 5, 6, 7, 8]);
    assert_eq!(a[0].hole.iter().filter(|&&h| h).count(), 32);
    assert!(b[0].hole.iter().all(|&h| !h));
    let points = [(0, 0.5, 0.5), (4, 0.5, 0.5), (4, 0.1, 0.8), (7, 0.3, 0.3)];
    for method in ["patch", "bfr"] {
        let rows = oracle_eval_tagged(&cage.0, &cage.1, &plain, &points, method, Some(10), &none)
            .expect("eval none");
        let reference = oracle_eval_tagged(
            &cage.0,
            &cage.1,
            &plain,
            &points,
            method,
            Some(10),
            &edge_only,
        )
        .expect("eval edge-only");
        assert!(
            rows[0].is_none() && rows[3].is_none(),
            "{method}: boundary faces"
        );
        for i in [1, 2] {
            let (x, y) = (
                rows[i].expect("centre face"),
                reference[i].expect("surface"),
            );
            assert!(
                rel_diff(&x, &y) <= 1e-14,
                "{method}: centre point {:?}",
                points[i]
            );
        }
    }
    // With every boundary edge infinitely sharp, "none" drops nothing.
    let mut sharp_rim = Vec::new();
    for f in &cage.1 {
        for k in 0..4 {
            let (p, q) = (f[k], f[(k + 1) % 4]);
            let count = cage
                .1
                .iter()
                .filter(|g| (0..4).any(|j| (g[j], g[(j + 1) % 4]) == (q, p)))
                .count();
            if count == 0 {
                sharp_rim.push((p, q, 10.0));
            }
        }
    }
    assert_eq!(sharp_rim.len(), 12);
    let rim = refine_tagged(&cage, &creases(&sharp_rim), 1, &none);
    assert!(rim[0].hole.iter().all(|&h| !h), "sharpened rim under none");
}

#[test]
fn non_manifold_cages_refine() {
    if require_oracle().is_none() {
        return;
    }
    let tags = OracleTags::default();
    // Three quads on the edge (0, 1), OpenSubdiv sharpens non-manifold
    // edges, so that edge's refined point is its midpoint.
    let fin: Cage = (
        vec![
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0],
            [1.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0],
            [-1.0, 0.0, 1.0],
            [0.0, 1.0, 0.0],
            [0.0, 1.0, 1.0],
        ],
        vec![vec![0, 2, 3, 1], vec![0, 1, 5, 4], vec![0, 1, 7, 6]],
    );
    let l = refine_tagged(&fin, &tags, 2, &NO_OPTIONS);
    // V + E + F: 8 + 10 + 3, and four children per quad.
    assert_eq!((l[0].positions.len(), l[0].faces.len()), (21, 12));
    assert_eq!(l[0].positions[edge_child(&l[0], 0, 1)], [0.0, 0.0, 0.5]);
    // Two quads sharing only vertex 0: a bowtie.  Its vertex is sharpened
    // to a corner and stays put.
    let bowtie: Cage = (
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.2],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [-1.0, -1.0, 0.3],
            [0.0, -1.0, 0.0],
        ],
        vec![vec![0, 1, 2, 3], vec![0, 4, 5, 6]],
    );
    let l = refine_tagged(&bowtie, &tags, 3, &NO_OPTIONS);
    assert_eq!((l[0].positions.len(), l[0].faces.len()), (17, 8));
    assert!(
        l.iter().all(|x| x.positions[0] == [0.0; 3]),
        "bowtie vertex"
    );
    // A quad with a repeated vertex (OBJ "f 4 3 5 5") next to a proper quad,
    // and two faces back to back: OpenSubdiv takes both.
    let degenerate: Cage = (
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [2.0, 0.5, 0.0],
        ],
        vec![vec![0, 1, 2, 3], vec![3, 2, 4, 4]],
    );
    let l = refine_tagged(&degenerate, &tags, 2, &NO_OPTIONS);
    assert_eq!(l[0].faces.len(), 8);
    assert!(l[1].positions.iter().flatten().all(|c| c.is_finite()));
    let back_to_back: Cage = (
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ],
        vec![vec![0, 1, 2, 3], vec![3, 2, 1, 0]],
    );
    let l = refine_tagged(&back_to_back, &tags, 2, &NO_OPTIONS);
    assert_eq!((l[0].positions.len(), l[0].faces.len()), (10, 8));
    // Evaluation works on the non-manifold cages too.
    let rows = oracle_eval_tagged(
        &fin.0,
        &fin.1,
        &tags,
        &[(2, 0.5, 0.5)],
        "patch",
        None,
        &NO_OPTIONS,
    )
    .expect("eval fin");
    assert!(rows[0].is_some());
}

#[test]
fn option_flags_override_file_tags() {
    if require_oracle().is_none() {
        return;
    }
    let cage = grid(2);
    let in_file = |o: OracleOptions| OracleTags {
        file_options: o,
        ..OracleTags::default()
    };
    let edge_and_corner_file = in_file(OracleOptions {
        boundary: Some("edge-and-corner"),
        ..NO_OPTIONS
    });
    assert_eq!(
        edge_and_corner_file.tag_lines().unwrap(),
        vec!["t interpolateboundary 1/0/0 1".to_string()]
    );
    let default = refine_tagged(&cage, &OracleTags::default(), 2, &NO_OPTIONS);
    let from_file = refine_tagged(&cage, &edge_and_corner_file, 2, &NO_OPTIONS);
    let edge_only = OracleOptions {
        boundary: Some("edge-only"),
        ..NO_OPTIONS
    };
    let overridden = refine_tagged(&cage, &edge_and_corner_file, 2, &edge_only);
    // Edge-and-corner pins the grid's corner vertex 0; edge-only does not.
    assert_eq!(from_file[1].positions[0], cage.0[0]);
    assert_ne!(default[1].positions[0], cage.0[0]);
    assert_eq!(max_level_diff(&overridden, &default), 0.0);
    // The same for the crease method and the triangle rule.
    // An interior crease through the grid's centre vertex 4 whose
    // sharpness changes there (boundary edges are infinitely sharp anyway).
    let sharp = vec![(1, 4, 1.0), (4, 7, 3.0)];
    let chaikin_file = OracleTags {
        creases: sharp.clone(),
        ..in_file(OracleOptions {
            crease_method: Some("chaikin"),
            ..NO_OPTIONS
        })
    };
    let uniform_tags = OracleTags {
        creases: sharp,
        ..OracleTags::default()
    };
    let uniform = OracleOptions {
        crease_method: Some("uniform"),
        ..NO_OPTIONS
    };
    let chaikin = refine_tagged(&cage, &chaikin_file, 3, &NO_OPTIONS);
    let plain = refine_tagged(&cage, &uniform_tags, 3, &NO_OPTIONS);
    assert!(
        max_level_diff(&chaikin, &plain) > 1e-6,
        "creasemethod tag ignored"
    );
    let overridden = refine_tagged(&cage, &chaikin_file, 3, &uniform);
    assert_eq!(max_level_diff(&overridden, &plain), 0.0);
    let tri = pyramid();
    let smooth_file = in_file(OracleOptions {
        triangles: Some("smooth"),
        ..NO_OPTIONS
    });
    let catmark = OracleOptions {
        triangles: Some("catmark"),
        ..NO_OPTIONS
    };
    let plain = refine_tagged(&tri, &OracleTags::default(), 1, &NO_OPTIONS);
    let smooth = refine_tagged(&tri, &smooth_file, 1, &NO_OPTIONS);
    assert!(
        max_level_diff(&smooth, &plain) > 1e-6,
        "smoothtriangles tag ignored"
    );
    let overridden = refine_tagged(&tri, &smooth_file, 1, &catmark);
    assert_eq!(max_level_diff(&overridden, &plain), 0.0);
}

/// One sharpness shared by several crease pairs is the same as giving it to
/// each pair, in the regression shapes' own spelling.
#[test]
fn shared_crease_sharpness_matches_per_pair() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    let per_pair = creases(&[(0, 3, 1.4), (4, 5, 1.4)]);
    let shared = OracleTags {
        extra_lines: vec!["t crease 4/1/0 0 3 4 5 1.4".to_string()],
        ..OracleTags::default()
    };
    let a = refine_tagged(&cage, &per_pair, 2, &NO_OPTIONS);
    let b = refine_tagged(&cage, &shared, 2, &NO_OPTIONS);
    assert_eq!(max_level_diff(&a, &b), 0.0);
    let smooth = refine_tagged(&cage, &OracleTags::default(), 2, &NO_OPTIONS);
    assert!(max_level_diff(&a, &smooth) > 1e-3);
}

#[test]
fn tag_errors_name_the_line() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    // The OBJ has 8 vertex and 6 face lines, so the first tag is line 15.
    let refine = |tags: OracleTags| {
        oracle_refine_tagged(&cage.0, &cage.1, &tags, 1, &NO_OPTIONS).unwrap_err()
    };
    let raw = |lines: &[&str]| OracleTags {
        extra_lines: lines.iter().map(|s| s.to_string()).collect(),
        ..OracleTags::default()
    };
    for (tags, needles) in [
        (raw(&["t vertexedit 0/0/0"]), vec!["line 15", "vertexedit"]),
        (
            raw(&["t hole 1/0/0 0", "t facevaryinginterpolateboundary 1/0/0 1"]),
            vec!["line 16", "unsupported tag"],
        ),
        (
            creases(&[(0, 6, 1.0)]),
            vec!["line 15", "(0, 6)", "not an edge"],
        ),
        (creases(&[(0, 8, 1.0)]), vec!["line 15", "out of range"]),
        (
            raw(&["t crease 3/1/0 0 1 2 1.0"]),
            vec!["line 15", "2k/1/0"],
        ),
        (
            raw(&["t crease 2/1/0 0 1"]),
            vec!["line 15", "float 1 of 1"],
        ),
        (
            raw(&["t corner 1/1/0 0 1.0 7"]),
            vec!["line 15", "extra argument"],
        ),
        (
            OracleTags {
                holes: vec![6],
                ..OracleTags::default()
            },
            vec!["line 15", "hole face 6"],
        ),
        (
            raw(&["t interpolateboundary 1/0/0 3"]),
            vec!["line 15", "interpolateboundary"],
        ),
        (
            raw(&["t creasemethod 0/0/1 uniform"]),
            vec!["line 15", "normal or chaikin"],
        ),
    ] {
        let err = refine(tags);
        assert!(err.contains("exit status: 2"), "{err}");
        for n in needles {
            assert!(err.contains(n), "{n:?} missing from {err}");
        }
    }
    let bad_flag = OracleOptions {
        crease_method: Some("normal"),
        ..NO_OPTIONS
    };
    let err =
        oracle_refine_tagged(&cage.0, &cage.1, &OracleTags::default(), 1, &bad_flag).unwrap_err();
    assert!(err.contains("--crease-method"), "{err}");
    // Tags and options also reach bench and eval through the same reader.
    let obj = write_tagged_obj(&cage.0, &cage.1, &raw(&["t bogus 0/0/0"])).expect("obj");
    let err = oracle_eval_file(&obj.0, &[(0, 0.5, 0.5)], "bfr", None, &NO_OPTIONS).unwrap_err();
    assert!(err.contains("line 15") && err.contains("bogus"), "{err}");
}

/// Documents where `Far::PrimvarRefiner::Limit` (the `limit` of refine) is
/// not the limit, against the patch table evaluated at the same vertex: a
/// corner with sharpness left at that level gets the corner mask, and a dart
/// only converges slowly (by about 0.43 per level here).  The patch table
/// carries OpenSubdiv's own dart error too (its end caps use the level-10
/// `Limit`, roughly 1e-5 off), far below the 1e-3 differences checked.
#[test]
fn primvar_limit_is_not_the_limit_at_semi_sharp_corners_and_darts() {
    if require_oracle().is_none() {
        return;
    }
    let cage = cube();
    // Level-1 vertex 0 is base vertex 0's child; its limit is at corner
    // (0, 0) of face 0 = [0, 3, 2, 1].
    let at_vertex_0 = |tags: &OracleTags| -> [f64; 3] {
        let rows = oracle_eval_tagged(
            &cage.0,
            &cage.1,
            tags,
            &[(0, 0.0, 0.0)],
            "patch",
            None,
            &NO_OPTIONS,
        )
        .expect("eval");
        let r = rows[0].expect("surface");
        [r[0], r[1], r[2]]
    };
    let dist = |a: [f64; 3], b: [f64; 3]| dot(sub(a, b), sub(a, b)).sqrt();
    let corner = OracleTags {
        corners: vec![(0, 1.5)],
        ..OracleTags::default()
    };
    let exact = at_vertex_0(&corner);
    let levels = refine_tagged(&cage, &corner, 2, &NO_OPTIONS);
    // Level 1 still has sharpness 0.5 at the vertex: corner mask, no move.
    assert_eq!(levels[0].limit[0], [0.0; 3]);
    assert!(dist(exact, [0.0; 3]) > 0.2, "{exact:?}");
    // At level 2 the sharpness is spent and Limit is exact.
    assert!(dist(levels[1].limit[0], exact) < 1e-14);
    // One sharp edge (0, 1) makes vertex 0 a dart.
    let dart = creases(&[(0, 1, 10.0)]);
    let exact = at_vertex_0(&dart);
    let levels = refine_tagged(&cage, &dart, 4, &NO_OPTIONS);
    let errors: Vec<f64> = levels.iter().map(|l| dist(l.limit[0], exact)).collect();
    println!("dart: |Limit - patch| at levels 1..4: {errors:?}");
    assert!(
        errors[3] > 1e-4 && errors.windows(2).all(|w| w[1] < w[0]),
        "{errors:?}"
    );
}
