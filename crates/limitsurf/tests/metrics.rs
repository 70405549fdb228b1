//! Fidelity metrics: convergence on regular surfaces, and TR-689's ordering of the
//! methods built so far on the Figure-1 shape.

use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::mesh::PolyMesh;
use limitsurf::metrics::{measure, Fidelity};
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::shapes;
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};

fn fidelity(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    method: Method,
    levels: u32,
    open: bool,
) -> Fidelity {
    let surface = Evaluator::new(mesh, scheme, &EvalOptions::default()).unwrap();
    let t = tessellate(
        mesh,
        scheme,
        method,
        &TessellateOptions::default().with_levels(levels),
    )
    .unwrap();
    measure(&t, &surface, method.name(), 0.0, open).unwrap()
}

/// On a regular torus the limit polygonization converges: normal deviation like h
/// (halving per level), parametric distance like h² (quartering).
#[test]
fn limit_polygonizations_converge_on_regular_surfaces() {
    let torus = shapes::torus(12, 8);
    let f: Vec<Fidelity> = (1..=4)
        .map(|n| fidelity(&torus, &CatmullClark, Method::Limit, n, false))
        .collect();
    for w in f.windows(2) {
        let dev = w[0].max_normal_deviation_deg / w[1].max_normal_deviation_deg;
        let dist = w[0].max_distance / w[1].max_distance;
        assert!((1.7..2.3).contains(&dev), "deviation ratio {dev}");
        assert!((3.4..4.6).contains(&dist), "distance ratio {dist}");
        assert!(w[1].watertight && w[1].triangles == 4 * w[0].triangles);
    }
    assert_eq!(f[0].triangles_near, 0);
}

/// TR-689 Figure 1 at λ = 0.9 (valence-8 EV at the centre of an elliptic paraboloid):
/// `uniform` is faceted near the EV, `limit` better, `adaptive` smooth with more
/// triangles near the EV, its spokes no longer than the regular edges; `exact` (the
/// characteristic-map rings) too, with fewer triangles than `adaptive` and fewer than
/// twice `uniform`'s (the margins).
#[test]
fn figure_one_ordering_of_uniform_limit_and_adaptive() {
    let mesh = shapes::fan(8, 6);
    let tuned = Bounded::new(0.9).unwrap();
    let [u, l, a, e] = [
        Method::Uniform,
        Method::Limit,
        Method::Adaptive,
        Method::Exact,
    ]
    .map(|m| fidelity(&mesh, &tuned, m, 3, true));
    assert!(
        u.max_normal_deviation_deg >= 3.0 * e.max_normal_deviation_deg,
        "{u:?}\n{e:?}"
    );
    assert!(
        a.triangles > e.triangles && e.triangles < 2 * u.triangles,
        "{a:?}\n{e:?}"
    );
    assert!(
        l.max_normal_deviation_near_deg > 1.4 * e.max_normal_deviation_near_deg,
        "{l:?}\n{e:?}"
    );
    assert!(
        e.longest_edge_ratio < 0.5 * l.longest_edge_ratio && e.watertight,
        "{e:?}"
    );
    // `bezier-triangles`: the margin (uniform at least 2× worse).
    let t = fidelity(&mesh, &tuned, Method::BezierTriangles, 3, true);
    assert!(
        u.max_normal_deviation_deg >= 2.0 * t.max_normal_deviation_deg && t.watertight,
        "{u:?}\n{t:?}"
    );
    // `bezier-spokes` follows the spokes but is coarse between them.
    let b = fidelity(&mesh, &tuned, Method::BezierSpokes, 3, true);
    assert!(
        b.longest_edge_ratio > 2.0 * e.longest_edge_ratio && b.watertight,
        "{b:?}\n{e:?}"
    );
    assert!(
        b.max_normal_deviation_near_deg < l.max_normal_deviation_near_deg,
        "{b:?}\n{l:?}"
    );
    assert!(
        u.max_normal_deviation_near_deg > l.max_normal_deviation_near_deg,
        "{u:?}\n{l:?}"
    );
    assert!(
        l.max_normal_deviation_near_deg > 1.5 * a.max_normal_deviation_near_deg,
        "{l:?}\n{a:?}"
    );
    assert!(
        u.max_normal_deviation_deg >= 3.0 * a.max_normal_deviation_deg,
        "{u:?}\n{a:?}"
    );
    assert!(a.triangles_near > 10 * u.triangles_near);
    assert!(
        a.longest_edge_ratio < 0.5 * l.longest_edge_ratio,
        "{a:?}\n{l:?}"
    );
    // Catmull-Clark has no artifact to speak of: adaptive adds little.
    let cc = [Method::Limit, Method::Adaptive].map(|m| fidelity(&mesh, &CatmullClark, m, 3, true));
    assert!(
        cc[1].triangles < cc[0].triangles + cc[0].triangles / 50,
        "{:?}",
        cc[1]
    );
}

