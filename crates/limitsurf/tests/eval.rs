//! The exactness contract of `limitsurf::eval` (module docs), one test per sentence.

mod common;

use common::rng::Lcg;

use limitsurf::eval::{EvalOptions, Evaluator, LimitSample};
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{BoundaryInterpolation, Bounded, CatmullClark, Scheme};
use limitsurf::shapes;

fn schemes() -> Vec<(&'static str, Box<dyn Scheme>)> {
    vec![
        ("catmull-clark", Box::new(CatmullClark)),
        ("bounded 0.9", Box::new(Bounded::new(0.9).unwrap())),
        ("bounded tuned", Box::new(Bounded::tuned())),
    ]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn size(mesh: &PolyMesh) -> f64 {
    let (lo, hi) = mesh.bounding_box().unwrap();
    dist(lo, hi)
}

/// The vertex at dyadic point (a, b)/2^k of a quad domain that is face `face` of level
/// `start` (a base quad at level 0, or an n-gon's sub-face at level 1), found by
/// descending the plan's topologies (child c of a face sits at its corner c, its corner
/// 0 at the parent corner, corner 1 towards the next corner).
fn dyadic_vertex(
    plan: &RefinementPlan,
    start: usize,
    face: usize,
    a: u64,
    b: u64,
    k: usize,
) -> usize {
    // Track the point in integer units of the current face: (x, y) in [0, 2^(k−l)].
    let (mut f, mut x, mut y) = (face, a as i64, b as i64);
    for step in 0..k {
        let half = 1i64 << (k - step - 1);
        let c = match (x >= half, y >= half) {
            (false, false) => 0,
            (true, false) => 1,
            (true, true) => 2,
            (false, true) => 3,
        };
        let full = 2 * half;
        // Child coordinates: rotate so that the child's corner 0 is the parent corner c.
        (x, y) = match c {
            0 => (x, y),
            1 => (y, full - x),
            2 => (full - x, full - y),
            _ => (full - y, x),
        };
        f = plan.topology(start + step).face_offsets()[f] as usize + c;
        assert!(x <= half && y <= half, "point left its quadrant");
    }
    let corner = match (x, y) {
        (0, 0) => 0,
        (1, 0) => 1,
        (1, 1) => 2,
        (0, 1) => 3,
        _ => unreachable!("dyadic point is not a corner: ({x}, {y})"),
    };
    plan.topology(start + k).face(f)[corner] as usize
}

/// The dyadic points of the plan's last level in every quad domain of `mesh` (quads,
/// and n-gon sub-faces in Bfr's layout), with the vertex that sits at each.
fn dyadic_points(mesh: &PolyMesh, plan: &RefinementPlan) -> (Vec<(usize, f64, f64)>, Vec<usize>) {
    let levels = plan.levels();
    let offsets = plan.topology(0).face_offsets();
    let mut points = Vec::new();
    let mut vertices = Vec::new();
    for (f, face) in mesh.faces().enumerate() {
        let domains: Vec<(usize, usize, (f64, f64), f64)> = if face.len() == 4 {
            vec![(0, f, (0.0, 0.0), 1.0)]
        } else {
            let dim = (face.len() as f64).sqrt().ceil() as usize;
            (0..face.len())
                .map(|i| {
                    (
                        1,
                        offsets[f] as usize + i,
                        ((i % dim) as f64, (i / dim) as f64),
                        0.5,
                    )
                })
                .collect()
        };
        for (start, g, origin, scale) in domains {
            let k = levels - start;
            let n = 1u64 << k;
            for a in 0..=n {
                for b in 0..=n {
                    let (s, t) = (a as f64 / n as f64, b as f64 / n as f64);
                    points.push((f, origin.0 + scale * s, origin.1 + scale * t));
                    vertices.push(dyadic_vertex(plan, start, g, a, b, k));
                }
            }
        }
    }
    (points, vertices)
}

/// Evaluation at dyadic (u, v) equals refinement to that level followed by the limit
/// stencils, on every face of the asset suite (n-gons included), for every scheme and
/// for a scheme read from a file.
#[test]
fn dyadic_points_equal_refinement_then_limit_stencils() {
    let mut worst = 0.0f64;
    let mut all = schemes();
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../schemes/bounded-0.8.toml");
    let (custom, _) = limitsurf::analysis::load_scheme(&file).unwrap();
    all.push(("file bounded-0.8", Box::new(custom)));
    // Tuned 2-ring rules at valence 8 (the neighbours' vertex points and the 1-ring's
    // outer edges), Bounded's elsewhere.
    let params = [0.02, -0.01, 0.015, 0.01, 0.02, -0.01];
    let ring = limitsurf::analysis::bounded_ring(0.9, params, 8).unwrap();
    all.push(("bounded-ring 0.9", Box::new(ring)));
    for (name, mesh) in shapes::asset_suite() {
        let topology = Topology::new(&mesh).unwrap();
        // Level 2 in every quad domain (an n-gon's sub-faces start one level down).
        let k = if topology.is_all_quads() { 2 } else { 3 };
        for (scheme_name, scheme) in &all {
            let options = RefineOptions::default();
            let plan = match RefinementPlan::new(&topology, scheme.as_ref(), k, &options) {
                Ok(plan) => plan,
                Err(e) => {
                    // A scheme may not cover every valence: both refuse alike.
                    let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default());
                    assert_eq!(eval.unwrap_err().to_string(), e.to_string());
                    continue;
                }
            };
            let refined = plan.refine_positions(&mesh.positions).unwrap();
            let limit = LimitPlan::new(plan.topology(k), scheme.as_ref(), &options)
                .unwrap()
                .apply(&refined)
                .unwrap();
            let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
            let scale = size(&mesh);
            let (points, vertices) = dyadic_points(&mesh, &plan);
            let samples: Vec<LimitSample> = eval
                .evaluate_many(&points)
                .into_iter()
                .collect::<Result<_, _>>()
                .unwrap();
            for ((s, &v), p) in samples.iter().zip(&vertices).zip(&points) {
                let expected = std::array::from_fn(|i| limit.positions[3 * v + i]);
                let d = dist(s.position, expected) / scale;
                worst = worst.max(d);
                assert!(
                    d < 1e-12,
                    "{name} / {scheme_name} at {p:?}: vertex {v}: {:?} vs {expected:?} ({d:.2e})",
                    s.position
                );
                let normal = std::array::from_fn(|i| limit.normals[3 * v + i]);
                let a = angle(s.normal, normal);
                assert!(
                    a < 1e-9,
                    "{name} / {scheme_name} at {p:?}: normal {a:.2e} rad off"
                );
            }
        }
    }
    println!("worst dyadic difference: {worst:.2e}");
}

