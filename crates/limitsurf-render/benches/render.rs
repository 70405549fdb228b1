//! Rendering speed: a 160 × 160 quad saddle (51 200 triangles) at 800 × 600 with 3 × 3
//! samples, smooth, flat with edges, and coloured; throughput in output pixels.
//! `cargo bench -p limitsurf-render --bench render`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use limitsurf_render::{render, RenderOptions, Shading, Values, View};

#[path = "../tests/common/mod.rs"]
mod common;
use common::saddle;

fn bench(c: &mut Criterion) {
    let scene = saddle(160);
    let mut coloured = scene.clone();
    coloured.values = Values::PerVertex(scene.positions.iter().map(|p| p[2]).collect());
    let base = RenderOptions::default().with_view(View::ThreeQuarter);
    let mut group = c.benchmark_group("render_saddle_51k_tris_800x600_ss3");
    group.sample_size(10);
    group.throughput(Throughput::Elements(800 * 600));
    group.bench_function("smooth", |b| b.iter(|| render(&scene, &base).unwrap()));
    let flat = base.clone().with_shading(Shading::Flat).with_edges(true);
    group.bench_function("flat_edges", |b| b.iter(|| render(&scene, &flat).unwrap()));
    group.bench_function("colour_map", |b| {
        b.iter(|| render(&coloured, &base).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