/// The goal, where the scheme's surface is smooth: on the Figure-1 shape at level
/// 3, `exact` and `bezier-triangles` are as good inside the EV region as `uniform` is on
/// regular surface (its triangles outside the EV regions under Catmull-Clark, 3.1°),
/// with at most 1.3× its triangles. `bezier-triangles` approximates (10% slack) and is
/// left out at λ = 0.8, where it reaches 4.3°; `exact` gets 5% there.
#[test]
fn exact_and_bezier_triangles_match_regular_fidelity_on_smooth_surfaces() {
    let mesh = shapes::fan(8, 3);
    let baseline = fidelity(&mesh, &CatmullClark, Method::Uniform, 3, true);
    let regular = baseline.max_normal_deviation_regular_deg;
    let both = [(Method::Exact, 1.0), (Method::BezierTriangles, 1.1)];
    type Goals<'a> = &'a [(Method, f64)];
    let schemes: Vec<(Box<dyn Scheme>, Goals)> = vec![
        (Box::new(CatmullClark), &both),
        (Box::new(Bounded::new(0.6).unwrap()), &both),
        (Box::new(Bounded::new(0.7).unwrap()), &both),
        (
            Box::new(Bounded::new(0.8).unwrap()),
            &[(Method::Exact, 1.05)],
        ),
    ];
    for (scheme, methods) in &schemes {
        for &(method, slack) in methods.iter() {
            let f = fidelity(&mesh, scheme.as_ref(), method, 3, true);
            assert!(
                f.max_normal_deviation_near_deg <= slack * regular
                    && 10 * f.triangles <= 13 * baseline.triangles,
                "{}: {f:?} against {regular}°",
                scheme.name()
            );
        }
    }
}

/// Why the goal is out of reach at λ = 0.9: the 1-ring bounded family's surface itself
/// ripples with a period of one level (its cup changes sign, `scheme analyze`). Along a
/// spoke, over one level band, the normal's tilt from the EV's normal swings back and
/// forth by degrees, where Catmull-Clark's grows monotonically. No polygonization with
/// about one ring per level (TR-689's steps of γ) can follow that.
#[test]
fn the_bounded_family_ripples_along_the_spoke_at_lambda_0_9() {
    let mesh = shapes::fan(8, 3);
    let wobble = |scheme: &dyn Scheme| {
        let surface = Evaluator::new(&mesh, scheme, &EvalOptions::default()).unwrap();
        let axis = surface.evaluate(0, 0.0, 0.0).unwrap().normal;
        let tilt: Vec<f64> = (0..=80)
            .map(|j| {
                let u = (-6.0 - j as f64 / 80.0).exp2();
                let n = surface.evaluate(0, u, 0.0).unwrap().normal;
                let dot: f64 = (0..3).map(|k| n[k] * axis[k]).sum();
                dot.clamp(-1.0, 1.0).acos().to_degrees()
            })
            .collect();
        let travel: f64 = tilt.windows(2).map(|w| (w[1] - w[0]).abs()).sum();
        travel - (tilt[80] - tilt[0]).abs()
    };
    let (cc, tuned) = (wobble(&CatmullClark), wobble(&Bounded::new(0.9).unwrap()));
    eprintln!("back-and-forth of the normal over one level: CC {cc:.3}°, bounded 0.9 {tuned:.3}°");
    assert!(cc < 0.1 && tuned > 10.0, "CC {cc}, bounded 0.9 {tuned}");
    // Finer rings follow the ripple, slowly: 4 rings per γ take `exact` from about 12°
    // to about 8° at 1.9× `uniform`'s triangles, and leave the regular cells alone.
    let tuned = Bounded::new(0.9).unwrap();
    let surface = Evaluator::new(&mesh, &tuned, &EvalOptions::default()).unwrap();
    let [one, four] = [1, 4].map(|density| {
        let options = TessellateOptions::default()
            .with_levels(3)
            .with_ring_density(density);
        let t = tessellate(&mesh, &tuned, Method::Exact, &options).unwrap();
        measure(&t, &surface, "exact", 0.0, true).unwrap()
    });
    assert!(
        four.max_normal_deviation_near_deg < 0.8 * one.max_normal_deviation_near_deg
            && four.max_normal_deviation_regular_deg == one.max_normal_deviation_regular_deg
            && four.triangles > one.triangles,
        "{one:?}\n{four:?}"
    );
}