/// The faces of `fan(n, m)` at the centre have it at their corner 0: face s·m².
fn centre_face(m: usize) -> usize {
    let _ = m;
    0
}

fn angle(a: [f64; 3], b: [f64; 3]) -> f64 {
    let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    dist(cross, [0.0; 3]).atan2(dot)
}

/// At an irregular vertex the position is the scheme's limit stencil applied to the
/// vertex's 1-ring, and the normal the cross product of its tangent stencils.
#[test]
fn the_irregular_vertex_is_the_limit_stencil_of_its_ring() {
    use limitsurf::analysis::analyze;
    use limitsurf::refine::gather;
    use limitsurf::scheme::Reach;
    for n in [3, 5, 8, 12, 24, 64, 100] {
        for (name, scheme) in [
            ("catmull-clark", Box::new(CatmullClark) as Box<dyn Scheme>),
            ("bounded 0.9", Box::new(Bounded::new(0.9).unwrap())),
        ] {
            let mesh = shapes::fan(n, 4);
            let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
            let s = eval.evaluate(centre_face(4), 0.0, 0.0).unwrap();
            assert!(s.at_irregular_vertex);
            assert_eq!([s.duu, s.duv, s.dvv], [[0.0; 3]; 3]);
            let topology = Topology::new(&mesh).unwrap();
            let a = analyze(scheme.as_ref(), n, Reach::OneRing).unwrap();
            let hood = gather(&topology, 0, Reach::OneRing).unwrap();
            let apply = |w: &[f64]| -> [f64; 3] {
                let mut acc = [0.0; 3];
                for (&p, &x) in hood.points.iter().zip(w) {
                    (0..3).for_each(|k| acc[k] += x * mesh.positions[3 * p as usize + k]);
                }
                acc
            };
            let limit = apply(&a.stencils.limit);
            let d = dist(s.position, limit);
            assert!(d < 1e-13, "{name} n={n}: {:?} vs {limit:?}", s.position);
            let t = [
                apply(&a.stencils.tangents[0]),
                apply(&a.stencils.tangents[1]),
            ];
            let normal_angle = angle(s.normal, t[0]).min(angle(s.normal, t[1]));
            // The normal is perpendicular to both tangents.
            assert!(
                (normal_angle - std::f64::consts::FRAC_PI_2).abs() < 1e-12,
                "{name} n={n}"
            );
            // du and dv are unit tangents along the face's edges, in the tangent plane.
            for d in [s.du, s.dv] {
                assert!((dist(d, [0.0; 3]) - 1.0).abs() < 1e-12);
                let off = (angle(d, s.normal) - std::f64::consts::FRAC_PI_2).abs();
                assert!(
                    off < 1e-9,
                    "{name} n={n}: edge tangent {off:.2e} off the plane"
                );
            }
        }
    }
}

