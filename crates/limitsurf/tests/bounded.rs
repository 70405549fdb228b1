//! The bounded-curvature family: designed spectra, limit masks, refinement behaviour.

use limitsurf::analysis::analyze;
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::Topology;
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{Bounded, Reach, Scheme, VertexConfig};

const LAMBDAS: [f64; 5] = [0.55, 0.7, 0.8, 0.9, 0.95];

#[test]
fn spectra_are_exactly_as_designed() {
    for lambda in LAMBDAS {
        let scheme = Bounded::new(lambda).unwrap();
        let mu = lambda * lambda;
        for n in (3..=64).filter(|&n| n != 4) {
            let a = analyze(&scheme, n, Reach::OneRing).unwrap();
            let v = &a.spectrum.values;
            let top = [1.0, lambda, lambda, mu, mu, mu];
            for (k, (z, t)) in v.iter().zip(top).enumerate() {
                assert!(
                    (z.re - t).abs() < 1e-10 && z.im.abs() < 1e-10,
                    "lambda {lambda}, n {n}: eigenvalue {k} is {z:?}, designed {t}"
                );
            }
            let rest = v[6].modulus();
            assert!(
                rest < mu * (1.0 - 1e-6),
                "lambda {lambda}, n {n}: {rest} reaches mu {mu}"
            );
            // The 2-ring adds only the regular eigenvalues, all below mu.
            if n <= 12 {
                let two = analyze(&scheme, n, Reach::TwoRing).unwrap();
                assert!((two.lambda - lambda).abs() < 1e-10);
                assert!(two.spectrum.values[6].modulus() < mu * (1.0 - 1e-6));
            }
        }
    }
}

#[test]
fn closed_form_limit_masks_equal_the_eigenvectors() {
    for lambda in LAMBDAS {
        let scheme = Bounded::new(lambda).unwrap();
        for n in [3, 5, 6, 8, 12, 24] {
            let a = analyze(&scheme, n, Reach::OneRing).unwrap();
            let masks = scheme.limit_masks(&VertexConfig::interior(n)).unwrap();
            let flat = |m: &limitsurf::scheme::LimitMask| m.flat();
            for (x, y) in a.stencils.limit.iter().zip(flat(&masks.position)) {
                assert!(
                    (x - y).abs() < 1e-10,
                    "lambda {lambda} n {n}: limit {x} vs {y}"
                );
            }
            for k in 0..2 {
                for (x, y) in a.stencils.tangents[k].iter().zip(flat(&masks.tangents[k])) {
                    assert!(
                        (x - y).abs() < 1e-9,
                        "lambda {lambda} n {n} t{k}: {x} vs {y}"
                    );
                }
            }
        }
    }
}

#[test]
fn unreachable_targets_are_refused_with_the_reason() {
    for bad in [0.3, 0.35, 1.0, 1.2, f64::NAN, -0.5] {
        let e = Bounded::new(bad).unwrap_err().to_string();
        assert!(e.contains("out of range"), "{e}");
    }
    // Even valences carry the face rule's 1/4 at frequency n/2: lambda must exceed 1/2.
    let scheme = Bounded::new(0.45).unwrap();
    assert!(scheme.check_valence(5).is_ok());
    let e = scheme.check_valence(6).unwrap_err().to_string();
    assert!(
        e.contains("valence 6") && e.contains("frequency 3") && e.contains("lambda > 0.5"),
        "{e}"
    );
}

