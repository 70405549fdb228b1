//! Exact evaluation against OpenSubdiv 3.5 for standard Catmull-Clark, wherever
//! OpenSubdiv is exact: at dyadic points (limit points of refined vertices), anywhere on
//! regular faces (Bfr), and anywhere outside the 2⁻¹⁰ squares at irregular corners with
//! the patch table isolated to level 10. Asset suite, both boundary rules, 1e-12.

mod common;

use common::oracle::{oracle_eval, require_oracle, scratch_file};
use common::rng::Lcg;
use limitsurf::eval::{EvalOptions, Evaluator, LimitSample};
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::scheme::{BoundaryInterpolation, CatmullClark};
use limitsurf::shapes;

const TOL: f64 = 1e-12;

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn norm(a: [f64; 3]) -> f64 {
    dist(a, [0.0; 3])
}

/// A base-mesh vertex that is not the regular corner of B-spline patches.
fn irregular(t: &Topology, v: usize, boundary: BoundaryInterpolation) -> bool {
    let ring = t.ring(v);
    match (ring.boundary, ring.face_count()) {
        (false, 4) | (true, 2) => false,
        (true, 1) => boundary == BoundaryInterpolation::EdgeOnly,
        _ => true,
    }
}

/// One quad domain of a base face: a quad itself, or one sub-face of an n-gon; maps
/// unit-square coordinates to the face's (u, v), with its irregular corners.
struct Domain {
    face: usize,
    origin: (f64, f64),
    scale: f64,
    irregular: [bool; 4],
}

impl Domain {
    fn uv(&self, s: f64, t: f64) -> (usize, f64, f64) {
        (
            self.face,
            self.origin.0 + self.scale * s,
            self.origin.1 + self.scale * t,
        )
    }
}

fn domains(mesh: &PolyMesh, boundary: BoundaryInterpolation) -> Vec<Domain> {
    let t = Topology::new(mesh).unwrap();
    let mut out = Vec::new();
    for (f, face) in mesh.faces().enumerate() {
        let irr = |k: usize| irregular(&t, face[k] as usize, boundary);
        if face.len() == 4 {
            out.push(Domain {
                face: f,
                origin: (0.0, 0.0),
                scale: 1.0,
                irregular: [irr(0), irr(1), irr(2), irr(3)],
            });
        } else {
            let dim = (face.len() as f64).sqrt().ceil() as usize;
            for i in 0..face.len() {
                out.push(Domain {
                    face: f,
                    origin: ((i % dim) as f64, (i / dim) as f64),
                    scale: 0.5,
                    // The sub-face's far corner is the face centre, of valence n.
                    irregular: [irr(i), false, true, false],
                });
            }
        }
    }
    out
}

fn write(mesh: &PolyMesh, name: &str) -> common::oracle::TempFile {
    let file = scratch_file(name, "obj").unwrap();
    limitsurf::io::write_mesh(&file.0, mesh).unwrap();
    file
}

fn boundary_name(b: BoundaryInterpolation) -> &'static str {
    match b {
        BoundaryInterpolation::EdgeOnly => "edge-only",
        _ => "edge-and-corner",
    }
}

fn cases() -> Vec<(String, PolyMesh, BoundaryInterpolation)> {
    let mut out = Vec::new();
    for (name, mesh) in shapes::asset_suite() {
        let closed = Topology::new(&mesh).unwrap().is_closed();
        out.push((name.clone(), mesh.clone(), BoundaryInterpolation::EdgeOnly));
        if !closed {
            out.push((name, mesh, BoundaryInterpolation::EdgeAndCorner));
        }
    }
    out
}

/// Largest differences (position relative to the mesh size, derivatives relative to
/// their size) between our samples and OpenSubdiv's.
fn compare(
    ours: &[LimitSample],
    theirs: &[[f64; 9]],
    scale: f64,
    with_derivatives: &[bool],
) -> (f64, f64) {
    let mut worst = (0.0f64, 0.0f64);
    for ((s, o), &d) in ours.iter().zip(theirs).zip(with_derivatives) {
        let p = [o[0], o[1], o[2]];
        worst.0 = worst.0.max(dist(s.position, p) / scale);
        if d {
            let size = norm(s.du).max(norm(s.dv));
            let du = dist(s.du, [o[3], o[4], o[5]]) / size;
            let dv = dist(s.dv, [o[6], o[7], o[8]]) / size;
            worst.1 = worst.1.max(du).max(dv);
        }
    }
    worst
}

fn evaluate(
    mesh: &PolyMesh,
    boundary: BoundaryInterpolation,
    points: &[(usize, f64, f64)],
) -> Vec<LimitSample> {
    let options = EvalOptions::default().with_boundary(boundary);
    let eval = Evaluator::new(mesh, &CatmullClark, &options).unwrap();
    eval.evaluate_many(points)
        .into_iter()
        .collect::<Result<_, _>>()
        .unwrap()
}

fn size(mesh: &PolyMesh) -> f64 {
    let (lo, hi) = mesh.bounding_box().unwrap();
    dist(lo, hi)
}

