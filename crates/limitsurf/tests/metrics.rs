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
