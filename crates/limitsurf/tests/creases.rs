//! Sharp features in refinement, checked against facts that need no reference
//! implementation: infinitely sharp creases follow the cubic B-spline rules along the
//! crease, infinitely sharp corners never move, zero sharpness changes nothing, and
//! holes and the boundary rule `none` remove faces without moving any point. (The
//! agreement with OpenSubdiv itself, to 1e-12, is in `tests/osd_creases.rs`.)

use limitsurf::mesh::{
    BoundaryInterpolation, Corner, Crease, CreaseMethod, PolyMesh, SubdivisionTags, Topology,
};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::CatmullClark;
use limitsurf::shapes;

fn refine_all(mesh: &PolyMesh, levels: usize, options: &RefineOptions) -> Vec<Vec<f64>> {
    let topology = Topology::new(mesh).unwrap();
    let plan = RefinementPlan::new(&topology, &CatmullClark, levels, options).unwrap();
    plan.refine_all(&mesh.positions).unwrap()
}

fn tagged(mesh: &PolyMesh, tags: SubdivisionTags) -> PolyMesh {
    PolyMesh {
        tags,
        uvs: None,
        ..mesh.clone()
    }
}

fn point(p: &[f64], v: usize) -> [f64; 3] {
    [p[3 * v], p[3 * v + 1], p[3 * v + 2]]
}

/// The four edges of the cube's bottom face (vertices 0, 2, 3, 1 in `shapes::cube`),
/// infinitely sharp: every level's points on that loop are the uniform cubic B-spline
/// subdivision of the loop, whatever the surface does around it.
#[test]
fn an_infinitely_sharp_loop_subdivides_as_a_cubic_b_spline() {
    let cube = shapes::cube();
    let face: Vec<u32> = cube.faces().next().unwrap().to_vec();
    let creases = (0..4)
        .map(|i| Crease {
            vertices: [face[i], face[(i + 1) % 4]],
            sharpness: 10.0,
        })
        .collect();
    let mesh = tagged(
        &cube,
        SubdivisionTags {
            creases,
            ..Default::default()
        },
    );
    let topology = Topology::new(&mesh).unwrap();
    let plan = RefinementPlan::new(&topology, &CatmullClark, 1, &RefineOptions::default()).unwrap();
    let level = plan.refine_all(&mesh.positions).unwrap().pop().unwrap();
    let layout = limitsurf::refine::ChildLayout::of(&topology);
    for i in 0..4 {
        let (prev, v, next) = (face[(i + 3) % 4], face[i], face[(i + 1) % 4]);
        let want: Vec<f64> = (0..3)
            .map(|k| {
                let c = |u: u32| mesh.positions[3 * u as usize + k];
                (c(prev) + 6.0 * c(v) + c(next)) / 8.0
            })
            .collect();
        let got = point(&level, layout.vertex_point(v as usize) as usize);
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).abs() < 1e-15,
                "vertex {v}: {got:?} vs {want:?}"
            );
        }
    }
    assert!(plan.is_tagged());
}

#[test]
fn an_infinitely_sharp_corner_never_moves_and_a_semi_sharp_one_does_later() {
    let cube = shapes::cube();
    for (sharpness, still) in [(10.0f32, 4usize), (3.0, 3)] {
        let mesh = tagged(
            &cube,
            SubdivisionTags {
                corners: vec![Corner {
                    vertex: 0,
                    sharpness,
                }],
                ..Default::default()
            },
        );
        let levels = refine_all(&mesh, 4, &RefineOptions::default());
        let topology = Topology::new(&mesh).unwrap();
        let plan =
            RefinementPlan::new(&topology, &CatmullClark, 4, &RefineOptions::default()).unwrap();
        // Follow vertex 0 through the levels (a vertex point's index moves each level).
        let mut v = 0usize;
        for (k, positions) in levels.iter().enumerate().skip(1) {
            v = limitsurf::refine::ChildLayout::of(plan.topology(k - 1)).vertex_point(v) as usize;
            let moved = point(positions, v) != point(&mesh.positions, 0);
            assert_eq!(moved, k > still, "sharpness {sharpness}, level {k}");
        }
    }
}

