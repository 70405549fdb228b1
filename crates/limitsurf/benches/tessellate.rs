//! Criterion benchmarks of the polygonizations (triangles per second).
//!
//! ```text
//! cargo bench --bench tessellate            # about 30 s
//! cargo bench --bench tessellate -- --quick # a few seconds, coarser
//! ```
//!
//! Every method on TR-689's Figure-1 shape (`fan(8, 6)`, valence-8 EV on an elliptic
//! paraboloid) at level 3, under `bounded:lambda=0.9` and Catmull-Clark; throughput in
//! output triangles. Each iteration is a whole `tessellate` call, including building
//! its evaluator.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::shapes::fan;
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
use std::hint::black_box;
use std::time::Duration;

fn methods(c: &mut Criterion) {
    let mesh = fan(8, 6);
    let options = TessellateOptions::default().with_levels(3);
    let schemes: [(&str, Box<dyn Scheme>); 2] = [
        ("bounded_0.9", Box::new(Bounded::new(0.9).unwrap())),
        ("cc", Box::new(CatmullClark)),
    ];
    for (name, scheme) in &schemes {
        let mut group = c.benchmark_group(format!("tessellate_fig1_level3_{name}"));
        group
            .sample_size(10)
            .measurement_time(Duration::from_secs(2));
        for method in Method::ALL {
            let triangles = tessellate(&mesh, scheme.as_ref(), method, &options)
                .unwrap()
                .triangles
                .len();
            group.throughput(Throughput::Elements(triangles as u64));
            group.bench_function(method.name(), |b| {
                b.iter(|| tessellate(black_box(&mesh), scheme.as_ref(), method, &options).unwrap())
            });
        }
        group.finish();
    }
}

criterion_group!(benches, methods);
criterion_main!(benches);
