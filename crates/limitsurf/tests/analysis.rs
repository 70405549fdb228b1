//! Eigen-analysis of Catmull-Clark against its closed forms, n = 3…64.

use limitsurf::analysis::{analyze, local_matrix};
use limitsurf::scheme::{CatmullClark, Reach, Scheme, VertexConfig};
use std::f64::consts::PI;

/// Every eigenvalue of Catmull-Clark's 1-ring matrix at valence n, by frequency.
fn closed_form_spectrum(n: usize) -> Vec<f64> {
    let nf = n as f64;
    let b = (3.0 * nf - 7.0) / (4.0 * nf);
    let c = (nf - 3.0) / (16.0 * nf);
    let disc = (b * b - 4.0 * c).sqrt();
    let mut out = vec![1.0, (b + disc) / 2.0, (b - disc) / 2.0];
    for k in 1..n {
        let t = 2.0 * PI * k as f64 / nf;
        if 2 * k == n {
            out.extend([0.25, 0.25]);
            continue;
        }
        let r = ((1.0 + t.cos()) * (9.0 + t.cos())).sqrt();
        out.push((5.0 + t.cos() + r) / 16.0);
        out.push((5.0 + t.cos() - r) / 16.0);
    }
    out.sort_by(|a, b| b.total_cmp(a));
    out
}

#[test]
fn catmull_clark_spectra_match_the_closed_forms() {
    for n in 3..=64 {
        let a = analyze(&CatmullClark, n, Reach::OneRing).unwrap();
        let expected = closed_form_spectrum(n);
        assert_eq!(a.spectrum.values.len(), expected.len());
        for (z, e) in a.spectrum.values.iter().zip(&expected) {
            assert!(z.im.abs() < 1e-12, "n = {n}: complex eigenvalue {z:?}");
            assert!((z.re - e).abs() < 1e-12, "n = {n}: {} vs {e}", z.re);
        }
        let theta = 2.0 * PI / n as f64;
        let lambda =
            (5.0 + theta.cos() + (theta / 2.0).cos() * (2.0 * (9.0 + theta.cos())).sqrt()) / 16.0;
        assert!((a.lambda - lambda).abs() < 1e-12, "n = {n}");
    }
}

#[test]
fn two_ring_spectrum_adds_the_regular_eigenvalues() {
    for n in [3, 5, 8] {
        let one = analyze(&CatmullClark, n, Reach::OneRing).unwrap();
        let two = analyze(&CatmullClark, n, Reach::TwoRing).unwrap();
        assert_eq!(two.spectrum.values.len(), 6 * n + 1);
        // The outer block contributes 1/8, 1/16, 1/32, 1/64, n times each.
        let mut extra: Vec<f64> = two.spectrum.values.iter().map(|z| z.re).collect();
        for z in &one.spectrum.values {
            let k = extra
                .iter()
                .position(|x| (x - z.re).abs() < 1e-9)
                .expect("1-ring eigenvalue");
            extra.remove(k);
        }
        extra.sort_by(|a, b| b.total_cmp(a));
        let mut expected: Vec<f64> = [0.125, 0.0625, 0.03125, 0.015625]
            .iter()
            .flat_map(|&x| vec![x; n])
            .collect();
        expected.sort_by(|a, b| b.total_cmp(a));
        for (x, e) in extra.iter().zip(&expected) {
            assert!((x - e).abs() < 1e-10, "n = {n}: {x} vs {e}");
        }
        assert!((one.lambda - two.lambda).abs() < 1e-12);
    }
}

#[test]
fn limit_and_tangent_stencils_match_the_closed_forms() {
    for n in (3..=16).chain([24, 64]) {
        let a = analyze(&CatmullClark, n, Reach::OneRing).unwrap();
        let masks = CatmullClark
            .limit_masks(&VertexConfig::interior(n))
            .unwrap();
        let flat = |m: &limitsurf::scheme::LimitMask| m.flat();
        let limit = flat(&masks.position);
        for (x, y) in a.stencils.limit.iter().zip(&limit) {
            assert!((x - y).abs() < 1e-12, "n = {n}: limit {x} vs {y}");
        }
        // The closed-form tangents carry 4 cos(iθ) on the edges; ours carry cos(iθ).
        for k in 0..2 {
            let closed = flat(&masks.tangents[k]);
            for (x, y) in a.stencils.tangents[k].iter().zip(&closed) {
                assert!(
                    (4.0 * x - y).abs() < 1e-11,
                    "n = {n} tangent {k}: {x} vs {y}"
                );
            }
        }
    }
}

#[test]
fn local_matrices_are_affine_and_the_regular_case_is_bicubic() {
    let m = local_matrix(&CatmullClark, 4, Reach::OneRing).unwrap();
    for i in 0..m.size {
        let sum: f64 = (0..m.size).map(|j| m.get(i, j)).sum();
        assert!((sum - 1.0).abs() < 1e-15);
    }
    // Regular vertex rule: 9/16, 3/32 per edge neighbour, 1/64 per face neighbour.
    assert!((m.get(0, 0) - 9.0 / 16.0).abs() < 1e-15);
    assert!((m.get(0, 1) - 3.0 / 32.0).abs() < 1e-15);
    assert!((m.get(0, 5) - 1.0 / 64.0).abs() < 1e-15);
    assert!(local_matrix(&CatmullClark, 2, Reach::OneRing).is_err());
}