/// |P(2^-k, 2^-k) − P(0,0)| shrinks by λ per level, and normals converge to the
/// tangent-stencil normal, finite and unit down to 2^-1000 and the smallest subnormal.
#[test]
fn approach_to_the_vertex_shrinks_by_lambda_and_normals_converge() {
    for (name, scheme, lambda) in [
        (
            "bounded 0.9",
            Box::new(Bounded::new(0.9).unwrap()) as Box<dyn Scheme>,
            0.9f64,
        ),
        ("bounded 0.7", Box::new(Bounded::new(0.7).unwrap()), 0.7),
        (
            "catmull-clark",
            Box::new(CatmullClark),
            limitsurf::scheme::catmull_clark_subdominant(8),
        ),
    ] {
        let mesh = shapes::fan(8, 4);
        let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
        let centre = eval.evaluate(0, 0.0, 0.0).unwrap();
        let at = |k: i32| eval.evaluate(0, 2f64.powi(-k), 2f64.powi(-k)).unwrap();
        let gap = |k: i32| dist(at(k).position, centre.position);
        // The ratio converges like (μ/λ)^k; positions resolve offsets down to ~1e-16.
        let deepest = (1e-10f64.ln() / lambda.ln()) as i32;
        for k in [deepest - 20, deepest - 10, deepest] {
            let ratio = gap(k + 1) / gap(k);
            assert!(
                (ratio - lambda).abs() < 1e-5,
                "{name}: ratio {ratio} at level {k}"
            );
        }
        let mut last = f64::INFINITY;
        for k in [10, 20, 40, 80, 160] {
            let a = angle(at(k).normal, centre.normal);
            assert!(
                a <= last + 1e-15,
                "{name}: normal error grew at level {k}: {a}"
            );
            last = a;
        }
        assert!(
            last < 1e-6,
            "{name}: normal still {last} rad off at level 160"
        );
        for (u, v) in [
            (2f64.powi(-1000), 2f64.powi(-1000)),
            (f64::MIN_POSITIVE * 1e-15, 0.0),
            (0.0, 5e-324),
        ] {
            let s = eval.evaluate(0, u, v).unwrap();
            assert!(!s.at_irregular_vertex);
            assert!(
                (dist(s.normal, [0.0; 3]) - 1.0).abs() < 1e-12,
                "{name}: normal at {u:e}"
            );
            assert!(
                angle(s.normal, centre.normal) < 1e-9,
                "{name} at ({u:e}, {v:e})"
            );
            assert!(s.position.iter().all(|x| x.is_finite()));
            // (2λ)^1074 ≤ 1.8^1074 ≈ 1e274: large but finite.
            assert!(s.du.iter().chain(&s.dv).all(|x| x.is_finite()), "{name}");
        }
    }
}

