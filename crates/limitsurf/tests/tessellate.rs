//! Polygonizations: crack-free on the whole asset suite, for every method built and for
//! Catmull-Clark and `bounded:lambda=0.9`; vertices where each method says.

use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::shapes;
use limitsurf::tessellate::{tessellate, Method, TessellateOptions, TriMesh};
use std::collections::HashMap;

fn schemes() -> Vec<(&'static str, Box<dyn Scheme>)> {
    vec![
        ("catmull-clark", Box::new(CatmullClark)),
        ("bounded 0.9", Box::new(Bounded::new(0.9).unwrap())),
    ]
}

fn available() -> Vec<Method> {
    Method::ALL.to_vec()
}

fn size(mesh: &PolyMesh) -> f64 {
    let (lo, hi) = mesh.bounding_box().unwrap();
    (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>().sqrt()
}

/// Vertices closer than `tol` to another vertex (duplicates along seams).
fn near_duplicates(t: &TriMesh, tol: f64) -> usize {
    let cell = |x: f64| (x / tol).floor() as i64;
    let mut grid: HashMap<(i64, i64, i64), Vec<usize>> = HashMap::new();
    let mut count = 0;
    for i in 0..t.vertex_count() {
        let p = t.position(i);
        let (x, y, z) = (cell(p[0]), cell(p[1]), cell(p[2]));
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(list) = grid.get(&(x + dx, y + dy, z + dz)) {
                        for &j in list {
                            let q = t.position(j);
                            let d = (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt();
                            if d < tol {
                                count += 1;
                            }
                        }
                    }
                }
            }
        }
        grid.entry((x, y, z)).or_default().push(i);
    }
    count
}

/// No bad edges; for a closed input, no boundary and the input's Euler characteristic.
fn assert_manifold(
    t: &TriMesh,
    topology: &Topology,
    what: &str,
) -> limitsurf::tessellate::EdgeCounts {
    let edges = t.edge_counts();
    assert_eq!(edges.bad, 0, "{what}: non-manifold or flipped edges");
    if topology.is_closed() {
        assert_eq!(edges.boundary, 0, "{what}: cracks");
        let euler = t.vertex_count() as i64 - edges.manifold as i64 + t.triangles.len() as i64;
        assert_eq!(
            euler,
            topology.euler_characteristic(),
            "{what}: Euler characteristic"
        );
    }
    edges
}

/// A closed manifold input gives a closed manifold output (every edge of exactly two
/// triangles, once each way; the Euler characteristic kept), an open one no bad edges;
/// no two vertices coincide; normals are unit. The characteristic-map methods also at 3
/// rings per step of γ.
#[test]
fn every_method_is_crack_free_on_the_asset_suite() {
    let runs: Vec<(Method, u32)> = available()
        .into_iter()
        .flat_map(|m| {
            let dense = matches!(
                m,
                Method::Exact | Method::BezierSpokes | Method::BezierTriangles
            );
            [(m, 1), (m, 3)].into_iter().take(if dense { 2 } else { 1 })
        })
        .collect();
    for (name, mesh) in shapes::asset_suite() {
        let topology = Topology::new(&mesh).unwrap();
        for (scheme_name, scheme) in schemes() {
            for &(method, density) in &runs {
                let options = TessellateOptions::default()
                    .with_levels(2)
                    .with_ring_density(density);
                let what = format!(
                    "{name} / {scheme_name} / {} / density {density}",
                    method.name()
                );
                let t = tessellate(&mesh, scheme.as_ref(), method, &options)
                    .unwrap_or_else(|e| panic!("{what}: {e}"));
                let edges = assert_manifold(&t, &topology, &what);
                if topology.is_closed() {
                    // assert_manifold checked the boundary and the Euler characteristic.
                } else if method == Method::Adaptive {
                    // Boundary irregular vertices get finer cells along the boundary too.
                    assert!(
                        edges.boundary >= topology.boundary_edge_count() << 2,
                        "{what}"
                    );
                } else {
                    assert_eq!(
                        edges.boundary,
                        topology.boundary_edge_count() << 2,
                        "{what}: boundary edges"
                    );
                }
                // Vertices of the uniform polyhedron may coincide in degenerate cages;
                // limit points of distinct parameters do not.
                if method != Method::Uniform {
                    assert_eq!(
                        near_duplicates(&t, 1e-12 * size(&mesh)),
                        0,
                        "{what}: duplicates"
                    );
                }
                for i in 0..t.vertex_count() {
                    let n = &t.normals[3 * i..3 * i + 3];
                    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                    assert!(
                        (len - 1.0).abs() < 1e-12,
                        "{what}: normal {i} has length {len}"
                    );
                }
            }
        }
    }
}