#[test]
fn zero_sharpness_and_no_holes_change_nothing() {
    let cube = shapes::cube();
    let mesh = tagged(
        &cube,
        SubdivisionTags {
            creases: vec![Crease {
                vertices: [0, 1],
                sharpness: 0.0,
            }],
            corners: vec![Corner {
                vertex: 3,
                sharpness: -1.0,
            }],
            ..Default::default()
        },
    );
    let options = RefineOptions::default();
    assert_eq!(
        refine_all(&mesh, 3, &options),
        refine_all(&cube, 3, &options)
    );
}

#[test]
fn holes_and_boundary_none_drop_faces_but_move_no_point() {
    let grid = shapes::grid(4, 4);
    let holed = tagged(
        &grid,
        SubdivisionTags {
            holes: vec![5],
            ..Default::default()
        },
    );
    let options = RefineOptions::default();
    assert_eq!(
        refine_all(&holed, 2, &options),
        refine_all(&grid, 2, &options)
    );
    let topology = Topology::new(&holed).unwrap();
    let plan = RefinementPlan::new(&topology, &CatmullClark, 2, &options).unwrap();
    let out = plan.refine(&holed.positions).unwrap();
    assert_eq!(out.face_count(), 16 * 16 - 16);
    // Under `none`, the faces at boundary vertices go: only the inner 2 × 2 of the
    // 4 × 4 grid keeps a surface; the points are those of edge-only.
    let none = options.clone().with_boundary(BoundaryInterpolation::None);
    assert_eq!(refine_all(&grid, 2, &none), refine_all(&grid, 2, &options));
    let topology = Topology::new(&grid).unwrap();
    let plan = RefinementPlan::new(&topology, &CatmullClark, 2, &none).unwrap();
    assert_eq!(plan.refine(&grid.positions).unwrap().face_count(), 4 * 16);
}

#[test]
fn chaikin_equals_uniform_for_a_constant_integral_crease() {
    let cube = shapes::cube();
    let face: Vec<u32> = cube.faces().next().unwrap().to_vec();
    let creases = (0..4)
        .map(|i| Crease {
            vertices: [face[i], face[(i + 1) % 4]],
            sharpness: 2.0,
        })
        .collect();
    let mesh = tagged(
        &cube,
        SubdivisionTags {
            creases,
            ..Default::default()
        },
    );
    let uniform = refine_all(&mesh, 3, &RefineOptions::default());
    let chaikin = refine_all(
        &mesh,
        3,
        &RefineOptions::default().with_crease_method(CreaseMethod::Chaikin),
    );
    assert_eq!(uniform, chaikin);
}

#[test]
fn bad_tags_are_refused_with_the_tag_named() {
    let cube = shapes::cube();
    for (tags, expect) in [
        (
            SubdivisionTags {
                creases: vec![Crease {
                    vertices: [0, 7],
                    sharpness: 1.0,
                }],
                ..Default::default()
            },
            "crease 0",
        ),
        (
            SubdivisionTags {
                corners: vec![Corner {
                    vertex: 99,
                    sharpness: 1.0,
                }],
                ..Default::default()
            },
            "corner 0",
        ),
        (
            SubdivisionTags {
                holes: vec![6],
                ..Default::default()
            },
            "hole 0",
        ),
    ] {
        let e = Topology::new(&tagged(&cube, tags)).unwrap_err().to_string();
        assert!(e.contains(expect), "{e}");
    }
}

/// A bumpy 4 × 4 grid with one infinitely sharp interior edge whose ends (vertices 12,
/// the centre, and 13) are darts.
fn dart_grid() -> PolyMesh {
    let mut grid = shapes::grid(4, 4);
    for p in grid.positions.chunks_exact_mut(3) {
        p[2] = 0.2 * p[0] * p[0] - 0.1 * p[0] * p[1] + 0.05 * p[1] * p[1] * p[1];
    }
    tagged(
        &grid,
        SubdivisionTags {
            creases: vec![Crease {
                vertices: [12, 13],
                sharpness: 10.0,
            }],
            ..Default::default()
        },
    )
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt()
}