/// Evaluating a point set in one batch gives exactly what evaluating each point does.
#[test]
fn batches_equal_single_points() {
    let mesh = shapes::fan(5, 3);
    let scheme = Bounded::new(0.9).unwrap();
    let eval = Evaluator::new(&mesh, &scheme, &EvalOptions::default()).unwrap();
    let mut points = Vec::new();
    for f in 0..mesh.face_count() {
        for k in 0..40 {
            let u = 2f64.powi(-(k % 23)) * 0.73;
            let v = 2f64.powi(-(k % 17)) * 0.41;
            points.push((f, u, v));
        }
    }
    let many = eval.evaluate_many(&points);
    for (p, s) in points.iter().zip(many) {
        assert_eq!(s.unwrap(), eval.evaluate(p.0, p.1, p.2).unwrap(), "{p:?}");
    }
}

/// Quad-face points, many of them close to corners.
fn sample_points(mesh: &PolyMesh, per_face: usize, seed: u64) -> Vec<(usize, f64, f64)> {
    let mut rng = Lcg(seed);
    let mut out = Vec::new();
    for (f, face) in mesh.faces().enumerate() {
        if face.len() != 4 {
            continue;
        }
        for i in 0..per_face {
            let (u, v) = (rng.next(), rng.next());
            let shrink = 2f64.powi(-((i % 5) as i32) * 6);
            out.push((f, u * shrink, v * shrink));
        }
    }
    out
}

/// Positions are affine-invariant: evaluating a transformed mesh gives the transformed
/// points.
#[test]
fn positions_are_affine_invariant() {
    let m = [[0.8, -0.3, 0.2], [0.1, 1.2, -0.4], [0.3, 0.2, 0.9]];
    let offset = [2.0, -1.5, 0.7];
    let map = |p: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| offset[i] + (0..3).map(|j| m[i][j] * p[j]).sum::<f64>())
    };
    for (name, mesh) in shapes::asset_suite() {
        let mut moved = mesh.clone();
        for v in 0..mesh.vertex_count() {
            let q = map(mesh.position(v));
            moved.positions[3 * v..3 * v + 3].copy_from_slice(&q);
        }
        for (scheme_name, scheme) in schemes().into_iter().take(2) {
            let options = EvalOptions::default();
            let a = Evaluator::new(&mesh, scheme.as_ref(), &options).unwrap();
            let b = Evaluator::new(&moved, scheme.as_ref(), &options).unwrap();
            let points = sample_points(&mesh, 6, 7);
            let scale = size(&moved);
            for (p, (x, y)) in points.iter().zip(
                a.evaluate_many(&points)
                    .into_iter()
                    .zip(b.evaluate_many(&points)),
            ) {
                let (x, y) = (x.unwrap(), y.unwrap());
                let d = dist(map(x.position), y.position) / scale;
                assert!(d < 1e-13, "{name} / {scheme_name} at {p:?}: {d:.2e}");
            }
        }
    }
}

/// The (u, v) of the point at parameter `t` along edge `e` of a quad (edge e runs from
/// corner e to corner e + 1).
fn on_edge(e: usize, t: f64) -> (f64, f64) {
    match e {
        0 => (t, 0.0),
        1 => (1.0, t),
        2 => (1.0 - t, 1.0),
        _ => (0.0, 1.0 - t),
    }
}

/// The (face, u, v) at fraction `tau` along edge `e` (from corner e to corner e + 1) of
/// base face `face` of size `n`: on the quad's boundary, or for an n-gon on the edges of
/// its sub-faces i (first half) and i + 1 (second half) in Bfr's layout.
fn along_edge(face: usize, n: usize, e: usize, tau: f64) -> (usize, f64, f64) {
    if n == 4 {
        let (u, v) = on_edge(e, tau);
        return (face, u, v);
    }
    let dim = (n as f64).sqrt().ceil() as usize;
    let origin = |i: usize| ((i % dim) as f64, (i / dim) as f64);
    if tau < 0.5 {
        // Sub-face e's edge 0, from the vertex to the edge's midpoint.
        let o = origin(e);
        (face, o.0 + tau, o.1)
    } else {
        // Sub-face e + 1's edge 3, from the edge's midpoint to its vertex.
        let o = origin((e + 1) % n);
        (face, o.0, o.1 + 0.5 * (2.0 - 2.0 * tau))
    }
}

