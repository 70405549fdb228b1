//! The characteristic ring is the limit surface: its samples equal the exact
//! evaluator's values at the same (face, u, v), for every kind of scheme.

use limitsurf::analysis::{
    bounded_ring, characteristic_fields, eigen_fan, export_scheme, load_scheme, ring_samples,
};
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::scheme::{Bounded, CatmullClark, Reach, Scheme};

/// Largest |ring sample − evaluator| over every sample and all five eigenfunctions,
/// relative to the fields' size.
fn ring_vs_evaluator(scheme: &dyn Scheme, n: usize) -> f64 {
    let fields = characteristic_fields(scheme, n).unwrap();
    let zero = vec![0.0; fields[0].len()];
    let meshes = [
        eigen_fan(n, [&fields[0], &fields[1], &fields[2]]).unwrap(),
        eigen_fan(n, [&fields[3], &fields[4], &zero]).unwrap(),
    ];
    let samples = ring_samples(scheme, n).unwrap();
    assert_eq!(samples.len(), n * 12 * limitsurf::analysis::SAMPLES.pow(2));
    let points: Vec<(usize, f64, f64)> = samples.iter().map(|s| (s.face, s.u, s.v)).collect();
    let scale = fields.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut worst = 0.0f64;
    for (m, mesh) in meshes.iter().enumerate() {
        let eval = Evaluator::new(mesh, scheme, &EvalOptions::default()).unwrap();
        for (s, got) in samples.iter().zip(eval.evaluate_many(&points)) {
            let got = got.unwrap();
            for d in 0..if m == 0 { 3 } else { 2 } {
                worst = worst.max((got.position[d] - s.values[3 * m + d]).abs() / scale);
            }
        }
    }
    worst
}

fn check(scheme: &dyn Scheme, valences: &[usize]) {
    for &n in valences {
        let d = ring_vs_evaluator(scheme, n);
        assert!(
            d < 1e-12,
            "{} at valence {n}: ring off the limit by {d:e}",
            scheme.name()
        );
    }
}

#[test]
fn ring_samples_are_the_limit_surface_for_catmull_clark() {
    check(&CatmullClark, &[3, 5, 8]);
}

#[test]
fn ring_samples_are_the_limit_surface_for_the_bounded_family() {
    check(&Bounded::new(0.9).unwrap(), &[3, 5, 8]);
    check(&Bounded::tuned(), &[6]);
}

#[test]
fn ring_samples_are_the_limit_surface_for_two_ring_rules() {
    let scheme = bounded_ring(0.8, [0.1, -0.2, 0.05, 0.1, 0.05, -0.05], 6).unwrap();
    check(&scheme, &[6]);
}

#[test]
fn ring_samples_are_the_limit_surface_for_scheme_files() {
    let dir = std::env::temp_dir().join(format!("limitsurf-ring-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scheme = bounded_ring(0.8, [0.1, -0.2, 0.05, 0.1, 0.05, -0.05], 5).unwrap();
    let path = dir.join("ring.json");
    let file = export_scheme(&scheme, "ring-test", &[5], Reach::TwoRing).unwrap();
    limitsurf::analysis::write_scheme_file(&file, &path).unwrap();
    let (loaded, _) = load_scheme(&path).unwrap();
    check(&loaded, &[5]);
}
