//! Feature-adaptive isolation evaluates the same surface as uniform isolation, with
//! memory that grows with the features rather than with the cage.

use limitsurf::design::BoundedTwoRing;
use limitsurf::eval::{EvalOptions, Evaluator, Isolation, LimitSample};
use limitsurf::mesh::PolyMesh;
use limitsurf::scheme::{BoundaryInterpolation, Bounded, CatmullClark, Scheme};
use limitsurf::shapes;

/// Parameters on every face: a grid, points on the dividing lines, and points towards
/// each corner down to 2⁻⁴⁰.
fn parameters() -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for a in 0..=6 {
        for b in 0..=6 {
            out.push((a as f64 / 6.0, b as f64 / 6.0));
        }
    }
    for k in [3, 9, 20, 40] {
        let e = (2.0f64).powi(-k);
        for (u, v) in [
            (e, e),
            (1.0 - e, e),
            (1.0 - e, 1.0 - e),
            (e, 1.0 - e),
            (e, 0.3),
        ] {
            out.push((u, v));
        }
    }
    out.extend([(0.5, 0.25), (0.25, 0.5), (0.125, 0.375), (0.49, 0.51)]);
    out
}

fn points(mesh: &PolyMesh, ev: &Evaluator) -> Vec<(usize, f64, f64)> {
    let mut out = Vec::new();
    for f in 0..ev.face_count() {
        let size = mesh.face_sizes[f] as usize;
        for &(u, v) in &parameters() {
            // An n-gon's domain is its sub-faces' tiles: scale into the first one.
            let (u, v) = if size == 4 {
                (u, v)
            } else {
                (u / 2.0, v / 2.0)
            };
            out.push((f, u, v));
        }
    }
    out
}

