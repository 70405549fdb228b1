//! `Derivatives::First` computes the same position, first derivatives and normal as
//! `Derivatives::Second`, bit for bit, and marks the second derivatives it skipped.

use limitsurf::eval::{Derivatives, EvalOptions, Evaluator, FacePoint, LimitSample};
use limitsurf::mesh::PolyMesh;
use limitsurf::scheme::{BoundaryInterpolation, Bounded, CatmullClark, Scheme};
use limitsurf::shapes;

/// Points on every face: a grid, and points towards corner 0 down to 2⁻⁶⁰ (deep in the
/// iteration near an irregular vertex), in the first sub-face of an n-gon.
fn points(mesh: &PolyMesh) -> Vec<(usize, f64, f64)> {
    let mut uv = Vec::new();
    for a in 0..=4 {
        for b in 0..=4 {
            uv.push((a as f64 / 4.0, b as f64 / 4.0));
        }
    }
    for k in [1, 3, 7, 20, 60] {
        let e = 2f64.powi(-k);
        uv.extend([(e, e), (e, 0.3 * e), (0.7 * e, e)]);
    }
    let mut out = Vec::new();
    for (f, &size) in mesh.face_sizes.iter().enumerate() {
        let scale = if size == 4 { 1.0 } else { 0.5 };
        out.extend(uv.iter().map(|&(u, v)| (f, u * scale, v * scale)));
    }
    out
}

fn bits(a: [f64; 3]) -> [u64; 3] {
    a.map(f64::to_bits)
}

fn assert_first_matches(name: &str, first: &LimitSample, full: &LimitSample) {
    assert_eq!(
        bits(first.position),
        bits(full.position),
        "{name}: position"
    );
    assert_eq!(bits(first.du), bits(full.du), "{name}: du");
    assert_eq!(bits(first.dv), bits(full.dv), "{name}: dv");
    assert_eq!(bits(first.normal), bits(full.normal), "{name}: normal");
    assert_eq!(first.depth, full.depth, "{name}: depth");
    assert_eq!(
        first.at_irregular_vertex, full.at_irregular_vertex,
        "{name}"
    );
    for d in [first.duu, first.duv, first.dvv] {
        assert!(
            d.iter().all(|x| x.is_nan()),
            "{name}: second derivative {d:?}"
        );
    }
    assert!(first.curvatures().0.is_nan() && first.curvatures().1.is_nan());
    for d in [full.duu, full.duv, full.dvv] {
        assert!(d.iter().all(|x| x.is_finite()), "{name}: {d:?}");
    }
}

fn check(name: &str, mesh: &PolyMesh, scheme: &dyn Scheme, boundary: BoundaryInterpolation) {
    let options = EvalOptions::default().with_boundary(boundary);
    let full = Evaluator::new(mesh, scheme, &options).expect(name);
    let first =
        Evaluator::new(mesh, scheme, &options.with_derivatives(Derivatives::First)).expect(name);
    let pts = points(mesh);
    let many_full = full.evaluate_many(&pts);
    let many_first = first.evaluate_many(&pts);
    let mut compared = 0;
    for (i, &(f, u, v)) in pts.iter().enumerate() {
        let at = format!("{name} at ({f}, {u}, {v})");
        match (&many_first[i], &many_full[i]) {
            (Ok(a), Ok(b)) => {
                assert_first_matches(&at, a, b);
                // One at a time is the batch, bit for bit.
                let one = first.evaluate(f, u, v).expect(&at);
                assert_eq!(bits(one.position), bits(a.position), "{at}");
                assert_eq!(bits(one.du), bits(a.du), "{at}");
                compared += 1;
            }
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{at}"),
            (a, b) => panic!("{at}: {a:?} vs {b:?}"),
        }
    }
    assert!(
        compared > pts.len() / 2,
        "{name}: only {compared} points evaluated"
    );
}

#[test]
fn first_derivatives_equal_the_full_evaluation() {
    let bounded = Bounded::new(0.9).unwrap();
    for (name, mesh) in shapes::asset_suite() {
        for scheme in [&CatmullClark as &dyn Scheme, &bounded] {
            for boundary in [
                BoundaryInterpolation::EdgeOnly,
                BoundaryInterpolation::EdgeAndCorner,
            ] {
                check(&format!("{name}/{boundary:?}"), &mesh, scheme, boundary);
            }
        }
    }
}

/// At an irregular vertex itself (second derivatives zero under `Second`) and in the
/// characteristic map, `First` leaves them NaN too.
#[test]
fn first_derivatives_at_the_vertex_and_in_the_characteristic_map() {
    let mesh = shapes::fan(5, 3);
    let first = Evaluator::new(
        &mesh,
        &CatmullClark,
        &EvalOptions::default().with_derivatives(Derivatives::First),
    )
    .unwrap();
    let full = Evaluator::new(&mesh, &CatmullClark, &EvalOptions::default()).unwrap();
    let centre = mesh
        .faces()
        .position(|f| f[0] == 0)
        .expect("a face at the centre");
    let at = FacePoint::near_corner(centre, None, 0, 0.0, 0.0);
    let (a, b) = (
        first.evaluate_at(&at).unwrap(),
        full.evaluate_at(&at).unwrap(),
    );
    assert!(b.at_irregular_vertex && b.duu == [0.0; 3]);
    assert_first_matches("centre", &a, &b);
    let (a, b) = (
        first
            .characteristic_map(centre, 0.01, 0.02)
            .unwrap()
            .unwrap(),
        full.characteristic_map(centre, 0.01, 0.02)
            .unwrap()
            .unwrap(),
    );
    assert_first_matches("characteristic map", &a, &b);
}