fn spoke_lengths(levels: &[Vec<f64>], plan: &RefinementPlan, ev: usize) -> Vec<f64> {
    // The EV keeps its index chain: vertex points come last at each level.
    let mut v = ev;
    let mut out = Vec::new();
    for (level, positions) in levels.iter().enumerate() {
        let t = plan.topology(level);
        let ring = t.ring(v);
        let p = |i: usize| [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
        let c = p(v);
        let longest = ring
            .edges
            .iter()
            .map(|&e| {
                let q = p(t.other_end(e as usize, v as u32) as usize);
                ((q[0] - c[0]).powi(2) + (q[1] - c[1]).powi(2) + (q[2] - c[2]).powi(2)).sqrt()
            })
            .fold(0.0, f64::max);
        out.push(longest);
        if level < plan.levels() {
            v = limitsurf::refine::ChildLayout::of(t).vertex_point(v) as usize;
        }
    }
    out
}

#[test]
fn spokes_shrink_by_lambda_per_level() {
    let mesh = limitsurf::shapes::fan(8, 4);
    let topology = Topology::new(&mesh).unwrap();
    for lambda in [0.7, 0.9] {
        let scheme = Bounded::new(lambda).unwrap();
        let plan = RefinementPlan::new(&topology, &scheme, 7, &RefineOptions::default()).unwrap();
        let levels = plan.refine_all(&mesh.positions).unwrap();
        let spokes = spoke_lengths(&levels, &plan, 0);
        // The ratio approaches lambda like (mu/lambda)^k = lambda^k: 0.8976 at level 7
        // for lambda = 0.9.
        let ratio = spokes[7] / spokes[6];
        assert!(
            (ratio - lambda).abs() < 5e-3,
            "lambda {lambda}: spokes {spokes:?}"
        );
    }
}

#[test]
fn the_limit_stencil_is_where_deep_refinement_converges() {
    let mesh = limitsurf::shapes::pole(5, 1);
    let topology = Topology::new(&mesh).unwrap();
    let lambda = 0.8;
    let scheme = Bounded::new(lambda).unwrap();
    let options = RefineOptions::default();
    let levels_n = 8;
    let plan = RefinementPlan::new(&topology, &scheme, levels_n, &options).unwrap();
    let levels = plan.refine_all(&mesh.positions).unwrap();
    let ev0 = (0..topology.vertex_count())
        .find(|&i| topology.valence(i) == 5)
        .unwrap();
    // The EV's index at every level, and its limit computed at levels 1 and 7.
    let mut index = vec![ev0];
    for level in 0..levels_n {
        let next =
            limitsurf::refine::ChildLayout::of(plan.topology(level)).vertex_point(index[level]);
        index.push(next as usize);
    }
    let at = |level: usize, p: &[f64]| {
        let i = index[level];
        [p[3 * i], p[3 * i + 1], p[3 * i + 2]]
    };
    let limit_at = |level: usize| {
        let frame = LimitPlan::new(plan.topology(level), &scheme, &options)
            .unwrap()
            .apply(&levels[level])
            .unwrap();
        at(level, &frame.positions)
    };
    let (l1, l7) = (limit_at(1), limit_at(7));
    let d = |a: [f64; 3], b: [f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    assert!(d(l1, l7) < 1e-12, "limit moved by {}", d(l1, l7));
    // The EV itself approaches that point like mu^k (its lambda modes vanish there).
    let dist: Vec<f64> = (1..=levels_n).map(|k| d(at(k, &levels[k]), l1)).collect();
    let ratio = dist[levels_n - 1] / dist[levels_n - 2];
    assert!((ratio - lambda * lambda).abs() < 2e-2, "distances {dist:?}");
}

#[test]
fn the_built_in_table_is_the_tuners_result() {
    use limitsurf::scheme::bounded::TUNED_LAMBDA;
    for &(n, lambda) in TUNED_LAMBDA
        .iter()
        .filter(|(n, _)| [3, 5, 8, 16].contains(n))
    {
        let t = limitsurf::analysis::tune(n).unwrap();
        assert!(
            (t.lambda - lambda).abs() < 1e-5,
            "valence {n}: tuner {} vs table {lambda}",
            t.lambda
        );
        assert!(t.cup_ratio.is_finite() && t.regular);
    }
    let scheme = Bounded::tuned();
    assert_eq!(scheme.name(), "bounded");
    assert!((scheme.lambda_at(8).unwrap() - 0.603028).abs() < 1e-12);
    let e = scheme.lambda_at(20).unwrap_err().to_string();
    assert!(e.contains("not 20") && e.contains("bounded:lambda="), "{e}");
}

#[test]
fn two_ring_rules_keep_the_spectrum_and_the_search_does_not_get_worse() {
    use limitsurf::analysis::{bounded_ring, characteristic, tune_ring};
    let n = 6;
    let lambda = 0.8;
    let scheme = bounded_ring(lambda, [0.1, -0.2, 0.05, 0.1, 0.05, -0.05], n).unwrap();
    let a = analyze(&scheme, n, Reach::TwoRing).unwrap();
    let top = [
        1.0,
        lambda,
        lambda,
        lambda * lambda,
        lambda * lambda,
        lambda * lambda,
    ];
    for (z, t) in a.spectrum.values.iter().zip(top) {
        assert!((z.re - t).abs() < 1e-9, "{z:?} vs {t}");
    }
    // The 1-ring limit masks are still Bounded's: the 1-ring block did not change.
    let plain = analyze(&Bounded::new(lambda).unwrap(), n, Reach::OneRing).unwrap();
    for (x, y) in a.stencils.limit.iter().zip(&plain.stencils.limit) {
        assert!((x - y).abs() < 1e-10);
    }
    assert!(characteristic(&scheme, n).unwrap().regular);
    let t = tune_ring(n, lambda).unwrap();
    let one_ring = characteristic(&Bounded::new(lambda).unwrap(), n)
        .unwrap()
        .cup;
    let one_ring_negative = -one_ring.k_min / one_ring.k_max;
    assert!(
        t.objective <= 1e3 + one_ring_negative + 1e-12,
        "{t:?} vs {one_ring_negative}"
    );
}

/// Every vertex near a tuned EV has its limit where its refinement converges. Their
/// standard masks alone would be wrong (they assume standard rules around the vertex
/// forever, but the EV's spoke rules change the next level there: up to 3e-2 off on the
/// cube at λ = 0.9), so the limit plan takes one local step for them first.
#[test]
fn vertices_around_tuned_evs_converge_to_their_limit_stencils() {
    use limitsurf::refine::ChildLayout;
    for (name, mesh) in [
        ("cube", limitsurf::shapes::cube()),
        ("fan-5", limitsurf::shapes::fan(5, 3)),
    ] {
        for lambda in [0.7, 0.9] {
            let scheme = Bounded::new(lambda).unwrap();
            let topology = Topology::new(&mesh).unwrap();
            let options = RefineOptions::default();
            let deep = 7;
            let plan = RefinementPlan::new(&topology, &scheme, deep, &options).unwrap();
            let levels = plan.refine_all(&mesh.positions).unwrap();
            let start = 2;
            let limit = LimitPlan::new(plan.topology(start), &scheme, &options)
                .unwrap()
                .apply(&levels[start])
                .unwrap();
            // Follow each vertex's vertex points down: regular vertices converge like 4^-k
            // (the 1/4 eigenvalue of the bicubic spline), so the gaps must shrink by about
            // 4 per level towards the stencils' values.
            let gap = |depth: usize| {
                let mut worst = 0.0f64;
                for v in 0..plan.topology(start).vertex_count() {
                    if plan.topology(start).valence(v) != 4 {
                        continue;
                    }
                    let mut w = v;
                    for level in start..depth {
                        w = ChildLayout::of(plan.topology(level)).vertex_point(w) as usize;
                    }
                    let p = &levels[depth][3 * w..3 * w + 3];
                    let q = &limit.positions[3 * v..3 * v + 3];
                    let d = (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt();
                    worst = worst.max(d);
                }
                worst
            };
            let (before, last) = (gap(deep - 1), gap(deep));
            assert!(
                last < 2e-4 && last < before / 3.0,
                "{name} λ = {lambda}: limit stencils {last:.2e} from deep refinement \
                 ({before:.2e} one level up)"
            );
        }
    }
}