/// The limit point of a dart is where its vertex converges under refinement: the
/// distance shrinks every level, to 4e-4 of the first after six. (The smooth limit
/// mask, which OpenSubdiv applies at darts, is not: refinement stalls 1.3e-2 away from
/// it.) Computed at the cage and again at level 3, from a different geometry, the limit
/// point and normal are the same: the stencil is invariant under the dart's own step.
#[test]
fn a_dart_limit_is_where_its_vertex_converges() {
    use limitsurf::limit::LimitPlan;
    use limitsurf::refine::ChildLayout;
    let mesh = dart_grid();
    let options = RefineOptions::default();
    let topology = Topology::new(&mesh).unwrap();
    const LEVELS: usize = 6;
    let plan = RefinementPlan::new(&topology, &CatmullClark, LEVELS, &options).unwrap();
    let levels = plan.refine_all(&mesh.positions).unwrap();
    let frame = LimitPlan::new(&topology, &CatmullClark, &options)
        .unwrap()
        .apply(&mesh.positions)
        .unwrap();
    let limit = point(&frame.positions, 12);
    // The smooth (valence-4) limit mask at the centre: 4/9, 1/9 per edge, 1/36 per face.
    let smooth = {
        let p = |v: usize| point(&mesh.positions, v);
        let edges = [7, 11, 13, 17];
        let faces = [6, 8, 16, 18];
        std::array::from_fn(|k| {
            4.0 / 9.0 * p(12)[k]
                + edges.iter().map(|&e| p(e)[k] / 9.0).sum::<f64>()
                + faces.iter().map(|&f| p(f)[k] / 36.0).sum::<f64>()
        })
    };
    let mut v = 12usize;
    let mut ours = Vec::new();
    let mut theirs = Vec::new();
    for (level, positions) in levels.iter().enumerate() {
        ours.push(distance(point(positions, v), limit));
        theirs.push(distance(point(positions, v), smooth));
        if level < LEVELS {
            v = ChildLayout::of(plan.topology(level)).vertex_point(v) as usize;
        }
    }
    println!("distance to our dart limit by level: {ours:?}");
    println!("distance to the smooth mask point: {theirs:?}");
    for k in 1..=LEVELS {
        assert!(
            ours[k] < ours[k - 1],
            "level {k}: the vertex moves away from the limit"
        );
    }
    assert!(
        ours[LEVELS] < 5e-4 * ours[0],
        "the vertex does not converge: {ours:?}"
    );
    assert!(
        theirs[LEVELS] > 100.0 * ours[LEVELS],
        "the smooth mask is as good"
    );
    let deep = LimitPlan::for_level(&plan, 3, &CatmullClark, &options)
        .unwrap()
        .apply(&levels[3])
        .unwrap();
    let mut w = 12usize;
    for level in 0..3 {
        w = ChildLayout::of(plan.topology(level)).vertex_point(w) as usize;
    }
    let d = distance(point(&deep.positions, w), limit);
    assert!(d < 1e-13, "limit at level 3 differs by {d:e}");
    let (n0, n3) = (point(&frame.normals, 12), point(&deep.normals, w));
    let dot: f64 = (0..3).map(|k| n0[k] * n3[k]).sum();
    assert!(
        dot > 1.0 - 1e-12,
        "normals at the cage and level 3 differ: {n0:?} {n3:?}"
    );
}

/// Exact evaluation refines uniformly until semi-sharp sharpness has run out; where
/// that passes the face bound, the error says so instead of exhausting memory.
#[test]
fn evaluation_refuses_sharpness_that_would_need_too_many_levels() {
    use limitsurf::eval::{EvalOptions, Evaluator};
    let mut grid = tagged(
        &shapes::grid(4, 4),
        SubdivisionTags {
            creases: vec![Crease {
                vertices: [6, 7],
                sharpness: 9.5,
            }],
            ..Default::default()
        },
    );
    let e = Evaluator::new(&grid, &CatmullClark, &EvalOptions::default()).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("semi-sharp sharpness runs out after 10"),
        "{text}"
    );
    assert!(text.contains("EvalOptions::max_faces"), "{text}");
    grid.tags.creases[0].sharpness = 2.0;
    let eval = Evaluator::new(&grid, &CatmullClark, &EvalOptions::default()).unwrap();
    assert!(eval.isolation_level() >= 2);
}
