//! Criterion benchmarks of exact limit evaluation ([`Evaluator`]).
//!
//! ```text
//! cargo bench --bench eval            # about 15 s
//! cargo bench --bench eval -- --quick # a few seconds, coarser
//! cargo bench --bench eval -- deep    # only the single deep point
//! ```
//!
//! Group `eval_many`, throughput in elements = points, evaluators prebuilt:
//!
//! * `regular_torus_64x64`: 10 000 uniform points on the torus 64×64 (every face a
//!   B-spline patch);
//! * `ev_faces_fan8_cc`: 10 000 points on the 8 faces around the valence-8 centre of
//!   `fan(8, 4)`, u and v log-uniform in [1e-6, 1] (most points many levels deep),
//!   Catmull-Clark;
//! * `ev_faces_fan8_bounded_0.9`: the same points, bounded scheme λ = 0.9.
//!
//! Group `eval_single`: one [`Evaluator::evaluate`] at (0, 1e-12, 1e-12) on `fan(8, 4)`
//! under the bounded scheme λ = 0.9 (about 40 levels below the base mesh).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::mesh::PolyMesh;
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::shapes::{fan, torus};
use std::hint::black_box;
use std::time::Duration;

const POINTS: usize = 10_000;

type Point = (usize, f64, f64);

/// SplitMix64, uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as f64 / 2f64.powi(64)
    }

    fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }
}

/// Uniform points on a quad mesh.
fn uniform_points(mesh: &PolyMesh, rng: &mut Rng) -> Vec<Point> {
    (0..POINTS)
        .map(|_| (rng.below(mesh.face_count()), rng.unit(), rng.unit()))
        .collect()
}

/// Points on the quads at vertex `centre`, offsets from its corner log-uniform in
/// [1e-6, 1].
fn corner_points(mesh: &PolyMesh, centre: u32, rng: &mut Rng) -> Vec<Point> {
    let faces: Vec<(usize, usize)> = mesh
        .faces()
        .enumerate()
        .filter(|(_, f)| f.len() == 4)
        .filter_map(|(i, f)| f.iter().position(|&v| v == centre).map(|c| (i, c)))
        .collect();
    (0..POINTS)
        .map(|_| {
            let (f, corner) = faces[rng.below(faces.len())];
            let (x, y) = (10f64.powf(-6.0 * rng.unit()), 10f64.powf(-6.0 * rng.unit()));
            let u = if corner == 1 || corner == 2 {
                1.0 - x
            } else {
                x
            };
            let v = if corner >= 2 { 1.0 - y } else { y };
            (f, u, v)
        })
        .collect()
}

fn evaluator(mesh: &PolyMesh, scheme: &dyn Scheme) -> Evaluator {
    Evaluator::new(mesh, scheme, &EvalOptions::default()).expect("evaluator")
}

fn benches(c: &mut Criterion) {
    let mut rng = Rng(0x5eed_2024);
    let torus = torus(64, 64);
    let regular = uniform_points(&torus, &mut rng);
    let fan = fan(8, 4);
    let deep = corner_points(&fan, 0, &mut rng);
    let bounded = Bounded::new(0.9).expect("bounded scheme");

    let cases: [(&str, Evaluator, &[Point]); 3] = [
        (
            "regular_torus_64x64",
            evaluator(&torus, &CatmullClark),
            &regular,
        ),
        ("ev_faces_fan8_cc", evaluator(&fan, &CatmullClark), &deep),
        (
            "ev_faces_fan8_bounded_0.9",
            evaluator(&fan, &bounded),
            &deep,
        ),
    ];
    let mut group = c.benchmark_group("eval_many");
    group.throughput(Throughput::Elements(POINTS as u64));
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs(2));
    for (name, ev, points) in &cases {
        assert!(
            ev.evaluate_many(points).iter().all(Result::is_ok),
            "{name}: a point failed"
        );
        let mut out = Vec::new();
        group.bench_function(*name, |b| {
            b.iter(|| ev.evaluate_many_into(black_box(points), &mut out))
        });
    }
    group.finish();

    let ev = evaluator(&fan, &bounded);
    let mut group = c.benchmark_group("eval_single");
    group.throughput(Throughput::Elements(1));
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs(2));
    group.bench_function("deep_point_fan8_bounded_0.9", |b| {
        b.iter(|| {
            ev.evaluate(0, black_box(1e-12), black_box(1e-12))
                .expect("deep point")
        })
    });
    group.finish();
}

criterion_group!(eval, benches);
criterion_main!(eval);