#[test]
fn catmull_clark_characteristic_maps_are_regular_and_injective() {
    use limitsurf::analysis::characteristic;
    for n in 3..=16 {
        let c = characteristic(&CatmullClark, n).unwrap();
        assert!(
            c.regular && c.injective && c.winding.abs() == 1,
            "n = {n}: {c:?}"
        );
        // Catmull-Clark's cup is convex and its saddles hyperbolic over the ring.
        assert!(
            c.cup.one_sign && c.cup.k_min > 0.0,
            "n = {n}: cup {:?}",
            c.cup
        );
        for s in c.saddles {
            assert!(s.one_sign && s.k_max < 0.0, "n = {n}: saddle {s:?}");
        }
    }
}

#[test]
fn bounded_family_characteristic_maps_match_the_literature() {
    use limitsurf::analysis::characteristic;
    use limitsurf::scheme::Bounded;
    // literature.md §2.3: regular up to lambda 0.9 for every tested valence; the cup
    // stops being convex above about 0.63–0.71, and changes sign at 0.9.
    for n in [3, 5, 6, 8, 10, 12, 16] {
        for lambda in [0.6, 0.7, 0.8, 0.9] {
            let c = characteristic(&Bounded::new(lambda).unwrap(), n).unwrap();
            assert!(
                c.regular && c.injective,
                "n = {n}, lambda = {lambda}: {c:?}"
            );
        }
        let c = characteristic(&Bounded::new(0.9).unwrap(), n).unwrap();
        assert!(!c.cup.one_sign, "n = {n}: cup at 0.9 {:?}", c.cup);
    }
    let c = characteristic(&Bounded::new(0.6).unwrap(), 8).unwrap();
    assert!(c.cup.one_sign && c.cup.ratio < 1.5, "{:?}", c.cup);
}

/// The 1-ring's shape in the characteristic map: √2 on the regular grid, above 1 for
/// Catmull-Clark, a star (below 1) for the 1-ring bounded family at λ = 0.9, whose
/// surface ripples.
#[test]
fn ring_shape_of_the_characteristic_map() {
    use limitsurf::analysis::characteristic;
    use limitsurf::scheme::{Bounded, CatmullClark};
    let regular = characteristic(&CatmullClark, 4).unwrap().ring_shape;
    assert!((regular - 2f64.sqrt()).abs() < 1e-9, "{regular}");
    for n in [3, 5, 8, 12] {
        let cc = characteristic(&CatmullClark, n).unwrap().ring_shape;
        let tuned = characteristic(&Bounded::new(0.9).unwrap(), n)
            .unwrap()
            .ring_shape;
        assert!(
            cc > 1.2 && tuned < 0.8,
            "valence {n}: CC {cc}, bounded 0.9 {tuned}"
        );
    }
}

/// The Fourier (block-diagonal) spectrum of a symmetric scheme equals the dense one:
/// same eigenvalues, and left/right vectors that are eigenvectors of the same matrix.
#[test]
fn fourier_spectra_equal_dense_spectra() {
    use limitsurf::analysis::{dense_spectrum, is_rotation_symmetric, symmetric_spectrum};
    use limitsurf::scheme::Bounded;
    let schemes: Vec<Box<dyn Scheme>> =
        vec![Box::new(CatmullClark), Box::new(Bounded::new(0.9).unwrap())];
    for scheme in &schemes {
        for n in [3, 5, 8, 13] {
            for reach in [Reach::OneRing, Reach::TwoRing] {
                let m = local_matrix(scheme.as_ref(), n, reach).unwrap();
                assert!(is_rotation_symmetric(&m));
                let (f, d) = (symmetric_spectrum(&m).unwrap(), dense_spectrum(&m).unwrap());
                for (a, b) in f.values.iter().zip(&d.values) {
                    assert!(
                        (a.modulus() - b.modulus()).abs() < 1e-10,
                        "{n} {reach:?}: {a:?} vs {b:?}"
                    );
                }
                // Every Fourier pair is an eigenpair: |A r − z r| and |l A − z l| small.
                for k in 0..m.size {
                    let z = f.values[k];
                    let (r, l) = (&f.right(k), &f.left(k));
                    let mut worst = 0.0f64;
                    for i in 0..m.size {
                        let (mut ar, mut la) = ((0.0, 0.0), (0.0, 0.0));
                        for j in 0..m.size {
                            ar.0 += m.get(i, j) * r[j].0;
                            ar.1 += m.get(i, j) * r[j].1;
                            la.0 += l[j].0 * m.get(j, i);
                            la.1 += l[j].1 * m.get(j, i);
                        }
                        let zr = (z.re * r[i].0 - z.im * r[i].1, z.re * r[i].1 + z.im * r[i].0);
                        let zl = (z.re * l[i].0 - z.im * l[i].1, z.re * l[i].1 + z.im * l[i].0);
                        worst = worst
                            .max((ar.0 - zr.0).hypot(ar.1 - zr.1))
                            .max((la.0 - zl.0).hypot(la.1 - zl.1));
                    }
                    assert!(
                        worst < 1e-10,
                        "{} n = {n}: eigenpair {k} off by {worst:e}",
                        scheme.name()
                    );
                }
            }
        }
    }
}

/// Valence 360 is analysed through its Fourier blocks: the spectrum matches Catmull-Clark's
/// closed form.
#[test]
fn valence_360_is_analysed_by_symmetry() {
    let a = analyze(&CatmullClark, 360, Reach::TwoRing).unwrap();
    let theta = 2.0 * PI / 360.0;
    let lambda =
        (5.0 + theta.cos() + (theta / 2.0).cos() * (2.0 * (9.0 + theta.cos())).sqrt()) / 16.0;
    assert!((a.lambda - lambda).abs() < 1e-12);
    assert!((a.stencils.limit.iter().sum::<f64>() - 1.0).abs() < 1e-12);
}
