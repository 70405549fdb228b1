//! The eigenvector-designed 2-ring family `bounded-2ring`: its spectrum, its shape
//! targets (issue 11), real data on its exact limit surface, and its scheme files.

use limitsurf::analysis::{analyze, characteristic, export_scheme, load_scheme, write_scheme_file};
use limitsurf::design::BoundedTwoRing;
use limitsurf::metrics::{data_curvature, FanLayout, Quadratic};
use limitsurf::scheme::{Reach, Scheme};

/// The leading eigenvalues are 1, λ, λ, μ, μ, μ for λ = 0.9, to 1e-10.
fn assert_designed_spectrum(a: &limitsurf::analysis::Analysis) {
    for (z, t) in a
        .spectrum
        .values
        .iter()
        .zip([1.0, 0.9, 0.9, 0.81, 0.81, 0.81])
    {
        assert!(
            (z.re - t).abs() < 1e-10 && z.im.abs() < 1e-10,
            "{z:?} vs {t}"
        );
    }
}

#[test]
fn spectrum_is_as_designed_and_weights_stay_modest() {
    let scheme = BoundedTwoRing::new(0.9).unwrap();
    let d = scheme.design(8).unwrap();
    let a = analyze(&scheme, 8, Reach::TwoRing).unwrap();
    assert_designed_spectrum(&a);
    assert!(a.spectrum.values[6].modulus() < 0.81 * 0.5);
    assert!(d.max_change < 0.16 && d.min_weight > -0.04, "{d:?}");
    // The limit stencil is closer to a convex combination than the 1-ring family's
    // (centre weight 1.30 against 1.80; not yet convex: see the README).
    let one_ring = analyze(
        &limitsurf::scheme::Bounded::new(0.9).unwrap(),
        8,
        Reach::OneRing,
    )
    .unwrap();
    assert!(a.stencils.limit[0] < 1.35 && one_ring.stencils.limit[0] > 1.75);
    assert_eq!(scheme.name(), "bounded-2ring:lambda=0.9");
}

#[test]
fn lambda_0_9_has_a_convex_cup_and_hyperbolic_saddles_at_high_valence() {
    let scheme = BoundedTwoRing::new(0.9).unwrap();
    for (n, bound) in [(8, 4.0), (12, 2.5), (16, 2.0)] {
        let c = characteristic(&scheme, n).unwrap();
        assert!(c.injective, "n = {n}: {c:?}");
        assert!(
            c.cup.one_sign && c.cup.k_min > 0.0 && c.cup.ratio <= bound,
            "n = {n}: cup {:?}",
            c.cup
        );
        for s in c.saddles {
            assert!(s.one_sign && s.k_max < 0.0, "n = {n}: saddle {s:?}");
        }
    }
}

#[test]
fn lambda_0_8_has_a_convex_cup_at_every_valence_from_5_to_16() {
    let scheme = BoundedTwoRing::new(0.8).unwrap();
    for n in 5..=16 {
        let c = characteristic(&scheme, n).unwrap();
        assert!(
            c.injective && c.cup.one_sign && c.cup.k_min > 0.0,
            "n = {n}: {c:?}"
        );
        if n >= 8 {
            assert!(c.cup.ratio <= 2.0, "n = {n}: cup ratio {}", c.cup.ratio);
        }
    }
}

/// Real data, exact evaluation: elliptic data stays elliptic in every ring, hyperbolic
/// data hyperbolic, and the curvature settles (it grows without bound under
/// Catmull-Clark, whose μ exceeds λ²).
#[test]
fn real_data_keeps_its_curvature_sign_and_the_curvature_settles() {
    let scheme = BoundedTwoRing::new(0.9).unwrap();
    for (layout, q) in [FanLayout::Star, FanLayout::Polar]
        .into_iter()
        .flat_map(|l| Quadratic::STANDARD.map(|q| (l, q)))
    {
        let rings = data_curvature(&scheme, 8, layout, q, 3..=30).unwrap();
        for r in &rings[..18] {
            if q.b > 0.0 {
                assert!(
                    r.k_min > 0.0,
                    "{}: ring {} K from {}",
                    q.name(),
                    r.ring,
                    r.k_min
                );
            } else {
                assert!(
                    r.k_max < 0.0,
                    "{}: ring {} K up to {}",
                    q.name(),
                    r.ring,
                    r.k_max
                );
            }
        }
        let size = |k: usize| rings[k].k_min.abs().max(rings[k].k_max.abs());
        let last = rings.len() - 1;
        assert!(
            size(last) / size(last - 1) < 1.02,
            "{}: still growing",
            q.name()
        );
    }
    let cc = data_curvature(
        &limitsurf::scheme::CatmullClark,
        8,
        FanLayout::Star,
        Quadratic::STANDARD[0],
        28..=30,
    )
    .unwrap();
    assert!(cc[2].k_max / cc[1].k_max > 1.1);
}

