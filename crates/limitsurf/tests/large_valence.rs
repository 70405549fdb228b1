//! Symmetry makes large valences cheap (issue 11, part 5): the frequency-by-frequency
//! routes give the same numbers as the dense and evaluator routes they replace.

use limitsurf::analysis::{analyze, local_matrix, SymmetricPower};
use limitsurf::design::BoundedTwoRing;
use limitsurf::metrics::{data_curvature, data_curvature_evaluated, FanLayout, Quadratic};
use limitsurf::scheme::{Bounded, CatmullClark, Reach, Scheme};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1e-300)
}

/// K of real data per ring: the frequency route (2-ring stepped by blocks, annulus
/// sampled from composed stencils) equals exact evaluation at every sample.
#[test]
fn frequency_data_curvature_equals_the_evaluator() {
    let schemes: Vec<(Box<dyn Scheme>, usize)> = vec![
        (Box::new(CatmullClark), 5),
        (Box::new(CatmullClark), 8),
        (Box::new(Bounded::new(0.9).unwrap()), 5),
        (Box::new(BoundedTwoRing::new(0.9).unwrap()), 8),
    ];
    for (scheme, n) in &schemes {
        for layout in [FanLayout::Star, FanLayout::Polar] {
            for q in Quadratic::STANDARD {
                let fast = data_curvature(scheme.as_ref(), *n, layout, q, 3..=20).unwrap();
                let slow =
                    data_curvature_evaluated(scheme.as_ref(), *n, layout, q, 3..=20).unwrap();
                for (a, b) in fast.iter().zip(&slow) {
                    assert_eq!(a.ring, b.ring);
                    assert!(
                        close(a.k_min, b.k_min, 1e-11) && close(a.k_max, b.k_max, 1e-11),
                        "{} n = {n} {layout:?} {}: {a:?} vs {b:?}",
                        scheme.name(),
                        q.name()
                    );
                }
            }
        }
    }
}

/// Stepping by frequency equals multiplying by the dense matrix, for smooth data (five
/// frequencies) and for data that carries every frequency.
#[test]
fn symmetric_power_steps_like_the_matrix() {
    for (scheme, n) in [
        (Box::new(CatmullClark) as Box<dyn Scheme>, 7),
        (Box::new(Bounded::new(0.8).unwrap()), 6),
    ] {
        let m = local_matrix(scheme.as_ref(), n, Reach::TwoRing).unwrap();
        let smooth: Vec<f64> = (0..m.size).map(|p| smooth_value(p, n)).collect();
        let rough: Vec<f64> = (0..m.size)
            .map(|p| ((p * 7919 + 13) % 101) as f64 / 101.0 - 0.5)
            .collect();
        let mut power = SymmetricPower::new(&m, &[&smooth, &rough]).unwrap();
        assert!(
            power.frequencies().len() == n,
            "rough data carries every frequency"
        );
        let mut dense = [smooth.clone(), rough.clone()];
        for _ in 0..6 {
            power.step();
            for d in dense.iter_mut() {
                *d = m.apply(d);
            }
        }
        for (ours, theirs) in power.fields().iter().zip(&dense) {
            let scale = theirs.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            for (a, b) in ours.iter().zip(theirs) {
                assert!(
                    (a - b).abs() <= 1e-12 * scale,
                    "{} n = {n}: {a} vs {b}",
                    scheme.name()
                );
            }
        }
        let only_smooth = SymmetricPower::new(&m, &[&smooth]).unwrap();
        assert!(only_smooth.frequencies().len() <= 5);
    }
}

/// x² + y² − xy on the regular positions of the 2-ring (EV at the origin, spoke s at
/// angle 2πs/n): frequencies 0 and ±2 only.
fn smooth_value(p: usize, n: usize) -> f64 {
    let theta = 2.0 * std::f64::consts::PI / n as f64;
    let spoke = |s: usize, r: f64| {
        let a = theta * (s % n) as f64;
        [r * a.cos(), r * a.sin()]
    };
    let add = |a: [f64; 2], b: [f64; 2]| [a[0] + b[0], a[1] + b[1]];
    let xy = match p {
        0 => [0.0, 0.0],
        p if p <= n => spoke(p - 1, 1.0),
        p if p <= 2 * n => add(spoke(p - 1 - n, 1.0), spoke(p - n, 1.0)),
        p => {
            let (s, k) = ((p - 1 - 2 * n) / 4, (p - 1 - 2 * n) % 4);
            [
                spoke(s, 2.0),
                add(spoke(s, 2.0), spoke(s + 1, 1.0)),
                add(spoke(s, 2.0), spoke(s + 1, 2.0)),
                add(spoke(s, 1.0), spoke(s + 1, 2.0)),
            ][k]
        }
    };
    xy[0] * xy[0] + xy[1] * xy[1] - xy[0] * xy[1]
}

/// The analysis of a valence-360 EV holds its eigenvectors as Fourier modes: every one
/// is an eigenvector of the matrix (spot-checked), expanded on demand.
#[test]
fn valence_360_eigenvectors_are_modes() {
    let a = analyze(&CatmullClark, 360, Reach::TwoRing).unwrap();
    assert!(a.spectrum.frequency(0).is_some());
    for k in [1, 3, 100, 2000] {
        let (z, r) = (a.spectrum.values[k], a.spectrum.right(k));
        let m = &a.matrix;
        let worst = (0..m.size)
            .map(|i| {
                let (mut re, mut im) = (0.0, 0.0);
                let (columns, weights) = m.row(i);
                for (&j, &w) in columns.iter().zip(weights) {
                    re += w * r[j as usize].0;
                    im += w * r[j as usize].1;
                }
                let zr = (z.re * r[i].0 - z.im * r[i].1, z.re * r[i].1 + z.im * r[i].0);
                (re - zr.0).hypot(im - zr.1)
            })
            .fold(0.0f64, f64::max);
        assert!(worst < 1e-10, "eigenpair {k} off by {worst:e}");
    }
}
