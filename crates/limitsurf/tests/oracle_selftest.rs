//! Checks the OpenSubdiv oracle and its harness against facts that do not
//! depend on limitsurf, so a failure elsewhere can be trusted to be ours.

mod common;

use common::oracle::{
    match_points, max_rel_diff, oracle_bench, oracle_refine, require_oracle, same_faces,
    OracleLevel,
};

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