/// `uniform` puts vertices where refinement does; `limit` and `adaptive` on the exact
/// limit surface at their parameters.
#[test]
fn vertices_are_where_each_method_says() {
    for (name, mesh) in [
        ("fan-8", shapes::fan(8, 3)),
        ("cube", shapes::cube()),
        ("prism-5", shapes::prism(5)),
    ] {
        for (scheme_name, scheme) in schemes() {
            let options = TessellateOptions::default().with_levels(2);
            let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
            for method in [Method::Limit, Method::Adaptive, Method::Exact] {
                let t = tessellate(&mesh, scheme.as_ref(), method, &options).unwrap();
                for (i, p) in t.provenance.iter().enumerate() {
                    let s = eval.evaluate(p.face as usize, p.u, p.v).unwrap();
                    let d = (0..3)
                        .map(|k| (s.position[k] - t.positions[3 * i + k]).abs())
                        .fold(0.0, f64::max);
                    assert!(
                        d < 1e-14,
                        "{name} / {scheme_name} / {}: vertex {i}",
                        method.name()
                    );
                }
            }
            // Every uniform vertex is a vertex of the level-2 refinement.
            let t = tessellate(&mesh, scheme.as_ref(), Method::Uniform, &options).unwrap();
            let topology = Topology::new(&mesh).unwrap();
            let plan =
                RefinementPlan::new(&topology, scheme.as_ref(), 2, &RefineOptions::default())
                    .unwrap();
            let refined = plan.refine_positions(&mesh.positions).unwrap();
            let mut exact: HashMap<[u64; 3], ()> = HashMap::new();
            for p in refined.chunks_exact(3) {
                exact.insert([p[0].to_bits(), p[1].to_bits(), p[2].to_bits()], ());
            }
            for i in 0..t.vertex_count() {
                let p = t.position(i);
                assert!(
                    exact.contains_key(&p.map(f64::to_bits)),
                    "{name} / {scheme_name}: uniform vertex {i}"
                );
            }
            assert_eq!(
                t.vertex_count(),
                refined.len() / 3,
                "{name}: one vertex per refined vertex"
            );
        }
    }
}

/// `adaptive` refines around irregular vertices until the local edges are no longer
/// than the regular ones: far more triangles near the EV at λ = 0.9 than for
/// Catmull-Clark, none added elsewhere.
#[test]
fn adaptive_refines_only_around_evs() {
    let mesh = shapes::fan(8, 4);
    let options = TessellateOptions::default().with_levels(2);
    let count = |scheme: &dyn Scheme, method| {
        let t = tessellate(&mesh, scheme, method, &options).unwrap();
        let near = t.near_ev.iter().filter(|&&x| x).count();
        (t.triangles.len() - near, near)
    };
    let tuned = Bounded::new(0.9).unwrap();
    let (far_u, near_u) = count(&tuned, Method::Uniform);
    let (far_a, near_a) = count(&tuned, Method::Adaptive);
    let (_, near_cc) = count(&CatmullClark, Method::Adaptive);
    assert!(
        near_a > 10 * near_u,
        "λ = 0.9: {near_a} triangles near the EV vs {near_u} uniform"
    );
    assert!(
        near_a > 3 * near_cc,
        "λ = 0.9: {near_a} vs Catmull-Clark {near_cc}"
    );
    // Away from irregular vertices only level transitions add triangles.
    assert!(far_a <= far_u + 4 * 16 * 8, "{far_a} vs {far_u}");
}