#[test]
fn the_family_exports_to_a_two_ring_file_that_reloads_to_the_same_weights() {
    let scheme = BoundedTwoRing::new(0.9).unwrap();
    let dir = std::env::temp_dir().join(format!("limitsurf-2ring-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bounded-2ring.toml");
    let file = export_scheme(&scheme, "bounded-2ring-0.9", &[8], Reach::TwoRing).unwrap();
    write_scheme_file(&file, &path).unwrap();
    let (loaded, _) = load_scheme(&path).unwrap();
    let ours = analyze(&scheme, 8, Reach::TwoRing).unwrap();
    let theirs = analyze(&loaded, 8, Reach::TwoRing).unwrap();
    let d = ours
        .matrix
        .to_dense()
        .iter()
        .zip(&theirs.matrix.to_dense())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(d < 1e-15, "weights differ by {d:e}");
    let ours = scheme.neighbourhood_rules(8).unwrap().unwrap();
    let theirs = loaded.neighbourhood_rules(8).unwrap().unwrap();
    let (a, b) = (ours.limit.as_ref().unwrap(), theirs.limit.as_ref().unwrap());
    let d = a
        .position
        .iter()
        .zip(&b.position)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(d < 1e-12, "limit stencils differ by {d:e}");
}

#[test]
fn out_of_range_lambda_is_refused_with_the_range() {
    let e = BoundedTwoRing::new(0.4).unwrap_err().to_string();
    assert!(e.contains("(0.5000, 0.95]"), "{e}");
    for bad in [0.96, 1.0, f64::NAN] {
        assert!(BoundedTwoRing::new(bad).is_err());
    }
    assert!(BoundedTwoRing::new(0.95).is_ok());
}

/// The built-in table is the tuner's optimum: at valence 8 the cup's curvature at the
/// table's λ is within 5 % of the best of the λ 0.02 and 0.04 to either side (the
/// objective is flat and, since each λ is designed by a local search, noisy at that
/// level); and the frontier at valence 5 sits just below 0.9.
#[test]
fn the_tuned_table_is_a_local_optimum_and_the_frontier_is_sharp() {
    use limitsurf::design::{cup_ratio, TUNED_LAMBDA_2RING};
    let (_, lambda) = TUNED_LAMBDA_2RING
        .iter()
        .find(|(n, _)| *n == 8)
        .copied()
        .unwrap();
    let here = cup_ratio(8, lambda).unwrap();
    assert!(here.is_finite());
    let best = [-0.04, -0.02, 0.02, 0.04]
        .iter()
        .map(|step| cup_ratio(8, lambda + step).unwrap())
        .fold(f64::INFINITY, f64::min);
    assert!(
        here <= 1.05 * best,
        "{here} at the table's λ, {best} nearby"
    );
    assert!(cup_ratio(5, 0.897).unwrap().is_finite());
    assert!(cup_ratio(5, 0.9).unwrap().is_infinite());
    let scheme = BoundedTwoRing::tuned();
    assert_eq!(scheme.name(), "bounded-2ring");
    assert!((scheme.lambda_at(8).unwrap() - lambda).abs() < 1e-15);
    assert!(scheme.lambda_at(4).is_err() && scheme.lambda_at(17).is_err());
}

/// `limit=catmull-clark` imposes Catmull-Clark's (convex) limit stencil without moving
/// any designed eigenvector: the spectrum and the cup's shape stay, the cup's share of
/// quadratic data drops (so the EV is no longer a blister), and real data keeps the
/// sign of its curvature on the star fan.
#[test]
fn a_catmull_clark_limit_keeps_the_eigenvectors_and_is_convex() {
    use limitsurf::design::LimitChoice;
    let n = 8;
    let plain = BoundedTwoRing::new(0.9).unwrap();
    let convex = BoundedTwoRing::new(0.9)
        .unwrap()
        .with_limit(LimitChoice::CatmullClark);
    assert_eq!(
        convex.name(),
        "bounded-2ring:lambda=0.9,limit=catmull-clark"
    );
    let a = analyze(&convex, n, Reach::TwoRing).unwrap();
    assert_designed_spectrum(&a);
    let nf = n as f64;
    let d = nf * (nf + 5.0);
    let limit = &a.stencils.limit;
    assert!((limit[0] - nf * nf / d).abs() < 1e-12, "{}", limit[0]);
    for i in 0..n {
        assert!((limit[1 + i] - 4.0 / d).abs() < 1e-12);
        assert!((limit[1 + n + i] - 1.0 / d).abs() < 1e-12);
    }
    assert!(limit[1 + 2 * n..].iter().all(|w| w.abs() < 1e-12));
    let (p, c) = (plain.design(n).unwrap(), convex.design(n).unwrap());
    assert!(
        c.cup_share < 0.5 * p.cup_share,
        "{} vs {}",
        c.cup_share,
        p.cup_share
    );
    assert!(c.max_change < 0.25 && c.min_weight > -0.04, "{c:?}");
    let (kp, kc) = (
        characteristic(&plain, n).unwrap(),
        characteristic(&convex, n).unwrap(),
    );
    assert!((kp.cup.ratio - kc.cup.ratio).abs() < 1e-9);
    let q = Quadratic { a: 1.0, b: 1.0 };
    let rings = data_curvature(&convex, n, FanLayout::Star, q, 3..=20).unwrap();
    assert!(rings.iter().all(|r| r.k_min > 0.0), "{rings:?}");
}
