//! Criterion benchmarks of uniform Catmull-Clark refinement to level 4.
//!
//! ```text
//! cargo bench --bench refine            # 45–90 s on 2 cores
//! cargo bench --bench refine -- --quick # about 20 s, coarser
//! cargo bench --bench refine -- cube    # only the fast signal
//! ```
//!
//! One group per mesh, throughput in elements = vertices of the last level:
//!
//! * `plan`: [`RefinementPlan::new`] from a prebuilt base [`Topology`] (all topology and
//!   stencils of the four levels);
//! * `positions`: [`RefinementPlan::refine_positions`] (rayon-parallel on big levels);
//! * `limit_apply`: [`LimitPlan::apply`] on the last level (limit positions, tangents,
//!   normals), the limit plan prebuilt.
//!
//! Meshes: the cube (6 quads → 1 536, a fast signal), the torus 100×100 (10 000 regular
//! quads → 2.56 M) and the octagon torus 41×41 (10 086 quads, every face touches a
//! valence-8 vertex → 2.58 M). The big meshes take one iteration per sample (flat
//! sampling, ten samples): a plan takes most of a second or more to build there.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, SamplingMode, Throughput};
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::{RefineBuffers, RefineOptions, RefinementPlan};
use limitsurf::scheme::CatmullClark;
use limitsurf::shapes::{cube, octagon_torus, torus};
use std::cell::OnceCell;
use std::hint::black_box;
use std::time::Duration;

const LEVELS: usize = 4;

/// Outputs of big benchmarks are dropped outside the timed region (freeing a level-4
/// plan costs tens of milliseconds of munmap that is not construction); small ones are
/// dropped in it, so that thousands of results are not held at once.
fn run<O>(b: &mut criterion::Bencher<'_>, big: bool, mut f: impl FnMut() -> O) {
    if big {
        b.iter_batched(|| (), |()| f(), BatchSize::PerIteration);
    } else {
        b.iter(f);
    }
}

fn bench_mesh(c: &mut Criterion, name: &str, mesh: &PolyMesh, big: bool) {
    let options = RefineOptions::default();
    let topology = Topology::new(mesh).expect("valid mesh");
    // Output counts without refining: every face of k corners becomes k quads, so after
    // the first level V' = V + E + F with E' = 2E + C and F' = C (C corners).
    let vertices_out = vertices_after(&topology, LEVELS);

    let mut group = c.benchmark_group(format!("{name}_L{LEVELS}"));
    group.throughput(Throughput::Elements(vertices_out));
    group.sample_size(10);
    group.warm_up_time(Duration::from_millis(500));
    if big {
        group
            .sampling_mode(SamplingMode::Flat)
            .measurement_time(Duration::from_secs(3));
    } else {
        group.measurement_time(Duration::from_secs(1));
    }

    // Criterion calls a benchmark's closure once per sample, and only when the benchmark
    // passes the command-line filter: setup runs lazily, once (`-- cube` builds no big
    // plan).
    group.bench_function("plan", |b| {
        run(b, big, || {
            RefinementPlan::new(black_box(&topology), &CatmullClark, LEVELS, &options)
                .expect("plan")
        })
    });

    let plan = OnceCell::new();
    let plan = || {
        plan.get_or_init(|| {
            RefinementPlan::new(&topology, &CatmullClark, LEVELS, &options).expect("plan")
        })
    };
    group.bench_function("positions", |b| {
        let plan = plan();
        run(b, big, || {
            plan.refine_positions(black_box(&mesh.positions))
                .expect("positions")
        })
    });

    group.bench_function("positions_reused_buffers", |b| {
        let plan = plan();
        let mut buffers = RefineBuffers::default();
        plan.refine_into(&mesh.positions, &mut buffers)
            .expect("positions");
        b.iter(|| {
            plan.refine_into(black_box(&mesh.positions), &mut buffers)
                .expect("positions")
                .len()
        })
    });

    let limit = OnceCell::new();
    group.bench_function("limit_apply", |b| {
        let (limit, positions) = limit.get_or_init(|| {
            let plan = plan();
            let positions = plan.refine_positions(&mesh.positions).expect("positions");
            let limit =
                LimitPlan::new(plan.topology(LEVELS), &CatmullClark, &options).expect("limit plan");
            (limit, positions)
        });
        run(b, big, || limit.apply(black_box(positions)).expect("limit"))
    });
    group.finish();
}

/// Vertices after `levels` uniform steps (closed or open manifold meshes alike).
fn vertices_after(topology: &Topology, levels: usize) -> u64 {
    let (mut v, mut e, mut f, mut c) = (
        topology.vertex_count() as u64,
        topology.edge_count() as u64,
        topology.face_count() as u64,
        topology.corner_count() as u64,
    );
    for _ in 0..levels {
        (v, e, f, c) = (v + e + f, 2 * e + c, c, 4 * c);
    }
    v
}

fn benches(c: &mut Criterion) {
    bench_mesh(c, "cube", &cube(), false);
    bench_mesh(c, "torus_100x100", &torus(100, 100), true);
    bench_mesh(c, "octagon_torus_41x41", &octagon_torus(41, 41), true);
}

criterion_group!(refine, benches);
criterion_main!(refine);