/// Bad levels are errors that say so.
#[test]
fn bad_levels_are_errors() {
    let mesh = shapes::cube();
    let prism = shapes::prism(5);
    let e = tessellate(
        &prism,
        &CatmullClark,
        Method::Limit,
        &TessellateOptions::default().with_levels(0),
    )
    .unwrap_err();
    assert!(e.is_user_error() && e.to_string().contains("level"), "{e}");
    let e = tessellate(
        &mesh,
        &CatmullClark,
        Method::Limit,
        &TessellateOptions::default().with_levels(40),
    )
    .unwrap_err();
    assert!(e.is_user_error(), "{e}");
    for density in [0, 17] {
        let e = tessellate(
            &mesh,
            &CatmullClark,
            Method::Exact,
            &TessellateOptions::default().with_ring_density(density),
        )
        .unwrap_err();
        assert!(e.is_user_error() && e.to_string().contains("γ"), "{e}");
    }
    assert_eq!(
        Method::parse("bezier-triangles"),
        Some(Method::BezierTriangles)
    );
    assert_eq!(Method::parse("nope"), None);
}

/// Same input, same output, bit for bit (the parallel parts collect in order).
#[test]
fn output_is_deterministic() {
    let mesh = shapes::fan(5, 3);
    let tuned = Bounded::new(0.9).unwrap();
    for method in Method::ALL {
        let options = TessellateOptions::default().with_levels(2);
        let a = tessellate(&mesh, &tuned, method, &options).unwrap();
        let b = tessellate(&mesh, &tuned, method, &options).unwrap();
        assert_eq!(a.triangles, b.triangles, "{}", method.name());
        let bits = |t: &TriMesh| {
            t.positions
                .iter()
                .chain(&t.normals)
                .map(|x| x.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&a), bits(&b), "{}", method.name());
    }
}

/// The polygon edges of `uniform` are the level-n quads' edges (no diagonals: a closed
/// quad mesh has twice as many edges as faces); the sectors of `exact` are triangles,
/// so all their edges count.
#[test]
fn polygon_edges_leave_out_the_diagonals() {
    let cube = shapes::cube();
    let options = TessellateOptions::default().with_levels(2);
    let t = tessellate(&cube, &CatmullClark, Method::Uniform, &options).unwrap();
    let quads = t.triangles.len() / 2;
    assert_eq!(t.polygon_edges().len(), 2 * quads);
    let e = tessellate(&cube, &CatmullClark, Method::Exact, &options).unwrap();
    let all = e.edge_counts().manifold;
    let drawn = e.polygon_edges().len();
    assert!(drawn < all && drawn > all / 2, "{drawn} of {all}");
    assert!(e.polygon_edges().windows(2).all(|w| w[0] < w[1]));
}

/// Interior valence-2 vertices (folds): no method makes back-to-back triangles there.
/// Before the fix every cell at a fold was split along the diagonal that misses it, so
/// its two faces made the same triangle twice (issue 12: 4 bad edges and 177° of normal
/// deviation on such a cage).
#[test]
fn folds_tessellate_without_back_to_back_triangles() {
    for (name, mesh) in [
        ("folded grid", shapes::folded_grid()),
        ("folded cube", shapes::folded_cube()),
    ] {
        let topology = Topology::new(&mesh).unwrap();
        assert!((0..topology.vertex_count())
            .any(|v| !topology.is_boundary_vertex(v) && topology.valence(v) == 2));
        for method in available() {
            let what = format!("{name} / {}", method.name());
            let options = TessellateOptions::default().with_levels(3);
            let t = tessellate(&mesh, &CatmullClark, method, &options)
                .unwrap_or_else(|e| panic!("{what}: {e}"));
            assert_manifold(&t, &topology, &what);
        }
    }
}

/// A cube whose bottom face's loop is infinitely sharp and whose vertex 7 is an
/// infinitely sharp corner.
fn creased_cube() -> PolyMesh {
    use limitsurf::mesh::{Corner, Crease, SubdivisionTags};
    let mut cube = shapes::cube();
    let face: Vec<u32> = cube.faces().next().unwrap().to_vec();
    cube.tags = SubdivisionTags {
        creases: (0..4)
            .map(|i| Crease {
                vertices: [face[i], face[(i + 1) % 4]],
                sharpness: 10.0,
            })
            .collect(),
        corners: vec![Corner {
            vertex: 7,
            sharpness: 10.0,
        }],
        ..Default::default()
    };
    cube
}