/// Adjacent faces agree on their shared edge: positions to rounding, normals to 1e-9,
/// including points next to irregular vertices, and the seams between an n-gon's
/// sub-faces.
#[test]
fn adjacent_faces_agree_on_shared_edges() {
    for (name, mesh) in shapes::asset_suite() {
        let faces: Vec<&[u32]> = mesh.faces().collect();
        let mut edge_at: std::collections::HashMap<(u32, u32), (usize, usize)> = Default::default();
        for (f, face) in faces.iter().enumerate() {
            for e in 0..face.len() {
                edge_at.insert((face[e], face[(e + 1) % face.len()]), (f, e));
            }
        }
        // Dyadic, so that 1 − t is exact too (the other face's parameter).
        let ts = [
            2f64.powi(-30),
            3.0 / 1024.0,
            0.25,
            0.5,
            23.0 / 32.0,
            1.0 - 2f64.powi(-10),
        ];
        let mut ours = Vec::new();
        let mut theirs = Vec::new();
        for (&(a, b), &(f, e)) in &edge_at {
            let Some(&(g, d)) = edge_at.get(&(b, a)) else {
                continue;
            };
            for &t in &ts {
                ours.push(along_edge(f, faces[f].len(), e, t));
                // The other face runs the edge the other way.
                theirs.push(along_edge(g, faces[g].len(), d, 1.0 - t));
            }
        }
        for (f, face) in faces.iter().enumerate() {
            let n = face.len();
            if n == 4 {
                continue;
            }
            let dim = (n as f64).sqrt().ceil() as usize;
            let origin = |i: usize| ((i % dim) as f64, (i / dim) as f64);
            // The seam from edge i's midpoint to the centre: sub-face i's edge 1 and
            // sub-face i + 1's edge 2.
            for i in 0..n {
                let (p, q) = (origin(i), origin((i + 1) % n));
                for &t in &ts {
                    ours.push((f, p.0 + 0.5, p.1 + 0.5 * t));
                    theirs.push((f, q.0 + 0.5 * t, q.1 + 0.5));
                }
            }
        }
        for (scheme_name, scheme) in schemes().into_iter().take(2) {
            let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
            let scale = size(&mesh);
            let x = eval.evaluate_many(&ours);
            let y = eval.evaluate_many(&theirs);
            for (((p, q), x), y) in ours.iter().zip(&theirs).zip(x).zip(y) {
                let (x, y) = (x.unwrap(), y.unwrap());
                let d = dist(x.position, y.position) / scale;
                assert!(
                    d < 1e-13,
                    "{name} / {scheme_name} at {p:?} / {q:?}: positions {d:.2e}"
                );
                let a = angle(x.normal, y.normal);
                assert!(
                    a < 1e-9,
                    "{name} / {scheme_name} at {p:?} / {q:?}: normals {a:.2e} rad"
                );
            }
        }
    }
}

/// Derivatives agree with central differences of positions (first) and of first
/// derivatives (second), away from irregular vertices.
#[test]
fn derivatives_agree_with_finite_differences() {
    for (name, mesh) in shapes::asset_suite() {
        for (scheme_name, scheme) in schemes().into_iter().take(2) {
            let eval = match Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()) {
                Ok(e) => e,
                Err(e) => panic!("{name}: {e}"),
            };
            let mut rng = Lcg(11);
            for (f, face) in mesh.faces().enumerate() {
                if face.len() != 4 {
                    continue;
                }
                let (u, v) = (0.1 + 0.8 * rng.next(), 0.1 + 0.8 * rng.next());
                let h = 1e-5;
                let at = |u: f64, v: f64| eval.evaluate(f, u, v).unwrap();
                let s = at(u, v);
                let scale = dist(s.du, [0.0; 3]) + dist(s.dv, [0.0; 3]);
                let fd = |a: [f64; 3], b: [f64; 3]| -> [f64; 3] {
                    std::array::from_fn(|k| (a[k] - b[k]) / (2.0 * h))
                };
                let du = fd(at(u + h, v).position, at(u - h, v).position);
                let dv = fd(at(u, v + h).position, at(u, v - h).position);
                let duu = fd(at(u + h, v).du, at(u - h, v).du);
                let duv = fd(at(u, v + h).du, at(u, v - h).du);
                let dvv = fd(at(u, v + h).dv, at(u, v - h).dv);
                for (what, a, b) in [
                    ("du", s.du, du),
                    ("dv", s.dv, dv),
                    ("duu", s.duu, duu),
                    ("duv", s.duv, duv),
                    ("dvv", s.dvv, dvv),
                ] {
                    let d = dist(a, b) / scale;
                    assert!(
                        d < 1e-6,
                        "{name} / {scheme_name} face {f} ({u}, {v}) {what}: {a:?} vs {b:?}"
                    );
                }
            }
        }
    }
}