/// True when some vertex has exactly one face.
fn has_corner(mesh: &PolyMesh) -> bool {
    let mut count = vec![0usize; mesh.vertex_count()];
    for &v in &mesh.face_vertices {
        count[v as usize] += 1;
    }
    count.contains(&1)
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

fn norm(a: [f64; 3]) -> f64 {
    a.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Positions to 1e-12 of the cage's size, derivatives to 1e-9 relative, normals to 1e-9
/// over the sine of the angle between du and dv.
fn assert_same(name: &str, a: &LimitSample, b: &LimitSample, scale: f64, at: (usize, f64, f64)) {
    assert!(
        distance(a.position, b.position) <= 1e-12 * scale,
        "{name} at {at:?}: positions {:?} vs {:?}",
        a.position,
        b.position
    );
    for (da, db) in [(a.du, b.du), (a.dv, b.dv)] {
        let tol = 1e-9 * norm(da).max(norm(db)).max(scale);
        assert!(
            distance(da, db) <= tol,
            "{name} at {at:?}: derivative {da:?} vs {db:?}"
        );
    }
    // The normal's rounding grows as du and dv turn parallel (next to an edge-only
    // corner the two boundary edges become one smooth curve).
    let cross = norm([
        a.du[1] * a.dv[2] - a.du[2] * a.dv[1],
        a.du[2] * a.dv[0] - a.du[0] * a.dv[2],
        a.du[0] * a.dv[1] - a.du[1] * a.dv[0],
    ]);
    let sine = cross / (norm(a.du) * norm(a.dv)).max(f64::MIN_POSITIVE);
    assert!(
        distance(a.normal, b.normal) <= 1e-9 / sine.clamp(1e-6, 1.0),
        "{name} at {at:?}: normals {:?} vs {:?}",
        a.normal,
        b.normal
    );
    assert_eq!(
        a.at_irregular_vertex, b.at_irregular_vertex,
        "{name} at {at:?}"
    );
}

fn compare(name: &str, mesh: &PolyMesh, scheme: &dyn Scheme, options: &EvalOptions) -> Evaluator {
    let adaptive = Evaluator::new(mesh, scheme, options).expect("adaptive");
    let uniform = Evaluator::new(
        mesh,
        scheme,
        &options.clone().with_isolation(Isolation::Uniform),
    )
    .expect("uniform");
    // The edge-and-corner rule makes one-face corners sharp: those cages are isolated
    // uniformly (as every cage with sharp features).
    let corners = options.boundary == BoundaryInterpolation::EdgeAndCorner && has_corner(mesh);
    assert_eq!(
        adaptive.is_adaptive(),
        !corners,
        "{name}: untagged cages isolate adaptively"
    );
    assert!(!uniform.is_adaptive());
    let (lo, hi) = mesh.bounding_box().expect("non-empty");
    let scale = distance(lo, hi).max(1.0);
    let pts = points(mesh, &adaptive);
    let a = adaptive.evaluate_many(&pts);
    let b = uniform.evaluate_many(&pts);
    for ((x, y), at) in a.iter().zip(&b).zip(&pts) {
        match (x, y) {
            (Ok(x), Ok(y)) => assert_same(name, x, y, scale, *at),
            (Err(x), Err(y)) => assert_eq!(x.to_string(), y.to_string(), "{name} at {at:?}"),
            _ => panic!("{name} at {at:?}: {x:?} vs {y:?}"),
        }
    }
    // One point at a time takes the same path as the batch.
    for (k, at) in pts.iter().enumerate().step_by(7) {
        let one = adaptive.evaluate(at.0, at.1, at.2);
        match (&one, &a[k]) {
            (Ok(x), Ok(y)) => assert_eq!(x, y, "{name} at {at:?}"),
            (Err(_), Err(_)) => {}
            _ => panic!("{name} at {at:?}: {one:?} vs {:?}", a[k]),
        }
    }
    adaptive
}

#[test]
fn adaptive_equals_uniform_on_the_asset_suite() {
    let schemes: Vec<Box<dyn Scheme>> = vec![
        Box::new(CatmullClark),
        Box::new(Bounded::new(0.9).unwrap()),
        Box::new(BoundedTwoRing::new(0.9).unwrap()),
    ];
    for (name, mesh) in shapes::asset_suite() {
        for scheme in &schemes {
            for boundary in [
                BoundaryInterpolation::EdgeOnly,
                BoundaryInterpolation::EdgeAndCorner,
            ] {
                let options = EvalOptions::default().with_boundary(boundary);
                let (Ok(_), Ok(_)) = (
                    Evaluator::new(&mesh, scheme.as_ref(), &options),
                    Evaluator::new(
                        &mesh,
                        scheme.as_ref(),
                        &options.clone().with_isolation(Isolation::Uniform),
                    ),
                ) else {
                    // Both refuse, or the comparison below says which one does.
                    let a = Evaluator::new(&mesh, scheme.as_ref(), &options).is_ok();
                    let u = Evaluator::new(
                        &mesh,
                        scheme.as_ref(),
                        &options.clone().with_isolation(Isolation::Uniform),
                    )
                    .is_ok();
                    assert_eq!(a, u, "{name} {}: one isolation refuses", scheme.name());
                    continue;
                };
                let label = format!("{name} {} {boundary:?}", scheme.name());
                compare(&label, &mesh, scheme.as_ref(), &options);
            }
        }
    }
}

#[test]
fn close_evs_are_refined_locally() {
    let mesh = shapes::rotated_torus(40, 20);
    for scheme in [
        Box::new(CatmullClark) as Box<dyn Scheme>,
        Box::new(Bounded::new(0.9).unwrap()),
        Box::new(BoundedTwoRing::new(0.9).unwrap()),
    ] {
        let options = EvalOptions::default();
        let adaptive = compare("rotated torus", &mesh, scheme.as_ref(), &options);
        let uniform = Evaluator::new(
            &mesh,
            scheme.as_ref(),
            &options.clone().with_isolation(Isolation::Uniform),
        )
        .unwrap();
        assert_eq!(adaptive.irregular_vertex_count(), 16);
        assert!(adaptive.isolation_level() >= 2, "close EVs need levels");
        // Uniform keeps the whole cage at its last level; adaptive, the base cage and a
        // patch of bounded size per feature at each level.
        let cage = mesh.face_count();
        assert!(
            adaptive.isolation_faces() < cage + 16 * 4000,
            "{} faces kept",
            adaptive.isolation_faces()
        );
        assert!(uniform.isolation_faces() >= cage * 16);
    }
}

#[test]
fn cuts_that_meet_a_real_boundary() {
    // Cages large enough that the cut around the EV has an artificial border, and
    // whose real boundary lies within its reach.
    let cages = [
        (
            "grid, rotations at the border",
            shapes::rotated_grid(16, &[(0, 0), (1, 6), (13, 14)]),
        ),
        (
            "grid, rotations inside",
            shapes::rotated_grid(16, &[(3, 3), (7, 8), (11, 2)]),
        ),
    ];
    for (name, mesh) in &cages {
        for scheme in [
            Box::new(CatmullClark) as Box<dyn Scheme>,
            Box::new(Bounded::new(0.9).unwrap()),
        ] {
            let ev = compare(name, mesh, scheme.as_ref(), &EvalOptions::default());
            assert!(
                ev.isolation_faces() > mesh.face_count(),
                "{name}: something refined"
            );
        }
    }
}

#[test]
fn one_more_feature_costs_a_bounded_amount() {
    // The same features on a four times larger cage: the kept faces beyond the cage
    // itself do not grow with it.
    let small = shapes::rotated_torus(40, 20);
    let large = shapes::rotated_torus(80, 20);
    let extra = |mesh: &PolyMesh| {
        let ev = Evaluator::new(mesh, &CatmullClark, &EvalOptions::default()).unwrap();
        (
            ev.isolation_faces() - mesh.face_count(),
            ev.irregular_vertex_count(),
        )
    };
    let (a, na) = extra(&small);
    let (b, nb) = extra(&large);
    assert_eq!((na, nb), (16, 64));
    // Four times the features, four times the extra faces (to within the rounding of
    // where the cuts meet).
    assert!(b <= 4 * a + a / 4, "{a} extra faces for 16 EVs, {b} for 64");
}