/// Every method on a tagged cage: one closed surface (copies of a point counted once,
/// Euler characteristic 2), vertices on the sharp loop and at the corner split by face
/// with each side's own exact normal (the copies of a crease point differ by the
/// crease's angle), positions of copies bit for bit equal, every normal the exact one
/// of its own face; a hole leaves a gap of the hole's outline.
#[test]
fn tagged_cages_tessellate_closed_with_sharp_normals() {
    let cube = creased_cube();
    let eval = Evaluator::new(&cube, &CatmullClark, &EvalOptions::default()).unwrap();
    for method in available() {
        let what = format!("creased cube, {}", method.name());
        let options = TessellateOptions::default().with_levels(3);
        let t = tessellate(&cube, &CatmullClark, method, &options).unwrap();
        let edges = t.edge_counts();
        assert_eq!((edges.bad, edges.boundary), (0, 0), "{what}: {edges:?}");
        let mut points: Vec<u32> = t.same_point.clone();
        points.sort_unstable();
        points.dedup();
        let euler = points.len() as i64 - edges.manifold as i64 + t.triangles.len() as i64;
        assert_eq!(euler, 2, "{what}: Euler characteristic");
        let mut widest = 0.0f64;
        for (i, &p) in t.same_point.iter().enumerate() {
            let p = p as usize;
            if p != i {
                assert_eq!(t.position(i), t.position(p), "{what}: copy {i} moved");
                let (a, b) = (&t.normals[3 * i..3 * i + 3], &t.normals[3 * p..3 * p + 3]);
                let dot: f64 = (0..3).map(|k| a[k] * b[k]).sum();
                widest = widest.max(dot.clamp(-1.0, 1.0).acos().to_degrees());
            }
            let q = t.provenance[i];
            let exact = eval.evaluate(q.face as usize, q.u, q.v).unwrap().normal;
            let n = &t.normals[3 * i..3 * i + 3];
            let d = (0..3).map(|k| (n[k] - exact[k]).abs()).fold(0.0, f64::max);
            assert!(
                d < 1e-12,
                "{what}: vertex {i} normal is not its face's ({d:e})"
            );
        }
        assert!(
            widest > 45.0,
            "{what}: the crease's two normals differ by only {widest}°"
        );
    }
    let mut holed = cube.clone();
    holed.tags.holes = vec![2];
    let t = tessellate(
        &holed,
        &CatmullClark,
        Method::Exact,
        &TessellateOptions::default(),
    )
    .unwrap();
    assert!(
        t.triangle_face.iter().all(|&f| f != 2),
        "a hole was tessellated"
    );
    let edges = t.edge_counts();
    assert_eq!(
        (edges.bad, edges.boundary),
        (0, 4 * 8),
        "the hole's outline: {edges:?}"
    );
}

/// A non-manifold cage (three sheets on one edge) tessellates through its manifold
/// copy: every face's surface, and the three sheets meet along the fin's edge.
#[test]
fn non_manifold_cages_tessellate() {
    let fin = PolyMesh::from_faces(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.2],
            [0.0, 0.0, 1.0],
        ],
        &[vec![0, 1, 2], vec![1, 0, 3], vec![0, 1, 4]],
    );
    for method in [Method::Uniform, Method::Limit, Method::Exact] {
        let t = tessellate(&fin, &CatmullClark, method, &TessellateOptions::default()).unwrap();
        for f in 0..3 {
            assert!(
                t.triangle_face.contains(&f),
                "{}: face {f} missing",
                method.name()
            );
        }
        assert_eq!(t.edge_counts().bad, 0, "{}", method.name());
    }
}

/// Rings far below what (u, v) resolves: on the cube (its EVs at every corner of the
/// faces) at λ = 0.92 and ring density 8, the innermost ring lies 54 levels below its
/// level-3 face, beyond the 2⁻⁵³ that a base-face parameter next to u = 1 can tell
/// apart. The 2⁻¹²⁰ grid and the evaluator's corner-held points keep every ring point
/// distinct: closed, manifold, the Euler characteristic kept, no two vertices together.
#[test]
fn deep_rings_stay_distinct_at_every_corner() {
    let mesh = shapes::cube();
    let topology = Topology::new(&mesh).unwrap();
    let scheme = Bounded::new(0.92).unwrap();
    let options = TessellateOptions::default()
        .with_levels(3)
        .with_ring_density(8);
    for method in [Method::Exact, Method::BezierTriangles] {
        let t = tessellate(&mesh, &scheme, method, &options).unwrap();
        assert_manifold(&t, &topology, method.name());
        assert_eq!(
            near_duplicates(&t, 1e-9 * size(&mesh)),
            0,
            "{}",
            method.name()
        );
    }
}