/// Bad points are errors naming the face, never panics.
#[test]
fn bad_points_are_errors() {
    let mesh = shapes::cube();
    let eval = Evaluator::new(&mesh, &CatmullClark, &EvalOptions::default()).unwrap();
    for (f, u, v) in [
        (6, 0.5, 0.5),
        (0, -0.1, 0.5),
        (0, 0.5, 1.5),
        (0, f64::NAN, 0.5),
        (0, 0.5, f64::INFINITY),
    ] {
        let e = eval.evaluate(f, u, v).unwrap_err();
        assert!(e.is_user_error(), "{e}");
        assert!(e.to_string().contains(&format!("face {f}")), "{e}");
    }
    let many = eval.evaluate_many(&[(0, 0.5, 0.5), (9, 0.0, 0.0)]);
    assert!(many[0].is_ok() && many[1].is_err());
}

/// Both boundary rules: dyadic points of open meshes equal refinement then limit
/// stencils, corners and boundary irregular vertices included.
#[test]
fn boundaries_under_both_rules() {
    let k = 3;
    for (name, mesh) in shapes::asset_suite() {
        let topology = Topology::new(&mesh).unwrap();
        if topology.is_closed() || !topology.is_all_quads() {
            continue;
        }
        for boundary in [
            BoundaryInterpolation::EdgeOnly,
            BoundaryInterpolation::EdgeAndCorner,
        ] {
            for (scheme_name, scheme) in schemes().into_iter().take(2) {
                let options = RefineOptions::default().with_boundary(boundary);
                let plan = RefinementPlan::new(&topology, scheme.as_ref(), k, &options).unwrap();
                let refined = plan.refine_positions(&mesh.positions).unwrap();
                let limit = LimitPlan::new(plan.topology(k), scheme.as_ref(), &options)
                    .unwrap()
                    .apply(&refined)
                    .unwrap();
                let eval_options = EvalOptions::default().with_boundary(boundary);
                let eval = Evaluator::new(&mesh, scheme.as_ref(), &eval_options).unwrap();
                let n = 1u64 << k;
                for f in 0..mesh.face_count() {
                    for a in 0..=n {
                        for b in 0..=n {
                            let (u, v) = (a as f64 / n as f64, b as f64 / n as f64);
                            let s = eval.evaluate(f, u, v).unwrap();
                            let w = dyadic_vertex(&plan, 0, f, a, b, k);
                            let expected = std::array::from_fn(|i| limit.positions[3 * w + i]);
                            let d = dist(s.position, expected) / size(&mesh);
                            assert!(
                                d < 1e-12,
                                "{name} / {scheme_name} / {boundary:?}: ({f}, {u}, {v}) {d:.2e}"
                            );
                            let nd =
                                angle(s.normal, std::array::from_fn(|i| limit.normals[3 * w + i]));
                            assert!(nd < 1e-9, "{name} / {scheme_name} / {boundary:?}: normal at ({f}, {u}, {v}) {nd:.2e}");
                        }
                    }
                }
            }
        }
    }
}