/// Uniform refinement: the spoke/edge ratio grows by 2λ per level (TR-689 §1), the
/// polar artifact's cause; λ = 0.611 for Catmull-Clark at valence 8.
#[test]
fn spokes_outgrow_regular_edges_by_two_lambda_per_level() {
    let mesh = shapes::figure_one(8, 4);
    for (scheme, lambda) in [
        (Box::new(CatmullClark) as Box<dyn Scheme>, 0.611117),
        (Box::new(Bounded::new(0.9).unwrap()), 0.9),
    ] {
        let r = limitsurf::metrics::spoke_ratios(&mesh, scheme.as_ref(), 0, 6).unwrap();
        assert_eq!(r.len(), 7);
        let growth = r[6].ratio / r[5].ratio;
        assert!(
            (growth / (2.0 * lambda) - 1.0).abs() < 0.03,
            "{}: {growth} vs {}",
            scheme.name(),
            2.0 * lambda
        );
    }
}

/// Curvature along the spoke from the EV, exactly, on the Figure-1 shape (whose data
/// curvature is K = 2): bounded and near 2 for λ = 0.6; diverging for Catmull-Clark at
/// valence 8 (μ/λ² > 1); bounded in scale but rippling through zero within every level
/// for λ = 0.9.
#[test]
fn curvature_along_rays_shows_bounded_diverging_and_rippling_schemes() {
    use limitsurf::mesh::Topology;
    use limitsurf::metrics::{curvature_along_ray, RayDirection};
    let mesh = shapes::figure_one(8, 4);
    let topology = Topology::new(&mesh).unwrap();
    let face = (0..topology.face_count())
        .find(|&f| topology.face(f).contains(&0))
        .unwrap();
    // K at the 13 samples nearest the EV (levels 13 to 7, two samples per level).
    let near = |scheme: &dyn Scheme| -> Vec<f64> {
        let surface = Evaluator::new(&mesh, scheme, &EvalOptions::default()).unwrap();
        let ray =
            curvature_along_ray(&surface, &topology, 0, face, RayDirection::Spoke, 12, 25).unwrap();
        assert!(ray.windows(2).all(|w| w[0].distance < w[1].distance));
        ray.iter().take(13).map(|s| s.gaussian).collect()
    };
    let bounded = near(&Bounded::new(0.6).unwrap());
    assert!(
        bounded.iter().all(|k| (1.5..2.5).contains(k)),
        "{bounded:?}"
    );
    let cc = near(&CatmullClark);
    assert!(cc[0].abs() > 10.0 * cc[12].abs(), "{cc:?}");
    let rippling = near(&Bounded::new(0.9).unwrap());
    assert!(
        rippling.windows(2).all(|w| w[0] * w[1] < 0.0),
        "{rippling:?}"
    );
}