/// Dyadic points (i/8, j/8) of every quad domain: limit points of level-3 vertices,
/// which both OpenSubdiv methods at level 10 reproduce exactly. Derivatives too, except
/// at irregular corners (where they do not exist).
#[test]
fn dyadic_points_match_opensubdiv() {
    if require_oracle().is_none() {
        return;
    }
    let mut worst = (0.0f64, 0.0f64);
    for (name, mesh, boundary) in cases() {
        let file = write(&mesh, &name);
        let mut points = Vec::new();
        let mut derivs = Vec::new();
        for d in domains(&mesh, boundary) {
            for i in 0..=8 {
                for j in 0..=8 {
                    let corner = match (i, j) {
                        (0, 0) => Some(0),
                        (8, 0) => Some(1),
                        (8, 8) => Some(2),
                        (0, 8) => Some(3),
                        _ => None,
                    };
                    points.push(d.uv(i as f64 / 8.0, j as f64 / 8.0));
                    derivs.push(corner.is_none_or(|c| !d.irregular[c]));
                }
            }
        }
        let ours = evaluate(&mesh, boundary, &points);
        for method in ["bfr", "patch"] {
            let theirs =
                oracle_eval(&file.0, &points, boundary_name(boundary), method, Some(10)).unwrap();
            let (p, d) = compare(&ours, &theirs, size(&mesh), &derivs);
            assert!(
                p < TOL && d < TOL,
                "{name} {boundary:?} {method}: positions {p:.2e}, derivatives {d:.2e}"
            );
            worst = (worst.0.max(p), worst.1.max(d));
        }
    }
    println!(
        "dyadic points: positions {:.2e}, derivatives {:.2e}",
        worst.0, worst.1
    );
}

/// Any point of a face whose corners are all regular: a B-spline patch for both.
#[test]
fn regular_faces_match_opensubdiv_anywhere() {
    if require_oracle().is_none() {
        return;
    }
    let mut worst = (0.0f64, 0.0f64);
    let mut rng = Lcg(0x9e37_79b9_7f4a_7c15u64);
    let mut next = || rng.next();
    for (name, mesh, boundary) in cases() {
        let regular: Vec<Domain> = domains(&mesh, boundary)
            .into_iter()
            .filter(|d| d.scale == 1.0 && !d.irregular.iter().any(|&x| x))
            .collect();
        if regular.is_empty() {
            continue;
        }
        let file = write(&mesh, &name);
        let points: Vec<(usize, f64, f64)> = regular
            .iter()
            .flat_map(|d| {
                (0..12)
                    .map(|_| (d.face, next(), next()))
                    .collect::<Vec<_>>()
            })
            .collect();
        let ours = evaluate(&mesh, boundary, &points);
        let theirs = oracle_eval(&file.0, &points, boundary_name(boundary), "bfr", None).unwrap();
        let (p, d) = compare(&ours, &theirs, size(&mesh), &vec![true; points.len()]);
        assert!(
            p < TOL && d < TOL,
            "{name} {boundary:?}: positions {p:.2e}, derivatives {d:.2e}"
        );
        worst = (worst.0.max(p), worst.1.max(d));
    }
    println!(
        "regular faces: positions {:.2e}, derivatives {:.2e}",
        worst.0, worst.1
    );
}

/// Points of every face outside the 2⁻¹⁰ squares at irregular corners, against the
/// patch table isolated to level 10 (regular patches there).
#[test]
fn irregular_faces_match_the_level_10_patch_table_outside_the_corner_squares() {
    if require_oracle().is_none() {
        return;
    }
    let mut worst = (0.0f64, 0.0f64);
    let mut rng = Lcg(0x2545_f491_4f6c_dd1du64);
    let mut next = || rng.next();
    for (name, mesh, boundary) in cases() {
        let file = write(&mesh, &name);
        let mut points = Vec::new();
        for d in domains(&mesh, boundary) {
            if !d.irregular.iter().any(|&x| x) {
                continue;
            }
            // Sub-faces sit one level down: their squares are 2⁻⁹ of the sub-face.
            let square = if d.scale == 1.0 {
                2f64.powi(-10)
            } else {
                2f64.powi(-9)
            };
            let mut placed = 0;
            while placed < 24 {
                // Log-uniform towards corner 0, then reflected to a random corner.
                let (s, t) = (2f64.powf(-12.0 * next()), 2f64.powf(-12.0 * next()));
                let corner = (4.0 * next()) as usize % 4;
                let (s, t) = match corner {
                    0 => (s, t),
                    1 => (1.0 - s, t),
                    2 => (1.0 - s, 1.0 - t),
                    _ => (s, 1.0 - t),
                };
                let near = |c: usize| {
                    let (cx, cy) = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)][c];
                    (s - cx).abs() < square && (t - cy).abs() < square
                };
                if (0..4).any(|c| d.irregular[c] && near(c)) {
                    continue;
                }
                points.push(d.uv(s, t));
                placed += 1;
            }
        }
        if points.is_empty() {
            continue;
        }
        let ours = evaluate(&mesh, boundary, &points);
        let theirs =
            oracle_eval(&file.0, &points, boundary_name(boundary), "patch", Some(10)).unwrap();
        let (p, d) = compare(&ours, &theirs, size(&mesh), &vec![true; points.len()]);
        assert!(
            p < TOL && d < 1e-11,
            "{name} {boundary:?}: positions {p:.2e}, derivatives {d:.2e}"
        );
        worst = (worst.0.max(p), worst.1.max(d));
    }
    println!(
        "irregular faces, patch table level 10: positions {:.2e}, derivatives {:.2e}",
        worst.0, worst.1
    );
}