/// Bad meshes and budgets are errors that say what is wrong, never panics.
#[test]
fn bad_meshes_and_budgets_are_errors() {
    let mut mesh = shapes::cube();
    mesh.positions[4] = f64::NAN;
    let e = Evaluator::new(&mesh, &CatmullClark, &EvalOptions::default()).unwrap_err();
    assert!(
        e.is_user_error() && e.to_string().contains("vertex 1"),
        "{e}"
    );
    // The cube's EVs are adjacent: isolating them takes three steps (384 faces).
    let cube = shapes::cube();
    let tight = EvalOptions::default().with_max_faces(100);
    let e = Evaluator::new(&cube, &CatmullClark, &tight).unwrap_err();
    assert!(e.to_string().contains("max_faces"), "{e}");
    let ok = Evaluator::new(&cube, &CatmullClark, &EvalOptions::default()).unwrap();
    assert_eq!(
        (
            ok.isolation_level(),
            ok.irregular_vertex_count(),
            ok.template_count()
        ),
        (3, 8, 1)
    );
}

/// The characteristic map: zero at the EV, χ(u/2, v/2) = λ χ(u, v), spokes straight
/// rays at multiples of 2π/n, Jacobian positive (regular, counter-clockwise).
#[test]
fn the_characteristic_map_is_self_similar_with_straight_spokes() {
    for (name, scheme, lambda) in [
        (
            "catmull-clark",
            Box::new(CatmullClark) as Box<dyn Scheme>,
            limitsurf::scheme::catmull_clark_subdominant(8),
        ),
        ("bounded 0.9", Box::new(Bounded::new(0.9).unwrap()), 0.9),
    ] {
        let mesh = shapes::fan(8, 4);
        let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
        let chi = |u: f64, v: f64| eval.characteristic_map(0, u, v).unwrap().unwrap();
        assert!(dist(chi(0.0, 0.0).position, [0.0; 3]) < 1e-15);
        let mut rng = Lcg(3);
        for _ in 0..50 {
            let (u, v) = (rng.next(), rng.next());
            let (a, b) = (chi(u, v), chi(u / 2.0, v / 2.0));
            let scaled = a.position.map(|x| lambda * x);
            assert!(dist(b.position, scaled) < 1e-13, "{name} at ({u}, {v})");
            let det = a.du[0] * a.dv[1] - a.du[1] * a.dv[0];
            assert!(det > 0.0, "{name}: Jacobian {det} at ({u}, {v})");
        }
        // The u-edge of face 0 is a spoke: a straight ray at a multiple of 2π/8.
        let angle0 = chi(1.0, 0.0).position[1].atan2(chi(1.0, 0.0).position[0]);
        let sector = angle0 / (std::f64::consts::PI / 4.0);
        assert!(
            (sector - sector.round()).abs() < 1e-12,
            "{name}: spoke at {angle0}"
        );
        for u in [0.9, 0.5, 0.1, 1e-3, 1e-9] {
            let p = chi(u, 0.0).position;
            assert!(
                (p[1].atan2(p[0]) - angle0).abs() < 1e-12,
                "{name}: spoke bends at {u}"
            );
        }
        // Outside the EV's region there is no map.
        let far = mesh.face_count() - 1;
        assert!(eval.characteristic_map(far, 0.5, 0.5).unwrap().is_none());
    }
}

/// Curvatures from the fundamental forms: a grid whose control points sample the
/// parabolic cylinder z = a x² + b has a limit surface z = a x² + const (cubic B-splines
/// reproduce quadratics), so K = 0 and H = a (with the +z normal) at x = 0.
#[test]
fn curvatures_of_a_parabolic_cylinder() {
    let mut mesh = shapes::grid(8, 8);
    let a = 0.3;
    for p in mesh.positions.chunks_exact_mut(3) {
        p[2] = a * (p[0] - 4.0).powi(2) + 1.0;
    }
    let surface = Evaluator::new(&mesh, &CatmullClark, &EvalOptions::default()).unwrap();
    // Face (3, 3)'s far corner is x = 4.
    let s = surface.evaluate(3 * 8 + 3, 1.0, 0.5).unwrap();
    assert!((s.position[0] - 4.0).abs() < 1e-12, "{:?}", s.position);
    let (k, h) = s.curvatures();
    assert!(k.abs() < 1e-12 && (h - a).abs() < 1e-12, "K {k}, H {h}");
    let ev = shapes::fan(8, 3);
    let surface = Evaluator::new(&ev, &CatmullClark, &EvalOptions::default()).unwrap();
    let (k, h) = surface.evaluate(0, 0.0, 0.0).unwrap().curvatures();
    assert!(k.is_nan() && h.is_nan());
}

/// A cage scaled by 1e200 or 1e-200 has the unit cage's normals (unit, to rounding) in
/// evaluation and at the limit points, and positions and derivatives scaled by the
/// factor: no overflow to infinity, no underflow to zero-length normals.
#[test]
fn huge_and_tiny_cages_keep_unit_normals() {
    use limitsurf::limit::LimitPlan;
    let unit = shapes::cube();
    let points = [(0usize, 0.3, 0.2), (0, 0.0, 0.0), (3, 1e-9, 0.5)];
    let options = EvalOptions::default();
    let reference = Evaluator::new(&unit, &CatmullClark, &options).unwrap();
    for factor in [1e200, 1e-200] {
        let mut mesh = unit.clone();
        mesh.positions.iter_mut().for_each(|x| *x *= factor);
        let eval = Evaluator::new(&mesh, &CatmullClark, &options).unwrap();
        for &(f, u, v) in &points {
            let (a, b) = (
                eval.evaluate(f, u, v).unwrap(),
                reference.evaluate(f, u, v).unwrap(),
            );
            for k in 0..3 {
                assert!(
                    (a.normal[k] - b.normal[k]).abs() < 1e-12,
                    "{factor:e}: {a:?}"
                );
                assert!(
                    (a.position[k] / factor - b.position[k]).abs() < 1e-12,
                    "{factor:e} ({f}, {u}, {v}): {a:?} {b:?}"
                );
                // At an irregular vertex du is a unit tangent, not a derivative.
                let scale = if a.at_irregular_vertex { 1.0 } else { factor };
                assert!((a.du[k] / scale - b.du[k]).abs() < 1e-12, "{factor:e}");
            }
        }
        let topology = Topology::new(&mesh).unwrap();
        let frame = LimitPlan::new(&topology, &CatmullClark, &RefineOptions::default())
            .unwrap()
            .apply(&mesh.positions)
            .unwrap();
        for n in frame.normals.chunks_exact(3) {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((len - 1.0).abs() < 1e-12, "{factor:e}: limit normal {n:?}");
        }
    }
}

/// A [`FacePoint`] near any corner is as exact as (u, v) near (0, 0): on the cube (an EV
/// at every corner of every face) under λ = 0.9, points 2⁻ᵏ from each corner along the
/// diagonal approach the corner's limit point by λ per level (up to the μ/λ = 0.9 per
/// level of the next eigenvalue), down to k = 100, where 1 − 2⁻ᵏ would already be 1 in
/// f64 and the points would all sit on the corner; away from the corner they equal the
/// (u, v) evaluation.
#[test]
fn corner_points_stay_exact_far_below_the_resolution_of_u() {
    use limitsurf::eval::FacePoint;
    let mesh = shapes::cube();
    let scheme = Bounded::new(0.9).unwrap();
    let eval = Evaluator::new(&mesh, &scheme, &EvalOptions::default()).unwrap();
    for face in 0..mesh.face_count() {
        for corner in 0..4u8 {
            let at = |x: f64, y: f64| {
                eval.evaluate_at(&FacePoint::near_corner(face, None, corner, x, y))
                    .unwrap()
            };
            let (cu, cv): (f64, f64) =
                [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)][corner as usize];
            let (x, y) = (0.25, 0.375);
            let (u, v) = ((cu - x).abs(), (cv - y).abs());
            let plain = eval.evaluate(face, u, v).unwrap();
            assert!(dist(at(x, y).position, plain.position) < 1e-15);
            let ev = at(0.0, 0.0).position;
            let mut last = dist(at(2f64.powi(-40), 2f64.powi(-40)).position, ev);
            for k in 41..=100 {
                let d = dist(at(2f64.powi(-k), 2f64.powi(-k)).position, ev);
                assert!(
                    (d / last - 0.9).abs() < 0.5 * 0.9f64.powi(k) + 1e-9,
                    "face {face} corner {corner} k {k}: ratio {}",
                    d / last
                );
                last = d;
            }
        }
    }
}
